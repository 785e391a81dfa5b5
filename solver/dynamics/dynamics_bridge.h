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
#include "solver/dynamics/dynamics_memo.h"
#include "solver/linalg/row_major.h"

namespace dirtrel {

namespace bridge_detail {

struct Scratch {
  std::vector<double> z;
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
    const J* parts[3] = {x, u, w};
    const int sizes[3] = {nx, nu, nw};
    // The inputs in one list: their values into the scratch, their lanes read in place.
    thread_local std::vector<const J*> inputs;
    inputs.resize(size_t(nz));
    for (int b = 0, j = 0; b < 3; ++b) {
      for (int e = 0; e < sizes[b]; ++e, ++j) {
        s.z[j] = parts[b][e].a;
        inputs[size_t(j)] = &parts[b][e];
      }
    }
    const double *f = nullptr, *jacobian = nullptr;
    if (!PluginDerivatives(robot, s.z, 1, &f, &jacobian, nullptr)) return false;
    // xdot_i.v = sum_j J(i, j) z_j.v, as fixed-size lane updates (the matrices are too small
    // for a blocked product to pay).
    for (int i = 0; i < nx; ++i) {
      const double* row = jacobian + static_cast<size_t>(i) * nz;
      xdot[i].a = f[i];
      xdot[i].v.setZero();
      for (int j = 0; j < nz; ++j) {
        if (row[j] != 0.0) xdot[i].v += row[j] * inputs[size_t(j)]->v;
      }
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
    const J2* parts[3] = {x, u, w};
    const int sizes[3] = {nx, nu, nw};
    // The inputs in one list; b (nz x N): the outer lanes' values b_k.
    thread_local std::vector<const J2*> inputs;
    thread_local Eigen::Matrix<double, Eigen::Dynamic, N> b, hb;
    inputs.resize(size_t(nz));
    b.resize(nz, N);
    for (int p = 0, j = 0; p < 3; ++p) {
      for (int e = 0; e < sizes[p]; ++e, ++j) {
        const J2& zj = parts[p][e];
        s.z[j] = zj.a.a;
        inputs[size_t(j)] = &zj;
        for (int k = 0; k < N; ++k) b(j, k) = zj.v[k].a;
      }
    }
    const double *f = nullptr, *jacobian = nullptr, *hessian = nullptr;
    if (!PluginDerivatives(robot, s.z, 2, &f, &jacobian, &hessian)) return false;
    // Lane by lane, with fixed-size updates (the matrices are too small for blocked products
    // to pay), skipping the zeros of J and of H_i b:
    //   a.v = J d,  v[k].a = J b_k,  v[k].v = J c_k + (H_i b_k)' d.
    for (int i = 0; i < nx; ++i) {
      const double* row = jacobian + static_cast<size_t>(i) * nz;
      const double* hi = hessian + static_cast<size_t>(i) * nz * nz;  // row-major nz x nz
      hb.setZero(nz, N);                                              // column k is H_i b_k
      for (int j = 0; j < nz; ++j) {
        for (int l = 0; l < nz; ++l) {
          if (hi[j * nz + l] != 0.0) hb.row(j) += hi[j * nz + l] * b.row(l);
        }
      }
      J2& out = xdot[i];
      out.a.a = f[i];
      out.a.v.setZero();
      for (int k = 0; k < N; ++k) {
        out.v[k].a = 0.0;
        out.v[k].v.setZero();
      }
      for (int j = 0; j < nz; ++j) {
        const J2& zj = *inputs[size_t(j)];
        if (row[j] != 0.0) {
          out.a.v += row[j] * zj.a.v;
          for (int k = 0; k < N; ++k) {
            out.v[k].a += row[j] * zj.v[k].a;
            out.v[k].v += row[j] * zj.v[k].v;
          }
        }
        for (int k = 0; k < N; ++k) {
          if (hb(j, k) != 0.0) out.v[k].v += hb(j, k) * zj.a.v;
        }
      }
      if (!std::isfinite(out.a.a) || !out.a.v.allFinite()) return false;
      for (int k = 0; k < N; ++k) {
        if (!std::isfinite(out.v[k].a) || !out.v[k].v.allFinite()) return false;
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
