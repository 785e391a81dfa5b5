// MeasureFactorisation's counts on Jacobians whose normal matrix is known by hand:
//   J'J flops = sum over rows r of nnz_r (nnz_r + 1) (multiply-adds of J'J's lower triangle,
//   two flops each); CHOLMOD's factorisation flops = sum over columns j of c_j^2, c_j the
//   count of column j of L (diagonal included), and nnz(L) = sum c_j.
#include "solver/tools/factorisation_cost.h"

#include <memory>

#include <ceres/ceres.h>
#include <gtest/gtest.h>

namespace dirtrel {
namespace {

// r = A x with a fixed 4 x 3 A, so J = A and no entry of J is structurally zero.
class LinearResidual : public ceres::SizedCostFunction<4, 3> {
 public:
  bool Evaluate(double const* const* x, double* r, double** jacobians) const override {
    for (int i = 0; i < 4; ++i) {
      r[i] = 0.0;
      for (int j = 0; j < 3; ++j) {
        const double a = 1.0 + i + 2.0 * j * j;
        r[i] += a * x[0][j];
        if (jacobians && jacobians[0]) jacobians[0][3 * i + j] = a;
      }
    }
    return true;
  }
};

TEST(FactorisationCostTest, DenseBlockCountsMatchTheClosedForm) {
  double x[3] = {0.1, -0.2, 0.3};
  ceres::Problem problem;
  problem.AddResidualBlock(new LinearResidual, nullptr, x);
  const FactorisationCost c = MeasureFactorisation(problem, 2);
  EXPECT_EQ(c.unknowns, 3);
  EXPECT_EQ(c.rows, 4);
  EXPECT_EQ(c.jacobian_nonzeros, 12);
  EXPECT_DOUBLE_EQ(c.normal_flops, 4 * 3 * 4);        // 4 rows, nnz 3: 3 * 4 each
  EXPECT_DOUBLE_EQ(c.factor_nonzeros, 3 + 2 + 1);     // dense 3 x 3 lower triangle
  EXPECT_DOUBLE_EQ(c.factor_flops, 9 + 4 + 1);        // column counts 3, 2, 1
  EXPECT_GT(c.factor_seconds, 0.0);
}

TEST(FactorisationCostTest, SeparateBlocksDoNotCouple) {
  // Two blocks on separate parameters: J'J is block diagonal, L has two dense 3 x 3 blocks.
  double x[3] = {0.1, -0.2, 0.3}, y[3] = {1.0, 2.0, 3.0};
  ceres::Problem problem;
  problem.AddResidualBlock(new LinearResidual, nullptr, x);
  problem.AddResidualBlock(new LinearResidual, nullptr, y);
  const FactorisationCost c = MeasureFactorisation(problem, 1);
  EXPECT_EQ(c.unknowns, 6);
  EXPECT_DOUBLE_EQ(c.normal_flops, 2 * 48);
  EXPECT_DOUBLE_EQ(c.factor_nonzeros, 2 * 6);
  EXPECT_DOUBLE_EQ(c.factor_flops, 2 * 14);
}

TEST(FactorisationCostTest, DenseRateIsPositiveAndFinite) {
  const double rate = DenseFactorisationRate(200, 2);
  EXPECT_GT(rate, 1e6);     // any machine factors faster than 1 MFlop/s
  EXPECT_LT(rate, 1e13);    // and slower than 10 TFlop/s on one process
}

}  // namespace
}  // namespace dirtrel
