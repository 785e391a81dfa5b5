#include "solver/reduced/reduced_evaluation.h"

#include <algorithm>
#include <utility>

namespace dirtrel {

ReducedEvaluation::ReducedEvaluation(std::unique_ptr<ReducedFunnel> funnel,
                                     const TrajectoryVariables* vars)
    : funnel_(std::move(funnel)), vars_(vars) {}

std::vector<double> ReducedEvaluation::Point(const TrajectoryVariables& vars) const {
  const ReducedFunnel& f = *funnel_;
  std::vector<double> y(size_t(f.num_variables()));
  for (int i = 0; i < vars.N(); ++i) {
    std::copy_n(vars.state(i), vars.nx(), y.begin() + f.state_column(i));
  }
  for (int i = 0; i + 1 < vars.N(); ++i) {
    std::copy_n(vars.input(i), vars.nu(), y.begin() + f.input_column(i));
  }
  y[size_t(f.time_step_column())] = vars.h();
  return y;
}

void ReducedEvaluation::PrepareForEvaluation(bool evaluate_jacobians, bool) {
  if (prepare_on_callback_) Prepare(Point(*vars_), evaluate_jacobians);
}

bool ReducedEvaluation::PrepareSweeps(const std::vector<double>& y) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (y == y_ && (has_sweeps_ || !valid_)) return valid_;
  y_ = y;
  ++evaluations_;
  valid_ = funnel_->Evaluate(y.data(), true);
  has_sweeps_ = valid_;
  has_jacobian_ = false;
  return valid_;
}

Eigen::VectorXd ReducedEvaluation::Adjoint(const Eigen::VectorXd& W) const {
  return funnel_->Adjoint(W);
}

bool ReducedEvaluation::Prepare(const std::vector<double>& y, bool jacobian) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (y == y_ && (has_jacobian_ || !jacobian || !valid_)) return valid_;
  if (y != y_ || !has_sweeps_ || !jacobian) {
    y_ = y;
    ++evaluations_;
    valid_ = funnel_->Evaluate(y.data(), jacobian);
    has_sweeps_ = valid_ && jacobian;
  }
  has_jacobian_ = valid_ && jacobian;
  if (has_jacobian_) {
    ++jacobian_evaluations_;
    jacobian_ = funnel_->Jacobian();
    has_jacobian_ = jacobian_.allFinite();
    valid_ = has_jacobian_;
  }
  return valid_;
}

ReducedOutputCostFunction::ReducedOutputCostFunction(std::shared_ptr<ReducedEvaluation> evaluation,
                                                     int output)
    : evaluation_(std::move(evaluation)),
      output_(evaluation_->funnel().outputs().at(size_t(output))) {
  const ReducedFunnel& f = evaluation_->funnel();
  const TrajectoryVariables& v = f.trajectory();
  for (int i = 0; i < v.N(); ++i) mutable_parameter_block_sizes()->push_back(v.nx());
  for (int i = 0; i + 1 < v.N(); ++i) mutable_parameter_block_sizes()->push_back(v.nu());
  mutable_parameter_block_sizes()->push_back(1);
  set_num_residuals(output_.rows);
}

bool ReducedOutputCostFunction::Evaluate(double const* const* parameters, double* residuals,
                                         double** jacobians) const {
  const std::vector<int32_t>& sizes = parameter_block_sizes();
  std::vector<double> y;
  y.reserve(size_t(evaluation_->funnel().num_variables()));
  for (size_t k = 0; k < sizes.size(); ++k) {
    y.insert(y.end(), parameters[k], parameters[k] + sizes[k]);
  }
  if (!evaluation_->Prepare(y, jacobians != nullptr)) return false;
  const Eigen::VectorXd& r = evaluation_->residuals();
  std::copy_n(r.data() + output_.first_row, output_.rows, residuals);
  if (jacobians == nullptr) return true;
  const RowMajorMatrix& J = evaluation_->jacobian();
  int column = 0;
  for (size_t k = 0; k < sizes.size(); ++k) {
    if (jacobians[k] != nullptr) {
      Eigen::Map<RowMajorMatrix>(jacobians[k], output_.rows, sizes[k]) =
          J.block(output_.first_row, column, output_.rows, sizes[k]);
    }
    column += sizes[k];
  }
  return true;
}

}  // namespace dirtrel
