// The reduced robust terms as Ceres residual blocks. Every robust output of ReducedFunnel (a
// funnel cost or a robust constraint of one interval or knot) is one residual block over all
// of y's parameter blocks [x_0 .. x_{N-1}, u_0 .. u_{N-2}, h]; its Jacobian is that output's
// rows of the reduced Jacobian J = r_y + r_z Z (dense: K_i depends on the whole future, S_i
// on the whole past).
//
// ReducedEvaluation holds the one ReducedFunnel that all these blocks read. As the problem's
// EvaluationCallback it evaluates the recursions and J once per evaluation point, before any
// block runs; a block evaluated outside Ceres' loop (the outer loop's objective and violation)
// finds the point it was evaluated at, or evaluates it then. Thread safe: Prepare locks.
#ifndef DIRTREL_SOLVER_REDUCED_REDUCED_EVALUATION_H_
#define DIRTREL_SOLVER_REDUCED_REDUCED_EVALUATION_H_

#include <memory>
#include <mutex>
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/evaluation_callback.h>

#include "solver/linalg/row_major.h"
#include "solver/reduced/reduced_funnel.h"
#include "solver/transcription/trajectory_variables.h"

namespace dirtrel {

class ReducedEvaluation : public ceres::EvaluationCallback {
 public:
  // `vars` holds the problem's parameter values (Ceres writes the evaluation point there
  // before it calls PrepareForEvaluation); it must outlive this object.
  ReducedEvaluation(std::unique_ptr<ReducedFunnel> funnel, const TrajectoryVariables* vars);

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override;

  // Makes y (ReducedFunnel's column order) the current point, with J if `jacobian`. False if
  // the recursions cannot be evaluated there.
  bool Prepare(const std::vector<double>& y, bool jacobian);

  // Makes y the current point with the blocks' Jacobians, for Adjoint, but without J.
  bool PrepareSweeps(const std::vector<double>& y);
  // J' W at the current point (after a successful PrepareSweeps or Prepare(.., true)).
  Eigen::VectorXd Adjoint(const Eigen::VectorXd& W) const;
  // False: PrepareForEvaluation does nothing, and each block prepares its own point (a
  // solver that evaluates only some blocks through ceres::Problem::Evaluate).
  void set_prepare_on_callback(bool prepare) { prepare_on_callback_ = prepare; }

  // At the current point (after a successful Prepare).
  const Eigen::VectorXd& residuals() const { return funnel_->residuals(); }
  const RowMajorMatrix& jacobian() const { return jacobian_; }
  const ReducedFunnel& funnel() const { return *funnel_; }

  // y of the trajectory, in ReducedFunnel's column order.
  std::vector<double> Point(const TrajectoryVariables& vars) const;

  // Evaluation counters, for benchmarks.
  long long evaluations() const { return evaluations_; }
  long long jacobian_evaluations() const { return jacobian_evaluations_; }

 private:
  std::unique_ptr<ReducedFunnel> funnel_;
  const TrajectoryVariables* vars_;
  std::mutex mutex_;
  std::vector<double> y_;
  bool valid_ = false, has_jacobian_ = false, has_sweeps_ = false;
  bool prepare_on_callback_ = true;
  RowMajorMatrix jacobian_;
  long long evaluations_ = 0, jacobian_evaluations_ = 0;
};

// Output `output` of the evaluation's ReducedFunnel, over all of y's parameter blocks.
class ReducedOutputCostFunction final : public ceres::CostFunction {
 public:
  ReducedOutputCostFunction(std::shared_ptr<ReducedEvaluation> evaluation, int output);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const std::shared_ptr<ReducedEvaluation> evaluation_;
  const ReducedFunnel::Output output_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_REDUCED_REDUCED_EVALUATION_H_
