// DynamicsDefectResidual: c = (x_{i+1} - f_h(x_i, u_i, 0)) / h, against a hand-written
// pendulum step for each integrator, and its Jet Jacobian against central differences
// (its wrong Jacobians: tests/wrong_jacobian_test.cc).
#include "solver/residuals/dynamics_defect_residual.h"

#include <cmath>

#include <gtest/gtest.h>

#include "plugins/loader.h"
#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

std::shared_ptr<RobotModel> Pendulum() {
  return LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_pendulum.so");
}

// The pendulum of docs/examples.md with its default parameters, written out by hand.
void PendulumF(const double* x, double u, double* f) {
  const double m = 1.0, lc = 0.5, b = 0.1, g = 9.81;
  f[0] = x[1];
  f[1] = (u - m * g * lc * std::sin(x[0]) - b * x[1]) / (m * lc * lc);
}

void HandStep(Integrator integrator, const double* x, double u, double h, double* out) {
  double k1[2], k2[2], k3[2], k4[2], s[2];
  PendulumF(x, u, k1);
  if (integrator == Integrator::kEuler) {
    for (int i = 0; i < 2; ++i) out[i] = x[i] + h * k1[i];
    return;
  }
  for (int i = 0; i < 2; ++i) s[i] = x[i] + 0.5 * h * k1[i];
  PendulumF(s, u, k2);
  if (integrator == Integrator::kMidpoint) {
    for (int i = 0; i < 2; ++i) out[i] = x[i] + h * k2[i];
    return;
  }
  for (int i = 0; i < 2; ++i) s[i] = x[i] + 0.5 * h * k2[i];
  PendulumF(s, u, k3);
  for (int i = 0; i < 2; ++i) s[i] = x[i] + h * k3[i];
  PendulumF(s, u, k4);
  for (int i = 0; i < 2; ++i) out[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

class DynamicsDefectTest : public ::testing::TestWithParam<Integrator> {};

TEST_P(DynamicsDefectTest, ValueMatchesHandWrittenStep) {
  auto cost = MakeAutoDiffCostFunction(DynamicsDefectResidual(Pendulum(), GetParam()));
  const std::vector<std::vector<double>> p = {{0.7, -1.3}, {2.1}, {0.04}, {0.66, -1.1}};
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, p, &r));
  double next[2];
  HandStep(GetParam(), p[0].data(), p[1][0], p[2][0], next);
  for (int i = 0; i < 2; ++i) {
    // Same operations in a different order: agreement to rounding (1e-12 relative to 1/h).
    EXPECT_NEAR(r[i], (p[3][i] - next[i]) / p[2][0], 1e-11) << "component " << i;
  }
}

TEST_P(DynamicsDefectTest, JacobianMatchesCentralDifferences) {
  auto cost = MakeAutoDiffCostFunction(DynamicsDefectResidual(Pendulum(), GetParam()));
  const auto check = testing::CheckJacobians(*cost, {{0.7, -1.3}, {2.1}, {0.04}, {0.66, -1.1}});
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

INSTANTIATE_TEST_SUITE_P(Integrators, DynamicsDefectTest,
                         ::testing::Values(Integrator::kEuler, Integrator::kMidpoint,
                                           Integrator::kRk4));

}  // namespace
}  // namespace dirtrel
