// The rigid-body chain algorithms (robots/urdf/rigid_body_dynamics.h) on hand-built chains:
// the composite-rigid-body mass matrix is symmetric positive definite and equals the one
// rebuilt column by column from Newton-Euler (a separate code path); forward dynamics inverts
// inverse dynamics; energy is conserved without damping and input under RK4, and is not when a
// plausible mistake (the velocity-product terms dropped) is made; a one-body chain is the
// closed-form pendulum; Jets through the algorithms match central differences.
#include "robots/urdf/rigid_body_dynamics.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

#include "robots/urdf/chain_model.h"

namespace dirtrel {
namespace urdf {
namespace {

// A random rotation (unit quaternion).
Eigen::Matrix3d RandomRotation(std::mt19937* rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Quaterniond q(g(*rng), g(*rng), g(*rng), g(*rng));
  return q.normalized().toRotationMatrix();
}

// A chain of `n` joints with random origins, axes and inertias; joint 2 (if any) prismatic.
ChainModel RandomChain(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5), pos(0.5, 2.0);
  ChainModel model;
  model.bodies.resize(n + 1);
  for (int i = 0; i < n; ++i) {
    ChainJoint j;
    j.name = "j" + std::to_string(i);
    j.type = (i == 2) ? JointType::kPrismatic : JointType::kRevolute;
    j.origin_position = Eigen::Vector3d(u(rng), u(rng), u(rng));
    j.origin_rotation = RandomRotation(&rng);
    j.axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    model.joints.push_back(j);
    BodyInertia& b = model.bodies[i + 1];
    b.mass = pos(rng);
    b.com = Eigen::Vector3d(u(rng), u(rng), u(rng));
    // Principal moments that satisfy the triangle inequality, rotated: a physical inertia.
    const Eigen::Vector3d d(pos(rng), pos(rng), pos(rng));
    const Eigen::Vector3d principal(d[1] + d[2], d[0] + d[2], d[0] + d[1]);
    const Eigen::Matrix3d R = RandomRotation(&rng);
    b.inertia = 0.1 * R * principal.asDiagonal() * R.transpose();
  }
  return model;
}

Eigen::VectorXd RandomVector(int n, std::mt19937* rng, double range) {
  std::uniform_real_distribution<double> u(-range, range);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(*rng);
  return v;
}

Eigen::MatrixXd Mass(const ChainModel& model, const Eigen::VectorXd& q) {
  const int n = model.NumJoints();
  const std::vector<double> M = MassMatrix(model, ForwardKinematics(model, q.data()));
  return Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(M.data(), n, n);
}

Eigen::VectorXd Inverse(const ChainModel& model, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                        const Eigen::Vector3d& gravity) {
  Eigen::VectorXd tau(q.size());
  InverseDynamics(model, ForwardKinematics(model, q.data()), qd.data(), qdd.data(), gravity,
                  tau.data());
  return tau;
}

TEST(RigidBodyDynamicsTest, MassMatrixIsSymmetricPositiveDefiniteAndMatchesNewtonEuler) {
  const ChainModel model = RandomChain(5, 7);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomVector(5, &rng, M_PI);
    const Eigen::MatrixXd M = Mass(model, q);
    // Written symmetric entry by entry: exactly symmetric.
    EXPECT_EQ((M - M.transpose()).cwiseAbs().maxCoeff(), 0.0);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-6) << "M not positive definite at trial " << trial;
    // Column j of M = Newton-Euler with qd = 0, qdd = e_j and no gravity. Both are sums of
    // O(10) products of O(1) numbers: agreement to 1e-12 (relative to |M|) is rounding.
    Eigen::MatrixXd by_columns(5, 5);
    for (int j = 0; j < 5; ++j) {
      by_columns.col(j) = Inverse(model, q, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Unit(5, j),
                                  Eigen::Vector3d::Zero());
    }
    EXPECT_LT((M - by_columns).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
  }
}

TEST(RigidBodyDynamicsTest, ForwardDynamicsInvertsInverseDynamics) {
  const ChainModel model = RandomChain(6, 3);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomVector(6, &rng, M_PI), qd = RandomVector(6, &rng, 2.0);
    const Eigen::VectorXd qdd = RandomVector(6, &rng, 5.0);
    const Eigen::VectorXd tau = Inverse(model, q, qd, qdd, model.gravity);
    Eigen::VectorXd back(6);
    ASSERT_TRUE(ForwardDynamics(model, ForwardKinematics(model, q.data()), qd.data(), tau.data(),
                                back.data()));
    // The Cholesky solve loses about cond(M) * eps; cond(M) of these chains is below 1e4, so
    // 1e-10 relative to |qdd| <= 5 leaves a margin of 100.
    EXPECT_LT((back - qdd).cwiseAbs().maxCoeff(), 1e-10 * 5.0) << "trial " << trial;
  }
}

// E = 1/2 qd^T M qd + V(q).
double Energy(const ChainModel& model, const Eigen::VectorXd& x) {
  const int n = model.NumJoints();
  const Eigen::VectorXd q = x.head(n), qd = x.tail(n);
  return 0.5 * qd.dot(Mass(model, q) * qd) +
         PotentialEnergy(model, ForwardKinematics(model, q.data()));
}

// xdot = [qd; qdd(q, qd, tau = 0)]; `drop_velocity_terms` computes the bias with qd = 0 (the
// mistake the energy test must catch).
Eigen::VectorXd Rate(const ChainModel& model, const Eigen::VectorXd& x, bool drop_velocity_terms) {
  const int n = model.NumJoints();
  const Eigen::VectorXd q = x.head(n), qd = x.tail(n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd qdd(n);
  const ChainPose<double> pose = ForwardKinematics(model, q.data());
  if (drop_velocity_terms) {
    const Eigen::VectorXd g = Inverse(model, q, zero, zero, model.gravity);
    qdd = Mass(model, q).llt().solve(-g);
  } else {
    EXPECT_TRUE(ForwardDynamics(model, pose, qd.data(), zero.data(), qdd.data()));
  }
  Eigen::VectorXd xdot(2 * n);
  xdot << qd, qdd;
  return xdot;
}

double EnergyDrift(const ChainModel& model, double h, double duration, bool drop) {
  const int n = model.NumJoints();
  std::mt19937 rng(9);
  Eigen::VectorXd x(2 * n);
  x << RandomVector(n, &rng, 1.0), RandomVector(n, &rng, 1.0);
  const double e0 = Energy(model, x);
  double worst = 0.0;
  const int steps = static_cast<int>(std::round(duration / h));
  for (int k = 0; k < steps; ++k) {
    const Eigen::VectorXd k1 = Rate(model, x, drop);
    const Eigen::VectorXd k2 = Rate(model, x + 0.5 * h * k1, drop);
    const Eigen::VectorXd k3 = Rate(model, x + 0.5 * h * k2, drop);
    const Eigen::VectorXd k4 = Rate(model, x + h * k3, drop);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    worst = std::max(worst, std::abs(Energy(model, x) - e0));
  }
  return worst;
}

TEST(RigidBodyDynamicsTest, EnergyIsConservedWithoutDampingAndInput) {
  ChainModel model = RandomChain(4, 21);
  // Joint rates of order 1 rad/s, h = 1 ms, 2 s: RK4's energy error per step is O(h^5 |f^(5)|)
  // and accumulates over 2000 steps; measured 1.1e-12 J on this chain, whose energy is O(10)
  // J (about 1e-13 relative: near rounding). The bound 1e-10 J leaves a factor 100 for other
  // compilers and flags, and is 1e12 times smaller than the drift of the broken dynamics below.
  const double drift = EnergyDrift(model, 1e-3, 2.0, false);
  EXPECT_LT(drift, 1e-10);
  const double broken = EnergyDrift(model, 1e-3, 2.0, true);
  EXPECT_GT(broken, 1e-3) << "dropping C(q, qd) qd went unnoticed";
  RecordProperty("energy_drift", std::to_string(drift));
  std::printf("energy drift %.3g J (broken dynamics %.3g J)\n", drift, broken);
}

// One revolute joint about y, a point mass m at distance l below it:
//   m l^2 qdd = -m g l sin(q) + tau   (q = 0 hangs down).
TEST(RigidBodyDynamicsTest, OneBodyChainIsThePendulum) {
  const double m = 1.3, l = 0.7, g = 9.81;
  ChainModel model;
  model.bodies.resize(2);
  ChainJoint j;
  j.axis = Eigen::Vector3d::UnitY();
  model.joints.push_back(j);
  model.bodies[1].mass = m;
  model.bodies[1].com = Eigen::Vector3d(0.0, 0.0, -l);
  for (double q : {0.0, 0.3, -1.2, 2.5}) {
    for (double tau : {0.0, 0.8}) {
      double qdd = 0.0;
      const double qd = 0.4;
      ASSERT_TRUE(ForwardDynamics(model, ForwardKinematics(model, &q), &qd, &tau, &qdd));
      // Rotation about +y moves the mass toward -x for q > 0: gravity pulls back, -g l sin q.
      const double expected = (-m * g * l * std::sin(q) + tau) / (m * l * l);
      EXPECT_NEAR(qdd, expected, 1e-12 * std::max(1.0, std::abs(expected))) << "q = " << q;
    }
  }
}

// d qdd / d (q, qd, tau) by Jets against central differences of the double version.
TEST(RigidBodyDynamicsTest, JetDerivativesMatchCentralDifferences) {
  constexpr int n = 3;
  using Jet = ceres::Jet<double, 3 * n>;
  const ChainModel model = RandomChain(n, 17);
  std::mt19937 rng(1);
  const Eigen::VectorXd z0 = RandomVector(3 * n, &rng, 1.0);
  auto qdd_of = [&](const Eigen::VectorXd& z) {
    Eigen::VectorXd qdd(n);
    ForwardDynamics(model, ForwardKinematics(model, z.data()), z.data() + n, z.data() + 2 * n,
                    qdd.data());
    return qdd;
  };
  Jet z[3 * n], qdd[n];
  for (int i = 0; i < 3 * n; ++i) z[i] = Jet(z0[i], i);
  ASSERT_TRUE(ForwardDynamics(model, ForwardKinematics(model, z), z + n, z + 2 * n, qdd));
  const double step = 1e-6;
  for (int k = 0; k < 3 * n; ++k) {
    Eigen::VectorXd zp = z0, zm = z0;
    zp[k] += step;
    zm[k] -= step;
    const Eigen::VectorXd numeric = (qdd_of(zp) - qdd_of(zm)) / (2 * step);
    for (int i = 0; i < n; ++i) {
      // Central differences: truncation O(step^2 f''') ~ 1e-12, rounding eps |f| / step ~
      // 1e-10 for |f| ~ 1; 1e-7 relative leaves room for |f| up to 1e3.
      EXPECT_NEAR(qdd[i].v[k], numeric[i], 1e-7 * std::max(1.0, std::abs(numeric[i])));
    }
  }
}

}  // namespace
}  // namespace urdf
}  // namespace dirtrel
