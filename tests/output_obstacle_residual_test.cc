// OutputObstacleResidual: g = g_o(h(x)) on the closed-form probe output
// (tests/support/probe_outputs.h), for each shape (output_obstacle_geometry.h): values against
// the closed form outside, inside and on the boundary; the box's active face and its
// gradient; Jacobians against the chain rule and central differences; wrong Jacobians caught.
#include "solver/residuals/output_obstacle_residual.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/jacobian_check.h"
#include "tests/support/probe_outputs.h"
#include "tests/support/wrong_jacobian_test.h"

namespace dirtrel {
namespace {

// h(kX) = (0.3 + 0.49, sin(1.1) 0.9, 0.3 (-0.7) 1.1) = (0.79, 0.80213, -0.231).
const Eigen::Vector4d kX(0.3, -0.7, 1.1, 0.9);
const std::vector<std::vector<double>> kParams = {{0.3, -0.7, 1.1, 0.9}};

OutputObstacle Sphere() {
  OutputObstacle o;
  o.shape = ObstacleShape::kSphere;
  o.center = Eigen::Vector3d(0.5, 0.5, 0.0);
  o.radius = 0.3;
  return o;
}

OutputObstacle Box() {
  OutputObstacle o;
  o.shape = ObstacleShape::kBox;
  o.lower = Eigen::Vector3d(0.0, -1.0, -1.0);
  o.upper = Eigen::Vector3d(0.6, 1.0, 1.0);
  return o;
}

OutputObstacle HalfSpace() {
  OutputObstacle o;
  o.shape = ObstacleShape::kHalfSpace;
  o.normal = Eigen::Vector3d(0.0, 3.0, 4.0);  // |n| = 5
  o.offset = 1.0;
  return o;
}

double ResidualAt(const OutputObstacle& o, const std::vector<double>& x) {
  std::vector<double> r;
  EXPECT_TRUE(testing::EvaluateResiduals(
      *OutputObstacleResidual::Create(testing::ProbeFunction(), o), {x}, &r));
  return r.empty() ? 0.0 : r[0];
}

TEST(OutputObstacleResidualTest, SphereIsTheSquaredDistanceMinusRadiusSquared) {
  const Eigen::Vector3d y = testing::ProbeValue(kX);
  const double expected = (y - Sphere().center).squaredNorm() - 0.09;
  // A few roundings of O(1) numbers.
  EXPECT_NEAR(ResidualAt(Sphere(), kParams[0]), expected, 1e-15);
  EXPECT_GT(expected, 0.0);  // outside
  // x = (0.5, 0, 0, 0) puts y = (0.5, 0, 0): 0.5 from the centre in y_1, g = 0.25 - 0.09.
  EXPECT_NEAR(ResidualAt(Sphere(), {0.5, 0.0, 0.0, 0.0}), 0.16, 1e-15);
  // x = (0.5, 0, pi/2, 0.5): y = (0.5, 0.5, 0) is the centre, g = -r^2.
  EXPECT_NEAR(ResidualAt(Sphere(), {0.5, 0.0, M_PI / 2, 0.5}), -0.09, 1e-15);
}

TEST(OutputObstacleResidualTest, BoxIsTheDistanceBeyondTheFurthestFace) {
  // y = (0.79, 0.802, -0.231): beyond the upper face in y_0 by 0.19; the other faces are
  // further inside.
  EXPECT_NEAR(ResidualAt(Box(), kParams[0]), 0.79 - 0.6, 1e-15);
  // x = (0.2, 0, 0, 0): y = (0.2, 0, 0) inside; the nearest face is y_0's lower one, 0.2 away.
  EXPECT_NEAR(ResidualAt(Box(), {0.2, 0.0, 0.0, 0.0}), -0.2, 1e-15);
  // On the upper face of y_0.
  EXPECT_NEAR(ResidualAt(Box(), {0.6, 0.0, 0.0, 0.0}), 0.0, 1e-15);
}

TEST(OutputObstacleResidualTest, HalfSpaceIsTheSignedDistance) {
  const Eigen::Vector3d y = testing::ProbeValue(kX);
  const double expected = (3.0 * y[1] + 4.0 * y[2] - 1.0) / 5.0;
  EXPECT_NEAR(ResidualAt(HalfSpace(), kParams[0]), expected, 1e-15);
}

TEST(OutputObstacleResidualTest, JacobianIsTheChainRule) {
  const Eigen::MatrixXd J = testing::ProbeJacobian(kX);
  const Eigen::Vector3d y = testing::ProbeValue(kX);
  const Eigen::Vector3d grads[3] = {2 * (y - Sphere().center), Eigen::Vector3d(1, 0, 0),
                                    Eigen::Vector3d(0, 0.6, 0.8)};
  const OutputObstacle shapes[3] = {Sphere(), Box(), HalfSpace()};
  for (int s = 0; s < 3; ++s) {
    auto cost = OutputObstacleResidual::Create(testing::ProbeFunction(), shapes[s]);
    std::vector<double> r;
    std::vector<std::vector<double>> jac;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, kParams, &r, &jac));
    const Eigen::VectorXd expected = J.transpose() * grads[s];
    // A 3-term dot product of O(1) numbers.
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(jac[0][j], expected[j], 1e-14) << s << ", " << j;
    // kJacobianTolerance (1e-6 relative): see jacobian_check.h. kX is 0.19 from the box's
    // nearest other face, far beyond the differences' step.
    const auto check = testing::CheckJacobians(*cost, kParams);
    EXPECT_TRUE(check.ok()) << s << ": " << check.max_error << " at " << check.worst;
  }
}

// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h), every shape, at the point of
// the Jacobian tests above.
std::vector<testing::ResidualCase> WrongJacobianCases() {
  return {
      {"Sphere", [] { return OutputObstacleResidual::Create(testing::ProbeFunction(), Sphere()); },
       kParams},
      {"Box", [] { return OutputObstacleResidual::Create(testing::ProbeFunction(), Box()); },
       kParams},
      {"HalfSpace",
       [] { return OutputObstacleResidual::Create(testing::ProbeFunction(), HalfSpace()); },
       kParams}};
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(OutputObstacle, WrongJacobianTest,
                         ::testing::ValuesIn(WrongJacobianCases()), testing::CaseName);

}  // namespace
}  // namespace dirtrel
