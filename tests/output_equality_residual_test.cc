// OutputEqualityResidual: c = h(x) - value on the closed-form probe output
// (tests/support/probe_outputs.h): the value against the closed form, zero at a point whose
// output is the target, the Jacobian against the hand-written one and central differences, a
// wrong Jacobian caught.
#include "solver/residuals/output_equality_residual.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/jacobian_check.h"
#include "tests/support/probe_outputs.h"
#include "tests/support/wrong_jacobian_test.h"

namespace dirtrel {
namespace {

const Eigen::Vector4d kX(0.3, -0.7, 1.1, 0.9);
const std::vector<std::vector<double>> kParams = {{0.3, -0.7, 1.1, 0.9}};

std::unique_ptr<ceres::CostFunction> Cost(const Eigen::Vector3d& value) {
  return OutputEqualityResidual::Create(testing::ProbeFunction(), value);
}

TEST(OutputEqualityResidualTest, ValueIsOutputMinusTarget) {
  const Eigen::Vector3d target(1.0, -2.0, 0.5);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(target), kParams, &r));
  const Eigen::Vector3d expected = testing::ProbeValue(kX) - target;
  // One subtraction of O(1) numbers.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r[i], expected[i], 1e-15);
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(testing::ProbeValue(kX)), kParams, &r));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r[i], 0.0);  // the same double computation
}

TEST(OutputEqualityResidualTest, JacobianIsTheOutputJacobian) {
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost({0, 0, 0}), kParams, &r, &jac));
  const Eigen::MatrixXd J = testing::ProbeJacobian(kX);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(jac[0][i * 4 + j], J(i, j), 1e-15);
  }
  // kJacobianTolerance (1e-6 relative): see jacobian_check.h.
  const auto check = testing::CheckJacobians(*Cost({1, 2, 3}), kParams);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h), at the point of
// JacobianIsTheOutputJacobian.
std::vector<testing::ResidualCase> WrongJacobianCases() {
  return {{"Probe", [] { return Cost({1, 2, 3}); }, kParams}};
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(OutputEquality, WrongJacobianTest,
                         ::testing::ValuesIn(WrongJacobianCases()), testing::CaseName);

}  // namespace
}  // namespace dirtrel
