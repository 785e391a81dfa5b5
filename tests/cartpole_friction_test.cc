// The cart-pole plugin's Coulomb friction (robots/cartpole/cartpole.cc; docs/examples.md 6.2): the
// simulator's true plant for the mu sweep, so its sign and size must be right.
//
//   F = -sign(xd) mu (mc + mp) g   on the cart,   H qdd + C qd + G = B (u + w) + [F; 0]
//
// The friction's contribution to qdd is H^-1 [F; 0] (the rest of f does not depend on mu):
//
//   d xdd = h22 F / det,   d thetadd = -h12 F / det,   det = h11 h22 - h12^2,
//   h11 = mc + mp, h12 = mp l cos(theta), h22 = mp l^2.
//
// Checked: f(mu) - f(mu = 0) against this closed form for xd > 0 and xd < 0 (the sign flips;
// friction opposes the motion, so it decelerates the cart); at mu = 0, f is the frictionless
// manipulator equation written out here independently, for either direction of motion; no
// friction at xd = 0; the size proportional to mu.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "plugins/loader.h"
#include "solver/simulation/plant_parameters.h"

namespace dirtrel {
namespace {

constexpr double kMc = 1.0, kMp = 0.2, kL = 0.5, kG = 9.81;
// Both sides are a handful of floating-point operations on numbers of order 10: they agree
// to ~1e-15; 1e-12 catches any wrong factor.
constexpr double kTolerance = 1e-12;

std::shared_ptr<RobotModel> LoadCartPole(double mu) {
  auto robot = LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_cartpole.so");
  ApplyParameters(robot.get(), {{"mc", kMc}, {"mp", kMp}, {"l", kL}, {"g", kG}, {"mu", mu}},
                  "test");
  return robot;
}

Eigen::Vector4d F(const RobotModel& robot, const Eigen::Vector4d& x, double u, double w) {
  Eigen::Vector4d xdot;
  EXPECT_TRUE(robot.Dynamics(x.data(), &u, &w, xdot.data()));
  return xdot;
}

// H^-1 [force; 0] for the pole angle theta: the accelerations [xdd, thetadd] a cart force
// causes.
Eigen::Vector2d AccelerationFromCartForce(double theta, double force) {
  Eigen::Matrix2d H;
  H << kMc + kMp, kMp * kL * std::cos(theta),  //
      kMp * kL * std::cos(theta), kMp * kL * kL;
  return H.inverse() * Eigen::Vector2d(force, 0.0);
}

// The frictionless manipulator equation, written out: qdd = H^-1 (B (u + w) - C qd - G).
Eigen::Vector2d FrictionlessQdd(const Eigen::Vector4d& x, double u, double w) {
  Eigen::Matrix2d H;
  H << kMc + kMp, kMp * kL * std::cos(x[1]),  //
      kMp * kL * std::cos(x[1]), kMp * kL * kL;
  const Eigen::Vector2d rhs(u + w + kMp * kL * x[3] * x[3] * std::sin(x[1]),
                            -kMp * kG * kL * std::sin(x[1]));
  return H.inverse() * rhs;
}

// At mu = 0 the plugin is the frictionless cart-pole, whichever way the cart moves.
TEST(CartPoleFrictionTest, NoFrictionAtMuZero) {
  const auto robot = LoadCartPole(0.0);
  for (double xd : {-0.7, 0.0, 0.7}) {
    SCOPED_TRACE("xd " + std::to_string(xd));
    Eigen::Vector4d x;
    x << 0.3, 2.1, xd, 1.4;
    const double u = 2.5, w = -0.4;
    const Eigen::Vector2d qdd = FrictionlessQdd(x, u, w);
    const Eigen::Vector4d xdot = F(*robot, x, u, w);
    EXPECT_NEAR(xdot[0], x[2], kTolerance);
    EXPECT_NEAR(xdot[1], x[3], kTolerance);
    EXPECT_NEAR(xdot[2], qdd[0], kTolerance);
    EXPECT_NEAR(xdot[3], qdd[1], kTolerance);
  }
}

TEST(CartPoleFrictionTest, FrictionHasTheRightSignAndSize) {
  const double mu = 0.1;
  const auto with = LoadCartPole(mu);
  const auto without = LoadCartPole(0.0);
  const double force = mu * (kMc + kMp) * kG;  // 1.1772 N
  for (double theta : {0.0, 0.8, M_PI / 2, 2.5, M_PI}) {
    for (double xd : {0.6, -0.6, 1e-6, -1e-6}) {
      SCOPED_TRACE("theta " + std::to_string(theta) + ", xd " + std::to_string(xd));
      Eigen::Vector4d x;
      x << -0.2, theta, xd, 0.9;
      const Eigen::Vector4d delta = F(*with, x, 1.5, 0.3) - F(*without, x, 1.5, 0.3);
      // Friction opposes the cart's velocity.
      const Eigen::Vector2d expected = AccelerationFromCartForce(theta, xd > 0 ? -force : force);
      EXPECT_NEAR(delta[0], 0.0, kTolerance);
      EXPECT_NEAR(delta[1], 0.0, kTolerance);
      EXPECT_NEAR(delta[2], expected[0], kTolerance);
      EXPECT_NEAR(delta[3], expected[1], kTolerance);
      EXPECT_LT(delta[2] * xd, 0.0) << "friction must decelerate the cart";
    }
  }
}

TEST(CartPoleFrictionTest, NoFrictionAtRestAndProportionalToMu) {
  const auto with = LoadCartPole(0.3);
  const auto double_mu = LoadCartPole(0.6);
  const auto reference = LoadCartPole(0.0);
  Eigen::Vector4d moving, resting;
  moving << 0.1, 1.0, 0.8, -0.5;
  resting << 0.1, 1.0, 0.0, -0.5;
  // sign(0) = 0: the plugin applies no friction to a cart at rest (no stiction model).
  EXPECT_EQ(F(*with, resting, 1.0, 0.0), F(*reference, resting, 1.0, 0.0));
  const Eigen::Vector4d d1 = F(*with, moving, 1.0, 0.0) - F(*reference, moving, 1.0, 0.0);
  const Eigen::Vector4d d2 = F(*double_mu, moving, 1.0, 0.0) - F(*reference, moving, 1.0, 0.0);
  EXPECT_LT(d1[2], 0.0);
  EXPECT_NEAR(d2[2], 2.0 * d1[2], kTolerance);
  EXPECT_NEAR(d2[3], 2.0 * d1[3], kTolerance);
}

}  // namespace
}  // namespace dirtrel
