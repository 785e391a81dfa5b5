#include "solver/transcription/transcription.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "plugins/loader.h"
#include "solver/dynamics/integrator.h"
#include "solver/error.h"
#include "solver/linalg/symmetric_sqrt.h"
#include "solver/residuals/autodiff.h"
#include "solver/residuals/bound_residual.h"
#include "solver/residuals/boundary_state_residual.h"
#include "solver/residuals/circle_obstacle_residual.h"
#include "solver/residuals/duration_bound_residual.h"
#include "solver/residuals/dynamics_defect_hessian.h"
#include "solver/residuals/dynamics_defect_residual.h"
#include "solver/residuals/memoized_dynamics.h"
#include "solver/residuals/minimum_time_residual.h"
#include "solver/residuals/running_cost_hessian.h"
#include "solver/residuals/running_cost_residual.h"
#include "solver/residuals/terminal_cost_residual.h"
#include "solver/transcription/output_transcription.h"

namespace dirtrel {
namespace {

bool HasFiniteBound(const Bounds& b) { return b.lower.size() > 0 && b.any(); }

// Barrier scales: `factor` (solver.barrier_delta) times the bound's natural size (a quarter of
// the range, or 1 for a one-sided bound), at least 1e-3.
std::vector<double> BoundDeltas(const Bounds& b, double factor) {
  std::vector<double> d;
  for (int j = 0; j < b.lower.size(); ++j) {
    const bool lo = std::isfinite(b.lower[j]), hi = std::isfinite(b.upper[j]);
    const double range = (lo && hi) ? 0.25 * (b.upper[j] - b.lower[j]) : 1.0;
    const double scale = std::max(1e-3, factor * range);
    if (lo) d.push_back(scale);
    if (hi) d.push_back(scale);
  }
  return d;
}

std::string Vec(const double* v, int n) {
  std::ostringstream s;
  s << "[";
  for (int i = 0; i < n; ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

}  // namespace

void AddDirtranTerms(const Problem& problem, std::shared_ptr<const RobotModel> robot,
                     TrajectoryVariables* vars, PenalizedProblem* out) {
  const int N = vars->N(), nx = vars->nx();
  ceres::Problem& cp = out->problem();
  double* h = vars->time_step();
  cp.AddParameterBlock(h, 1);
  for (int i = 0; i < N; ++i) cp.AddParameterBlock(vars->state(i), nx);
  for (int i = 0; i + 1 < N; ++i) cp.AddParameterBlock(vars->input(i), vars->nu());

  // Dynamics defects.
  const DynamicsDefectResidual defect(robot, problem.integrator);
  const std::shared_ptr<const WeightedHessian> defect_hessian = MakeDynamicsDefectHessian(defect);
  for (int i = 0; i + 1 < N; ++i) {
    out->AddEquality(
        std::make_unique<MemoizedDynamicsCostFunction>(MakeAutoDiffCostFunction(defect)),
        {vars->state(i), vars->input(i), h, vars->state(i + 1)},
        "dynamics defect, interval " + std::to_string(i), defect_hessian);
  }
  // Boundary states.
  if (problem.initial_state_constraint) {
    out->AddEquality(BoundaryStateResidual(problem.x0), {vars->state(0)}, "initial state x0");
  }
  if (problem.terminal_state_constraint) {
    out->AddEquality(BoundaryStateResidual(problem.goal), {vars->state(N - 1)},
                     "terminal state (goal)");
  }
  // Bounds and obstacles.
  if (HasFiniteBound(problem.input_bounds)) {
    const auto deltas = BoundDeltas(problem.input_bounds, problem.solver.barrier_delta);
    for (int i = 0; i + 1 < N; ++i) {
      out->AddInequality(BoundResidual(problem.input_bounds.lower, problem.input_bounds.upper),
                         {vars->input(i)}, "input bounds, interval " + std::to_string(i), deltas);
    }
  }
  if (HasFiniteBound(problem.state_bounds)) {
    const auto deltas = BoundDeltas(problem.state_bounds, problem.solver.barrier_delta);
    for (int i = 0; i < N; ++i) {
      out->AddInequality(BoundResidual(problem.state_bounds.lower, problem.state_bounds.upper),
                         {vars->state(i)}, "state bounds, knot " + std::to_string(i), deltas);
    }
  }
  for (size_t k = 0; k < problem.obstacles.size(); ++k) {
    const CircleObstacle& o = problem.obstacles[k];
    const int last = o.last_knot < 0 ? N - 1 : o.last_knot;
    for (int i = o.first_knot; i <= last; ++i) {
      out->AddInequality(CircleObstacleResidual(o, nx), {vars->state(i)},
                         "obstacle " + std::to_string(k) + ", knot " + std::to_string(i),
                         {std::max(1e-3, problem.solver.barrier_delta * o.radius * o.radius)});
    }
  }
  // Costs.
  if (problem.running.enabled) {
    const Eigen::MatrixXd sq = SymmetricSqrt(problem.running.Q);
    const Eigen::MatrixXd sr = SymmetricSqrt(problem.running.R);
    const RunningCostResidual residual(sq, sr, problem.running.x_ref, problem.running.u_ref,
                                       problem.running.time_weighted);
    // One exact Hessian for every interval (the blocks differ only in their parameters).
    const auto hessian = std::make_shared<const RunningCostHessian>(residual);
    for (int i = 0; i + 1 < N; ++i) {
      out->AddCost(MakeAutoDiffCostFunction(residual), {vars->state(i), vars->input(i), h},
                   "running cost, interval " + std::to_string(i), "nominal", hessian);
    }
  }
  if (problem.terminal.enabled) {
    out->AddCost(TerminalCostResidual(SymmetricSqrt(problem.terminal.Q), problem.terminal.x_ref),
                 {vars->state(N - 1)}, "terminal cost");
  }
  AddOutputTerms(problem, RobotOutputsOf(robot), vars, out);
  if (problem.minimum_time_weight > 0.0) {
    out->AddCost(MinimumTimeResidual(problem.minimum_time_weight, N - 1), {h},
                 "minimum-time cost");
  }
  // Time step: fixed, or bounded by an inequality (a penalty, like the input bounds).
  // Ceres parameter bounds would do it exactly, but with bounds Ceres runs a projected line
  // search after every successful step, which doubled the cost of a DIRTREL iteration.
  if (problem.time.fixed()) {
    cp.SetParameterBlockConstant(h);
  } else {
    // In seconds of T, not of h (duration_bound_residual.h): as strong as the cost it bounds.
    Bounds hb;
    hb.lower = Eigen::VectorXd::Constant(1, problem.time.min_duration);
    hb.upper = Eigen::VectorXd::Constant(1, problem.time.max_duration);
    out->AddInequality(
        DurationBoundResidual(problem.time.min_duration, problem.time.max_duration, N - 1), {h},
        "time step bounds", BoundDeltas(hb, problem.solver.barrier_delta));
  }
}

double MaxDynamicsDefect(const Problem& problem, const RobotModel& robot,
                         const TrajectoryVariables& vars) {
  const int nx = vars.nx(), nw = robot.NumDisturbances();
  std::vector<double> w(std::max(1, nw), 0.0), f(nx);
  double worst = 0.0;
  for (int i = 0; i + 1 < vars.N(); ++i) {
    if (!IntegratorStep<double>(problem.integrator, robot, vars.state(i), vars.input(i),
                                w.data(), vars.h(), f.data())) {
      return std::numeric_limits<double>::infinity();
    }
    for (int j = 0; j < nx; ++j) worst = std::max(worst, std::abs(vars.state(i + 1)[j] - f[j]));
  }
  return worst;
}

void CheckDynamicsFinite(const Problem& problem, const RobotModel& robot,
                         const TrajectoryVariables& vars, const std::string& what) {
  const int nx = vars.nx(), nw = robot.NumDisturbances();
  std::vector<double> w(std::max(1, nw), 0.0), f(nx);
  for (int i = 0; i + 1 < vars.N(); ++i) {
    bool ok = robot.Dynamics(vars.state(i), vars.input(i), w.data(), f.data());
    for (double v : f) ok = ok && std::isfinite(v);
    if (!ok) {
      throw InputError("robot '" + robot.Name() + "' returned a non-finite value (NaN/inf) or "
                       "failed for f(x, u, 0) at knot " + std::to_string(i) + " of " + what +
                       ": x = " + Vec(vars.state(i), nx) + ", u = " +
                       Vec(vars.input(i), vars.nu()) +
                       ". Fix the dynamics there or give another initial guess.");
    }
  }
}

}  // namespace dirtrel
