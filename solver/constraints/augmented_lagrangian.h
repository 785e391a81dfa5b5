// The augmented-Lagrangian outer loop around ceres::Solve (docs/design.md: constraints,
// convergence).
//
// Phases:
//   1. feasibility: costs switched off (cost_scale = 0), constraints only, until the violation
//      is below feasibility_tolerance (or the phase's iteration budget is spent);
//   2. optimality: costs on, multipliers estimated (least squares) and rho reset,
//      bound-constrained-Lagrangian updates in
//      the LANCELOT style: after each inner solve, if the violation v <= eta the multipliers
//      are updated and eta tightened (eta <- eta / rho^0.9); otherwise rho grows by rho_growth
//      and eta is reset to 1 / rho^0.1: the multipliers move only when a small violation shows
//      that they are nearly right, and rho grows only when they are not (docs/design.md:
//      constraints, on growing both at every iteration).
//   3. barrier (inequality_method = barrier, once every inequality is strictly satisfied): the
//      inequalities switch to log barriers with weight mu, shrunk by barrier_mu_factor each
//      outer iteration down to barrier_mu_min; every later iterate stays strictly feasible.
// Inner solves are inexact (inexact_inner_iterations) until the violation is near the
// tolerance. Converged: max violation <= tolerance, the inner solve converged, and (barrier) mu
// at its floor. Stalled (only with stall_outer_iterations > 0): that many outer iterations in a
// row ended unconverged either feasible (the inner solve crawls along the constraints) or at
// max_rho (the penalty can grow no more); the loop then stops with status "stalled".
// Infeasible (infeasibility_detector.h): the inner solves converge, rho grows and the violation
// does not fall; the loop stops with status "infeasible" and lists the unmet constraints. A
// non-converged run (iteration budget, stall, interrupt) restores the best iterate seen: the
// lowest violation, ties broken by the objective.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_AUGMENTED_LAGRANGIAN_H_
#define DIRTREL_SOLVER_CONSTRAINTS_AUGMENTED_LAGRANGIAN_H_

#include <functional>
#include <string>
#include <vector>

#include <ceres/solver.h>

#include "solver/constraints/kkt_residual.h"
#include "solver/constraints/penalized_problem.h"
#include "solver/optimizer/inner_solver.h"
#include "solver/problem.h"
#include "solver/solution.h"

namespace dirtrel {

// The problem file's settings (OuterLoopSettings, problem.h: tolerance, iteration limits,
// threads, rho, inequality method, barrier mu) and the outer loop's own.
struct AugmentedLagrangianOptions : OuterLoopSettings {
  // Inexact inner solves: while the violation is above 10 x tolerance, an inner solve stops
  // after this many LM iterations. The multipliers are still wrong there, so the subproblem's
  // exact minimiser is not the answer either; the multiplier and penalty updates make the
  // progress. The last solves run to max_inner_iterations.
  int inexact_inner_iterations = 150;
  bool feasibility_phase = true;
  // Estimate the equality multipliers (PenalizedProblem::EstimateEqualityMultipliers) when
  // the optimality phase starts from a (nearly) feasible point.
  bool estimate_multipliers = true;
  double feasibility_tolerance = 1e-3;
  int max_feasibility_iterations = 10;
  double barrier_mu_factor = 0.1;
  double barrier_mu_min = 1e-7;
  // > 0: stop with status "stalled" (above) after this many stalled outer iterations in a row,
  // so that the caller can switch inner solvers (InnerSolver::kAuto). 0: never.
  int stall_outer_iterations = 0;
  // Stop with status "infeasible" when the violation stops falling while rho grows
  // (infeasibility_detector.h). Off only to test the other exits on an inconsistent problem.
  bool detect_infeasibility = true;
  bool ceres_progress = false;  // Ceres' own per-iteration lines on stdout
  // Non-empty: every inner solve is SolveProjectedLm (projected_levenberg_marquardt.h) with
  // this projection, instead of ceres::Solve. It must restore the problem's projected
  // constraint blocks (PenalizedProblem::SetProjected) to c = 0 from the other variables.
  std::function<bool()> projection;
  std::vector<const double*> projected_blocks;  // the parameter blocks `projection` rewrites
  std::vector<ceres::ResidualBlockId> projected_residuals;  // PenalizedProblem::SetProjected's
  // Non-empty: every inner solve is this one, with the iteration budget (takes precedence over
  // `projection`).
  InnerSolve inner_solve;
  // The inner LM's linear solver: sparse for block-banded Jacobians; the reduced formulation's
  // dense robust rows make J'J dense.
  ceres::LinearSolverType linear_solver = ceres::SPARSE_NORMAL_CHOLESKY;
  // Inner (LM) tolerances.
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
};

// How the outer loop ended (the header comment above says when each happens).
enum class OuterLoopStatus { kConverged, kMaxIterations, kStalled, kInfeasible, kInterrupted,
                             kFailed };
// The outer loop's phases (above), and the iterations of the interior-point method that can
// take its place (optimizer/interior_point.h).
enum class OuterPhase { kFeasibility, kOptimality, kBarrier, kInteriorPoint };
// The names solution.json and the progress lines use: "converged", "max_iterations",
// "stalled", "infeasible", "interrupted", "failed"; "feasibility", "optimality", "barrier",
// "interior_point".
const char* ToString(OuterLoopStatus status);
const char* ToString(OuterPhase phase);

struct AugmentedLagrangianResult {
  bool converged = false;
  OuterLoopStatus status = OuterLoopStatus::kMaxIterations;
  std::string failure;  // kFailed: why
  // ToString(status), or "failed: <failure>".
  std::string StatusText() const;
  int outer_iterations = 0;
  int inner_iterations = 0;
  double seconds = 0.0;
  double objective = 0.0;
  ViolationReport violation;
  std::vector<OuterIterationRecord> history;
  // Status "infeasible" (infeasibility_detector.h): the constraints not met at the best
  // iterate, largest violation first, and the penalty range over which the violation did not
  // fall.
  std::vector<UnmetConstraint> unmet;
  // Failed residual evaluations of the whole run and the last one (evaluation_failures.h).
  long long failed_evaluations = 0;
  std::string last_failed_evaluation;
  double infeasible_rho_from = 0.0, infeasible_rho_to = 0.0;
  KktResidual kkt;  // at the returned point
};

// The outer loop's order of iterates: the lower violation, where every violation at or below
// `tolerance` counts as equal, then the lower objective. True if (violation_a, objective_a) is
// at least as good as (violation_b, objective_b); false if objective_a is NaN.
bool AtLeastAsGood(double violation_a, double objective_a, double violation_b,
                   double objective_b, double tolerance);

// The ceres::Solver options of an inner solve (LM, SPARSE_NORMAL_CHOLESKY on SuiteSparse).
ceres::Solver::Options InnerSolverOptions(const AugmentedLagrangianOptions& options);

using OuterIterationCallback = std::function<void(const OuterIterationRecord&)>;

AugmentedLagrangianResult SolveAugmentedLagrangian(PenalizedProblem* problem,
                                                   const AugmentedLagrangianOptions& options,
                                                   const OuterIterationCallback& on_iteration);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_AUGMENTED_LAGRANGIAN_H_
