// One constraint residual block as the outer loop sees it: its multipliers, and a way to
// evaluate the raw constraint (c for an equality, g for an inequality g >= 0) at the current
// parameter values, in doubles.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_CONSTRAINT_BLOCK_H_
#define DIRTREL_SOLVER_CONSTRAINTS_CONSTRAINT_BLOCK_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ceres {
class CostFunction;
}

namespace dirtrel {

class WeightedHessian;

// A residual block as it was given, before any penalty reshapes it: its cost function (c, g or
// r_cost, with derivatives) and the parameter blocks it reads. Solvers that keep their own
// multipliers (interior_point.h) evaluate these; `hessian`, where the block has one, gives
// them its exact second derivatives (else they difference the Jacobian).
struct RawBlock {
  std::shared_ptr<const ceres::CostFunction> function;
  std::vector<double*> parameters;
  std::shared_ptr<const WeightedHessian> hessian;
};

enum class ConstraintKind { kEquality, kInequality };

struct ConstraintBlock {
  std::string label;  // what and where, e.g. "dynamics defect, interval 3"
  ConstraintKind kind = ConstraintKind::kEquality;
  int size = 0;
  std::vector<double> lambda;  // multipliers (>= 0 for inequalities)
  double rho = 10.0;           // this block's penalty weight (the outer loop grows it where
                               // the violation does not fall)
  std::vector<double> delta;   // barrier scales, one per component (inequalities)
  // Restored to c = 0 by the inner solver's projection after every step (DIRTREL's Riccati
  // and funnel defects, projected_levenberg_marquardt.h): a fixed weight rho, lambda = 0, and
  // the outer loop's penalty and multiplier updates leave it alone (PenalizedProblem keeps it
  // out of the list they act on).
  bool projected = false;
  std::function<bool(double* values)> evaluate;  // c or g, `size` values
  RawBlock raw;                                  // the same, with derivatives
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_CONSTRAINT_BLOCK_H_
