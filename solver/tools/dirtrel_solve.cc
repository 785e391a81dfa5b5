// dirtrel_solve: solves a trajectory-optimisation problem file with DIRTRAN or DIRTREL.
//
//   dirtrel_solve --problem=data/problems/pendulum.yaml --out=out/pendulum
//
// Writes DIR/solution.json, DIR/trajectory.csv and DIR/trajectory.png. Exit codes: 0 converged,
// 2 bad input (the message says what to fix), 3 not converged (the best iterate is still
// written, with "converged": false), 4 locally infeasible (written too; the unmet constraints
// are listed).
#include <gflags/gflags.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "common/join.h"
#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/input_limits.h"
#include "solver/interrupt.h"
#include "solver/io/atomic_file.h"
#include "solver/io/output_directory.h"
#include "solver/io/plot.h"
#include "solver/io/problem_file.h"
#include "solver/io/solution_check.h"
#include "solver/io/solution_json.h"
#include "solver/io/trajectory_csv.h"
#include "solver/output_report.h"
#include "solver/prepare_problem.h"
#include "solver/problem_names.h"
#include "solver/solve.h"
#include "solver/tools/tool_main.h"
#include "solver/transcription/initial_guess.h"

DEFINE_string(problem, "", "Problem file (YAML), e.g. data/problems/pendulum.yaml. Required.");
DEFINE_string(method, "", "dirtran or dirtrel (default: the problem file's, else dirtran).");
DEFINE_string(integrator, "", "euler, midpoint or rk4 (default: the problem file's).");
DEFINE_int32(knots, 0, "Number of knots N (default: the problem file's).");
DEFINE_string(out, "", "Output directory (default: out/<problem file name>).");
DEFINE_string(plugin_dir, "",
              "Robot plugin directories, colon-separated, searched before $DIRTREL_ROBOT_PATH "
              "and the default directory next to this program (../lib/dirtrel/robots).");
DEFINE_string(robot_path, "", "Load the robot from this plugin file instead of by name.");
DEFINE_int32(threads, 0, "Threads for Ceres' residual evaluation (default: problem file's, 2).");
DEFINE_int32(max_iterations, 0, "Maximum outer (augmented-Lagrangian) iterations.");
DEFINE_int32(max_inner_iterations, 0, "Maximum Levenberg-Marquardt iterations per inner solve.");
DEFINE_double(tolerance, 0.0, "Constraint tolerance at convergence (default: 1e-6).");
DEFINE_string(initial_guess, "", "Warm start from this solution.json (resampled if N differs).");
DEFINE_string(inner_solver, "",
              "DIRTREL's inner solver: ceres (Ceres' LM, the Riccati and funnel defects "
              "penalised) or projected (P and S restored by the exact recursions after every "
              "LM step, those defects held exactly) or auto (ceres, switching to the other one "
              "whenever the outer loop stalls; at most 3 runs) or quasi_newton (the reduced "
              "formulation only: Gauss-Newton on DIRTRAN's terms, damped BFGS on the robust "
              "terms) or interior_point (the lifted formulation only: the interior-point "
              "method on the lifted NLP instead of the augmented-Lagrangian loop). Default: "
              "the problem file's solver.dirtrel_inner_solver, else auto.");
DEFINE_string(formulation, "",
              "DIRTREL's formulation: reduced (DIRTRAN's variables; P, K and S from the "
              "recursions, their Jacobians composed by tangent and adjoint sweeps), lifted (P "
              "and S as decision variables with defect constraints; --inner_solver applies) or "
              "auto (picks one by the problem's size). Default: the problem file's "
              "solver.formulation, else auto.");
DEFINE_string(nlp_solver, "",
              "DIRTRAN's NLP solver (DIRTRAN runs and DIRTREL's warm start): "
              "interior_point (primal-dual, with the exact Hessian of the Lagrangian; when it "
              "does not converge, the augmented-Lagrangian loop goes on from its last iterate), "
              "augmented_lagrangian (the outer loop around a least-squares inner solver) or "
              "auto (interior_point for DIRTRAN runs, augmented_lagrangian for DIRTREL's warm "
              "start). Default: the problem file's solver.nlp_solver, else auto.");
DEFINE_string(lifted_jacobians, "",
              "DIRTREL's lifted blocks: analytic (default; hand-derived matrix algebra on the "
              "Jet-derived linearisation) or autodiff (DynamicAutoDiffCostFunction throughout).");
DEFINE_string(robust_rule, "",
              "DIRTREL's robust constraints: paper (the sigma points +- columns of E^1/2) or "
              "support (the exact support function; first order for obstacles). Default: the "
              "problem file's robust.rule, else paper.");
DEFINE_bool(verbose, false, "Also print Ceres' own per-iteration lines.");
DEFINE_bool(plot, true, "Write trajectory.png (needs gnuplot).");
DEFINE_bool(list_robots, false,
            "List every robot plugin on the search path (--robot_path, --plugin_dir, "
            "$DIRTREL_ROBOT_PATH, ../lib/dirtrel/robots): name, dimensions, names, parameters "
            "and file; then exit.");

namespace {

// The command line, read from the flags once, in main(); a flag that was not given is empty.
struct CommandLine {
  std::string problem, method, integrator, out, plugin_dir, robot_path, initial_guess;
  std::string inner_solver, formulation, nlp_solver, lifted_jacobians, robust_rule;
  std::optional<int> knots, threads, max_iterations, max_inner_iterations;
  std::optional<double> tolerance;
  std::string tolerance_text;  // --tolerance as written, for its message
  bool verbose = false, plot = true, list_robots = false;
};

constexpr int kExitConverged = 0;
using dirtrel::kExitBadInput;
constexpr int kExitNotConverged = 3;
constexpr int kExitInfeasible = 4;

std::string Stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

// The flags that override the problem file, applied to it; throws InputError on a bad value.
void ApplyFlags(const CommandLine& c, dirtrel::Problem* p) {
  using dirtrel::InputError;
  if (!c.method.empty() && !dirtrel::ParseMethod(c.method, &p->method)) {
    throw InputError("--method=" + c.method + ": use one of " +
                     dirtrel::Join(dirtrel::MethodNames()));
  }
  if (!c.integrator.empty() && !dirtrel::ParseIntegrator(c.integrator, &p->integrator)) {
    throw InputError("--integrator=" + c.integrator + ": use one of " +
                     dirtrel::Join(dirtrel::IntegratorNames()));
  }
  if (c.knots) {
    if (*c.knots < 2 || *c.knots > dirtrel::kMaxKnots) {
      throw InputError("--knots=" + std::to_string(*c.knots) +
                       ": give a number of knots from 2 to " + std::to_string(dirtrel::kMaxKnots));
    }
    p->knots = *c.knots;
  }
  if (!c.robust_rule.empty() && !dirtrel::ParseRobustRule(c.robust_rule, &p->robust.rule)) {
    throw InputError("--robust_rule=" + c.robust_rule + ": use one of " +
                     dirtrel::Join(dirtrel::RobustRuleNames()));
  }
  // Each count flag, when given, must be at least 1: 0 is not "the default".
  const std::tuple<const char*, const std::optional<int>&, int*> counts[] = {
      {"threads", c.threads, &p->solver.threads},
      {"max_iterations", c.max_iterations, &p->solver.max_outer_iterations},
      {"max_inner_iterations", c.max_inner_iterations, &p->solver.max_inner_iterations}};
  for (const auto& [name, value, target] : counts) {
    if (!value) continue;
    if (*value < 1) {
      throw InputError("--" + std::string(name) + "=" + std::to_string(*value) +
                       ": give at least 1 (leave the flag out for the problem file's value)");
    }
    *target = *value;
  }
  if (!c.lifted_jacobians.empty()) {
    if (c.lifted_jacobians != "analytic" && c.lifted_jacobians != "autodiff") {
      throw InputError("--lifted_jacobians=" + c.lifted_jacobians + ": use analytic or autodiff");
    }
    p->solver.analytic_lifted_jacobians = c.lifted_jacobians == "analytic";
  }
  if (!c.inner_solver.empty() &&
      !dirtrel::ParseInnerSolver(c.inner_solver, &p->solver.dirtrel_inner_solver)) {
    throw InputError("--inner_solver=" + c.inner_solver + ": use one of " +
                     dirtrel::Join(dirtrel::InnerSolverNames()));
  }
  if (!c.formulation.empty() && !dirtrel::ParseFormulation(c.formulation, &p->solver.formulation)) {
    throw InputError("--formulation=" + c.formulation + ": use one of " +
                     dirtrel::Join(dirtrel::FormulationNames()));
  }
  if (!c.nlp_solver.empty() && !dirtrel::ParseNlpSolver(c.nlp_solver, &p->solver.nlp_solver)) {
    throw InputError("--nlp_solver=" + c.nlp_solver + ": use one of " +
                     dirtrel::Join(dirtrel::NlpSolverNames()));
  }
  if (c.tolerance) {
    if (!std::isfinite(*c.tolerance) || !(*c.tolerance > 0.0)) {
      throw InputError("--tolerance=" + c.tolerance_text +
                       ": give a finite number > 0, e.g. 1e-6 (leave the flag out for the "
                       "problem file's value)");
    }
    p->solver.tolerance = *c.tolerance;
  }
}

void PrintIteration(const dirtrel::OuterIterationRecord& r) {
  std::printf("%5d  %-20s  %13.6e  %9.2e  %9.2e  %8.1e  %6d  %9.2e  %8.3fs  %s\n", r.iteration,
              r.phase.c_str(), r.cost, r.max_violation, r.stationarity, r.rho,
              r.inner_iterations, r.step_norm, r.seconds, r.worst.c_str());
  if (r.failed_evaluations > 0) {
    // Ceres rejects such trial steps silently; say how many and where the last one was.
    std::printf("       %lld failed evaluations (NaN/inf or false from a residual), last: %s\n",
                r.failed_evaluations, r.last_failed_evaluation.c_str());
  }
  std::fflush(stdout);
}

void PrintRobot(const dirtrel::RobotModel& robot, const std::string& path) {
  std::printf("%s (nx %d, nu %d, nw %d)\n", robot.Name().c_str(), robot.NumStates(),
              robot.NumInputs(), robot.NumDisturbances());
  std::printf("  file          %s\n", path.c_str());
  std::printf("  states        %s\n", dirtrel::Join(robot.StateNames(), "(none)").c_str());
  std::printf("  inputs        %s\n", dirtrel::Join(robot.InputNames(), "(none)").c_str());
  std::printf("  disturbances  %s\n", dirtrel::Join(robot.DisturbanceNames(), "(none)").c_str());
  const std::vector<dirtrel::ParameterInfo> parameters = robot.Parameters();
  std::printf("  parameters%s\n", parameters.empty() ? "    (none)" : "");
  for (const auto& p : parameters) {
    std::printf("    %-10s = %-10.6g %-8s %s\n", p.name.c_str(), p.value, p.unit.c_str(),
                p.description.c_str());
  }
}

// --list_robots: the --robot_path file (if given), then every robot on the search path, in
// the order the loader searches it (the first robot of a name is the one a problem file gets).
int ListRobots(const std::string& plugin_dir, const std::string& robot_path) {
  const std::vector<std::string> search_path = dirtrel::RobotSearchPath(plugin_dir);
  std::printf("robot plugin search path: %s\n", dirtrel::Join(search_path, "(none)").c_str());
  int count = 0;
  if (!robot_path.empty()) {
    PrintRobot(*dirtrel::LoadRobotFromFile(robot_path), robot_path);
    ++count;
  }
  std::vector<std::string> problems;
  for (const dirtrel::RobotListing& listing : dirtrel::ListRobots(search_path, &problems)) {
    PrintRobot(*dirtrel::LoadRobotFromFile(listing.path), listing.path);
    ++count;
  }
  std::printf("%d robot%s\n", count, count == 1 ? "" : "s");
  std::fflush(stdout);
  for (const auto& p : problems) std::fprintf(stderr, "warning: skipped: %s\n", p.c_str());
  return kExitConverged;
}

// What to try after a solve that ran out of outer iterations or stalled (docs/benchmarks.md,
// "DIRTRAN against DIRTREL: the lifted formulation").
void PrintNotConvergedHint(const dirtrel::Problem& problem, const dirtrel::Solution& s,
                           const std::string& json) {
  std::printf("not converged: %s holds the best iterate (\"converged\": false).\n",
              json.c_str());
  if (s.failed_evaluations > 0) {
    std::printf("  %lld residual evaluations failed (the last: %s): the robot or a residual\n"
                "  cannot be evaluated where the solver tried to go. Fix the dynamics there, or\n"
                "  keep the states away from that region with state_bounds.\n",
                s.failed_evaluations, s.last_failed_evaluation.c_str());
  }
  // A DIRTRAN run whose interior point did not converge went on with the augmented-Lagrangian
  // loop (its budget: --max_iterations); the interior point's own is --max_inner_iterations.
  const char* budget = problem.method == dirtrel::Method::kDirtran &&
                               s.nlp_solver_stages.size() > 1
                           ? "--max_iterations (or --max_inner_iterations, the interior point's)"
                           : "--max_iterations";
  if (s.max_violation > problem.solver.tolerance) {
    std::printf("  The constraints are still violated (max %.2e > tolerance %.2e): raise\n"
                "  %s, or start from a better --initial_guess.\n",
                s.max_violation, problem.solver.tolerance, budget);
  } else if (problem.method == dirtrel::Method::kDirtrel) {
    // The projected LM holds the lifted defects exactly instead of penalising them, which
    // removes one cause of a feasible DIRTREL stall, the crawl of the penalised defects
    // (projected_levenberg_marquardt.h; docs/benchmarks.md compares the inner solvers).
    const bool projected =
        problem.solver.dirtrel_inner_solver == dirtrel::InnerSolver::kProjected;
    std::printf(
        "  Feasible but not optimal: DIRTREL can stall like this, more often at large N. Try\n"
        "%s"
        "  solving at a smaller --knots first and passing that solution.json as\n"
        "  --initial_guess (mesh refinement)%s; docs/benchmarks.md.\n",
        projected ? ""
                  : "  --inner_solver=projected (it converged every case of the benchmark), or\n",
        projected ? ", or --inner_solver=auto (switches inner solvers on a stall)" : "");
  } else {
    std::printf("  Feasible but not optimal: raise %s, or start from a better\n"
                "  --initial_guess.\n",
                budget);
  }
}

// After a stall (max_iterations, stalled, infeasible, a failed inner solve): whether the plugin's
// derivatives agree with its dynamics at the result (solver/stall_derivative_check.h). A
// disagreement is the likelier cause of the stall, so it goes to stderr.
void PrintDerivativeCheck(const dirtrel::Solution& s, const std::string& json) {
  const dirtrel::DerivativeCheckRecord& c = s.derivative_check;
  if (!c.ran) return;
  std::vector<std::string> knots;
  for (int k : c.knots) knots.push_back(std::to_string(k));
  if (c.agree) {
    std::printf(
        "  The robot plugin's derivatives agree with central differences of its dynamics\n"
        "  at knots %s of the result (derivative_check in %s).\n",
        dirtrel::Join(knots).c_str(), json.c_str());
    return;
  }
  std::fprintf(stderr,
               "warning: the robot plugin's derivatives disagree with central differences of its\n"
               "  dynamics at knot %d of the result (knots %s checked, w = 0): %s (%.2g times "
               "the tolerance)\n"
               "  The solver follows the plugin's Jacobian() and Hessian(), so a wrong entry "
               "stalls it: fix the\n"
               "  plugin and run dirtrel_check_plugin on its file (dirtrel_solve --list_robots "
               "shows it);\n"
               "  derivative_check in %s.\n",
               c.worst_knot, dirtrel::Join(knots).c_str(), c.worst.c_str(), c.worst_ratio,
               json.c_str());
}

// After status "infeasible": which constraints could not be met, and by how much.
void PrintInfeasible(const dirtrel::Solution& s, const std::string& json) {
  constexpr size_t kListed = 10;
  double rho_from = 0.0, rho_to = 0.0;
  if (!s.history.empty()) {
    const size_t n = s.history.size();
    rho_from = s.history[n > 4 ? n - 4 : 0].rho;
    rho_to = s.history.back().rho;
  }
  std::printf("infeasible: the constraints cannot be met near this trajectory: the violation "
              "stopped falling\n"
              "  while rho grew from %.1e to %.1e (%s holds the closest iterate,\n"
              "  \"status\": \"infeasible\"). Not met (largest violation first):\n",
              rho_from, rho_to, json.c_str());
  for (size_t k = 0; k < s.unmet_constraints.size() && k < kListed; ++k) {
    std::printf("    %-40s  %.3e\n", s.unmet_constraints[k].first.c_str(),
                s.unmet_constraints[k].second);
  }
  if (s.unmet_constraints.size() > kListed) {
    std::printf("    ... and %zu more (unmet_constraints in %s)\n",
                s.unmet_constraints.size() - kListed, json.c_str());
  }
  if (s.derivative_check.ran && !s.derivative_check.agree) {
    // A wrong Jacobian stalls a feasible problem in the same way (tests/data/problems/
    // wrong_jacobian_stall.yaml): the likelier cause, so the advice about the problem waits.
    std::printf(
        "  The robot plugin's derivatives disagree with its dynamics (the warning on stderr):\n"
        "  a wrong derivative stalls the solver, so a feasible problem can end here. Fix the\n"
        "  plugin first (dirtrel_check_plugin on its file), then solve again.\n");
    return;
  }
  std::printf("  Check that x0, the goal, the bounds and the obstacles are consistent (an obstacle\n"
              "  must not contain x0 or the goal; the goal must lie inside the state bounds; the\n"
              "  input bounds must allow the motion), or widen time.max.\n");
}

// After status "failed: non-finite cost": which part of the cost is not finite, and what to
// change (more iterations would not help).
void PrintNonFiniteCost(const dirtrel::Problem& problem, const dirtrel::Solution& s,
                        const std::string& json) {
  std::printf("failed: the cost is not finite (total %g, nominal %g", s.cost_total, s.cost_nominal);
  if (problem.robust.defined) std::printf(", robust l_W %g", s.cost_robust);
  std::printf("): %s holds no answer\n", json.c_str());
  if (std::isfinite(s.cost_nominal)) {
    std::printf(
        "  l_W overflows: the funnel grows without bound where the TVLQR closed loop is\n"
        "  unstable. Give lqr.Q and lqr.QN that stabilise it, shrink robust.D, or rescale\n"
        "  the units.\n");
  } else {
    std::printf(
        "  The nominal cost overflows along this trajectory: rescale the cost weights or\n"
        "  the units.\n");
  }
}

int Run(const CommandLine& c) {
  if (c.list_robots) return ListRobots(c.plugin_dir, c.robot_path);
  if (c.problem.empty()) {
    throw dirtrel::InputError("--problem is required, e.g. --problem=data/problems/pendulum.yaml");
  }
  dirtrel::ProblemFile file = dirtrel::LoadProblemFile(c.problem);
  ApplyFlags(c, &file.problem);

  dirtrel::PreparedProblem prepared = dirtrel::PrepareProblem(
      std::move(file), dirtrel::RobotSearchPath(c.plugin_dir), c.robot_path);
  const dirtrel::Problem& problem = prepared.problem;
  std::shared_ptr<dirtrel::RobotModel> robot = prepared.robot;

  dirtrel::SolveOptions options;
  options.ceres_progress = c.verbose;
  if (!c.initial_guess.empty()) {
    dirtrel::RequireCompleteOutputSet(c.initial_guess);
    const dirtrel::Solution previous = dirtrel::ReadSolutionJson(c.initial_guess);
    dirtrel::CheckSolutionNumbers(previous, c.initial_guess, dirtrel::SolutionUse::kInitialGuess);
    options.initial_guess = dirtrel::GuessFromSolution(problem, *robot, previous, c.initial_guess);
    options.initial_guess_source = c.initial_guess;
  }
  const std::string out_dir = c.out.empty() ? "out/" + Stem(c.problem) : c.out;
  // Locked, checked writable and cleaned of a killed run's temporaries before the solve.
  const dirtrel::OutputDirectory out = dirtrel::OutputDirectory::Open(out_dir);
  for (const std::string& name : out.removed_temporaries()) {
    std::fprintf(stderr, "note: removed %s, a temporary that a killed run left\n",
                 out.Path(name).c_str());
  }

  std::printf("dirtrel_solve: %s (nx %d, nu %d, nw %d), %s, %s, N %d, T in [%g, %g] s\n",
              robot->Name().c_str(), robot->NumStates(), robot->NumInputs(),
              robot->NumDisturbances(), dirtrel::ToString(problem.method),
              dirtrel::ToString(problem.integrator), problem.knots, problem.time.min_duration,
              problem.time.max_duration);
  std::printf("%5s  %-20s  %13s  %9s  %9s  %8s  %6s  %9s  %9s  %s\n", "outer", "phase", "cost",
              "max viol", "kkt", "rho/mu", "inner", "step", "time", "worst constraint");
  dirtrel::InstallInterruptHandler();
  const dirtrel::Solution s = dirtrel::Solve(problem, robot, options, PrintIteration);

  const std::string json = out_dir + "/solution.json";
  out.BeginPublish();  // the three files and then outputs.json: one consistent set
  dirtrel::WriteSolutionJson(s, json);
  dirtrel::WriteTrajectoryCsv(s, out_dir + "/trajectory.csv");
  std::string plot_message;
  bool plotted = false;
  if (c.plot) {
    dirtrel::PlotOptions plot_options;
    plot_options.title = robot->Name() + " " + s.method + " (" + s.integrator + ", N = " +
                         std::to_string(s.N) + ")";
    if (problem.input_bounds.lower.size() > 0) {
      plot_options.u_lower = problem.input_bounds.lower;
      plot_options.u_upper = problem.input_bounds.upper;
    }
    plotted = dirtrel::PlotTrajectory(s, out_dir + "/trajectory.png", &plot_message, plot_options);
  }
  std::vector<std::string> published = {"solution.json", "trajectory.csv"};
  if (plotted) published.push_back("trajectory.png");
  out.EndPublish(published);

  double max_abs_u = 0.0;
  if (s.u.size() > 0) max_abs_u = s.u.cwiseAbs().maxCoeff();
  std::printf("summary: %s after %d outer / %d inner iterations in %.3f s\n", s.status.c_str(),
              s.outer_iterations, s.inner_iterations, s.solve_seconds);
  std::printf("         T = %.6f s (h = %.6g), cost total %.6g (nominal %.6g", s.h * (s.N - 1),
              s.h, s.cost_total, s.cost_nominal);
  if (problem.robust.defined) std::printf(", robust l_W %.6g", s.cost_robust);
  std::printf("), max defect %.2e, max violation %.2e, max |u| %.4g\n", s.max_defect,
              s.max_violation, max_abs_u);
  std::printf("         first-order optimality: stationarity %.2e, complementarity %.2e\n",
              s.kkt_stationarity, s.kkt_complementarity);
  for (const std::string& line :
       dirtrel::DescribeOutputTerms(problem, dirtrel::RobotOutputsOf(robot), s.x)) {
    std::printf("         %s\n", line.c_str());
  }
  if (s.failed_evaluations > 0) {
    std::printf("         %lld failed evaluations in all (failed_evaluations in %s), the last: %s\n",
                s.failed_evaluations, json.c_str(), s.last_failed_evaluation.c_str());
  }
  std::printf("wrote %s, %s/trajectory.csv%s\n", json.c_str(), out_dir.c_str(),
              plotted ? (", " + out_dir + "/trajectory.png").c_str() : "");
  if (c.plot && !plotted) std::fprintf(stderr, "warning: no plot: %s\n", plot_message.c_str());
  // "stalled": an auto run whose best iterate came from a run that stalled.
  if (!s.converged && (s.status == "max_iterations" || s.status == "stalled")) {
    PrintNotConvergedHint(problem, s, json);
  }
  if (s.status == "failed: non-finite cost") PrintNonFiniteCost(problem, s, json);
  const bool infeasible = s.status == "infeasible";
  if (infeasible) PrintInfeasible(s, json);
  PrintDerivativeCheck(s, json);
  if (infeasible) return kExitInfeasible;
  return s.converged ? kExitConverged : kExitNotConverged;
}

}  // namespace

int main(int argc, char** argv) {
  return dirtrel::ToolMain(
      argc, argv,
      "solves a trajectory-optimisation problem with DIRTRAN or DIRTREL\n"
      "  dirtrel_solve --problem=data/problems/pendulum.yaml [--method=dirtrel] [--out=DIR]\n"
      "exit codes: 0 converged, 2 bad input, 3 not converged (best iterate still written),\n"
      "4 locally infeasible (the unmet constraints are listed), 1 unexpected internal error",
      [] {
        using dirtrel::FlagGiven;
        CommandLine c;
        c.problem = FLAGS_problem;
        c.method = FLAGS_method;
        c.integrator = FLAGS_integrator;
        c.out = FLAGS_out;
        c.plugin_dir = FLAGS_plugin_dir;
        c.robot_path = FLAGS_robot_path;
        c.initial_guess = FLAGS_initial_guess;
        c.inner_solver = FLAGS_inner_solver;
        c.formulation = FLAGS_formulation;
        c.nlp_solver = FLAGS_nlp_solver;
        c.lifted_jacobians = FLAGS_lifted_jacobians;
        c.robust_rule = FLAGS_robust_rule;
        if (FlagGiven("knots")) c.knots = FLAGS_knots;
        if (FlagGiven("threads")) c.threads = FLAGS_threads;
        if (FlagGiven("max_iterations")) c.max_iterations = FLAGS_max_iterations;
        if (FlagGiven("max_inner_iterations")) c.max_inner_iterations = FLAGS_max_inner_iterations;
        if (FlagGiven("tolerance")) {
          c.tolerance = FLAGS_tolerance;
          c.tolerance_text = gflags::GetCommandLineFlagInfoOrDie("tolerance").current_value;
        }
        c.verbose = FLAGS_verbose;
        c.plot = FLAGS_plot;
        c.list_robots = FLAGS_list_robots;
        return Run(c);
      });
}
