// TerminalCostResidual: r = sqrt(2) Q^1/2 (x_N - x_ref). The cost 1/2 |r|^2 against
// (x_N - x_ref)' Q (x_N - x_ref) computed from Q directly, the components and the Jacobian
// sqrt(2) S against hand-written values for a non-symmetric square root S (so a transposed
// weight would show), the Jet Jacobian against central differences
// (its wrong Jacobians: tests/wrong_jacobian_test.cc).
#include "solver/residuals/terminal_cost_residual.h"

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "solver/linalg/symmetric_sqrt.h"
#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

// A non-symmetric, non-diagonal factor: Q = S'S.
Eigen::MatrixXd S() {
  Eigen::MatrixXd s(4, 4);
  s << 1.1, 0.3, -0.2, 0.5,  //
      -0.4, 0.9, 0.6, 0.1,   //
      0.2, -0.7, 1.3, 0.0,   //
      0.3, 0.2, 0.4, 0.8;
  return s;
}
Eigen::MatrixXd Q() { return S().transpose() * S(); }
Eigen::VectorXd XRef() {
  Eigen::VectorXd x(4);
  x << 3.14159, 0.0, -0.5, 1.25;
  return x;
}
const std::vector<std::vector<double>> kParams = {{2.6, -0.45, 0.8, 1.9}};

double HandCost(const std::vector<double>& x) {
  const Eigen::MatrixXd q = Q();
  const Eigen::VectorXd xr = XRef();
  double s = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) s += (x[i] - xr[i]) * q(i, j) * (x[j] - xr[j]);
  return s;
}

double HalfSquaredNorm(const std::vector<double>& r) {
  double s = 0;
  for (double v : r) s += 0.5 * v * v;
  return s;
}

TEST(TerminalCostResidual, HalfSquaredNormEqualsQuadraticCost) {
  auto cost = MakeAutoDiffCostFunction(TerminalCostResidual(SymmetricSqrt(Q()), XRef()));
  ASSERT_EQ(cost->num_residuals(), 4);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, kParams, &r));
  const double expected = HandCost(kParams[0]);
  // The eigendecomposition root reproduces Q to ~1e-15 |Q| times cond(Q) (< 100 here); 1e-12
  // relative leaves a margin while a missing sqrt(2) is off by a factor 2.
  EXPECT_NEAR(HalfSquaredNorm(r), expected, 1e-12 * expected);
}

TEST(TerminalCostResidual, ComponentsAndJacobianMatchHandProductWithNonSymmetricRoot) {
  auto cost = MakeAutoDiffCostFunction(TerminalCostResidual(S(), XRef()));
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, kParams, &r, &jac));
  const Eigen::MatrixXd s = S();
  const Eigen::VectorXd xr = XRef();
  for (int i = 0; i < 4; ++i) {
    double v = 0;
    for (int j = 0; j < 4; ++j) {
      v += s(i, j) * (kParams[0][j] - xr[j]);
      // The Jet derivative of a linear map is sqrt(2) S_ij up to one rounding.
      EXPECT_NEAR(jac[0][4 * i + j], std::sqrt(2.0) * s(i, j), 1e-15) << "entry " << i << j;
    }
    // Same products, possibly summed in another order: rounding only (|r| ~ 1..5).
    EXPECT_NEAR(r[i], std::sqrt(2.0) * v, 1e-13) << "component " << i;
  }
  // Any S with S'S = Q gives the same cost; rounding of two different sums, relative.
  const double expected = HandCost(kParams[0]);
  EXPECT_NEAR(HalfSquaredNorm(r), expected, 1e-12 * expected);
}

TEST(TerminalCostResidual, JacobianMatchesCentralDifferences) {
  auto cost = MakeAutoDiffCostFunction(TerminalCostResidual(S(), XRef()));
  // kJacobianTolerance: see tests/support/jacobian_check.h.
  const auto check = testing::CheckJacobians(*cost, kParams);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

}  // namespace
}  // namespace dirtrel
