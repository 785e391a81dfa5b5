// The output bridge (solver/dynamics/output_bridge.h) on the closed-form probe output
// (tests/support/probe_outputs.h): values in double; the lanes of a Jet value are J dx; the
// lanes of the Jet Jacobian are the Hessian contracted with dx, against central differences
// of the hand-written Jacobian; a failing output is reported as false.
#include "solver/dynamics/output_bridge.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <vector>

#include "tests/support/probe_outputs.h"

namespace dirtrel {
namespace {

using Jet = ceres::Jet<double, 2>;

const Eigen::Vector4d kX(0.3, -0.7, 1.1, 0.9);
// Two directions: lane 0 moves x along d0, lane 1 along d1.
const Eigen::Vector4d kD0(1.0, 0.5, -0.2, 0.3), kD1(0.0, -1.0, 0.4, 2.0);

std::vector<Jet> Seeded() {
  std::vector<Jet> x(4);
  for (int j = 0; j < 4; ++j) {
    x[j].a = kX[j];
    x[j].v << kD0[j], kD1[j];
  }
  return x;
}

TEST(OutputBridgeTest, DoubleValueAndJacobianAreThePlugins) {
  const OutputFunction h = testing::ProbeFunction();
  double y[3], jac[12];
  ASSERT_TRUE(EvaluateOutputJacobian(h, kX.data(), y, jac));
  const Eigen::Vector3d expected = testing::ProbeValue(kX);
  const Eigen::MatrixXd J = testing::ProbeJacobian(kX);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(y[i], expected[i]);  // the same double computation
    for (int j = 0; j < 4; ++j) EXPECT_EQ(jac[i * 4 + j], J(i, j));
  }
}

TEST(OutputBridgeTest, JetValueLanesAreJacobianTimesDirection) {
  const OutputFunction h = testing::ProbeFunction();
  const std::vector<Jet> x = Seeded();
  std::vector<Jet> y(3);
  ASSERT_TRUE(EvaluateOutput(h, x.data(), y.data()));
  const Eigen::MatrixXd J = testing::ProbeJacobian(kX);
  const Eigen::Vector3d v = testing::ProbeValue(kX), l0 = J * kD0, l1 = J * kD1;
  for (int i = 0; i < 3; ++i) {
    // A product of a 3x4 matrix and a vector of O(1) entries: rounding only, 1e-15.
    EXPECT_NEAR(y[i].a, v[i], 1e-15);
    EXPECT_NEAR(y[i].v[0], l0[i], 1e-15);
    EXPECT_NEAR(y[i].v[1], l1[i], 1e-15);
  }
}

TEST(OutputBridgeTest, JetJacobianLanesAreTheDirectionalDerivativeOfTheJacobian) {
  const OutputFunction h = testing::ProbeFunction();
  const std::vector<Jet> x = Seeded();
  std::vector<Jet> y(3), jac(12);
  ASSERT_TRUE(EvaluateOutputJacobian(h, x.data(), y.data(), jac.data()));
  const double t = 1e-6;
  for (int lane = 0; lane < 2; ++lane) {
    const Eigen::Vector4d d = lane == 0 ? kD0 : kD1;
    const Eigen::MatrixXd numeric =
        (testing::ProbeJacobian(kX + t * d) - testing::ProbeJacobian(kX - t * d)) / (2 * t);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) {
        // Central differences with t = 1e-6 of O(1) smooth entries: truncation t^2 ~ 1e-12,
        // rounding 1e-16 / t ~ 1e-10; 1e-8.
        EXPECT_NEAR(jac[i * 4 + j].v[lane], numeric(i, j), 1e-8) << i << ", " << j;
      }
    }
  }
}

TEST(OutputBridgeTest, AFailingOutputIsFalse) {
  OutputFunction h = testing::ProbeFunction();
  h.index = 1;  // the probe robot has one output
  double y[3];
  EXPECT_FALSE(EvaluateOutput(h, kX.data(), y));
  const std::vector<Jet> x = Seeded();
  std::vector<Jet> yj(3), jac(12);
  EXPECT_FALSE(EvaluateOutput(h, x.data(), yj.data()));
  EXPECT_FALSE(EvaluateOutputJacobian(h, x.data(), yj.data(), jac.data()));
}

}  // namespace
}  // namespace dirtrel
