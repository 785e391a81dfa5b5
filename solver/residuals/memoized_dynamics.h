// A cost function that keeps the plugin's results for the length of each of its evaluations
// (dynamics_memo.h). A Jacobian of more columns than one pass of Jets holds runs the functor
// once per pass, at the same values: with the memo, the plugin is called once per point, not
// once per pass. Residuals, Jacobians and failures are the wrapped function's.
#ifndef DIRTREL_SOLVER_RESIDUALS_MEMOIZED_DYNAMICS_H_
#define DIRTREL_SOLVER_RESIDUALS_MEMOIZED_DYNAMICS_H_

#include <memory>
#include <utility>

#include <ceres/cost_function.h>

#include "solver/dynamics/dynamics_memo.h"

namespace dirtrel {

class MemoizedDynamicsCostFunction final : public ceres::CostFunction {
 public:
  explicit MemoizedDynamicsCostFunction(std::unique_ptr<ceres::CostFunction> inner)
      : inner_(std::move(inner)) {
    set_num_residuals(inner_->num_residuals());
    *mutable_parameter_block_sizes() = inner_->parameter_block_sizes();
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const ScopedDynamicsMemo memo;
    return inner_->Evaluate(parameters, residuals, jacobians);
  }

 private:
  std::unique_ptr<ceres::CostFunction> inner_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_MEMOIZED_DYNAMICS_H_
