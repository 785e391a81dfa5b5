// Test support for the lifted DIRTREL blocks (Riccati, funnel, robust constraints) and the
// linearisation cache: plugin loading, a configured linear plugin with its closed-form midpoint
// linearisation, seeded random matrices, and the TVLQR gain and matrix square roots written
// independently of the library with plain Eigen.
#ifndef DIRTREL_TESTS_SUPPORT_LIFTED_FIXTURE_H_
#define DIRTREL_TESTS_SUPPORT_LIFTED_FIXTURE_H_

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <ceres/cost_function.h>
#include <gtest/gtest.h>

#include "dirtrel/robot_model.h"
#include "plugins/loader.h"
#include "solver/dynamics/linearization_cache.h"
#include "solver/problem.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace testing {

inline std::shared_ptr<RobotModel> LoadPlugin(const std::string& name) {
  return LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_" + name + ".so");
}

inline void SetOrThrow(RobotModel* robot, const std::string& name, double value) {
  std::string error;
  if (!robot->SetParameter(name, value, &error)) throw std::runtime_error(error);
}

// The linear plugin x' = A x + B u + G w with every entry set (dimensions from the matrices).
inline std::shared_ptr<RobotModel> LinearPlugin(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                const Eigen::MatrixXd& G) {
  auto robot = LoadPlugin("linear");
  SetOrThrow(robot.get(), "nx", double(A.rows()));
  SetOrThrow(robot.get(), "nu", double(B.cols()));
  SetOrThrow(robot.get(), "nw", double(G.cols()));
  auto set = [&](char m, const Eigen::MatrixXd& M) {
    for (int i = 0; i < M.rows(); ++i) {
      for (int j = 0; j < M.cols(); ++j) {
        SetOrThrow(robot.get(),
                   std::string(1, m) + "[" + std::to_string(i) + "," + std::to_string(j) + "]",
                   M(i, j));
      }
    }
  };
  set('A', A);
  set('B', B);
  set('G', G);
  return robot;
}

// Midpoint step of x' = A x + B u + G w in closed form:
//   f_h = x + h (A (x + h/2 (A x + B u + G w)) + B u + G w), so
//   A_d = I + h A + h^2/2 A^2,  B_d = h B + h^2/2 A B,  G_d = h G + h^2/2 A G,
// and their h-derivatives A + h A^2, B + h A B, G + h A G.
struct MidpointLinear {
  Eigen::MatrixXd A, B, G, dA_dh, dB_dh, dG_dh;
};
inline MidpointLinear ClosedFormMidpoint(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         const Eigen::MatrixXd& G, double h) {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(A.rows(), A.cols());
  MidpointLinear out;
  out.A = I + h * A + 0.5 * h * h * A * A;
  out.B = h * B + 0.5 * h * h * A * B;
  out.G = h * G + 0.5 * h * h * A * G;
  out.dA_dh = A + h * A * A;
  out.dB_dh = B + h * A * B;
  out.dG_dh = G + h * A * G;
  return out;
}

inline Eigen::MatrixXd RandomMatrix(int rows, int cols, std::mt19937* rng, double lo = -1.0,
                                    double hi = 1.0) {
  std::uniform_real_distribution<double> dist(lo, hi);
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) m(i, j) = dist(*rng);
  }
  return m;
}

// P = L L' + I with L seeded random: symmetric positive definite.
inline Eigen::MatrixXd RandomSpd(int n, std::mt19937* rng) {
  const Eigen::MatrixXd L = RandomMatrix(n, n, rng);
  return L * L.transpose() + Eigen::MatrixXd::Identity(n, n);
}

// Upper triangle row by row (the packed layout of linalg/packed_symmetric.h).
inline std::vector<double> Packed(const Eigen::MatrixXd& m) {
  std::vector<double> out;
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = r; c < m.cols(); ++c) out.push_back(m(r, c));
  }
  return out;
}

inline std::vector<double> RowMajor(const Eigen::MatrixXd& m) {
  std::vector<double> out;
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = 0; c < m.cols(); ++c) out.push_back(m(r, c));
  }
  return out;
}

inline std::vector<double> ToVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// The TVLQR gain of eq. 13, K = (R + B'PB)^-1 B'PA, by an LU solve (not the library's Cholesky).
inline Eigen::MatrixXd LqrGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                               const Eigen::MatrixXd& P, const Eigen::MatrixXd& R) {
  return (R + B.transpose() * P * B).fullPivLu().solve(B.transpose() * P * A);
}

// Principal square root of a symmetric PSD matrix by eigen-decomposition.
inline Eigen::MatrixXd SqrtPsd(const Eigen::MatrixXd& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (m + m.transpose()));
  return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
         eig.eigenvectors().transpose();
}

// (M + eps^2 I)^1/2 - eps I.
inline Eigen::MatrixXd SqrtmEps(const Eigen::MatrixXd& m, double eps) {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(m.rows(), m.cols());
  return SqrtPsd(m + eps * eps * I) - eps * I;
}

// sqrt(|z|^2 + eps^2) - eps.
inline double Snorm(const Eigen::VectorXd& z, double eps) {
  return std::sqrt(z.squaredNorm() + eps * eps) - eps;
}

// One interval of a lifted block: a robot, its integrator, the point (x_i, u_i, h), a seeded
// SPD P_{i+1} and the LQR weights, and a cache with no knots (Lookup computes on the spot).
// For the linear plugin, `A_c, B_c, G_c` are the continuous matrices and `d` the closed-form
// midpoint linearisation.
struct LiftedCase {
  std::shared_ptr<RobotModel> robot;
  Integrator integrator = Integrator::kMidpoint;
  Eigen::VectorXd x, u;
  double h = 0.05;
  Eigen::MatrixXd P_next, Q, R;
  std::shared_ptr<LinearizationCache> cache;
  Eigen::MatrixXd A_c, B_c, G_c;
  MidpointLinear d;
  int nx() const { return int(x.size()); }
  int nu() const { return int(u.size()); }
  int nw() const { return robot->NumDisturbances(); }
  // The first four parameter blocks of every lifted block: x_i, u_i, h, packed P_{i+1}.
  std::vector<std::vector<double>> Head() const {
    return {ToVector(x), ToVector(u), {h}, Packed(P_next)};
  }
};

// The linear plugin, nx = 3, nu = 2, nw = 2, every matrix dense, midpoint.
inline LiftedCase LinearLiftedCase(unsigned seed) {
  LiftedCase c;
  c.A_c.resize(3, 3);
  c.A_c << 0.2, 1.0, -0.4, -1.5, -0.3, 0.7, 0.6, -0.8, 0.1;
  c.B_c.resize(3, 2);
  c.B_c << 0.5, -0.2, 1.0, 0.3, -0.7, 0.9;
  c.G_c.resize(3, 2);
  c.G_c << 0.1, 0.4, -0.6, 0.2, 0.3, -1.1;
  c.robot = LinearPlugin(c.A_c, c.B_c, c.G_c);
  c.integrator = Integrator::kMidpoint;
  c.x = Eigen::Vector3d(0.4, -1.2, 0.8);
  c.u = Eigen::Vector2d(0.3, -0.6);
  c.h = 0.05;
  std::mt19937 rng(seed);
  c.P_next = RandomSpd(3, &rng);
  c.Q.resize(3, 3);
  c.Q << 4.0, 0.5, 0.0, 0.5, 2.0, -0.3, 0.0, -0.3, 1.0;
  c.R.resize(2, 2);
  c.R << 0.5, 0.1, 0.1, 0.2;
  c.cache = std::make_shared<LinearizationCache>(c.robot, c.integrator,
                                                 std::vector<LinearizationCache::KnotPointers>{});
  c.d = ClosedFormMidpoint(c.A_c, c.B_c, c.G_c, c.h);
  return c;
}

// The pendulum (nonlinear: dA/dx != 0) at theta = 0.7, thetadot = -1.3, u = 0.4, h = 0.05.
inline LiftedCase PendulumLiftedCase(Integrator integrator, unsigned seed) {
  LiftedCase c;
  c.robot = LoadPlugin("pendulum");
  c.integrator = integrator;
  c.x = Eigen::Vector2d(0.7, -1.3);
  c.u = Eigen::VectorXd::Constant(1, 0.4);
  c.h = 0.05;
  std::mt19937 rng(seed);
  c.P_next = RandomSpd(2, &rng);
  c.Q = Eigen::Vector2d(10.0, 1.0).asDiagonal();
  c.R = Eigen::MatrixXd::Constant(1, 1, 0.3);
  c.cache = std::make_shared<LinearizationCache>(c.robot, c.integrator,
                                                 std::vector<LinearizationCache::KnotPointers>{});
  return c;
}

// A cache over one interval whose KnotPointers point at `params` (x, u, h, P_{i+1} in the
// first four blocks), with the closed-loop layer enabled and prefilled as Ceres' callback
// would (values and derivatives).
inline std::shared_ptr<LinearizationCache> PrefilledCache(
    const LiftedCase& c, const std::vector<std::vector<double>>& params) {
  std::vector<LinearizationCache::KnotPointers> knots = {
      {params[0].data(), params[1].data(), params[2].data(), params[3].data()}};
  auto cache = std::make_shared<LinearizationCache>(c.robot, c.integrator, knots);
  cache->EnableClosedLoop(c.R);
  cache->PrepareForEvaluation(true, true);
  return cache;
}

inline const char* IntegratorName(Integrator i) {
  return i == Integrator::kEuler ? "euler" : (i == Integrator::kMidpoint ? "midpoint" : "rk4");
}

// Largest entrywise |a - b| / max(1, |b|) between the Jacobians of two cost functions with the
// same shape (b is the reference). Infinite if either fails to evaluate or the values differ
// by more than the same measure.
struct Agreement {
  double max_error = INFINITY;
  std::string worst;
};
inline Agreement CompareCostFunctions(const ceres::CostFunction& a, const ceres::CostFunction& b,
                                      const std::vector<std::vector<double>>& params) {
  Agreement out;
  std::vector<double> ra, rb;
  std::vector<std::vector<double>> ja, jb;
  if (a.num_residuals() != b.num_residuals()) return out;
  if (!EvaluateResiduals(a, params, &ra, &ja) || !EvaluateResiduals(b, params, &rb, &jb)) {
    return out;
  }
  out.max_error = 0.0;
  auto note = [&](double x, double ref, const std::string& where) {
    const double err = std::abs(x - ref) / std::max(1.0, std::abs(ref));
    if (!(err <= out.max_error)) {
      out.max_error = std::isnan(err) ? INFINITY : err;
      std::ostringstream s;
      s << where << ": " << x << " vs " << ref;
      out.worst = s.str();
    }
  };
  for (size_t i = 0; i < ra.size(); ++i) note(ra[i], rb[i], "residual " + std::to_string(i));
  for (size_t blk = 0; blk < params.size(); ++blk) {
    for (size_t k = 0; k < ja[blk].size(); ++k) {
      note(ja[blk][k], jb[blk][k],
           "block " + std::to_string(blk) + " entry " + std::to_string(k));
    }
  }
  return out;
}

// Every lifted block exists twice: the analytic ceres::CostFunction (the default) and the
// autodiffed functor (the reference). Both Jacobians against central differences, with
// kJacobianTolerance (jacobian_check.h).
inline void ExpectJacobiansMatchCentralDifferences(const ceres::CostFunction& analytic,
                                                   const ceres::CostFunction& autodiff,
                                                   const std::vector<std::vector<double>>& params) {
  const JacobianCheck ad = CheckJacobians(autodiff, params);
  EXPECT_TRUE(ad.ok()) << "autodiff: " << ad.max_error << " at " << ad.worst;
  const JacobianCheck an = CheckJacobians(analytic, params);
  EXPECT_TRUE(an.ok()) << "analytic: " << an.max_error << " at " << an.worst;
}

// The analytic block against the autodiff reference: both exact, so they differ only by the
// rounding of the same quantities, 1e-9 relative to max(1, |J|).
inline void ExpectAnalyticAgreesWithAutodiff(const ceres::CostFunction& analytic,
                                             const ceres::CostFunction& autodiff,
                                             const std::vector<std::vector<double>>& params) {
  const Agreement agree = CompareCostFunctions(analytic, autodiff, params);
  EXPECT_LE(agree.max_error, 1e-9) << agree.worst;
}

}  // namespace testing
}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_LIFTED_FIXTURE_H_
