// The common shape of the penalty residuals: a decorator that applies an elementwise map
// r_i = phi_i(c_i) to the residuals of an inner cost function c(z) (autodiffed or analytic),
// with the chain rule on its Jacobian: dr_i/dz = phi_i'(c_i) dc_i/dz. The three maps
// (equality_penalty_residual.h, inequality_residual.h, cost_term_residual.h) read rho, mu and
// the cost scale from the shared PenaltyState, so one Ceres problem serves every outer
// iteration.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_PENALTY_DECORATOR_H_
#define DIRTREL_SOLVER_CONSTRAINTS_PENALTY_DECORATOR_H_

#include <memory>
#include <utility>
#include <vector>

#include <ceres/cost_function.h>

namespace dirtrel {

class PenaltyDecorator : public ceres::CostFunction {
 public:
  explicit PenaltyDecorator(std::shared_ptr<const ceres::CostFunction> inner)
      : inner_(std::move(inner)) {
    set_num_residuals(inner_->num_residuals());
    *mutable_parameter_block_sizes() = inner_->parameter_block_sizes();
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (!inner_->Evaluate(parameters, residuals, jacobians)) return false;
    const std::vector<int32_t>& sizes = parameter_block_sizes();
    for (int i = 0; i < num_residuals(); ++i) {
      double value, slope;
      if (!Map(i, residuals[i], &value, &slope)) return false;
      residuals[i] = value;
      if (!jacobians) continue;
      for (size_t b = 0; b < sizes.size(); ++b) {
        if (!jacobians[b]) continue;
        double* row = jacobians[b] + size_t(i) * sizes[b];
        for (int j = 0; j < sizes[b]; ++j) row[j] *= slope;
      }
    }
    return true;
  }

  const ceres::CostFunction& inner() const { return *inner_; }
  // r_i = phi_i(c) and phi_i'(c) for the inner residual c of row i: the map alone, for a
  // caller that evaluates c itself (reduced_robust_part.h).
  bool Apply(int i, double c, double* value, double* slope) const {
    return Map(i, c, value, slope);
  }

 protected:
  // r_i = phi_i(c), and phi_i'(c). Return false to reject the evaluation point.
  virtual bool Map(int i, double c, double* value, double* slope) const = 0;

 private:
  const std::shared_ptr<const ceres::CostFunction> inner_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_PENALTY_DECORATOR_H_
