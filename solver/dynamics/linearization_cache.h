// The linearisation cache of DIRTREL (docs/design.md: plugins).
//
// The Riccati, funnel and robust-constraint blocks of interval i all need
//   Z_i = [A_i B_i G_i] = d f_h / d(x, u, w)   at (x_i, u_i, 0, h)         (nx x nz)
// and, for their Jacobians, dZ_i / d(x_i, u_i, h)                          (nx*nz x ny)
// with nz = nx + nu + nw, ny = nx + nu + 1. Computing these inside every block with nested
// Jets would repeat the same second-order work in every pass of every block. Here they are
// computed once per knot and evaluation point:
//
//   - As a ceres::EvaluationCallback, PrepareForEvaluation fills every knot's entry for the
//     point Ceres is about to evaluate (values only, or values and derivatives when Jacobians
//     are requested), before any residual block runs.
//   - Lookup(i, x, u, h) returns knot i's entry if it was computed at exactly (x, u, h);
//     otherwise (a block evaluated outside Ceres' loop: a unit test, the outer loop's
//     violation check after a rejected step) it computes the entry in thread-local storage.
//     Correctness never depends on the callback; the callback only saves the work.
//
// dZ comes from nested Jets through the same IntegratorStep as the dynamics defect (chunks of
// kLanes outer x kLanes inner lanes), i.e. from the plugin's second derivatives.
//
// Thread safety: PrepareForEvaluation runs before evaluation starts (Ceres calls it from one
// thread); during evaluation the shared entries are read-only.
#ifndef DIRTREL_SOLVER_DYNAMICS_LINEARIZATION_CACHE_H_
#define DIRTREL_SOLVER_DYNAMICS_LINEARIZATION_CACHE_H_

#include <memory>
#include <vector>

#include <ceres/evaluation_callback.h>

#include <Eigen/Core>

#include "dirtrel/robot_model.h"
#include "solver/dynamics/closed_loop_derivatives.h"
#include "solver/problem.h"

namespace dirtrel {

struct KnotLinearization {
  std::vector<double> y;   // (x_i, u_i, h) it was computed at
  std::vector<double> Z;   // nx x nz, row-major: [A B G]
  std::vector<double> dZ;  // (nx * nz) x ny, row-major; empty unless has_derivatives
  bool valid = false;      // the dynamics could be evaluated
  bool has_derivatives = false;
};

class LinearizationCache : public ceres::EvaluationCallback {
 public:
  // The cache reads interval i's evaluation point from these pointers; P_next (the lifted
  // P_{i+1}, may be null) enables the closed-loop layer.
  struct KnotPointers {
    const double* x;
    const double* u;
    const double* h;
    const double* P_next = nullptr;
  };
  LinearizationCache(std::shared_ptr<const RobotModel> robot, Integrator integrator,
                     std::vector<KnotPointers> knots, int threads = 1);

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override;

  // Knot i's entry at (x, u, h). The reference is valid until the next call from this thread.
  const KnotLinearization& Lookup(int i, const double* x, const double* u, double h,
                                  bool need_derivatives) const;

  // The closed-loop layer (closed_loop_derivatives.h): K_i, Acl_i and their derivatives from
  // the linearisation and the lifted P_{i+1}, shared by the four lifted blocks of interval i.
  // Enabled by giving every KnotPointers a P_next and the LQR weight R here.
  void EnableClosedLoop(Eigen::MatrixXd R) { R_ = std::move(R); closed_loop_ = true; }
  // `R` must be the weight given to EnableClosedLoop (it is used when the entry is computed on
  // the spot: outside Ceres' evaluation loop, or with the layer disabled).
  const ClosedLoopDerivatives& LookupClosedLoop(int i, const double* x, const double* u,
                                                double h, const double* P_next,
                                                const Eigen::MatrixXd& R,
                                                bool need_derivatives) const;

  const RobotModel& robot() const { return *robot_; }
  int nx() const { return nx_; }
  int nu() const { return nu_; }
  int nw() const { return nw_; }
  int nz() const { return nx_ + nu_ + nw_; }
  int ny() const { return nx_ + nu_ + 1; }
  int num_knots() const { return int(knots_.size()); }

  // Computes one entry (values, and derivatives if asked).
  static bool Compute(const RobotModel& robot, Integrator integrator, const double* x,
                      const double* u, double h, bool derivatives, KnotLinearization* out);

  // Work counters, for benchmarks: entries computed by the callback / by Lookup misses.
  long long prepared_entries() const { return prepared_; }

 private:
  std::shared_ptr<const RobotModel> robot_;
  const Integrator integrator_;
  const int nx_, nu_, nw_;
  std::vector<KnotPointers> knots_;
  std::vector<KnotLinearization> entries_;
  std::vector<ClosedLoopDerivatives> closed_entries_;
  Eigen::MatrixXd R_;
  bool closed_loop_ = false;
  const int threads_;
  const unsigned long long id_;  // unique over the process: the thread-local memos' owner
  long long prepared_ = 0;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_DYNAMICS_LINEARIZATION_CACHE_H_
