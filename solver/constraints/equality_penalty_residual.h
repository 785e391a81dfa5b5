// Augmented-Lagrangian residual of an equality constraint c(z) = 0 (docs/design.md: constraints):
//
//   r = sqrt(rho) c + lambda / sqrt(rho)
//
// so 1/2 |r|^2 = lambda' c + rho/2 |c|^2 + const, the augmented-Lagrangian term. The inner
// cost function computes c and its Jacobian; rho and lambda come from the block.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_EQUALITY_PENALTY_RESIDUAL_H_
#define DIRTREL_SOLVER_CONSTRAINTS_EQUALITY_PENALTY_RESIDUAL_H_

#include <cmath>
#include <memory>
#include <utility>

#include "solver/constraints/constraint_block.h"
#include "solver/constraints/penalty_decorator.h"

namespace dirtrel {

class EqualityPenaltyResidual final : public PenaltyDecorator {
 public:
  EqualityPenaltyResidual(std::shared_ptr<const ceres::CostFunction> constraint,
                          std::shared_ptr<const ConstraintBlock> block)
      : PenaltyDecorator(std::move(constraint)), block_(std::move(block)) {}

 private:
  bool Map(int i, double c, double* value, double* slope) const override {
    const double s = std::sqrt(block_->rho);
    *value = s * c + block_->lambda[i] / s;
    *slope = s;
    return true;
  }

  const std::shared_ptr<const ConstraintBlock> block_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_EQUALITY_PENALTY_RESIDUAL_H_
