// The quadrotor plugin (robots/quadrotor/quadrotor.cc): the true plant of the forest example,
// so its equilibrium, its signs and its disturbance channel must be right.
//
//   p_dd = ([0, 0, -m g] + R [0, 0, kF sum(u)] + w) / m,   R = Rz(yaw) Ry(pitch) Rx(roll)
//   omega_d = I^-1 (tau - omega x I omega),  omega = T(rpy) rpy_d (body rates)
//
// Checked: hover is an equilibrium at any position and yaw; a thrust difference on the y-axis
// rotors (a pure roll moment) rolls the vehicle at L dF / Ixx and accelerates it towards -y, a
// difference on the x-axis rotors towards +x; a world-frame force w accelerates the vehicle by
// w / m at any attitude and touches nothing else. Against an independent computation (Eigen's
// rotation matrices, the body rates differentiated numerically): the translational and
// Euler's equations at random states, with a plausible mistake (dropping T_d rpy_d) that the
// same check catches. Pitch +-pi/2 (gimbal lock) is refused. The plugin is loaded from
// DIRTREL_PLUGIN_DIR, the folder that plugin_derivatives_test.cc scans, so the derivative loop
// checks it too.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "plugins/loader.h"
#include "solver/dynamics/integrator.h"
#include "solver/io/problem_file.h"

namespace dirtrel {
namespace {

using Vector12d = Eigen::Matrix<double, 12, 1>;

constexpr double kM = 0.5, kIxx = 0.0023, kIyy = 0.0023, kIzz = 0.004, kL = 0.175, kG = 9.81;
constexpr double kKm = 0.0245;
constexpr double kHoverThrust = kM * kG / 4.0;

std::shared_ptr<RobotModel> LoadQuadrotor() {
  return LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_quadrotor.so");
}

Vector12d F(const RobotModel& robot, const Vector12d& x, const Eigen::Vector4d& u,
            const Eigen::Vector3d& w) {
  Vector12d xdot;
  EXPECT_TRUE(robot.Dynamics(x.data(), u.data(), w.data(), xdot.data()));
  return xdot;
}

// x(t) from x0 with u and w held, by RK4 steps of h.
Vector12d Simulate(const RobotModel& robot, Vector12d x, const Eigen::Vector4d& u,
                   const Eigen::Vector3d& w, double duration, double h) {
  const int steps = static_cast<int>(std::lround(duration / h));
  Vector12d next;
  for (int k = 0; k < steps; ++k) {
    EXPECT_TRUE(IntegratorStep<double>(Integrator::kRk4, robot, x.data(), u.data(), w.data(), h,
                                       next.data()));
    x = next;
  }
  return x;
}

TEST(QuadrotorTest, ShapeNamesAndDefaultParameters) {
  const auto robot = LoadQuadrotor();
  EXPECT_EQ(robot->Name(), "quadrotor");
  EXPECT_EQ(robot->NumStates(), 12);
  EXPECT_EQ(robot->NumInputs(), 4);
  EXPECT_EQ(robot->NumDisturbances(), 3);
  EXPECT_EQ(robot->NumConfigurations(), 6);
  EXPECT_EQ(robot->StateNames()[3], "roll");
  EXPECT_EQ(robot->StateNames()[9], "rolldot");
  // Mellinger, Michael and Kumar's vehicle.
  const std::vector<std::pair<std::string, double>> expected = {
      {"m", kM},   {"Ixx", kIxx}, {"Iyy", kIyy}, {"Izz", kIzz},
      {"L", kL},   {"g", kG},     {"kF", 1.0},   {"kM", kKm}};
  const auto parameters = robot->Parameters();
  ASSERT_EQ(parameters.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(parameters[i].name, expected[i].first);
    EXPECT_EQ(parameters[i].value, expected[i].second) << expected[i].first;
    EXPECT_FALSE(parameters[i].unit.empty()) << expected[i].first;
  }
}

TEST(QuadrotorTest, HoverIsAnEquilibriumAtAnyPositionAndYaw) {
  const auto robot = LoadQuadrotor();
  const Eigen::Vector4d u = Eigen::Vector4d::Constant(kHoverThrust);
  for (const double yaw : {0.0, 0.7, -2.5}) {
    Vector12d x = Vector12d::Zero();
    x.head<3>() << 1.0, -2.0, 3.0;
    x[5] = yaw;
    const Vector12d xdot = F(*robot, x, u, Eigen::Vector3d::Zero());
    // zdd = 4 (m g / 4) / m - g: a few roundings of numbers of order 10, so ~1e-15; the
    // other entries are exactly 0 (sin(0) = 0 multiplies every term). 1e-12 is far below any
    // modelling error (a wrong factor shows up at order 1).
    EXPECT_LT(xdot.cwiseAbs().maxCoeff(), 1e-12) << "yaw " << yaw << ": " << xdot.transpose();
  }
  // And it is not trivially zero: 1% more thrust climbs at 0.01 g.
  const Vector12d climb =
      F(*robot, Vector12d::Zero(), Eigen::Vector4d::Constant(1.01 * kHoverThrust),
        Eigen::Vector3d::Zero());
  EXPECT_NEAR(climb[8], 0.01 * kG, 1e-12);
}

TEST(QuadrotorTest, RollMomentAcceleratesTowardsMinusY) {
  const auto robot = LoadQuadrotor();
  // Rotor 2 at (0, +L) pushes 0.05 N more, rotor 4 at (0, -L) 0.05 N less: total thrust m g,
  // roll moment tau_x = L * 0.1 N > 0 about body x, nothing about y or z (kM (u1 - u2 + u3 -
  // u4) = 0 since u2 + u4 is unchanged).
  const double dF = 0.1;
  Eigen::Vector4d u = Eigen::Vector4d::Constant(kHoverThrust);
  u[1] += dF / 2;
  u[3] -= dF / 2;
  const double alpha = kL * dF / kIxx;  // rad / s^2

  const Vector12d x0 = Vector12d::Zero();
  const Vector12d xdot0 = F(*robot, x0, u, Eigen::Vector3d::Zero());
  EXPECT_NEAR(xdot0[9], alpha, 1e-12);
  EXPECT_NEAR(xdot0[7], 0.0, 1e-15) << "level: no lateral force yet";

  // With the other rates zero, omega x I omega = 0 and rolldd stays alpha: roll = alpha t^2 / 2,
  // which RK4 integrates exactly (a polynomial of degree 2), so this is a rounding-level check.
  const double t = 0.2;
  const Vector12d x = Simulate(*robot, x0, u, Eigen::Vector3d::Zero(), t, 1e-3);
  const double roll = 0.5 * alpha * t * t;  // 0.152 rad
  EXPECT_NEAR(x[3], roll, 1e-12);
  EXPECT_NEAR(x[9], alpha * t, 1e-12);
  // A positive roll tilts the thrust, R e_z = [0, -sin(roll), cos(roll)], towards -y.
  const Vector12d xdot = F(*robot, x, u, Eigen::Vector3d::Zero());
  EXPECT_LT(xdot[7], -1.0) << "ydd must be negative (about -g sin(0.152) = -1.49 m/s^2)";
  EXPECT_NEAR(xdot[7], -kG * std::sin(x[3]), 1e-12);
  EXPECT_LT(x[7], 0.0);
  EXPECT_LT(x[1], 0.0);
  // A pure roll: no x motion, no pitch or yaw (up to the rounding of u1 - u2 + u3 - u4).
  for (const int i : {0, 4, 5, 6, 10, 11}) EXPECT_NEAR(x[i], 0.0, 1e-14) << "state " << i;

  // The mirror image (rotor 4 pushes harder) goes towards +y.
  std::swap(u[1], u[3]);
  const Vector12d mirrored = Simulate(*robot, x0, u, Eigen::Vector3d::Zero(), t, 1e-3);
  EXPECT_GT(mirrored[7], 0.0);
  EXPECT_NEAR(mirrored[1], -x[1], 1e-12);
}

TEST(QuadrotorTest, PitchMomentAcceleratesTowardsPlusX) {
  const auto robot = LoadQuadrotor();
  // Rotor 3 at (-L, 0) pushes harder than rotor 1 at (+L, 0): tau_y = L (u3 - u1) > 0, a
  // positive pitch, R e_z = [sin(pitch), 0, cos(pitch)]: towards +x.
  Eigen::Vector4d u = Eigen::Vector4d::Constant(kHoverThrust);
  u[2] += 0.05;
  u[0] -= 0.05;
  const Vector12d x = Simulate(*robot, Vector12d::Zero(), u, Eigen::Vector3d::Zero(), 0.2, 1e-3);
  EXPECT_GT(x[4], 0.1);
  EXPECT_GT(x[6], 0.0);
  EXPECT_GT(x[0], 0.0);
  EXPECT_NEAR(x[1], 0.0, 1e-14);
  EXPECT_NEAR(x[3], 0.0, 1e-14);
}

TEST(QuadrotorTest, WorldFrameForceAcceleratesByFOverMAtAnyAttitude) {
  const auto robot = LoadQuadrotor();
  const Eigen::Vector3d w(0.3, -0.2, 0.05);  // N
  const Eigen::Vector4d u(1.1, 1.3, 1.2, 1.4);
  Vector12d hover = Vector12d::Zero();
  Vector12d tilted;
  tilted << 0.4, -1.0, 2.0, 0.5, -0.3, 1.2, 1.0, 2.0, -0.5, 0.7, -0.4, 0.9;
  for (const Vector12d& x : {hover, tilted}) {
    const Vector12d d = F(*robot, x, u, w) - F(*robot, x, u, Eigen::Vector3d::Zero());
    // Each side rounds a sum of order 10 once more with w / m of order 1: ~1e-15.
    EXPECT_LT((d.segment<3>(6) - w / kM).cwiseAbs().maxCoeff(), 1e-13) << d.transpose();
    EXPECT_EQ(d.head<6>().cwiseAbs().maxCoeff(), 0.0) << "w is a force, not a velocity";
    EXPECT_EQ(d.tail<3>().cwiseAbs().maxCoeff(), 0.0) << "w acts at the centre of mass";
  }
  // After a short time at hover the displacement is w t^2 / (2 m) (RK4: exact for t^2).
  const double t = 0.1;
  const Vector12d x =
      Simulate(*robot, hover, Eigen::Vector4d::Constant(kHoverThrust), w, t, 1e-3);
  EXPECT_LT((x.head<3>() - w / kM * t * t / 2).cwiseAbs().maxCoeff(), 1e-14);
}

// The body rates of ZYX Euler angles, written from R = Rz Ry Rx: omega = Rx' Ry' [0, 0, yawd]
// + Rx' [0, pitchd, 0] + [rolld, 0, 0].
Eigen::Vector3d BodyRates(const Eigen::Vector3d& rpy, const Eigen::Vector3d& rpyd) {
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()).matrix();
  return Rx.transpose() * Ry.transpose() * Eigen::Vector3d(0, 0, rpyd[2]) +
         Rx.transpose() * Eigen::Vector3d(0, rpyd[1], 0) + Eigen::Vector3d(rpyd[0], 0, 0);
}

// d omega / dt along (rpyd, rpydd), by central differences of BodyRates.
Eigen::Vector3d BodyRateDerivative(const Eigen::Vector3d& rpy, const Eigen::Vector3d& rpyd,
                                   const Eigen::Vector3d& rpydd) {
  const double e = 1e-5;
  return (BodyRates(rpy + e * rpyd, rpyd + e * rpydd) -
          BodyRates(rpy - e * rpyd, rpyd - e * rpydd)) /
         (2 * e);
}

TEST(QuadrotorTest, MatchesRotationMatricesAndEulersEquationsAtRandomStates) {
  const auto robot = LoadQuadrotor();
  const Eigen::Vector3d inertia(kIxx, kIyy, kIzz);
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> angle(-1.2, 1.2), rate(-3.0, 3.0), thrust(0.0, 4.0),
      force(-0.5, 0.5);
  double wrong_conversion_error = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    Vector12d x;
    for (int i = 0; i < 3; ++i) x[i] = rate(rng);
    for (int i = 3; i < 6; ++i) x[i] = angle(rng);
    for (int i = 6; i < 12; ++i) x[i] = rate(rng);
    Eigen::Vector4d u;
    for (int i = 0; i < 4; ++i) u[i] = thrust(rng);
    const Eigen::Vector3d w(force(rng), force(rng), force(rng));
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Vector12d xdot = F(*robot, x, u, w);
    const Eigen::Vector3d rpy = x.segment<3>(3), rpyd = x.tail<3>(), rpydd = xdot.tail<3>();

    EXPECT_EQ(xdot.head<6>(), x.tail<6>());
    // Translation with Eigen's rotation matrix.
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                  .matrix();
    const Eigen::Vector3d pdd =
        (R * Eigen::Vector3d(0, 0, u.sum()) + w) / kM - Eigen::Vector3d(0, 0, kG);
    EXPECT_LT((xdot.segment<3>(6) - pdd).cwiseAbs().maxCoeff(), 1e-12);

    // Euler's equations in the body frame.
    const Eigen::Vector3d omega = BodyRates(rpy, rpyd);
    const Eigen::Vector3d tau(kL * (u[1] - u[3]), kL * (u[2] - u[0]),
                              kKm * (u[0] - u[1] + u[2] - u[3]));
    const Eigen::Vector3d omega_d =
        (tau - omega.cross(inertia.asDiagonal() * omega)).cwiseQuotient(inertia);
    // Central differences with e = 1e-5: truncation ~ e^2 |omega'''| and rounding ~ 1e-16 |omega|
    // / e, both below 1e-8 here, against |omega_d| of order 100 (tau / I ~ 0.7 / 0.0023).
    const double scale = std::max(1.0, omega_d.cwiseAbs().maxCoeff());
    EXPECT_LT((BodyRateDerivative(rpy, rpyd, rpydd) - omega_d).cwiseAbs().maxCoeff() / scale,
              1e-7);

    // The plausible mistake, rpy_dd = T^-1 omega_d (dropping T_d rpy_d), fails the same check.
    Eigen::Matrix3d T;
    for (int j = 0; j < 3; ++j) T.col(j) = BodyRates(rpy, Eigen::Vector3d::Unit(j));
    const Eigen::Vector3d wrong = T.inverse() * omega_d;
    wrong_conversion_error = std::max(
        wrong_conversion_error,
        (BodyRateDerivative(rpy, rpyd, wrong) - omega_d).cwiseAbs().maxCoeff() / scale);
  }
  EXPECT_GT(wrong_conversion_error, 1e-2) << "the check could not tell the mistake apart";
}

TEST(QuadrotorTest, RefusesGimbalLock) {
  const auto robot = LoadQuadrotor();
  Vector12d x = Vector12d::Zero();
  x[4] = M_PI / 2;
  const Eigen::Vector4d u = Eigen::Vector4d::Constant(kHoverThrust);
  const Eigen::Vector3d w = Eigen::Vector3d::Zero();
  Vector12d xdot;
  EXPECT_FALSE(robot->Dynamics(x.data(), u.data(), w.data(), xdot.data()));
}

// The three forest problems are one task with three methods or gust sets.
TEST(QuadrotorTest, ForestProblemFilesDifferOnlyInMethodAndGustSet) {
  const std::string dir = std::string(DIRTREL_SOURCE_DIR) + "/data/problems/";
  const Problem dirtran = LoadProblemFile(dir + "quadrotor_forest.yaml").problem;
  const Problem dirtrel1 = LoadProblemFile(dir + "quadrotor_forest_dirtrel1.yaml").problem;
  const Problem dirtrel2 = LoadProblemFile(dir + "quadrotor_forest_dirtrel2.yaml").problem;
  EXPECT_EQ(dirtran.method, Method::kDirtran);
  EXPECT_EQ(dirtrel1.method, Method::kDirtrel);
  EXPECT_EQ(dirtrel2.method, Method::kDirtrel);
  EXPECT_EQ(dirtrel1.robust.D, Eigen::Vector3d(0.04, 0.04, 0.0025).asDiagonal().toDenseMatrix());
  EXPECT_EQ(dirtrel2.robust.D, Eigen::Vector3d(0.16, 0.16, 0.0025).asDiagonal().toDenseMatrix());

  const std::vector<std::pair<Eigen::Vector2d, double>> trees = {
      {{0.495, 2.3}, 0.83}, {{2.2, 4.5}, 1.01}, {{-1.85, 5.2}, 1.03},
      {{0.0, 5.8}, 0.85},   {{0.25, 7.5}, 0.91}, {{-1.35, 8.5}, 0.99}};
  for (const Problem* p : {&dirtran, &dirtrel1, &dirtrel2}) {
    SCOPED_TRACE(p->source);
    EXPECT_EQ(p->robot, "quadrotor");
    EXPECT_EQ(p->knots, 61);
    EXPECT_TRUE(p->time.fixed());
    EXPECT_EQ(p->time.max_duration, 3.0);
    ASSERT_EQ(p->x0.size(), 12);
    ASSERT_EQ(p->goal.size(), 12);
    EXPECT_EQ(p->x0.head<3>(), Eigen::Vector3d(0.5, -1.5, 0.5));
    EXPECT_EQ(p->goal.head<3>(), Eigen::Vector3d(0.5, 11.0, 0.5));
    EXPECT_NEAR(p->x0[7], 12.5 / 3, 1e-15);
    EXPECT_EQ(p->goal.tail<6>(), p->x0.tail<6>());
    EXPECT_EQ(p->input_bounds.lower, Eigen::Vector4d::Zero());
    EXPECT_EQ(p->input_bounds.upper, Eigen::Vector4d::Constant(10.0));
    EXPECT_EQ(p->robust.E1, (1e-4 * Eigen::MatrixXd::Identity(12, 12)).eval());
    Eigen::VectorXd q(12);
    q << 10, 10, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1;
    EXPECT_EQ(p->lqr.Q, q.asDiagonal().toDenseMatrix());
    EXPECT_EQ(p->lqr.QN, p->lqr.Q);
    EXPECT_EQ(p->lqr.R, (0.1 * Eigen::MatrixXd::Identity(4, 4)).eval());
    ASSERT_EQ(p->obstacles.size(), trees.size());
    for (size_t k = 0; k < trees.size(); ++k) {
      const CircleObstacle& o = p->obstacles[k];
      EXPECT_EQ(Eigen::Vector2d(o.cx, o.cy), trees[k].first) << "tree " << k;
      EXPECT_EQ(o.radius, trees[k].second) << "tree " << k;
      EXPECT_EQ(o.ix, 0);
      EXPECT_EQ(o.iy, 1);
      // Every knot but the two fixed ends (the paper's knots 2..N-1): [1, -2] as written.
      EXPECT_EQ(o.first_knot, 1);
      EXPECT_EQ(o.last_knot, -2);
      EXPECT_EQ(ResolveKnotIndex(o.last_knot, p->knots), 59);
    }
    // Everything but the method and D is the DIRTRAN file's.
    EXPECT_EQ(p->running.Q, dirtran.running.Q);
    EXPECT_EQ(p->running.R, dirtran.running.R);
    EXPECT_EQ(p->parameters, dirtran.parameters);
    EXPECT_EQ(p->integrator, dirtran.integrator);
  }
}

}  // namespace
}  // namespace dirtrel
