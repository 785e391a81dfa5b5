// BoundaryStateResidual: c = x_i - x_target. The value against the hand-written difference, the
// Jet Jacobian (the identity) exactly and against central differences
// (its wrong Jacobians: tests/wrong_jacobian_test.cc).
#include "solver/residuals/boundary_state_residual.h"

#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

Eigen::VectorXd Target() {
  Eigen::VectorXd t(4);
  t << 3.14159, -0.25, 0.0, 7.5;
  return t;
}
const std::vector<std::vector<double>> kParams = {{2.9, 0.6, -1.05, 7.5}};

TEST(BoundaryStateResidual, ValueIsDifferenceToTarget) {
  auto cost = MakeAutoDiffCostFunction(BoundaryStateResidual(Target()));
  ASSERT_EQ(cost->num_residuals(), 4);
  ASSERT_EQ(cost->parameter_block_sizes(), std::vector<int>{4});
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, kParams, &r));
  // One subtraction per component, the same one written here: exact.
  EXPECT_EQ(r[0], 2.9 - 3.14159);
  EXPECT_EQ(r[1], 0.6 + 0.25);
  EXPECT_EQ(r[2], -1.05);
  EXPECT_EQ(r[3], 0.0);
}

TEST(BoundaryStateResidual, JetJacobianIsIdentity) {
  auto cost = MakeAutoDiffCostFunction(BoundaryStateResidual(Target()));
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, kParams, &r, &jac));
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      // The derivative of p - const is carried exactly by the Jet.
      EXPECT_EQ(jac[0][4 * i + j], i == j ? 1.0 : 0.0) << "entry " << i << ", " << j;
    }
  }
}

TEST(BoundaryStateResidual, JacobianMatchesCentralDifferences) {
  auto cost = MakeAutoDiffCostFunction(BoundaryStateResidual(Target()));
  // kJacobianTolerance: see tests/support/jacobian_check.h.
  const auto check = testing::CheckJacobians(*cost, kParams);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

}  // namespace
}  // namespace dirtrel
