// The urdf robot (robots/urdf/) on the URDFs in data/robots/: the one-link URDF is the
// closed-form pendulum; the two-link URDF is the acrobot plugin's equations (robots/acrobot,
// compiled into this test); the iiwa's gravity torques equal a sum over its links through a
// forward kinematics written here from the joint table (Eigen, not the chain code); its mass
// matrix is symmetric positive definite; energy is conserved without damping and input;
// payload_mass and the disturbance force enter as they should; bad input gives clear errors.
#include "robots/urdf/urdf_robot.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "robots/urdf/rigid_body_dynamics.h"
#include "robots/urdf/urdf_chain_parser.h"

// The acrobot plugin's model struct, to compare against its very equations.
#include "robots/acrobot/acrobot.cc"

namespace dirtrel {
namespace urdf {
namespace {

const std::string kRobots = std::string(DIRTREL_SOURCE_DIR) + "/data/robots/";

std::unique_ptr<UrdfRobot> Load(const std::string& file, const std::string& frame,
                                const std::string& payload = "") {
  RobotConfiguration c;
  c.model_file = kRobots + file;
  c.options["disturbance_frame"] = frame;
  if (!payload.empty()) c.options["payload_link"] = payload;
  return UrdfRobot::Create(c);
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const UrdfError& e) {
    return e.what();
  }
  return "(no error)";
}

// ---- the one-link URDF is the pendulum: m l^2 thetadd = u - m g l sin(theta) - b thetadot ----
TEST(UrdfRobotTest, OneLinkUrdfIsTheClosedFormPendulum) {
  auto robot = Load("pendulum.urdf", "bob");
  ASSERT_EQ(robot->NumStates(), 2);
  ASSERT_EQ(robot->NumInputs(), 1);
  EXPECT_EQ(robot->StateNames(), (std::vector<std::string>{"pivot", "pivot_dot"}));
  const double lc = 0.5, b = 0.1, g = 9.81;
  for (double m : {1.0, 1.7}) {  // payload_mass is the pendulum's mass (the bob)
    std::string error;
    ASSERT_TRUE(robot->SetParameter("payload_mass", m, &error)) << error;
    for (double theta : {0.0, 0.4, -2.0, 3.0}) {
      for (double u : {0.0, -1.5}) {
        const double x[2] = {theta, 0.7}, w[3] = {0, 0, 0};
        double xdot[2];
        ASSERT_TRUE(robot->Dynamics(x, &u, w, xdot));
        const double expected = (u - m * g * lc * std::sin(theta) - b * x[1]) / (m * lc * lc);
        EXPECT_DOUBLE_EQ(xdot[0], 0.7);
        // Rounding of a few products of O(10) numbers.
        EXPECT_NEAR(xdot[1], expected, 1e-12 * std::max(1.0, std::abs(expected)));
      }
    }
  }
}

// A horizontal force w_x at the bob, hanging straight down: its torque about +y is
// (r x w)_y = r_z w_x - r_x w_z = -lc w_x, so thetadd = -lc w_x / (m lc^2).
TEST(UrdfRobotTest, DisturbanceForceEntersThroughTheFrameJacobian) {
  auto robot = Load("pendulum.urdf", "bob");
  const double x[2] = {0.0, 0.0}, u = 0.0, w[3] = {2.0, 5.0, 0.0};
  double xdot[2];
  ASSERT_TRUE(robot->Dynamics(x, &u, w, xdot));
  // w_y is along the axis: no torque. Exact up to the rounding of sin/cos(0) and two products.
  EXPECT_NEAR(xdot[1], -0.5 * 2.0 / (1.0 * 0.25), 1e-12);
}

// ---- the two-link URDF against the acrobot plugin (its H, C, G, damping; elbow actuated) ----
TEST(UrdfRobotTest, TwoLinkUrdfMatchesTheAcrobotEquations) {
  auto robot = Load("two_link.urdf", "tip");
  ASSERT_EQ(robot->NumStates(), 4);
  const acrobot::Acrobot acrobot;  // default parameters = the URDF's (see two_link.urdf)
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3.0, 3.0), torque(-5, 5);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const double x[4] = {angle(rng), angle(rng), rate(rng), rate(rng)};
    const double elbow = torque(rng), no_w = 0.0, w[3] = {0, 0, 0};
    const double u[2] = {0.0, elbow};
    double expected[4], xdot[4];
    ASSERT_TRUE(acrobot.Dynamics<double>(x, &elbow, &no_w, expected));
    ASSERT_TRUE(robot->Dynamics(x, u, w, xdot));
    for (int i = 0; i < 4; ++i) {
      worst =
          std::max(worst, std::abs(xdot[i] - expected[i]) / std::max(1.0, std::abs(expected[i])));
    }
  }
  // Two different roundings of the same rational functions of sin/cos; det H >= 0.2 here, so
  // the division does not amplify rounding beyond 1e-13.
  EXPECT_LT(worst, 1e-12);
  std::printf("two-link URDF vs acrobot: worst relative difference %.2e\n", worst);
}

// ---- the iiwa, through an independent forward kinematics of its joint table ----
struct TableJoint {
  Eigen::Vector3d xyz, rpy;
};
// Joints 1..7 (origin in the parent link), then the flange and the payload.
const TableJoint kIiwaJoints[7] = {{{0, 0, 0.1575}, {0, 0, 0}},
                                   {{0, 0, 0.2025}, {M_PI / 2, 0, M_PI}},
                                   {{0, 0.2045, 0}, {M_PI / 2, 0, M_PI}},
                                   {{0, 0, 0.2155}, {M_PI / 2, 0, 0}},
                                   {{0, 0.1845, 0}, {-M_PI / 2, M_PI, 0}},
                                   {{0, 0, 0.2155}, {M_PI / 2, 0, 0}},
                                   {{0, 0.081, 0}, {-M_PI / 2, M_PI, 0}}};
const double kIiwaMass[7] = {5.76, 6.35, 3.5, 3.5, 3.5, 1.8, 1.2};  // links 1..7, kg
const Eigen::Vector3d kIiwaCom[7] = {{0, -0.03, 0.12},  {0.0003, 0.059, 0.042}, {0, 0.03, 0.13},
                                     {0, 0.067, 0.034}, {0.0001, 0.021, 0.076}, {0, 0.0006, 0.0004},
                                     {0, 0, 0.02}};

Eigen::Isometry3d Origin(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(xyz);
  t.rotate(Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()));
  return t;
}

// g_j(q) = dV/dq_j = -sum_{k >= j} m_k gravity . (z_j x (c_k - o_j)), the payload (at the
// flange + 0.011 m along the flange's z, which the rpy (pi, pi, pi) leaves pointing along link
// 7's z) included with link 7.
struct HandKinematics {
  std::vector<Eigen::Vector3d> origin, axis, com;  // joints 1..7; links 1..7 and the payload
};

HandKinematics HandForwardKinematics(const Eigen::VectorXd& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  HandKinematics k{std::vector<Eigen::Vector3d>(7), std::vector<Eigen::Vector3d>(7),
                   std::vector<Eigen::Vector3d>(8)};
  for (int j = 0; j < 7; ++j) {
    t = t * Origin(kIiwaJoints[j].xyz, kIiwaJoints[j].rpy);
    k.origin[j] = t.translation();
    k.axis[j] = t.linear().col(2);
    t = t * Eigen::AngleAxisd(q[j], Eigen::Vector3d::UnitZ());
    k.com[j] = t * kIiwaCom[j];
  }
  k.com[7] = t * (Origin({0, 0, 0.045}, {M_PI, M_PI, M_PI}) * Eigen::Vector3d(0, 0, 0.011));
  return k;
}

Eigen::VectorXd HandGravityTorque(const Eigen::VectorXd& q, double payload_mass) {
  const Eigen::Vector3d gravity(0, 0, -9.81);
  const HandKinematics kinematics = HandForwardKinematics(q);
  const std::vector<Eigen::Vector3d>& origin = kinematics.origin;
  const std::vector<Eigen::Vector3d>& axis = kinematics.axis;
  const std::vector<Eigen::Vector3d>& com = kinematics.com;
  std::vector<double> mass(kIiwaMass, kIiwaMass + 7);
  mass.push_back(payload_mass);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(7);
  for (int j = 0; j < 7; ++j) {
    for (int k = j; k < 8; ++k) {
      tau[j] -= mass[k] * gravity.dot(axis[j].cross(com[k] - origin[j]));
    }
  }
  return tau;
}

Eigen::VectorXd ChainGravityTorque(const ChainModel& chain, const Eigen::VectorXd& q) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  Eigen::VectorXd tau(7);
  InverseDynamics(chain, ForwardKinematics(chain, q.data()), zero.data(), zero.data(),
                  chain.gravity, tau.data());
  return tau;
}

const Eigen::VectorXd& PaperStart() {  // the paper's initial pose of the arm example
  static const Eigen::VectorXd q =
      (Eigen::VectorXd(7) << 0, -0.683, 0, 1.77, 0, 0.88, -1.57).finished();
  return q;
}

TEST(UrdfRobotTest, IiwaGravityTorqueEqualsASumOverItsLinks) {
  const ChainModel chain = ParseUrdfFile(kRobots + "iiwa14.urdf");
  ASSERT_EQ(chain.NumJoints(), 7);
  double total = 0.0;
  for (const Frame& f : chain.frames) total += f.inertia.mass;
  // Every link's mass, the fixed ones merged in: a sum of ten decimals, rounding ~1e-14.
  EXPECT_NEAR(total, 34.61, 1e-12);
  for (const Eigen::VectorXd& q :
       {Eigen::VectorXd(Eigen::VectorXd::Zero(7)), PaperStart(),
        Eigen::VectorXd((Eigen::VectorXd(7) << 0.3, 0.9, -1.1, -1.4, 2.0, -0.5, 1.0).finished())}) {
    const Eigen::VectorXd hand = HandGravityTorque(q, 4.0);
    const Eigen::VectorXd chain_tau = ChainGravityTorque(chain, q);
    // Torques up to ~100 N m from sums of ~30 products: rounding ~1e-13 relative. The table's
    // pi is M_PI, the URDF's 3.14159265359 (error 2e-12) and 1.57079632679 (5e-12): lever arms
    // under 1.3 m times 35 kg g move the torque by < 1e-8 N m; the tolerance is 1e-8.
    EXPECT_LT((hand - chain_tau).cwiseAbs().maxCoeff(), 1e-8)
        << "q = " << q.transpose() << "\nhand  " << hand.transpose() << "\nchain "
        << chain_tau.transpose();
    std::printf("iiwa g(q) at q = [");
    for (int i = 0; i < 7; ++i) std::printf("%s%g", i ? ", " : "", q[i]);
    std::printf("]: [");
    for (int i = 0; i < 7; ++i) std::printf("%s%.6f", i ? ", " : "", chain_tau[i]);
    std::printf("] N m\n");
  }
  // At q = 0 the arm points up: only the small horizontal offsets of the centres of mass give
  // torque, and none about the joints that turn about the vertical (1, 3, 5, 7).
  const Eigen::VectorXd up = ChainGravityTorque(chain, Eigen::VectorXd::Zero(7));
  // Zero in exact arithmetic (gravity along the axis has no moment about it). The URDF's pi/2,
  // 1.57079632679, can tilt an axis from the vertical by ~1e-11 rad; times at most 35 kg g at
  // 1.3 m (450 N m) that is < 1e-8 N m.
  for (int j : {0, 2, 4, 6}) EXPECT_NEAR(up[j], 0.0, 1e-8);
}

// The task-space outputs: the payload frame's position against the hand kinematics of the
// joint table, and its velocity against central differences of that position along qd.
TEST(UrdfRobotTest, IiwaPayloadOutputsMatchTheHandKinematics) {
  auto robot = Load("iiwa14.urdf", "weight_link");
  const std::vector<OutputInfo> outputs = robot->Outputs();
  int position = -1;
  for (size_t k = 0; k < outputs.size(); ++k) {
    if (outputs[k].name == "weight_link.position") position = static_cast<int>(k);
  }
  ASSERT_GE(position, 0);
  ASSERT_EQ(outputs[position + 1].name, "weight_link.velocity");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> rate(-1.0, 1.0);
  for (const Eigen::VectorXd& q :
       {Eigen::VectorXd(Eigen::VectorXd::Zero(7)), PaperStart(),
        Eigen::VectorXd((Eigen::VectorXd(7) << 0.3, 0.9, -1.1, -1.4, 2.0, -0.5, 1.0).finished())}) {
    Eigen::VectorXd x(14), qd(7);
    for (int j = 0; j < 7; ++j) qd[j] = rate(rng);
    x << q, qd;
    double p[3], v[3];
    ASSERT_TRUE(robot->Output(position, x.data(), p));
    ASSERT_TRUE(robot->Output(position + 1, x.data(), v));
    const Eigen::Vector3d hand = HandForwardKinematics(q).com[7];
    // Products of seven rotations, lengths ~1 m: rounding ~1e-15; the URDF's rounded pi/2 and
    // pi (5e-12 rad) move a point 1.3 m out by < 1e-11 m; 1e-10 m.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], hand[i], 1e-10) << "q = " << q.transpose();
    // Central differences with t = 1e-6: truncation t^2 |d^3 p / dt^3| ~ 1e-12, rounding
    // 1e-16 / t ~ 1e-10 m/s; 1e-8 m/s.
    const double t = 1e-6;
    const Eigen::Vector3d numeric =
        (HandForwardKinematics(q + t * qd).com[7] - HandForwardKinematics(q - t * qd).com[7]) /
        (2 * t);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(v[i], numeric[i], 1e-8) << "q = " << q.transpose();
  }
  // At q = 0 the arm points up: the payload 0.011 m beyond the flange at 1.306 m. The URDF's
  // decimals are exact to 1e-12 m here.
  double up[3];
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(14);
  ASSERT_TRUE(robot->Output(position, zero.data(), up));
  EXPECT_NEAR(up[2], 1.317, 1e-12);
}

// The two-link arm's tip (joints about +y, q = 0 hanging down): closed form.
TEST(UrdfRobotTest, TwoLinkTipOutputsAreTheClosedForm) {
  auto robot = Load("two_link.urdf", "tip");
  const std::vector<OutputInfo> outputs = robot->Outputs();
  ASSERT_EQ(outputs.size(), 8u);  // base, upper_arm, forearm, tip
  ASSERT_EQ(outputs[6].name, "tip.position");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double x[4] = {angle(rng), angle(rng), rate(rng), rate(rng)};
    const double s1 = std::sin(x[0]), c1 = std::cos(x[0]);
    const double s12 = std::sin(x[0] + x[1]), c12 = std::cos(x[0] + x[1]);
    const double p[3] = {-(s1 + 2 * s12), 0.0, -(c1 + 2 * c12)};
    const double v[3] = {-(c1 * x[2] + 2 * c12 * (x[2] + x[3])), 0.0,
                         s1 * x[2] + 2 * s12 * (x[2] + x[3])};
    double y[3], yd[3];
    ASSERT_TRUE(robot->Output(6, x, y));
    ASSERT_TRUE(robot->Output(7, x, yd));
    // Lengths 1 and 2 m, rates up to 3 rad/s: a few roundings of O(10) numbers, 1e-13.
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(y[i], p[i], 1e-13) << "trial " << trial;
      EXPECT_NEAR(yd[i], v[i], 1e-13) << "trial " << trial;
    }
  }
  double y[3];
  const double x[4] = {0, 0, 0, 0};
  EXPECT_FALSE(robot->Output(8, x, y));
  EXPECT_FALSE(robot->Output(-1, x, y));
}

// Jacobian() answers a repeated point from its per-thread memo (jacobian_memo.h): the repeat
// is the same to the bit, and a parameter change (a new version) is never answered from the
// memo: after payload_mass = 6 kg the Jacobian is a fresh robot's with 6 kg, not the old one.
TEST(UrdfRobotTest, JacobianMemoNeverOutlivesAParameterChange) {
  auto robot = Load("iiwa14.urdf", "weight_link");
  auto heavy = Load("iiwa14.urdf", "weight_link");
  std::string error;
  ASSERT_TRUE(heavy->SetParameter("payload_mass", 6.0, &error)) << error;
  const Eigen::VectorXd x =
      (Eigen::VectorXd(14) << PaperStart(), Eigen::VectorXd::Constant(7, 0.3)).finished();
  const double u[7] = {1, -2, 3, -4, 5, -6, 7}, w[3] = {0.5, -0.2, 1.0};
  const int n = 14 * 24;
  std::vector<double> f1(14), f2(14), f3(14), j1(n), j2(n), j3(n);
  ASSERT_TRUE(robot->Jacobian(x.data(), u, w, f1.data(), j1.data()));
  ASSERT_TRUE(robot->Jacobian(x.data(), u, w, f2.data(), j2.data()));
  EXPECT_EQ(f1, f2);
  EXPECT_EQ(j1, j2);
  ASSERT_TRUE(robot->SetParameter("payload_mass", 6.0, &error)) << error;
  ASSERT_TRUE(robot->Jacobian(x.data(), u, w, f2.data(), j2.data()));
  ASSERT_TRUE(heavy->Jacobian(x.data(), u, w, f3.data(), j3.data()));
  EXPECT_NE(f1, f2);  // 2 kg more at the wrist changes every acceleration
  EXPECT_EQ(f2, f3);  // the same computation on equal robots
  EXPECT_EQ(j2, j3);
}

// The plugin path at rest (qd = 0): u = g(q) from the hand sum holds the arm (qdd = 0); with
// payload_mass = 6 kg, u = g(q; 6 kg) holds it; with 4 kg and the weight of 2 kg more as the
// disturbance force at the payload, the same u holds it (J^T w at the right frame).
TEST(UrdfRobotTest, IiwaHeldByItsGravityTorqueAndPayloadEqualsAForce) {
  auto robot = Load("iiwa14.urdf", "weight_link");
  const std::vector<ParameterInfo> parameters = robot->Parameters();
  ASSERT_EQ(parameters[0].name, "payload_mass");
  EXPECT_EQ(parameters[0].value, 4.0);
  const Eigen::VectorXd q = PaperStart();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(14);
  x.head(7) = q;
  // |qdd| <= |M^-1| |torque error|: torque error < 1e-8 N m (previous test), the smallest
  // eigenvalue of M at this q is above 1e-3 kg m^2 (checked below), so |qdd| < 1e-5.
  const ChainModel& chain = robot->chain();
  const std::vector<double> Mv = MassMatrix(chain, ForwardKinematics(chain, q.data()));
  const Eigen::MatrixXd M = Eigen::Map<const Eigen::MatrixXd>(Mv.data(), 7, 7);
  ASSERT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 1e-3);
  Eigen::VectorXd xdot(14);
  const double no_force[3] = {0, 0, 0};
  Eigen::VectorXd u = HandGravityTorque(q, 4.0);
  ASSERT_TRUE(robot->Dynamics(x.data(), u.data(), no_force, xdot.data()));
  EXPECT_LT(xdot.tail(7).cwiseAbs().maxCoeff(), 1e-5);

  u = HandGravityTorque(q, 6.0);
  std::string error;
  ASSERT_TRUE(robot->SetParameter("payload_mass", 6.0, &error)) << error;
  ASSERT_TRUE(robot->Dynamics(x.data(), u.data(), no_force, xdot.data()));
  EXPECT_LT(xdot.tail(7).cwiseAbs().maxCoeff(), 1e-5);
  ASSERT_TRUE(robot->SetParameter("payload_mass", 4.0, &error));
  const double weight_of_2kg[3] = {0, 0, -2.0 * 9.81};
  ASSERT_TRUE(robot->Dynamics(x.data(), u.data(), weight_of_2kg, xdot.data()));
  EXPECT_LT(xdot.tail(7).cwiseAbs().maxCoeff(), 1e-5);
  // ...and the check can fail: without the force the arm is not held.
  ASSERT_TRUE(robot->Dynamics(x.data(), u.data(), no_force, xdot.data()));
  // The missing 19.6 N at ~0.5 m is ~10 N m at the shoulder: qdd of order 1 rad/s^2, far above
  // 1e-2 and 1e3 times the 1e-5 that passes above.
  EXPECT_GT(xdot.tail(7).cwiseAbs().maxCoeff(), 1e-2);
}

TEST(UrdfRobotTest, IiwaMassMatrixIsSymmetricPositiveDefinite) {
  const ChainModel chain = ParseUrdfFile(kRobots + "iiwa14.urdf");
  std::mt19937 rng(19);
  double smallest = 1e9;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = std::uniform_real_distribution<double>(-2.9, 2.9)(rng);
    const std::vector<double> Mv = MassMatrix(chain, ForwardKinematics(chain, q.data()));
    const Eigen::MatrixXd M = Eigen::Map<const Eigen::MatrixXd>(Mv.data(), 7, 7);
    EXPECT_EQ((M - M.transpose()).cwiseAbs().maxCoeff(), 0.0);  // written symmetric
    smallest = std::min(smallest,
                        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff());
  }
  // Link 7's own inertia about its axis is 3e-4 kg m^2 plus the payload's 0.027: the smallest
  // eigenvalue cannot be far below that.
  EXPECT_GT(smallest, 1e-4);
  std::printf("iiwa: smallest eigenvalue of M over 100 random q: %.4g kg m^2\n", smallest);
}

// RK4 without damping and input: E = 1/2 qd' M qd + V stays constant up to the integrator's
// error, which is O(h^4) over a fixed time. From the paper's start pose with all rates 0.5
// rad/s, for 1 s: halving h must divide the drift by about 2^4 = 16 (accepted: 10 to 25), which
// shows it is RK4's truncation error and not a non-conservative model (measured: 7.3e-5 J and
// 4.5e-6 J, ratio 16.3, of 128 J). The drift at h = 0.5 ms, 3.5e-8 relative, is bounded by
// 2e-7 relative (a margin of 6 for other compilers' rounding of the fast wrist motion).
TEST(UrdfRobotTest, IiwaEnergyIsConservedWithoutDampingAndInput) {
  ChainModel chain = ParseUrdfFile(kRobots + "iiwa14.urdf");
  for (ChainJoint& j : chain.joints) j.damping = 0.0;
  const int n = 7;
  auto energy = [&](const Eigen::VectorXd& x) {
    const ChainPose<double> pose = ForwardKinematics(chain, x.data());
    const std::vector<double> Mv = MassMatrix(chain, pose);
    const Eigen::MatrixXd M = Eigen::Map<const Eigen::MatrixXd>(Mv.data(), n, n);
    return 0.5 * x.tail(n).dot(M * x.tail(n)) + PotentialEnergy(chain, pose);
  };
  auto rate = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd xdot(2 * n);
    const std::vector<double> tau(n, 0.0);
    xdot.head(n) = x.tail(n);
    EXPECT_TRUE(ForwardDynamics(chain, ForwardKinematics(chain, x.data()), x.data() + n, tau.data(),
                                xdot.data() + n));
    return xdot;
  };
  Eigen::VectorXd x0(2 * n);
  x0 << PaperStart(), Eigen::VectorXd::Constant(n, 0.5);
  const double e0 = energy(x0);
  auto drift = [&](double h) {
    Eigen::VectorXd x = x0;
    double worst = 0.0;
    for (int k = 0; k < static_cast<int>(std::round(1.0 / h)); ++k) {
      const Eigen::VectorXd k1 = rate(x), k2 = rate(x + 0.5 * h * k1);
      const Eigen::VectorXd k3 = rate(x + 0.5 * h * k2), k4 = rate(x + h * k3);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      worst = std::max(worst, std::abs(energy(x) - e0));
    }
    return worst;
  };
  const double coarse = drift(1e-3), fine = drift(5e-4);
  std::printf(
      "iiwa energy %.3f J, drift over 1 s: %.3g J (h = 1 ms), %.3g J (h = 0.5 ms), "
      "ratio %.1f\n",
      e0, coarse, fine, coarse / fine);
  EXPECT_GT(coarse / fine, 10.0);
  EXPECT_LT(coarse / fine, 25.0);
  EXPECT_LT(fine, 2e-7 * e0);
}

// ---- clear errors ----
const char* kTwoRevolute = R"(<robot name="t">
  <link name="a"/>
  <joint name="j1" type="%s"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="b"><inertial><mass value="1"/><origin xyz="1 0 0"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  %s
</robot>)";

std::string Urdf(const std::string& type, const std::string& extra = "") {
  char buffer[4096];
  std::snprintf(buffer, sizeof buffer, kTwoRevolute, type.c_str(), extra.c_str());
  return buffer;
}

TEST(UrdfRobotTest, ContinuousIsRevoluteAndPrismaticIsAccepted) {
  EXPECT_EQ(ParseUrdfString(Urdf("continuous"), "t.urdf").joints[0].type, JointType::kRevolute);
  EXPECT_EQ(ParseUrdfString(Urdf("prismatic"), "t.urdf").joints[0].type, JointType::kPrismatic);
}

TEST(UrdfRobotTest, UnsupportedJointsAreRefusedByName) {
  for (const char* type : {"floating", "planar"}) {
    const std::string message = ErrorOf([&] { ParseUrdfString(Urdf(type), "t.urdf"); });
    EXPECT_NE(message.find("t.urdf: joint 'j1' is " + std::string(type)), std::string::npos)
        << message;
    EXPECT_NE(message.find("only revolute, continuous, prismatic and fixed"), std::string::npos);
  }
}

TEST(UrdfRobotTest, ABranchingTreeIsNotASerialChain) {
  const std::string branch = R"(<joint name="j2" type="revolute"><parent link="a"/>
    <child link="c"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    </joint><link name="c"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>)";
  const std::string message = ErrorOf([&] { ParseUrdfString(Urdf("revolute", branch), "t"); });
  EXPECT_NE(message.find("do not form a serial chain: joints 'j1' and 'j2' both move relative "
                         "to link 'a'"),
            std::string::npos)
      << message;
}

TEST(UrdfRobotTest, MissingFileInvalidXmlAndMasslessLinksAreClearErrors) {
  std::string message = ErrorOf([] { ParseUrdfFile("/nonexistent/arm.urdf"); });
  EXPECT_NE(message.find("URDF file '/nonexistent/arm.urdf' cannot be read"), std::string::npos)
      << message;
  message = ErrorOf([] { ParseUrdfString("<robot name='x'><link name='a'>", "bad.urdf"); });
  EXPECT_NE(message.find("bad.urdf: not a valid URDF (liburdfdom: "), std::string::npos) << message;
  const std::string massless = R"(<robot name="t"><link name="a"/>
    <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    <link name="b"/></robot>)";
  message = ErrorOf([&] { ParseUrdfString(massless, "m.urdf"); });
  EXPECT_NE(message.find("m.urdf: the mass matrix is singular (no inertia beyond joint(s) j1)"),
            std::string::npos)
      << message;
}

TEST(UrdfRobotTest, UnknownFrameOptionOrParameterIsAClearError) {
  std::string message = ErrorOf([] { Load("two_link.urdf", "hand"); });
  EXPECT_NE(message.find("robot option disturbance_frame: no link named 'hand'. The links of "
                         "this URDF are: base, upper_arm, forearm, tip"),
            std::string::npos)
      << message;
  message = ErrorOf([] {
    RobotConfiguration c;
    c.model_file = kRobots + "two_link.urdf";
    c.options = {{"disturbance_frame", "tip"}, {"disturbance_link", "tip"}};
    UrdfRobot::Create(c);
  });
  EXPECT_NE(message.find("has no option 'disturbance_link'; its options are disturbance_frame "
                         "and payload_link"),
            std::string::npos)
      << message;
  message = ErrorOf([] {
    RobotConfiguration c;
    c.model_file = kRobots + "two_link.urdf";
    UrdfRobot::Create(c);
  });
  EXPECT_NE(message.find("needs the option disturbance_frame"), std::string::npos) << message;
  auto robot = Load("two_link.urdf", "tip");
  std::string error;
  EXPECT_FALSE(robot->SetParameter("payload_mass", -1.0, &error));
  EXPECT_NE(error.find("must be non-negative"), std::string::npos) << error;
  EXPECT_FALSE(robot->SetParameter("mass", 1.0, &error));
  EXPECT_NE(error.find("it has: payload_mass g"), std::string::npos) << error;
}

}  // namespace
}  // namespace urdf
}  // namespace dirtrel
