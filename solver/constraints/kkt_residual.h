// First-order optimality of a penalised problem at its current parameter values: the KKT
// residual, scaled as IPOPT scales it.
//
//   stationarity     |P(grad L)|_inf / s_d
//   complementarity  max_j |lhat_j g_j| over the inequality rows
//   feasibility      the largest constraint violation (PenalizedProblem::Violation)
//
// grad L is the gradient of the penalised objective 1/2 |r|^2 itself. With the residuals of
// penalized_problem.h it equals grad f + J_c' lhat_c - J_g' lhat_g, the Lagrangian's gradient
// at the first-order multiplier estimates lhat_c = lambda + rho c (equalities) and
// lhat_g = max(0, lambda - rho (g - shift delta)) (PHR inequalities) or
// mu (delta / g - 1) / delta (barriers, where g < delta). P zeroes each component that points a
// variable out through an active parameter bound (x within 1e-8 (1 + |bound|) of it). The
// scale s_d = max(1, |lhat|_inf / 100) keeps large multipliers from making a tolerance
// unreachable (IPOPT's s_max = 100).
//
// Not measured (NaN) when the problem has projected constraint blocks (the lifted formulation's
// projected inner solver): their multipliers live in that solver's KKT system, not in lambda.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_KKT_RESIDUAL_H_
#define DIRTREL_SOLVER_CONSTRAINTS_KKT_RESIDUAL_H_

#include <algorithm>

#include "solver/constraints/penalized_problem.h"

namespace dirtrel {

struct KktResidual {
  double stationarity = 0.0;
  double complementarity = 0.0;
  double feasibility = 0.0;
  double multiplier_scale = 1.0;  // s_d
  bool measured = false;          // false: see above, or an evaluation failed
  double max() const { return std::max({stationarity, complementarity, feasibility}); }
};

// `violation`: problem->Violation() at the current parameter values, which the caller has.
KktResidual MeasureKktResidual(PenalizedProblem* problem, const ViolationReport& violation);
inline KktResidual MeasureKktResidual(PenalizedProblem* problem) {
  return MeasureKktResidual(problem, problem->Violation());
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_KKT_RESIDUAL_H_
