// CircleObstacleResidual: g = (x[ix] - cx)^2 + (x[iy] - cy)^2 - r^2. The value against the closed
// form with non-default coordinate indices (ix = 2, iy = 0, so a swapped index or centre coordinate
// shows), outside, inside and on the circle; the Jet Jacobian against the hand-written gradient and
// against central differences (its wrong Jacobians: tests/wrong_jacobian_test.cc).
#include "solver/residuals/circle_obstacle_residual.h"

#include <vector>

#include <gtest/gtest.h>

#include "solver/problem.h"
#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

CircleObstacle Obstacle() {
  CircleObstacle o;
  o.ix = 2;
  o.iy = 0;
  o.cx = 0.4;
  o.cy = -1.2;
  o.radius = 0.7;
  return o;
}
constexpr int kNx = 4;
// x[ix] - cx = 1.1 - 0.4 = 0.7, x[iy] - cy = -0.3 + 1.2 = 0.9: g = 0.49 + 0.81 - 0.49 = 0.81.
const std::vector<std::vector<double>> kParams = {{-0.3, 5.0, 1.1, -2.0}};

double HandG(const std::vector<double>& x) {
  const double dx = x[2] - 0.4, dy = x[0] + 1.2;
  return dx * dx + dy * dy - 0.49;
}

TEST(CircleObstacleResidual, ValueMatchesClosedForm) {
  auto cost = MakeAutoDiffCostFunction(CircleObstacleResidual(Obstacle(), kNx));
  ASSERT_EQ(cost->num_residuals(), 1);
  ASSERT_EQ(cost->parameter_block_sizes(), std::vector<int>{kNx});
  // Outside (g = 0.81), inside (at the centre, g = -r^2), on the circle (g = 0).
  const std::vector<std::vector<double>> points = {
      kParams[0], {-1.2, 0.0, 0.4, 0.0}, {-1.2, 3.0, 1.1, -4.0}};
  const double expected[3] = {0.81, -0.49, 0.0};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, {points[k]}, &r));
    // A handful of roundings on numbers of order 1.
    EXPECT_NEAR(r[0], expected[k], 1e-15) << "point " << k;
    EXPECT_NEAR(r[0], HandG(points[k]), 1e-15) << "point " << k;
  }
}

TEST(CircleObstacleResidual, JetJacobianIsGradient) {
  auto cost = MakeAutoDiffCostFunction(CircleObstacleResidual(Obstacle(), kNx));
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, kParams, &r, &jac));
  // dg/dx = [2 (x0 - cy), 0, 2 (x2 - cx), 0] = [1.8, 0, 1.4, 0]; rounding only.
  const double expected[kNx] = {2 * (-0.3 + 1.2), 0.0, 2 * (1.1 - 0.4), 0.0};
  for (int j = 0; j < kNx; ++j) EXPECT_NEAR(jac[0][j], expected[j], 1e-15) << "column " << j;
}

TEST(CircleObstacleResidual, JacobianMatchesCentralDifferences) {
  auto cost = MakeAutoDiffCostFunction(CircleObstacleResidual(Obstacle(), kNx));
  // kJacobianTolerance: see tests/support/jacobian_check.h.
  const auto check = testing::CheckJacobians(*cost, kParams);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

}  // namespace
}  // namespace dirtrel
