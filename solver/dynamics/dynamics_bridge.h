// The Jet bridge: evaluates a plugin's f(x, u, w), which speaks doubles, for the scalar types
// of Ceres' automatic differentiation.
//
//   double                      f(z)
//   Jet<double, N>              value f(z0), lanes J dz                       (first order)
//   Jet<Jet<double, M>, N>      z(s, t) = z0 + d t + sum_k (b_k + c_k t) s_k  (second order)
//                               f.a = f(z0) + J d t,  f.v[k] = J b_k + (J c_k + H[b_k, d]) t
//
// so integrators, defects and constraint residuals are ordinary templated functors, and the
// derivatives they see are exact (to rounding) derivatives of the plugin's f. The nested form
// drops t^2 and s^2 terms, exactly as nested forward mode does.
//
// EvaluateDynamics returns false when the plugin reports failure or returns a non-finite value;
// residual functors pass that on to Ceres, which then rejects the trial step.
//
// Thread safety: scratch buffers are thread_local; the robot must be safe to call concurrently
// (robot_model.h).
#ifndef DIRTREL_SOLVER_DYNAMICS_DYNAMICS_BRIDGE_H_
#define DIRTREL_SOLVER_DYNAMICS_DYNAMICS_BRIDGE_H_

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <ceres/jet.h>

#include "dirtrel/robot_model.h"
#include "solver/linalg/row_major.h"

namespace dirtrel {

namespace bridge_detail {

struct Scratch {
  std::vector<double> z, f, jacobian, hessian;
};
inline Scratch& ThreadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

template <typename T>
struct Bridge;

template <>
struct Bridge<double> {
  static bool Evaluate(const RobotModel& robot, const double* x, const double* u,
                       const double* w, double* xdot) {
    if (!robot.Dynamics(x, u, w, xdot)) return false;
    for (int i = 0; i < robot.NumStates(); ++i) {
      if (!std::isfinite(xdot[i])) return false;
    }
    return true;
  }
};

template <int N>
struct Bridge<ceres::Jet<double, N>> {
  using J = ceres::Jet<double, N>;
  static bool Evaluate(const RobotModel& robot, const J* x, const J* u, const J* w, J* xdot) {
    const int nx = robot.NumStates(), nu = robot.NumInputs(), nw = robot.NumDisturbances();
    const int nz = nx + nu + nw;
    Scratch& s = ThreadScratch();
    s.z.resize(nz);
    s.f.resize(nx);
    s.jacobian.resize(static_cast<size_t>(nx) * nz);
    const J* parts[3] = {x, u, w};
    const int sizes[3] = {nx, nu, nw};
    Eigen::Matrix<double, Eigen::Dynamic, N> lanes(nz, N);
    for (int b = 0, j = 0; b < 3; ++b) {
      for (int e = 0; e < sizes[b]; ++e, ++j) {
        s.z[j] = parts[b][e].a;
        lanes.row(j) = parts[b][e].v.transpose();
      }
    }
    if (!robot.Jacobian(s.z.data(), s.z.data() + nx, s.z.data() + nx + nu, s.f.data(),
                        s.jacobian.data())) {
      return false;
    }
    const Eigen::Map<const RowMajorMatrix> jac(s.jacobian.data(), nx, nz);
    const Eigen::Matrix<double, Eigen::Dynamic, N> out = jac * lanes;
    for (int i = 0; i < nx; ++i) {
      xdot[i].a = s.f[i];
      xdot[i].v = out.row(i).transpose();
      // ceres::isfinite(Jet) looks at the value only: check the lanes too.
      if (!std::isfinite(xdot[i].a) || !xdot[i].v.allFinite()) return false;
    }
    return true;
  }
};

template <int M, int N>
struct Bridge<ceres::Jet<ceres::Jet<double, M>, N>> {
  using J1 = ceres::Jet<double, M>;
  using J2 = ceres::Jet<J1, N>;
  static bool Evaluate(const RobotModel& robot, const J2* x, const J2* u, const J2* w,
                       J2* xdot) {
    const int nx = robot.NumStates(), nu = robot.NumInputs(), nw = robot.NumDisturbances();
    const int nz = nx + nu + nw;
    Scratch& s = ThreadScratch();
    s.z.resize(nz);
    s.f.resize(nx);
    s.jacobian.resize(static_cast<size_t>(nx) * nz);
    s.hessian.resize(static_cast<size_t>(nx) * nz * nz);
    // d: inner lanes of the value (nz x M); b_k: outer lanes' values (nz x N);
    // c_k: outer lanes' inner lanes (one nz x M block per k).
    Eigen::Matrix<double, Eigen::Dynamic, M> d(nz, M);
    Eigen::Matrix<double, Eigen::Dynamic, N> b(nz, N);
    std::vector<Eigen::Matrix<double, Eigen::Dynamic, M>> c(N, Eigen::Matrix<double, Eigen::Dynamic, M>(nz, M));
    const J2* parts[3] = {x, u, w};
    const int sizes[3] = {nx, nu, nw};
    for (int p = 0, j = 0; p < 3; ++p) {
      for (int e = 0; e < sizes[p]; ++e, ++j) {
        const J2& zj = parts[p][e];
        s.z[j] = zj.a.a;
        d.row(j) = zj.a.v.transpose();
        for (int k = 0; k < N; ++k) {
          b(j, k) = zj.v[k].a;
          c[k].row(j) = zj.v[k].v.transpose();
        }
      }
    }
    if (!robot.Hessian(s.z.data(), s.z.data() + nx, s.z.data() + nx + nu, s.f.data(),
                       s.jacobian.data(), s.hessian.data())) {
      return false;
    }
    const Eigen::Map<const RowMajorMatrix> jac(s.jacobian.data(), nx, nz);
    const Eigen::Matrix<double, Eigen::Dynamic, M> jd = jac * d;  // nx x M
    const Eigen::Matrix<double, Eigen::Dynamic, N> jb = jac * b;  // nx x N
    for (int i = 0; i < nx; ++i) {
      const Eigen::Map<const RowMajorMatrix> hi(s.hessian.data() + static_cast<size_t>(i) * nz * nz,
                                           nz, nz);
      const Eigen::Matrix<double, N, M> hbd = b.transpose() * hi * d;  // H_i[b_k, d_m]
      xdot[i].a.a = s.f[i];
      xdot[i].a.v = jd.row(i).transpose();
      for (int k = 0; k < N; ++k) {
        xdot[i].v[k].a = jb(i, k);
        xdot[i].v[k].v = (jac.row(i) * c[k]).transpose() + hbd.row(k).transpose();
      }
      if (!std::isfinite(xdot[i].a.a) || !xdot[i].a.v.allFinite()) return false;
      for (int k = 0; k < N; ++k) {
        if (!std::isfinite(xdot[i].v[k].a) || !xdot[i].v[k].v.allFinite()) return false;
      }
    }
    return true;
  }
};

}  // namespace bridge_detail

// xdot = f(x, u, w) for T = double, Jet<double, N> or Jet<Jet<double, M>, N>.
template <typename T>
bool EvaluateDynamics(const RobotModel& robot, const T* x, const T* u, const T* w, T* xdot) {
  return bridge_detail::Bridge<T>::Evaluate(robot, x, u, w, xdot);
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_DYNAMICS_DYNAMICS_BRIDGE_H_
