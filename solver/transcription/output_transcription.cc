#include "solver/transcription/output_transcription.h"

#include <algorithm>
#include <utility>

#include "common/join.h"
#include "solver/error.h"
#include "solver/linalg/symmetric_sqrt.h"
#include "solver/residuals/output_cost_residual.h"
#include "solver/residuals/output_equality_residual.h"
#include "solver/residuals/output_obstacle_geometry.h"
#include "solver/residuals/output_obstacle_residual.h"
#include "solver/residuals/robust_output_obstacle_residual.h"

namespace dirtrel {
namespace {

// The barrier's scale for an obstacle (solver.barrier_delta times its natural scale).
double ObstacleDelta(const Problem& problem, const OutputObstacle& o) {
  return std::max(1e-3, problem.solver.barrier_delta * ObstacleScale(o));
}

int LastKnot(const OutputObstacle& o, int N) { return o.last_knot < 0 ? N - 1 : o.last_knot; }

// The cost's reference; not given: zeros.
Eigen::VectorXd Reference(const OutputCost& c, const OutputFunction& h) {
  return c.ref.size() > 0 ? c.ref : Eigen::VectorXd::Zero(h.size);
}

}  // namespace

OutputFunction ResolveOutput(const std::shared_ptr<const RobotOutputs>& outputs, int nx,
                             const std::string& name) {
  std::vector<std::string> names;
  if (outputs) {
    const std::vector<OutputInfo> list = outputs->Outputs();
    for (size_t k = 0; k < list.size(); ++k) {
      if (list[k].name == name) {
        return OutputFunction{outputs, static_cast<int>(k), list[k].size, nx, name};
      }
      names.push_back(list[k].name);
    }
  }
  throw InputError("the robot has no output '" + name + "'; its outputs are: " +
                   Join(names, "(none: the plugin exports no task-space outputs)"));
}

void AddOutputTerms(const Problem& problem, const std::shared_ptr<const RobotOutputs>& outputs,
                    TrajectoryVariables* vars, PenalizedProblem* out) {
  const OutputTerms& terms = problem.outputs;
  if (terms.empty()) return;
  const int N = vars->N(), nx = vars->nx();
  const auto resolve = [&](const std::string& name) { return ResolveOutput(outputs, nx, name); };
  for (const OutputCost& c : terms.terminal_costs) {
    const OutputFunction h = resolve(c.output);
    out->AddCost(OutputCostResidual::Create(h, SymmetricSqrt(c.W), Reference(c, h), false),
                 {vars->state(N - 1)}, "terminal cost on " + c.output);
  }
  for (const OutputCost& c : terms.running_costs) {
    const OutputFunction h = resolve(c.output);
    const Eigen::MatrixXd sqrt_W = SymmetricSqrt(c.W);
    for (int i = 0; i + 1 < N; ++i) {
      std::vector<double*> blocks = {vars->state(i)};
      if (c.time_weighted) blocks.push_back(vars->time_step());
      out->AddCost(OutputCostResidual::Create(h, sqrt_W, Reference(c, h), c.time_weighted), blocks,
                   "running cost on " + c.output + ", knot " + std::to_string(i));
    }
  }
  for (const OutputEquality& e : terms.terminal_equalities) {
    out->AddEquality(OutputEqualityResidual::Create(resolve(e.output), e.value),
                     {vars->state(N - 1)}, "terminal " + e.output);
  }
  for (size_t k = 0; k < terms.obstacles.size(); ++k) {
    const OutputObstacle& o = terms.obstacles[k];
    const OutputFunction h = resolve(o.output);
    for (int i = o.first_knot; i <= LastKnot(o, N); ++i) {
      out->AddInequality(
          OutputObstacleResidual::Create(h, o), {vars->state(i)},
          "output obstacle " + std::to_string(k) + " (" + o.output + "), knot " + std::to_string(i),
          {ObstacleDelta(problem, o)});
    }
  }
}

std::vector<LiftedTerm> MakeRobustOutputTerms(const Problem& problem,
                                              const std::shared_ptr<const RobotOutputs>& outputs,
                                              int N, int nx, int columns) {
  std::vector<LiftedTerm> terms;
  const RobustRule rule = problem.robust.rule;
  for (size_t k = 0; k < problem.outputs.obstacles.size(); ++k) {
    const OutputObstacle& o = problem.outputs.obstacles[k];
    const OutputFunction h = ResolveOutput(outputs, nx, o.output);
    for (int i = o.first_knot; i <= LastKnot(o, N); ++i) {
      terms.push_back({LiftedTermKind::kInequality,
                       i,
                       RobustOutputObstacleResidual::Create(h, o, rule, columns),
                       {{LiftedVariable::kState, i}, {LiftedVariable::kFunnel, i}},
                       "robust output obstacle " + std::to_string(k) + " (" + o.output +
                           "), knot " + std::to_string(i),
                       std::vector<double>(rule == RobustRule::kPaper ? 2 * nx : 1,
                                           ObstacleDelta(problem, o))});
    }
  }
  return terms;
}

}  // namespace dirtrel
