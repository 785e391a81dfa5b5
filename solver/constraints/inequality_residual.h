// Residual of an inequality constraint g(z) >= 0, in one of two modes (PenaltyState):
//
//   penalty (PHR augmented Lagrangian):  r = sqrt(rho) max(0, lambda/rho + s delta - g)
//       1/2 r^2 is the Powell-Hestenes-Rockafellar term; lambda <- max(0, lambda - rho g).
//       s = PenaltyState::inequality_shift is 0 except to push into the interior. With
//       PenaltyState::inactive_slopes the max is left out: r = sqrt(rho) (lambda/rho + s delta
//       - g), negative where inactive, for a caller that takes the max itself.
//   barrier:                             r = sqrt(mu) sqrt(2 phi(g / delta))   (log_barrier.h)
//       rejects g <= 0, so Ceres never accepts a step that leaves the strictly feasible set.
//
// The inner cost function computes g and its Jacobian.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_INEQUALITY_RESIDUAL_H_
#define DIRTREL_SOLVER_CONSTRAINTS_INEQUALITY_RESIDUAL_H_

#include <cmath>
#include <memory>
#include <utility>

#include <ceres/jet.h>

#include "solver/constraints/constraint_block.h"
#include "solver/constraints/log_barrier.h"
#include "solver/constraints/penalty_decorator.h"
#include "solver/constraints/penalty_state.h"

namespace dirtrel {

class InequalityResidual final : public PenaltyDecorator {
 public:
  InequalityResidual(std::shared_ptr<const ceres::CostFunction> constraint,
                     std::shared_ptr<const ConstraintBlock> block,
                     std::shared_ptr<const PenaltyState> state)
      : PenaltyDecorator(std::move(constraint)), block_(std::move(block)), state_(std::move(state)) {}

 private:
  bool Map(int i, double g, double* value, double* slope) const override {
    const double delta = block_->delta[i];
    if (state_->inequality_mode == InequalityMode::kBarrier) {
      using J = ceres::Jet<double, 1>;
      J b;
      if (!LogBarrierResidual(J(g / delta, 0), &b)) return false;
      const double s = std::sqrt(state_->mu);
      *value = s * b.a;
      *slope = s * b.v[0] / delta;
      return true;
    }
    const double rho = block_->rho, s = std::sqrt(rho);
    const double shift = block_->lambda[i] / rho + state_->inequality_shift * delta;
    if (shift - g > 0.0 || state_->inactive_slopes) {
      *value = s * (shift - g);
      *slope = -s;
    } else {
      *value = 0.0;
      *slope = 0.0;
    }
    return true;
  }

  const std::shared_ptr<const ConstraintBlock> block_;
  const std::shared_ptr<const PenaltyState> state_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_INEQUALITY_RESIDUAL_H_
