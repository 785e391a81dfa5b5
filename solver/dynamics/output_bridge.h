// The output bridge: evaluates a robot's task-space output y = h(x) (dirtrel/robot_outputs.h),
// which speaks doubles, for the scalar types of Ceres' automatic differentiation, as the
// dynamics bridge (dynamics_bridge.h) does for f:
//
//   EvaluateOutput          double          y = h(x)
//                           Jet<double, N>  value h(x0), lanes J dx              (OutputJacobian)
//   EvaluateOutputJacobian  double          y and J = dh/dx                      (OutputJacobian)
//                           Jet<double, N>  y as above, J with lanes H[., dx]    (OutputHessian)
//
// so residual functors on outputs are ordinary templated functors whose derivatives are the
// plugin's exact ones: a robust constraint through the output Jacobian (the support rule) gets
// the derivative of J from the output's second derivatives. Both return false when the plugin
// reports failure or returns a non-finite value.
//
// Thread safety: scratch buffers are thread_local; the robot must be safe to call concurrently.
#ifndef DIRTREL_SOLVER_DYNAMICS_OUTPUT_BRIDGE_H_
#define DIRTREL_SOLVER_DYNAMICS_OUTPUT_BRIDGE_H_

#include <ceres/jet.h>

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "dirtrel/robot_outputs.h"
#include "solver/linalg/row_major.h"

namespace dirtrel {

// One output of a robot, resolved by name (ResolveOutput, transcription/output_terms.h).
struct OutputFunction {
  std::shared_ptr<const RobotOutputs> outputs;  // keeps the robot (and its plugin) alive
  int index = 0;                                // into outputs->Outputs()
  int size = 0;                                 // m
  int nx = 0;                                   // the robot's state dimension
  std::string name;
};

namespace output_bridge_detail {

struct Scratch {
  std::vector<double> x, y, jacobian, hessian;
};
inline Scratch& ThreadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

inline bool AllFinite(const std::vector<double>& v) {
  for (double e : v) {
    if (!std::isfinite(e)) return false;
  }
  return true;
}

template <typename T>
struct Bridge;

template <>
struct Bridge<double> {
  static bool Value(const OutputFunction& h, const double* x, double* y) {
    if (!h.outputs->Output(h.index, x, y)) return false;
    for (int i = 0; i < h.size; ++i) {
      if (!std::isfinite(y[i])) return false;
    }
    return true;
  }
  static bool Jacobian(const OutputFunction& h, const double* x, double* y, double* jacobian) {
    if (!h.outputs->OutputJacobian(h.index, x, y, jacobian)) return false;
    for (int i = 0; i < h.size; ++i) {
      if (!std::isfinite(y[i])) return false;
    }
    for (int k = 0; k < h.size * h.nx; ++k) {
      if (!std::isfinite(jacobian[k])) return false;
    }
    return true;
  }
};

template <int N>
struct Bridge<ceres::Jet<double, N>> {
  using J = ceres::Jet<double, N>;
  using Lanes = Eigen::Matrix<double, Eigen::Dynamic, N>;

  // x's values into s.x, its lanes into a (nx x N) matrix.
  static Lanes Split(const OutputFunction& h, const J* x, Scratch* s) {
    s->x.resize(h.nx);
    Lanes lanes(h.nx, N);
    for (int j = 0; j < h.nx; ++j) {
      s->x[j] = x[j].a;
      lanes.row(j) = x[j].v.transpose();
    }
    return lanes;
  }

  static bool Value(const OutputFunction& h, const J* x, J* y) {
    Scratch& s = ThreadScratch();
    const Lanes lanes = Split(h, x, &s);
    s.y.resize(h.size);
    s.jacobian.resize(static_cast<size_t>(h.size) * h.nx);
    if (!h.outputs->OutputJacobian(h.index, s.x.data(), s.y.data(), s.jacobian.data()) ||
        !AllFinite(s.y) || !AllFinite(s.jacobian)) {
      return false;
    }
    const Eigen::Map<const RowMajorMatrix> jac(s.jacobian.data(), h.size, h.nx);
    const Lanes out = jac * lanes;
    for (int i = 0; i < h.size; ++i) {
      y[i].a = s.y[i];
      y[i].v = out.row(i).transpose();
    }
    return true;
  }

  // jacobian[i * nx + j] = d h_i / d x_j, its lanes sum_l H[i][j][l] (lanes of x_l).
  static bool Jacobian(const OutputFunction& h, const J* x, J* y, J* jacobian) {
    Scratch& s = ThreadScratch();
    const Lanes lanes = Split(h, x, &s);
    const int m = h.size, nx = h.nx;
    s.y.resize(m);
    s.jacobian.resize(static_cast<size_t>(m) * nx);
    s.hessian.resize(static_cast<size_t>(m) * nx * nx);
    if (!h.outputs->OutputHessian(h.index, s.x.data(), s.y.data(), s.jacobian.data(),
                                  s.hessian.data()) ||
        !AllFinite(s.y) || !AllFinite(s.jacobian) || !AllFinite(s.hessian)) {
      return false;
    }
    const Eigen::Map<const RowMajorMatrix> jac(s.jacobian.data(), m, nx);
    const Lanes value_lanes = jac * lanes;
    for (int i = 0; i < m; ++i) {
      y[i].a = s.y[i];
      y[i].v = value_lanes.row(i).transpose();
      const Eigen::Map<const RowMajorMatrix> hi(s.hessian.data() + static_cast<size_t>(i) * nx * nx,
                                                nx, nx);
      const Lanes d = hi * lanes;  // row j: sum_l H[i][j][l] lanes_l
      for (int j = 0; j < nx; ++j) {
        J& entry = jacobian[static_cast<size_t>(i) * nx + j];
        entry.a = jac(i, j);
        entry.v = d.row(j).transpose();
      }
    }
    return true;
  }
};

}  // namespace output_bridge_detail

// y = h(x) (h.size entries) for T = double or Jet<double, N>.
template <typename T>
bool EvaluateOutput(const OutputFunction& h, const T* x, T* y) {
  return output_bridge_detail::Bridge<T>::Value(h, x, y);
}

// y = h(x) and its Jacobian (h.size x h.nx, row-major) for T = double or Jet<double, N>.
template <typename T>
bool EvaluateOutputJacobian(const OutputFunction& h, const T* x, T* y, T* jacobian) {
  return output_bridge_detail::Bridge<T>::Jacobian(h, x, y, jacobian);
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_DYNAMICS_OUTPUT_BRIDGE_H_
