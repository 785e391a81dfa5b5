// What the augmented-Lagrangian outer loop needs from an inner solver that is not Ceres' own:
// minimise the penalised objective at the problem's current parameter values, within an
// iteration budget, leaving the best accepted iterate in the parameter blocks.
#ifndef DIRTREL_SOLVER_OPTIMIZER_INNER_SOLVER_H_
#define DIRTREL_SOLVER_OPTIMIZER_INNER_SOLVER_H_

#include <functional>
#include <string>

namespace dirtrel {

struct InnerSolveSummary {
  int iterations = 0;      // accepted and rejected steps
  bool converged = false;  // a tolerance was met (not the budget)
  std::string failure;     // non-empty: the solve could not start (nothing was evaluated)
  std::string message;     // how it ended, for --ceres_progress
};

using InnerSolve = std::function<InnerSolveSummary(int max_iterations)>;

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OPTIMIZER_INNER_SOLVER_H_
