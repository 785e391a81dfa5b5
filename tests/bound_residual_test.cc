// BoundResidual: g >= 0 with one term per finite bound, v_j - lower_j and upper_j - v_j,
// ordered by component j and, within a component, the lower term before the upper one (the
// order bound_terms.h documents and transcription.cc's BoundDeltas assumes). Residual
// count and order with mixed finite/infinite bounds, values (including a violated bound), the
// exact Jet Jacobian and central differences (its wrong Jacobians: tests/wrong_jacobian_test.cc).
#include "solver/residuals/bound_residual.h"

#include <limits>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Component 0: both bounds; 1: upper only; 2: lower only; 3: none; 4: both.
Eigen::VectorXd Lower() {
  Eigen::VectorXd l(5);
  l << -1.0, -kInf, 0.5, -kInf, -2.0;
  return l;
}
Eigen::VectorXd Upper() {
  Eigen::VectorXd u(5);
  u << 2.0, 3.0, kInf, kInf, 1.5;
  return u;
}
// Component 2 violates its lower bound (g = -0.2); component 3 is far out but unbounded.
const std::vector<std::vector<double>> kParams = {{0.25, 2.1, 0.3, 100.0, 1.0}};

TEST(BoundResidual, CountsOnlyFiniteBounds) {
  EXPECT_EQ(BoundResidual(Lower(), Upper()).NumResiduals(), 6);
  EXPECT_EQ(BoundResidual(Lower(), Upper()).ParameterBlockSizes(), std::vector<int>{5});
  const Eigen::VectorXd none = Eigen::VectorXd::Constant(3, kInf);
  EXPECT_EQ(BoundResidual(-none, none).NumResiduals(), 0);
  EXPECT_EQ(BoundResidual(-none, none).ParameterBlockSizes(), std::vector<int>{3});
  EXPECT_EQ(BoundResidual(Eigen::Vector3d(0, 1, 2), none).NumResiduals(), 3);
  EXPECT_EQ(BoundResidual(-none, Eigen::Vector3d(0, kInf, 2)).NumResiduals(), 2);
}

TEST(BoundResidual, ValuesInterleavedPerComponent) {
  auto cost = MakeAutoDiffCostFunction(BoundResidual(Lower(), Upper()));
  ASSERT_EQ(cost->num_residuals(), 6);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, kParams, &r));
  // One subtraction each, and a - b == -(b - a) exactly in IEEE arithmetic: exact equality.
  EXPECT_EQ(r[0], 0.25 - (-1.0));  // v_0 - lower_0 = 1.25
  EXPECT_EQ(r[1], 2.0 - 0.25);     // upper_0 - v_0 = 1.75
  EXPECT_EQ(r[2], 3.0 - 2.1);      // upper_1 - v_1 = 0.9
  EXPECT_EQ(r[3], 0.3 - 0.5);      // v_2 - lower_2 = -0.2 (violated)
  EXPECT_EQ(r[4], 1.0 - (-2.0));   // v_4 - lower_4 = 3
  EXPECT_EQ(r[5], 1.5 - 1.0);      // upper_4 - v_4 = 0.5
}

TEST(BoundResidual, JetJacobianIsSignedSelection) {
  auto cost = MakeAutoDiffCostFunction(BoundResidual(Lower(), Upper()));
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, kParams, &r, &jac));
  // Row k: +1 (lower term) or -1 (upper term) in the column of its component, 0 elsewhere.
  const int column[6] = {0, 0, 1, 2, 4, 4};
  const double sign[6] = {+1, -1, -1, +1, +1, -1};
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 5; ++j) {
      // A signed copy of a parameter: the Jet derivative is exact.
      EXPECT_EQ(jac[0][5 * k + j], j == column[k] ? sign[k] : 0.0) << "row " << k << ", col " << j;
    }
  }
}

TEST(BoundResidual, JacobianMatchesCentralDifferences) {
  auto cost = MakeAutoDiffCostFunction(BoundResidual(Lower(), Upper()));
  // kJacobianTolerance: see tests/support/jacobian_check.h.
  const auto check = testing::CheckJacobians(*cost, kParams);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

}  // namespace
}  // namespace dirtrel
