#include "solver/solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "solver/dynamics/linearization.h"
#include "solver/error.h"
#include "solver/interrupt.h"
#include "solver/lqr/robust_cost.h"
#include "solver/lqr/tvlqr.h"
#include "solver/optimizer/interior_point.h"
#include "solver/optimizer/structured_quasi_newton.h"
#include "solver/problem_names.h"
#include "solver/reduced/formulation_choice.h"
#include "solver/reduced/reduced_robust_part.h"
#include "solver/reduced/reduced_transcription.h"
#include "solver/stall_derivative_check.h"
#include "solver/transcription/dirtrel_transcription.h"
#include "solver/transcription/initial_guess.h"
#include "solver/transcription/transcription.h"

namespace dirtrel {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// `rec` of a run that continues earlier ones, which took `outer_before` iterations and
// `seconds_before`: numbered and timed on from them, its phase prefixed by `tag`.
OuterIterationRecord Continued(OuterIterationRecord rec, int outer_before, double seconds_before,
                               const std::string& tag = "") {
  rec.phase = tag + rec.phase;
  rec.iteration += outer_before;
  rec.seconds += seconds_before;
  return rec;
}

// DIRTRAN on `vars` (in place), with the problem's NLP solver; `stages` gets the NLP solver
// of each run in order. The interior-point method's iterations are bounded by
// max_inner_iterations. When it ends without converging (and was not interrupted), the
// augmented-Lagrangian loop goes on from its last iterate, with multipliers from zero: that
// loop's feasibility phase and infeasibility test (infeasibility_detector.h) then decide, and
// its iterations and time add to the interior point's.
AugmentedLagrangianResult RunDirtran(const Problem& problem, std::shared_ptr<RobotModel> robot,
                                     TrajectoryVariables* vars,
                                     const AugmentedLagrangianOptions& al,
                                     const OuterIterationCallback& on_iteration,
                                     std::vector<std::string>* stages) {
  PenalizedProblem penalized;
  AddDirtranTerms(problem, robot, vars, &penalized);
  if (ResolveNlpSolver(problem) == NlpSolver::kAugmentedLagrangian) {
    stages->push_back(ToString(NlpSolver::kAugmentedLagrangian));
    return SolveAugmentedLagrangian(&penalized, al, on_iteration);
  }
  InteriorPointOptions ip;
  ip.tolerance = al.tolerance;
  ip.max_iterations = al.max_inner_iterations;
  // The last iterate, not the best: out of iterations it is the nearest to an optimum, where
  // the best one is often an early feasible iterate far from it; the augmented-Lagrangian
  // loop keeps its own best.
  ip.leave_best_iterate = false;
  stages->push_back(ToString(NlpSolver::kInteriorPoint));
  const AugmentedLagrangianResult first = SolveInteriorPoint(&penalized, ip, on_iteration);
  if (first.converged || first.status == OuterLoopStatus::kInterrupted) return first;
  stages->push_back(ToString(NlpSolver::kAugmentedLagrangian));
  penalized.ResetMultipliers();
  AugmentedLagrangianResult r =
      SolveAugmentedLagrangian(&penalized, al, [&](const OuterIterationRecord& rec) {
        if (on_iteration) on_iteration(Continued(rec, first.outer_iterations, first.seconds));
      });
  std::vector<OuterIterationRecord> history = first.history;
  for (const OuterIterationRecord& rec : r.history) {
    history.push_back(Continued(rec, first.outer_iterations, first.seconds));
  }
  r.history = std::move(history);
  r.outer_iterations += first.outer_iterations;
  r.inner_iterations += first.inner_iterations;
  r.seconds += first.seconds;  // failed_evaluations: the problem's count covers both runs
  return r;
}

struct DirtrelRun {
  AugmentedLagrangianResult result;
  FunnelVariables funnel;
  double nominal = 0.0, robust = 0.0;
  std::vector<std::string> stages;  // the inner solver of each augmented-Lagrangian run
  Formulation formulation = Formulation::kLifted;
};

// DIRTREL in the reduced formulation (reduced/reduced_transcription.h) on `vars` (in place):
// one augmented-Lagrangian run. The inner solver is SolveProjectedLm without dependent
// variables, i.e. Levenberg-Marquardt with the piecewise model of the penalised inequalities,
// unless the problem asks for `ceres` (Ceres' LM, whose model cannot see inequality rows that
// a step activates) or `quasi_newton` (SolveStructuredQuasiNewton: Gauss-Newton on DIRTRAN's
// blocks, damped BFGS on the robust part). `funnel` holds P and S by the recursions at the
// result.
DirtrelRun RunReducedDirtrel(const Problem& problem, std::shared_ptr<RobotModel> robot,
                             TrajectoryVariables* vars, AugmentedLagrangianOptions al,
                             const OuterIterationCallback& on_iteration) {
  std::unique_ptr<ReducedDirtrelProblem> d = MakeReducedDirtrelProblem(problem, robot, vars);
  // The start is feasible for the dynamics (DIRTRAN or the guess); P and S need no start.
  al.feasibility_phase = false;
  al.initial_rho = problem.solver.dirtrel_initial_rho;
  // The robust rows are dense in y, and so is J'J.
  al.linear_solver = ceres::DENSE_NORMAL_CHOLESKY;
  const InnerSolver requested = problem.solver.dirtrel_inner_solver;
  const InnerSolver inner =
      requested == InnerSolver::kCeres || requested == InnerSolver::kQuasiNewton
          ? requested
          : InnerSolver::kProjected;
  if (inner == InnerSolver::kProjected) al.projection = [] { return true; };
  ReducedRobustPart robust(d.get(), vars);
  if (inner == InnerSolver::kQuasiNewton) {
    // Only the sparse DIRTRAN blocks go through Ceres' evaluation; the robust part is
    // evaluated by its own sweeps.
    d->evaluation->set_prepare_on_callback(false);
    StructuredQuasiNewtonOptions qn;
    qn.function_tolerance = al.function_tolerance;
    qn.parameter_tolerance = al.parameter_tolerance;
    qn.gradient_tolerance = al.gradient_tolerance;
    qn.parameter_blocks = d->parameter_blocks;
    qn.stop_requested = [] { return StopRequested(); };
    const std::set<ceres::ResidualBlockId> robust_blocks(d->output_blocks.begin(),
                                                         d->output_blocks.end());
    std::vector<ceres::ResidualBlockId> all;
    d->penalized->problem().GetResidualBlocks(&all);
    for (ceres::ResidualBlockId id : all) {
      if (robust_blocks.count(id) == 0) qn.sparse_residuals.push_back(id);
    }
    al.inner_solve = [&d, &robust, qn](int max_iterations) mutable {
      qn.max_iterations = max_iterations;
      const StructuredQuasiNewtonSummary s =
          SolveStructuredQuasiNewton(&d->penalized->problem(), &robust, qn);
      InnerSolveSummary out;
      out.iterations = s.iterations();
      out.converged = s.converged;
      if (s.failed && s.iterations() == 0) out.failure = s.message;
      out.message = s.message + " (" + std::to_string(s.successful_steps) + " accepted, " +
                    std::to_string(s.damped_updates) + " damped and " +
                    std::to_string(s.skipped_updates) + " skipped BFGS updates)";
      return out;
    };
  }
  DirtrelRun run;
  run.result = SolveAugmentedLagrangian(d->penalized.get(), al, on_iteration);
  run.nominal = d->penalized->Objective("nominal");
  run.robust = d->penalized->Objective("robust");
  try {
    run.funnel = InitialFunnel(problem, *robot, *vars);
  } catch (const InputError&) {
    run.funnel = FunnelVariables();  // no funnel at a trajectory whose dynamics fail
  }
  run.stages = {ToString(inner)};
  run.formulation = Formulation::kReduced;
  return run;
}

// One DIRTREL augmented-Lagrangian run with `inner` (kCeres or kProjected) on `vars` (in
// place), lifted P and S initialised by the exact recursions.
DirtrelRun RunDirtrelWith(InnerSolver inner, const Problem& problem,
                          std::shared_ptr<RobotModel> robot, TrajectoryVariables* vars,
                          AugmentedLagrangianOptions al,
                          const OuterIterationCallback& on_iteration) {
  std::unique_ptr<DirtrelProblem> d = MakeDirtrelProblem(problem, robot, vars);
  // The start is feasible for every defect (nominal from DIRTRAN or the guess, P and S by the
  // exact recursions): no feasibility phase.
  al.feasibility_phase = false;
  al.initial_rho = problem.solver.dirtrel_initial_rho;
  if (inner == InnerSolver::kProjected) {
    // P and S become functions of the nominal trajectory: after every LM step the exact
    // recursions rewrite them, and their defects are the step's linear constraints
    // (projected_levenberg_marquardt.h) instead of penalties.
    al.projected_residuals = d->penalized->SetProjected(d->lifted_defects);
    al.projection = [&problem, &robot, vars, &d] {
      return ProjectLiftedVariables(problem, *robot, *vars, &d->funnel);
    };
    for (int i = 0; i < vars->N(); ++i) {
      al.projected_blocks.push_back(d->funnel.P(i));
      al.projected_blocks.push_back(d->funnel.S(i));
    }
  }
  DirtrelRun run;
  if (inner == InnerSolver::kInteriorPoint) {
    // The lifted NLP as it stands: every defect an equality, every robust bound an
    // inequality, the Riccati and funnel defects' curvature in the Newton matrix.
    InteriorPointOptions ip;
    ip.tolerance = al.tolerance;
    ip.max_iterations = al.max_inner_iterations;
    // The monotone barrier: started at DIRTRAN's optimum, it stays in that optimum's basin,
    // which the adaptive barrier, free to raise mu, can leave for a poorer local optimum.
    ip.adaptive_barrier = false;
    run.result = SolveInteriorPoint(d->penalized.get(), ip, on_iteration);
  } else {
    run.result = SolveAugmentedLagrangian(d->penalized.get(), al, on_iteration);
  }
  run.nominal = d->penalized->Objective("nominal");
  run.robust = d->penalized->Objective("robust");
  run.funnel = d->funnel;
  run.stages = {ToString(inner)};
  return run;
}

// Whether run a ends at least as well as run b: converged first, then the outer loop's order
// of iterates (AtLeastAsGood); a tie goes to a, the later run.
bool EndsAtLeastAsWell(const DirtrelRun& a, const DirtrelRun& b, double tolerance) {
  if (a.result.converged != b.result.converged) return a.result.converged;
  return AtLeastAsGood(a.result.violation.max(), a.nominal + a.robust, b.result.violation.max(),
                       b.nominal + b.robust, tolerance);
}

// DIRTREL with the problem's inner solver. kAuto: `ceres` first; when a run stalls
// (AugmentedLagrangianOptions::stall_outer_iterations), a fresh run with the other inner
// solver continues from its best iterate, at most kAutoInnerSolverStages runs, each with the
// whole outer-iteration budget. The counts and the history add up over the runs; the run
// that ends best gives the result.
DirtrelRun RunLiftedDirtrel(const Problem& problem, std::shared_ptr<RobotModel> robot,
                             TrajectoryVariables* vars, AugmentedLagrangianOptions al,
                             const OuterIterationCallback& on_iteration) {
  if (problem.solver.dirtrel_inner_solver != InnerSolver::kAuto) {
    return RunDirtrelWith(problem.solver.dirtrel_inner_solver, problem, robot, vars, al,
                          on_iteration);
  }
  DirtrelRun best;
  TrajectoryVariables best_vars = *vars;
  // Over all runs: the records count on from the earlier runs' iterations and time.
  std::vector<OuterIterationRecord> history;
  std::vector<std::string> stages;
  int outer = 0, inner_iterations = 0;
  double seconds = 0.0;
  InnerSolver inner = InnerSolver::kCeres;
  for (int stage = 1; stage <= kAutoInnerSolverStages; ++stage) {
    al.stall_outer_iterations = stage < kAutoInnerSolverStages ? kAutoStallOuterIterations : 0;
    const std::string tag = std::string(ToString(inner)) + ":";
    auto continued = [&, outer_before = outer, seconds_before = seconds](
                         const OuterIterationRecord& rec) {
      return Continued(rec, outer_before, seconds_before, tag);
    };
    auto tagged = [&](const OuterIterationRecord& rec) {
      if (on_iteration) on_iteration(continued(rec));
    };
    DirtrelRun run = RunDirtrelWith(inner, problem, robot, vars, al, tagged);
    for (const OuterIterationRecord& rec : run.result.history) history.push_back(continued(rec));
    outer += run.result.outer_iterations;
    inner_iterations += run.result.inner_iterations;
    seconds += run.result.seconds;
    stages.push_back(ToString(inner));
    const bool stalled = run.result.status == OuterLoopStatus::kStalled;
    if (stage == 1 || EndsAtLeastAsWell(run, best, al.tolerance)) {
      best = std::move(run);
      best_vars = *vars;
    }
    if (!stalled) break;
    inner = inner == InnerSolver::kCeres ? InnerSolver::kProjected : InnerSolver::kCeres;
  }
  *vars = best_vars;
  best.result.history = std::move(history);
  best.result.outer_iterations = outer;
  best.result.inner_iterations = inner_iterations;
  best.result.seconds = seconds;
  best.stages = std::move(stages);
  return best;
}

// DIRTREL in the problem's formulation (auto: ChooseFormulation).
DirtrelRun RunDirtrel(const Problem& problem, std::shared_ptr<RobotModel> robot,
                      TrajectoryVariables* vars, const AugmentedLagrangianOptions& al,
                      const OuterIterationCallback& on_iteration) {
  const InnerSolver inner = problem.solver.dirtrel_inner_solver;
  Formulation formulation = problem.solver.formulation;
  if (formulation == Formulation::kAuto) {
    formulation = inner == InnerSolver::kQuasiNewton     ? Formulation::kReduced
                  : inner == InnerSolver::kInteriorPoint ? Formulation::kLifted
                                                         : ChooseFormulation(problem, *robot);
  }
  if (formulation == Formulation::kReduced) {
    return RunReducedDirtrel(problem, robot, vars, al, on_iteration);
  }
  return RunLiftedDirtrel(problem, robot, vars, al, on_iteration);
}

}  // namespace

NlpSolver ResolveNlpSolver(const Problem& problem) {
  if (problem.solver.nlp_solver != NlpSolver::kAuto) return problem.solver.nlp_solver;
  return problem.method == Method::kDirtrel ? NlpSolver::kAugmentedLagrangian
                                            : NlpSolver::kInteriorPoint;
}

AugmentedLagrangianOptions OuterLoopOptions(const Problem& problem) {
  AugmentedLagrangianOptions o;
  static_cast<OuterLoopSettings&>(o) = problem.solver;  // the file's settings, every one
  return o;
}

void EvaluateFeedbackAndFunnel(const Problem& problem, const RobotModel& robot,
                               const TrajectoryVariables& vars, Solution* s) {
  const auto lin = LinearizeTrajectory(problem.integrator, robot, vars.StateMatrix(),
                                       vars.InputMatrix(), vars.h());
  const TvlqrResult lqr = SolveTvlqr(lin, problem.lqr.Q, problem.lqr.R, problem.lqr.QN);
  s->K = lqr.K;
  s->P = lqr.P;
  if (problem.robust.defined) {
    const RobustCostResult r = RobustCostAlgorithm1(lin, lqr.K, problem.robust.D,
                                                    problem.robust.E1, problem.robust.Ql,
                                                    problem.robust.Rl, problem.robust.QNl);
    s->E = r.E;
    s->cost_robust_algorithm1 = r.cost;
    s->cost_robust = r.cost;
  }
}

namespace {

// DIRTREL's inner solvers that run in one formulation only (quasi_newton: reduced;
// interior_point: lifted), asked for with the other: an input error that says what to set.
void CheckInnerSolverFitsFormulation(const Problem& problem) {
  if (problem.method != Method::kDirtrel) return;
  const InnerSolver inner = problem.solver.dirtrel_inner_solver;
  if (inner != InnerSolver::kQuasiNewton && inner != InnerSolver::kInteriorPoint) return;
  const Formulation needed =
      inner == InnerSolver::kQuasiNewton ? Formulation::kReduced : Formulation::kLifted;
  if (problem.solver.formulation == needed || problem.solver.formulation == Formulation::kAuto) {
    return;
  }
  throw InputError(problem.source + ": solver.dirtrel_inner_solver (--inner_solver) " +
                   ToString(inner) + " needs the " + ToString(needed) +
                   " formulation: set solver.formulation (--formulation) to " + ToString(needed) +
                   " or auto, or choose another inner solver");
}

}  // namespace

Solution Solve(const Problem& problem, std::shared_ptr<RobotModel> robot,
               const SolveOptions& options, const OuterIterationCallback& on_iteration) {
  const auto start = std::chrono::steady_clock::now();
  CheckInnerSolverFitsFormulation(problem);
  TrajectoryVariables vars = options.initial_guess ? *options.initial_guess
                                                   : LinearInitialGuess(problem, *robot);
  CheckDynamicsFinite(problem, *robot, vars,
                      options.initial_guess ? "the initial guess " + options.initial_guess_source
                                            : std::string("the initial guess"));
  AugmentedLagrangianOptions al = OuterLoopOptions(problem);
  al.ceres_progress = options.ceres_progress;

  Solution s;
  AugmentedLagrangianResult r;
  const bool dirtrel = problem.method == Method::kDirtrel;
  DirtrelRun robust_run;
  if (!dirtrel) {
    r = RunDirtran(problem, robot, &vars, al, on_iteration, &s.nlp_solver_stages);
    s.cost_nominal = r.objective;
    s.cost_total = r.objective;
  } else {
    if (!options.initial_guess) {
      // Warm start: DIRTRAN in the same run (docs/design.md: lifting).
      const auto warm_start = std::chrono::steady_clock::now();
      auto tagged = [&](const OuterIterationRecord& rec) {
        OuterIterationRecord copy = rec;
        copy.phase = "dirtran:" + copy.phase;
        if (on_iteration) on_iteration(copy);
      };
      const AugmentedLagrangianResult w =
          RunDirtran(problem, robot, &vars, al, tagged, &s.nlp_solver_stages);
      s.warm_start_outer_iterations = w.outer_iterations;
      s.warm_start_inner_iterations = w.inner_iterations;
      s.warm_start_seconds = Seconds(warm_start);
      s.warm_start_converged = w.converged;
      for (auto rec : w.history) {
        rec.phase = "dirtran:" + rec.phase;
        s.history.push_back(rec);
      }
    }
    const auto dirtrel_start = std::chrono::steady_clock::now();
    robust_run = RunDirtrel(problem, robot, &vars, al, on_iteration);
    r = robust_run.result;
    s.dirtrel_seconds = Seconds(dirtrel_start);
    s.cost_nominal = robust_run.nominal;
    s.cost_total = robust_run.nominal + robust_run.robust;
  }

  s.robot = robot->Name();
  s.method = ToString(problem.method);
  s.nlp_solver = ToString(ResolveNlpSolver(problem));
  s.integrator = ToString(problem.integrator);
  s.N = vars.N();
  s.nx = vars.nx();
  s.nu = vars.nu();
  s.nw = robot->NumDisturbances();
  s.h = vars.h();
  for (int i = 0; i < s.N; ++i) s.t.push_back(i * s.h);
  s.x = vars.StateMatrix();
  s.u = vars.InputMatrix();
  s.max_defect = MaxDynamicsDefect(problem, *robot, vars);
  s.max_violation = r.violation.max();
  if (r.kkt.measured) {
    s.kkt_stationarity = r.kkt.stationarity;
    s.kkt_complementarity = r.kkt.complementarity;
  }
  s.converged = r.converged;
  s.status = r.StatusText();
  s.outer_iterations = r.outer_iterations;
  s.inner_iterations = r.inner_iterations;
  s.history.insert(s.history.end(), r.history.begin(), r.history.end());
  for (const UnmetConstraint& c : r.unmet) s.unmet_constraints.emplace_back(c.label, c.violation);
  for (const OuterIterationRecord& rec : s.history) {  // DIRTREL: its warm start's too
    s.failed_evaluations += rec.failed_evaluations;
    if (rec.failed_evaluations > 0) s.last_failed_evaluation = rec.last_failed_evaluation;
  }
  for (const auto& p : robot->Parameters()) s.parameters.push_back({p.name, p.value});
  s.state_names = robot->StateNames();
  s.input_names = robot->InputNames();
  s.disturbance_names = robot->DisturbanceNames();
  s.Q = problem.lqr.Q;
  s.R = problem.lqr.R;
  s.QN = problem.lqr.QN;
  if (problem.robust.defined) {
    s.D = problem.robust.D;
    s.E1 = problem.robust.E1;
    s.Ql = problem.robust.Ql;
    s.Rl = problem.robust.Rl;
    s.QNl = problem.robust.QNl;
    s.robust_rule = ToString(problem.robust.rule);
  }
  if (dirtrel) {
    s.inner_solver = ToString(problem.solver.dirtrel_inner_solver);
    s.inner_solver_stages = robust_run.stages;
    s.formulation = ToString(robust_run.formulation);
    s.formulation_requested = ToString(problem.solver.formulation);
  }
  if (std::isfinite(s.max_defect)) {
    EvaluateFeedbackAndFunnel(problem, *robot, vars, &s);
    if (dirtrel && robust_run.funnel.N() == vars.N()) {
      // K, P, E and l_W from the lifted variables (reduced: by the recursions); Algorithm 1
      // (above) stays as the check.
      const LiftedFunnel lifted = EvaluateLiftedFunnel(problem, *robot, vars, robust_run.funnel);
      s.K = lifted.K;
      s.P = lifted.P;
      s.E = lifted.E;
      s.cost_robust = lifted.robust_cost;
    }
  }
  // A cost that is not a number (overflowing weights, a funnel that grows without bound) is no
  // answer, converged or not; more iterations would not help. A stop that was asked for, a
  // verdict of infeasibility and a failure of the outer loop keep their own status.
  const bool finite_cost = std::isfinite(s.cost_total) &&
                           (!problem.robust.defined || std::isfinite(s.cost_robust));
  const bool ran_out_or_converged = s.converged || r.status == OuterLoopStatus::kMaxIterations ||
                                    r.status == OuterLoopStatus::kStalled;
  if (ran_out_or_converged && !finite_cost) {
    s.converged = false;
    s.status = "failed: non-finite cost";
  }
  // A wrong plugin derivative looks like a stall (stall_derivative_check.h): check them there,
  // and where the inner solver failed without a step.
  const bool stalled =
      r.status == OuterLoopStatus::kMaxIterations || r.status == OuterLoopStatus::kStalled ||
      r.status == OuterLoopStatus::kInfeasible || r.status == OuterLoopStatus::kFailed;
  if (stalled) s.derivative_check = CheckDerivativesAtKnots(*robot, s.x, s.u);
  s.solve_seconds = Seconds(start);
  return s;
}

}  // namespace dirtrel
