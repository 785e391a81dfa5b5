// One solve, start to finish: initial guess -> transcription -> augmented-Lagrangian loop ->
// TVLQR and funnel on the result -> Solution.
//
//   Solution s = Solve(problem, robot, guess, on_iteration);
//
// `problem` must have been validated against `robot` (problem_validation.h) with the robot's
// parameters applied. Bad input surfaces as InputError; a solve that does not converge returns
// normally with converged = false and its best iterate.
#ifndef DIRTREL_SOLVER_SOLVE_H_
#define DIRTREL_SOLVER_SOLVE_H_

#include <memory>
#include <optional>
#include <string>

#include "dirtrel/robot_model.h"
#include "solver/constraints/augmented_lagrangian.h"
#include "solver/problem.h"
#include "solver/solution.h"
#include "solver/transcription/trajectory_variables.h"

namespace dirtrel {

struct SolveOptions {
  // Warm start (e.g. from --initial_guess); otherwise LinearInitialGuess.
  std::optional<TrajectoryVariables> initial_guess;
  std::string initial_guess_source;  // for messages
  bool ceres_progress = false;
};

Solution Solve(const Problem& problem, std::shared_ptr<RobotModel> robot,
               const SolveOptions& options, const OuterIterationCallback& on_iteration);

// The augmented-Lagrangian options a problem asks for.
AugmentedLagrangianOptions OuterLoopOptions(const Problem& problem);

// The NLP solver DIRTRAN runs with for `problem`: solver.nlp_solver, with kAuto resolved to
// the interior point for DIRTRAN runs and to the augmented-Lagrangian loop for DIRTREL's warm
// start (docs/design.md: interior-point, "Which NLP solver runs").
NlpSolver ResolveNlpSolver(const Problem& problem);

// Fills the TVLQR gains, the funnel (when D is given) and the costs of `s` from its nominal
// trajectory. Used by Solve, and by tools that re-evaluate a solution.
void EvaluateFeedbackAndFunnel(const Problem& problem, const RobotModel& robot,
                               const TrajectoryVariables& vars, Solution* s);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SOLVE_H_
