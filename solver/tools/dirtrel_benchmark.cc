// dirtrel_benchmark: measurements that the docs/benchmarks.md tables come from. Every ratio
// it prints is measured side by side in the same run.
//
//   dirtrel_benchmark --mode=stride
//       Evaluate() time (residuals + Jacobians) of autodiffed blocks for DynamicAutoDiff
//       strides 4, 8, 16, 32, relative to the stride in use (kAutodiffStride).
//   dirtrel_benchmark --mode=iteration --problem=data/problems/linear12.yaml --knots=61
//       time per Levenberg-Marquardt iteration of DIRTREL (from a DIRTRAN warm start), split
//       into Jacobian evaluation, residual evaluation, linear solve and the rest, with the
//       analytic and the autodiffed lifted blocks side by side (--linear_solver compares the
//       sparse linear algebra).
//   dirtrel_benchmark --mode=floor --cases=data/problems/pendulum.yaml@51,data/...@101
//       the flops of one Gauss-Newton linear solve (forming J'J, CHOLMOD's factorisation) of
//       DIRTRAN and DIRTREL side by side on the same trajectory, their measured factorisation
//       times, and CHOLMOD's rate on a dense matrix: the floor under an iteration's time.
//   dirtrel_benchmark --mode=sweep
//       the reduced formulation's sweeps against N and nx (sweep_benchmark.h).
//   dirtrel_benchmark --mode=nlp --cases=data/problems/pendulum.yaml@51,...
//       DIRTRAN's NLP solvers side by side: the augmented Lagrangian, the interior point and,
//       when built with IPOPT, IPOPT (nlp_benchmark.h).
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gflags/gflags.h>
#include <ceres/ordered_groups.h>
#include <ceres/solver.h>

#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/input_limits.h"
#include "solver/io/problem_file.h"
#include "solver/linalg/packed_symmetric.h"
#include "solver/prepare_problem.h"
#include "solver/residuals/autodiff.h"
#include "solver/residuals/dynamics_defect_residual.h"
#include "solver/residuals/funnel_defect_residual.h"
#include "solver/residuals/riccati_defect_residual.h"
#include "solver/residuals/robust_state_bound_residual.h"
#include "solver/solve.h"
#include "solver/tools/factorisation_cost.h"
#include "solver/tools/nlp_benchmark.h"
#include "solver/tools/sweep_benchmark.h"
#include "solver/tools/tool_main.h"
#include "solver/transcription/dirtrel_transcription.h"
#include "solver/transcription/transcription.h"

DEFINE_string(mode, "iteration", "stride, iteration, floor, sweep or nlp");
DEFINE_string(problem, "data/problems/linear12.yaml", "problem file (iteration mode)");
DEFINE_int32(knots, 0, "override the problem's N (iteration mode)");
DEFINE_int32(iterations, 20, "LM iterations to time (iteration mode)");
DEFINE_string(linear_solver, "cholmod",
              "iteration mode: cholmod (the solver's SPARSE_NORMAL_CHOLESKY on SuiteSparse), "
              "eigen (the same on Eigen's sparse Cholesky) or schur (SPARSE_SCHUR eliminating "
              "every other P_i)");
DEFINE_string(cases, "data/problems/pendulum.yaml@51",
              "floor and nlp modes: comma-separated problem@N (floor: each measured on its "
              "DIRTRAN solution; nlp: each solved from its linear initial guess)");
DEFINE_int32(nlp_max_iterations, 3000, "nlp mode: the interior-point methods' iteration budget");
DEFINE_int32(factor_repeats, 5, "floor mode: numeric factorisations timed (the fastest counts)");
DEFINE_int32(dense_size, 1500, "floor mode: the dense matrix that CHOLMOD's rate is measured on");
DEFINE_int32(repeats, 2000, "Evaluate() calls per measurement (stride mode)");

namespace dirtrel {
namespace {

using Clock = std::chrono::steady_clock;

// The command line, read from the flags once, in main().
struct BenchmarkOptions {
  std::string mode, problem, linear_solver, cases;
  int knots = 0;  // 0: the problem's N
  bool knots_given = false;
  int iterations = 0, nlp_max_iterations = 0, factor_repeats = 0, dense_size = 0, repeats = 0;
};

double MicrosPerEvaluate(const ceres::CostFunction& f, std::vector<std::vector<double>> params,
                         int repeats) {
  std::vector<const double*> p;
  for (auto& b : params) p.push_back(b.data());
  std::vector<double> r(f.num_residuals());
  std::vector<std::vector<double>> jac;
  std::vector<double*> jp;
  for (size_t b = 0; b < params.size(); ++b) {
    jac.emplace_back(size_t(f.num_residuals()) * params[b].size());
    jp.push_back(jac.back().data());
  }
  f.Evaluate(p.data(), r.data(), jp.data());  // warm up
  const auto start = Clock::now();
  for (int k = 0; k < repeats; ++k) f.Evaluate(p.data(), r.data(), jp.data());
  return 1e6 * std::chrono::duration<double>(Clock::now() - start).count() / repeats;
}

template <class Functor>
void StrideRow(const char* name, const Functor& f, const std::vector<std::vector<double>>& p,
               int repeats) {
  const int n = [&] {
    int s = 0;
    for (auto& b : p) s += int(b.size());
    return s;
  }();
  const double t4 = MicrosPerEvaluate(*MakeAutoDiffCostFunctionWithStride<4>(f), p, repeats);
  const double t8 = MicrosPerEvaluate(*MakeAutoDiffCostFunctionWithStride<8>(f), p, repeats);
  const double t16 = MicrosPerEvaluate(*MakeAutoDiffCostFunctionWithStride<16>(f), p, repeats);
  const double t32 = MicrosPerEvaluate(*MakeAutoDiffCostFunctionWithStride<32>(f), p, repeats);
  const double ref = kAutodiffStride == 4 ? t4 : kAutodiffStride == 8 ? t8 : kAutodiffStride == 16 ? t16 : t32;
  std::printf("| %s | %d | %.1f (%.2f) | %.1f (%.2f) | %.1f (%.2f) | %.1f (%.2f) |\n", name, n, t4,
              t4 / ref, t8, t8 / ref, t16, t16 / ref, t32, t32 / ref);
}

std::vector<double> Filled(int n, double base) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = base + 0.01 * ((i * 37) % 11);
  return v;
}

int StrideMode(const BenchmarkOptions& o) {
  auto cartpole = LoadRobotFromFile(DefaultRobotDirectory() + "/dirtrel_robot_cartpole.so");
  PreparedProblem lin = PrepareProblemFile(o.problem);
  const int nx = lin.robot->NumStates(), nu = lin.robot->NumInputs(), np = PackedSize(nx);
  auto cache = std::make_shared<LinearizationCache>(lin.robot, Integrator::kMidpoint,
                                                    std::vector<LinearizationCache::KnotPointers>{});
  std::vector<double> P(np, 0.0);
  {
    Eigen::MatrixXd Pm = Eigen::MatrixXd::Identity(nx, nx) * 5.0;
    PackSymmetric(Pm, P.data());
  }
  const int c = 3;
  std::printf("Evaluate() with Jacobians, microseconds (relative to stride %d), %d calls each\n\n",
              kAutodiffStride, o.repeats);
  std::printf("| block | parameters | stride 4 | stride 8 | stride 16 | stride 32 |\n");
  std::printf("|---|---|---|---|---|---|\n");
  StrideRow("dynamics defect, cart-pole (rk4)", DynamicsDefectResidual(cartpole, Integrator::kRk4),
            {{0.1, 0.5, -0.2, 0.3}, {1.5}, {0.05}, {0.11, 0.52, -0.18, 0.31}}, o.repeats);
  StrideRow("Riccati defect, linear nx=12 (autodiff)",
            RiccatiDefectResidual(cache, -1, lin.problem.lqr.Q, lin.problem.lqr.R),
            {Filled(nx, 0.1), Filled(nu, 0.2), {0.05}, P, P}, o.repeats);
  StrideRow(
      "funnel defect, linear nx=12 (autodiff)",
      FunnelDefectResidual(cache, -1, lin.problem.lqr.R, Eigen::MatrixXd::Identity(3, 3) * 0.2, c),
      {Filled(nx, 0.1), Filled(nu, 0.2), {0.05}, P, Filled(nx * c, 0.01), Filled(nx * c, 0.02)},
      o.repeats);
  Bounds b;
  b.lower = Eigen::VectorXd::Constant(nx, -5.0);
  b.upper = Eigen::VectorXd::Constant(nx, 5.0);
  StrideRow("robust state bounds (paper), nx=12",
            RobustStateBoundResidual(b, RobustRule::kPaper, nx, c),
            {Filled(nx, 0.1), Filled(nx * c, 0.01)}, o.repeats);
  return 0;
}

struct IterationTiming {
  int iterations = 0;
  double total = 0, jacobian = 0, residual = 0, linear = 0;
};

IterationTiming TimeIterations(const PreparedProblem& p, const TrajectoryVariables& warm,
                               bool analytic, const BenchmarkOptions& o) {
  Problem problem = p.problem;
  problem.solver.analytic_lifted_jacobians = analytic;
  TrajectoryVariables vars = warm;
  auto d = MakeDirtrelProblem(problem, p.robot, &vars);
  d->penalized->SetPenalty(problem.solver.dirtrel_initial_rho);
  d->penalized->EstimateEqualityMultipliers();
  AugmentedLagrangianOptions al = OuterLoopOptions(problem);
  ceres::Solver::Options options = InnerSolverOptions(al);
  options.max_num_iterations = o.iterations;
  options.function_tolerance = options.gradient_tolerance = options.parameter_tolerance = 0.0;
  if (o.linear_solver == "schur") {
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    std::vector<double*> blocks;
    d->penalized->problem().GetParameterBlocks(&blocks);
    for (double* b : blocks) ordering->AddElementToGroup(b, 1);
    for (int i = 0; i < vars.N(); i += 2) ordering->AddElementToGroup(d->funnel.P(i), 0);
    options.linear_solver_ordering = ordering;
    options.linear_solver_type = ceres::SPARSE_SCHUR;
  }
  if (o.linear_solver == "eigen") {
    options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  }
  ceres::Solver::Summary summary;
  ceres::Solve(options, &d->penalized->problem(), &summary);
  IterationTiming t;
  t.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  const double n = std::max(1, t.iterations);
  t.total = 1e3 * summary.minimizer_time_in_seconds / n;
  t.jacobian = 1e3 * summary.jacobian_evaluation_time_in_seconds / n;
  t.residual = 1e3 * summary.residual_evaluation_time_in_seconds / n;
  t.linear = 1e3 * summary.linear_solver_time_in_seconds / n;
  return t;
}

// The DIRTRAN solution of `problem_file` at `knots` (> 0: overrides the problem's N).
struct WarmStart {
  PreparedProblem prepared;
  Solution solution;
  TrajectoryVariables vars;
};
WarmStart SolveDirtran(const std::string& problem_file, int knots) {
  ProblemFile file = LoadProblemFile(problem_file);
  if (knots > 0) file.problem.knots = knots;
  file.problem.method = Method::kDirtran;
  PreparedProblem p = PrepareProblem(std::move(file), RobotSearchPath(""));
  Solution warm = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  TrajectoryVariables vars(warm.N, warm.nx, warm.nu);
  for (int i = 0; i < warm.N; ++i) {
    for (int j = 0; j < warm.nx; ++j) vars.state(i)[j] = warm.x(i, j);
  }
  for (int i = 0; i + 1 < warm.N; ++i) {
    for (int j = 0; j < warm.nu; ++j) vars.input(i)[j] = warm.u(i, j);
  }
  vars.set_h(warm.h);
  return {std::move(p), std::move(warm), std::move(vars)};
}

// One row of the floor table; its last column, floor ms, is (J'J + factorisation flops) at
// `dense_rate`.
void FloorRow(const std::string& robot, int N, const char* method, const FactorisationCost& c,
              double dense_rate) {
  std::printf("| %s | %d | %s | %d | %lld | %.2f | %.2f | %.0f | %.3f | %.2f | %.3f |\n",
              robot.c_str(), N, method, c.unknowns, c.jacobian_nonzeros, 1e-6 * c.normal_flops,
              1e-6 * c.factor_flops, c.factor_nonzeros, 1e3 * c.factor_seconds,
              1e-9 * c.factor_flops / c.factor_seconds,
              1e3 * (c.normal_flops + c.factor_flops) / dense_rate);
}

// --cases as (problem file, N) pairs; throws InputError on an item that is not problem@N or
// whose problem file does not load.
std::vector<std::pair<std::string, int>> Cases(const std::string& cases) {
  std::vector<std::pair<std::string, int>> out;
  for (size_t at = 0; at < cases.size();) {
    const size_t comma = std::min(cases.find(',', at), cases.size());
    const std::string item = cases.substr(at, comma - at);
    at = comma + 1;
    const size_t sep = item.rfind('@');
    if (sep == std::string::npos) {
      throw InputError("--cases: '" + item + "' is not problem@N (e.g. data/problems/pendulum.yaml@51)");
    }
    int knots = 0;
    try {
      knots = std::stoi(item.substr(sep + 1));
    } catch (const std::exception&) {
      knots = 0;
    }
    if (knots < 2) {
      throw InputError("--cases: '" + item + "': N after '@' must be an integer >= 2");
    }
    LoadProblemFile(item.substr(0, sep));  // a missing or malformed file fails before any output
    out.emplace_back(item.substr(0, sep), knots);
  }
  return out;
}

int FloorMode(const BenchmarkOptions& o) {
  const std::vector<std::pair<std::string, int>> cases = Cases(o.cases);
  const double dense_rate = DenseFactorisationRate(o.dense_size, o.factor_repeats);
  std::printf("CHOLMOD's factorisation of a dense %d x %d SPD matrix: %.2f GFlop/s\n\n",
              o.dense_size, o.dense_size, 1e-9 * dense_rate);
  std::printf("| problem | N | method | unknowns | nnz(J) | J'J MFlop | factorisation MFlop | "
              "nnz(L) | factorisation ms | GFlop/s | floor ms |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [file, knots] : cases) {
    WarmStart w = SolveDirtran(file, knots);
    PenalizedProblem dirtran;
    TrajectoryVariables dirtran_vars = w.vars;
    AddDirtranTerms(w.prepared.problem, w.prepared.robot, &dirtran_vars, &dirtran);
    const FactorisationCost a = MeasureFactorisation(dirtran.problem(), o.factor_repeats);
    TrajectoryVariables dirtrel_vars = w.vars;
    auto d = MakeDirtrelProblem(w.prepared.problem, w.prepared.robot, &dirtrel_vars);
    const FactorisationCost b = MeasureFactorisation(d->penalized->problem(), o.factor_repeats);
    const std::string& robot = w.prepared.problem.robot;
    FloorRow(robot, w.solution.N, "DIRTRAN", a, dense_rate);
    FloorRow(robot, w.solution.N, "DIRTREL", b, dense_rate);
    std::printf("| %s | %d | DIRTREL / DIRTRAN | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | | %.1f |\n",
                robot.c_str(), w.solution.N, double(b.unknowns) / a.unknowns,
                double(b.jacobian_nonzeros) / a.jacobian_nonzeros, b.normal_flops / a.normal_flops,
                b.factor_flops / a.factor_flops, b.factor_nonzeros / a.factor_nonzeros,
                b.factor_seconds / a.factor_seconds,
                (b.normal_flops + b.factor_flops) / (a.normal_flops + a.factor_flops));
  }
  return 0;
}

// Every count flag at least 1 (--knots at least 2 when given): a negative count would print
// "-2 iterations" and "-1000.00 ms" instead of an error.
void CheckCountFlags(const BenchmarkOptions& o) {
  const std::pair<const char*, int> counts[] = {{"iterations", o.iterations},
                                                {"factor_repeats", o.factor_repeats},
                                                {"dense_size", o.dense_size},
                                                {"repeats", o.repeats}};
  for (const auto& [name, value] : counts) {
    if (value < 1) {
      throw InputError("--" + std::string(name) + "=" + std::to_string(value) +
                       ": give at least 1");
    }
  }
  if (o.knots_given && (o.knots < 2 || o.knots > kMaxKnots)) {
    throw InputError("--knots=" + std::to_string(o.knots) + ": give a number of knots from 2 to " +
                     std::to_string(kMaxKnots));
  }
}

int IterationMode(const BenchmarkOptions& o) {
  WarmStart w = SolveDirtran(o.problem, o.knots);
  const PreparedProblem& p = w.prepared;
  const Solution& warm = w.solution;
  TrajectoryVariables& vars = w.vars;
  std::printf(
      "DIRTREL, %s, N = %d (nx %d, nu %d, nw %d), linear solver %s: ms per LM iteration "
      "over %d iterations\n\n",
      o.problem.c_str(), warm.N, warm.nx, warm.nu, warm.nw, o.linear_solver.c_str(), o.iterations);
  std::printf("| lifted Jacobians | iterations | total | Jacobian evaluation | residual evaluation | "
              "linear solve | other |\n|---|---|---|---|---|---|---|\n");
  IterationTiming rows[2];
  for (int k = 0; k < 2; ++k) {
    const bool analytic = k == 0;
    const IterationTiming t = TimeIterations(p, vars, analytic, o);
    rows[k] = t;
    std::printf("| %s | %d | %.2f | %.2f | %.2f | %.2f | %.2f |\n",
                analytic ? "analytic" : "autodiff", t.iterations, t.total, t.jacobian, t.residual,
                t.linear, t.total - t.jacobian - t.residual - t.linear);
  }
  std::printf("\nautodiff / analytic time per iteration: %.2f\n", rows[1].total / rows[0].total);
  return 0;
}

}  // namespace
}  // namespace dirtrel

int main(int argc, char** argv) {
  gflags::SetUsageMessage("dirtrel_benchmark --mode=stride|iteration|floor [--problem=F --knots=N]");
  dirtrel::ParseToolFlags(&argc, &argv);
  dirtrel::BenchmarkOptions o;
  o.mode = FLAGS_mode;
  o.problem = FLAGS_problem;
  o.linear_solver = FLAGS_linear_solver;
  o.cases = FLAGS_cases;
  o.knots = FLAGS_knots;
  o.knots_given = dirtrel::FlagGiven("knots");
  o.iterations = FLAGS_iterations;
  o.nlp_max_iterations = FLAGS_nlp_max_iterations;
  o.factor_repeats = FLAGS_factor_repeats;
  o.dense_size = FLAGS_dense_size;
  o.repeats = FLAGS_repeats;
  try {
    dirtrel::CheckCountFlags(o);
    if (o.mode == "stride") return dirtrel::StrideMode(o);
    if (o.mode == "iteration") return dirtrel::IterationMode(o);
    if (o.mode == "floor") return dirtrel::FloorMode(o);
    if (o.mode == "nlp") return dirtrel::NlpMode(dirtrel::Cases(o.cases), o.nlp_max_iterations);
    if (o.mode == "sweep") {
      return dirtrel::SweepMode({51, 101, 201, 401, 801}, {2, 4, 8, 12, 16, 24}, 5);
    }
    std::fprintf(stderr, "error: --mode must be stride, iteration, floor, sweep or nlp\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
