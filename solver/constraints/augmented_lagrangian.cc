#include "solver/constraints/augmented_lagrangian.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include <ceres/iteration_callback.h>
#include <ceres/solver.h>

#include "solver/constraints/infeasibility_detector.h"
#include "solver/constraints/parameter_snapshot.h"
#include "solver/interrupt.h"
#include "solver/optimizer/projected_levenberg_marquardt.h"

namespace dirtrel {
namespace {

class StopCallback : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return StopRequested() ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }
};

double MaxAbsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

const char* ToString(OuterLoopStatus status) {
  switch (status) {
    case OuterLoopStatus::kConverged:
      return "converged";
    case OuterLoopStatus::kMaxIterations:
      return "max_iterations";
    case OuterLoopStatus::kStalled:
      return "stalled";
    case OuterLoopStatus::kInfeasible:
      return "infeasible";
    case OuterLoopStatus::kInterrupted:
      return "interrupted";
    case OuterLoopStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

const char* ToString(OuterPhase phase) {
  switch (phase) {
    case OuterPhase::kFeasibility:
      return "feasibility";
    case OuterPhase::kOptimality:
      return "optimality";
    case OuterPhase::kBarrier:
      return "barrier";
    case OuterPhase::kInteriorPoint:
      return "interior_point";
  }
  return "unknown";
}

std::string AugmentedLagrangianResult::StatusText() const {
  if (status == OuterLoopStatus::kFailed) return "failed: " + failure;
  return ToString(status);
}

bool AtLeastAsGood(double violation_a, double objective_a, double violation_b,
                   double objective_b, double tolerance) {
  const double a = std::max(violation_a, tolerance), b = std::max(violation_b, tolerance);
  return a < b || (a == b && objective_a <= objective_b);
}

ceres::Solver::Options InnerSolverOptions(const AugmentedLagrangianOptions& options) {
  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver_options.linear_solver_type = options.linear_solver;
  solver_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  solver_options.max_num_iterations = options.max_inner_iterations;
  solver_options.num_threads = options.threads;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.minimizer_progress_to_stdout = options.ceres_progress;
  solver_options.logging_type =
      options.ceres_progress ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  return solver_options;
}

AugmentedLagrangianResult SolveAugmentedLagrangian(PenalizedProblem* pp,
                                                   const AugmentedLagrangianOptions& options,
                                                   const OuterIterationCallback& on_iteration) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  ceres::Solver::Options solver_options = InnerSolverOptions(options);
  StopCallback stop_callback;
  solver_options.callbacks.push_back(&stop_callback);

  PenaltyState& state = pp->state();
  ceres::Problem& problem = pp->problem();
  AugmentedLagrangianResult result;

  using Phase = OuterPhase;
  Phase phase = options.feasibility_phase ? Phase::kFeasibility : Phase::kOptimality;
  pp->SetPenalty(options.initial_rho);
  double rho = options.initial_rho;  // the largest block penalty
  state.cost_scale = phase == Phase::kFeasibility ? 0.0 : 1.0;
  state.inequality_mode = InequalityMode::kPenalty;
  double eta = 1.0 / std::pow(rho, 0.1);
  int feasibility_iterations = 0;
  const bool wants_barrier =
      options.inequality_method == InequalityMethod::kBarrier && pp->HasInequalities();
  constexpr double kInteriorMargin = 1e-3;  // of each constraint's barrier scale delta
  state.inequality_shift = 0.0;

  std::vector<double> previous = Snapshot(problem);
  std::vector<double> best = previous;
  double best_violation = std::numeric_limits<double>::infinity();
  double best_objective = std::numeric_limits<double>::infinity();
  bool best_is_optimality = false;

  {
    const ViolationReport v0 = pp->Violation();
    if (v0.evaluation_failed) {
      result.status = OuterLoopStatus::kFailed;
      result.failure = "could not evaluate " + v0.worst + " at the initial guess";
      result.violation = v0;
      return result;
    }
    if (phase == Phase::kOptimality && options.estimate_multipliers &&
        v0.max() <= options.feasibility_tolerance) {
      pp->EstimateEqualityMultipliers();
    }
  }

  double last_violation = std::numeric_limits<double>::infinity();
  int stalled_iterations = 0;
  InfeasibilityDetector infeasibility(options.tolerance, options.max_rho);
  ProjectedLmOptions projected_options;
  projected_options.function_tolerance = options.function_tolerance;
  projected_options.parameter_tolerance = options.parameter_tolerance;
  projected_options.projected_blocks = options.projected_blocks;
  projected_options.projected_residuals = options.projected_residuals;
  projected_options.stop_requested = [] { return StopRequested(); };

  for (int outer = 1; outer <= options.max_outer_iterations; ++outer) {
    solver_options.max_num_iterations =
        last_violation <= 10 * options.tolerance
            ? options.max_inner_iterations
            : std::min(options.max_inner_iterations, options.inexact_inner_iterations);
    int inner = 0;
    bool inner_converged = false;
    const long long failures_before = pp->failures().count();
    std::string failure;
    if (options.inner_solve) {
      const InnerSolveSummary summary = options.inner_solve(solver_options.max_num_iterations);
      inner = summary.iterations;
      if (options.ceres_progress) {
        std::printf("  inner solve: %s after %d iterations\n", summary.message.c_str(), inner);
      }
      inner_converged = summary.converged;
      failure = summary.failure;
    } else if (options.projection) {
      projected_options.max_iterations = solver_options.max_num_iterations;
      // Penalty mode: the inequalities' inactive rows carry their slopes for the LM's
      // working-set model.
      const bool working_set = state.inequality_mode == InequalityMode::kPenalty;
      projected_options.inequality_residuals =
          working_set ? pp->InequalityResidualBlocks() : std::vector<ceres::ResidualBlockId>();
      state.inactive_slopes = working_set;
      const ProjectedLmSummary summary =
          SolveProjectedLm(&problem, options.projection, projected_options);
      state.inactive_slopes = false;
      inner = summary.iterations();
      if (options.ceres_progress) {
        std::printf(
            "  projected LM: %s after %d successful / %d unsuccessful steps (%d working-set "
            "rows), F %.9e -> %.9e\n",
            summary.message.c_str(), summary.successful_steps, summary.unsuccessful_steps,
            summary.working_set_rows, summary.initial_cost, summary.final_cost);
      }
      inner_converged = summary.converged;
      if (summary.failed && inner == 0) failure = summary.message;
    } else {
      ceres::Solver::Summary summary;
      ceres::Solve(solver_options, &problem, &summary);
      inner = summary.num_successful_steps + summary.num_unsuccessful_steps;
      inner_converged = summary.termination_type == ceres::CONVERGENCE;
      if (summary.termination_type == ceres::FAILURE && inner == 0) failure = summary.message;
    }
    result.inner_iterations += inner;
    result.outer_iterations = outer;
    if (!failure.empty()) {
      result.status = OuterLoopStatus::kFailed;
      result.failure = failure;
      break;
    }

    const ViolationReport v = pp->Violation();
    const double objective = pp->Objective();
    const std::vector<double> current = Snapshot(problem);

    OuterIterationRecord record;
    record.iteration = outer;
    record.phase = ToString(phase);
    record.cost = objective;
    record.max_violation = v.max();
    record.rho = phase == Phase::kBarrier ? state.mu : rho;
    record.inner_iterations = inner;
    record.step_norm = MaxAbsDifference(current, previous);
    record.seconds = elapsed();
    record.worst = v.worst;
    record.failed_evaluations = pp->failures().count() - failures_before;
    {
      const KktResidual kkt = MeasureKktResidual(pp, v);
      if (kkt.measured) record.stationarity = kkt.stationarity;
    }
    if (record.failed_evaluations > 0) record.last_failed_evaluation = pp->failures().Last();
    result.history.push_back(record);
    if (on_iteration) on_iteration(record);
    previous = current;

    // Best iterate: optimality-phase iterates beat feasibility ones; then lower violation;
    // then (within the tolerance) lower objective.
    const bool optimality_iterate = phase != Phase::kFeasibility;
    const double vmax = v.max();
    last_violation = vmax;
    const bool better =
        !v.evaluation_failed &&
        ((optimality_iterate && !best_is_optimality) ||
         (optimality_iterate == best_is_optimality &&
          AtLeastAsGood(vmax, objective, best_violation, best_objective, options.tolerance)));
    if (better) {
      best = current;
      best_violation = vmax;
      best_objective = objective;
      best_is_optimality = optimality_iterate;
    }

    if (StopRequested()) {
      result.status = OuterLoopStatus::kInterrupted;
      break;
    }
    if (options.detect_infeasibility && phase != Phase::kBarrier) {
      infeasibility.Observe(static_cast<int>(phase), vmax, rho, inner_converged);
      if (infeasibility.Infeasible()) {
        result.status = OuterLoopStatus::kInfeasible;
        result.infeasible_rho_from = infeasibility.WindowStartRho();
        result.infeasible_rho_to = infeasibility.WindowEndRho();
        break;
      }
    }

    if (phase == Phase::kFeasibility) {
      ++feasibility_iterations;
      if (vmax <= options.feasibility_tolerance ||
          feasibility_iterations >= options.max_feasibility_iterations) {
        phase = Phase::kOptimality;
        state.cost_scale = 1.0;
        pp->SetPenalty(options.initial_rho);
        rho = options.initial_rho;
        pp->ResetMultipliers();
        if (options.estimate_multipliers) pp->EstimateEqualityMultipliers();
        eta = 1.0 / std::pow(rho, 0.1);
        continue;
      }
    } else if (phase == Phase::kOptimality && wants_barrier) {
      if (v.min_slack > 0.0) {
        // Strictly feasible: from here on the inequalities are barriers.
        phase = Phase::kBarrier;
        state.inequality_mode = InequalityMode::kBarrier;
        state.inequality_shift = 0.0;
        state.mu = options.barrier_mu;
        continue;
      }
      if (v.inequality <= options.feasibility_tolerance && state.inequality_shift == 0.0) {
        // Nearly feasible but on the boundary: push inside by a margin, then switch.
        state.inequality_shift = kInteriorMargin;
        continue;
      }
    }

    const bool barrier_done =
        wants_barrier ? (phase == Phase::kBarrier &&
                         state.mu <= options.barrier_mu_min * (1 + 1e-12))
                      : true;
    // Penalty mode: no multiplier left on an inactive inequality (barriers have none).
    const bool complementary =
        phase == Phase::kBarrier || v.complementarity <= options.tolerance;
    if (phase != Phase::kFeasibility && vmax <= options.tolerance && inner_converged &&
        barrier_done && complementary) {
      result.converged = true;
      result.status = OuterLoopStatus::kConverged;
      best = current;
      break;
    }
    if (options.stall_outer_iterations > 0 && phase != Phase::kFeasibility) {
      const bool stalled = barrier_done && (vmax <= options.tolerance || rho >= options.max_rho);
      stalled_iterations = stalled ? stalled_iterations + 1 : 0;
      if (stalled_iterations >= options.stall_outer_iterations) {
        result.status = OuterLoopStatus::kStalled;
        break;
      }
    }
    if (phase == Phase::kBarrier) {
      state.mu = std::max(options.barrier_mu_min, state.mu * options.barrier_mu_factor);
    }
    const double v_test = phase == Phase::kBarrier ? v.equality : vmax;
    if (v_test <= std::max(eta, options.tolerance)) {
      pp->UpdateMultipliers();
      eta = std::max(eta / std::pow(rho, 0.9), 0.1 * options.tolerance);
    } else if (rho < options.max_rho) {
      // Grow the penalty where the violation is above the threshold, not everywhere.
      pp->GrowPenalty(options.rho_growth,
                      options.per_block_penalty ? std::max(eta, options.tolerance) : -1.0,
                      options.max_rho);
      rho = pp->MaxPenalty();
      eta = 1.0 / std::pow(rho, 0.1);
    } else {
      pp->UpdateMultipliers();
    }
  }
  if (!result.converged) Restore(problem, best);
  result.violation = pp->Violation();
  if (result.status == OuterLoopStatus::kInfeasible &&
      result.violation.max() <= options.tolerance) {
    // The best iterate meets every constraint, so they can be met: the loop stalled instead.
    result.status = OuterLoopStatus::kStalled;
  }
  result.kkt = MeasureKktResidual(pp, result.violation);
  result.failed_evaluations = pp->failures().count();
  result.last_failed_evaluation = pp->failures().Last();
  if (result.status == OuterLoopStatus::kInfeasible) result.unmet = pp->UnmetConstraints(options.tolerance);
  result.objective = pp->Objective();
  result.seconds = elapsed();
  return result;
}

}  // namespace dirtrel
