#include "solver/transcription/lifted_terms.h"

#include <algorithm>
#include <string>

#include "solver/linalg/symmetric_sqrt.h"
#include "solver/residuals/autodiff.h"
#include "solver/residuals/funnel_cost_residual.h"
#include "solver/residuals/funnel_defect_residual.h"
#include "solver/residuals/riccati_defect_residual.h"
#include "solver/residuals/robust_input_bound_residual.h"
#include "solver/residuals/robust_obstacle_residual.h"
#include "solver/residuals/robust_state_bound_residual.h"
#include "solver/residuals/terminal_funnel_cost_residual.h"
#include "solver/transcription/output_transcription.h"

namespace dirtrel {

std::vector<LiftedTerm> MakeLiftedTerms(const Problem& problem,
                                        std::shared_ptr<const LinearizationCache> cache, int N,
                                        int c, const std::shared_ptr<const RobotOutputs>& outputs) {
  using V = LiftedVariable;
  const int nx = cache->nx();
  const RobustSpec& rs = problem.robust;
  const Eigen::MatrixXd sqrt_D = SymmetricSqrt(rs.D);
  const Eigen::MatrixXd sqrt_Ql = SymmetricSqrt(rs.Ql), sqrt_Rl = SymmetricSqrt(rs.Rl);
  const bool input_bounds = problem.input_bounds.lower.size() > 0 && problem.input_bounds.any();
  const bool state_bounds = problem.state_bounds.lower.size() > 0 && problem.state_bounds.any();
  const bool analytic = problem.solver.analytic_lifted_jacobians;
  const Eigen::MatrixXd& R = problem.lqr.R;
  std::vector<LiftedTerm> terms;
  auto add = [&](LiftedTermKind kind, int interval, std::unique_ptr<ceres::CostFunction> f,
                 std::vector<LiftedArgument> arguments, std::string label,
                 std::vector<double> delta = {}) {
    terms.push_back(
        {kind, interval, std::move(f), std::move(arguments), std::move(label), std::move(delta)});
  };
  for (int i = 0; i + 1 < N; ++i) {
    const std::string at = ", interval " + std::to_string(i);
    const std::vector<LiftedArgument> step = {
        {V::kState, i}, {V::kInput, i}, {V::kTimeStep}, {V::kRiccati, i + 1}};
    auto with = [&](std::vector<LiftedArgument> extra) {
      std::vector<LiftedArgument> arguments = step;
      arguments.insert(arguments.end(), extra.begin(), extra.end());
      return arguments;
    };
    std::unique_ptr<ceres::CostFunction> riccati, funnel, cost, bounds;
    if (analytic) {
      riccati = std::make_unique<RiccatiDefectCostFunction>(cache, i, problem.lqr.Q, R);
      funnel = std::make_unique<FunnelDefectCostFunction>(cache, i, R, sqrt_D, c);
      cost = std::make_unique<FunnelCostCostFunction>(cache, i, R, sqrt_Ql, sqrt_Rl, c, rs.weight);
      if (input_bounds) {
        bounds = std::make_unique<RobustInputBoundCostFunction>(cache, i, R, problem.input_bounds,
                                                                rs.rule, c);
      }
    } else {
      riccati = MakeAutoDiffCostFunction(RiccatiDefectResidual(cache, i, problem.lqr.Q, R));
      funnel = MakeAutoDiffCostFunction(FunnelDefectResidual(cache, i, R, sqrt_D, c));
      cost =
          MakeAutoDiffCostFunction(FunnelCostResidual(cache, i, R, sqrt_Ql, sqrt_Rl, c, rs.weight));
      if (input_bounds) {
        bounds = MakeAutoDiffCostFunction(
            RobustInputBoundResidual(cache, i, R, problem.input_bounds, rs.rule, c));
      }
    }
    add(LiftedTermKind::kRiccatiDefect, i, std::move(riccati), with({{V::kRiccati, i}}),
        "Riccati defect" + at);
    add(LiftedTermKind::kFunnelDefect, i, std::move(funnel),
        with({{V::kFunnel, i}, {V::kFunnel, i + 1}}), "funnel defect" + at);
    add(LiftedTermKind::kCost, i, std::move(cost), with({{V::kFunnel, i}}), "robust cost" + at);
    if (bounds) {
      add(LiftedTermKind::kInequality, i, std::move(bounds), with({{V::kFunnel, i}}),
          "robust input bounds" + at);
    }
  }
  add(LiftedTermKind::kCost, N - 1,
      MakeAutoDiffCostFunction(TerminalFunnelCostResidual(SymmetricSqrt(rs.QNl), c, rs.weight)),
      {{V::kFunnel, N - 1}}, "terminal robust cost");
  for (int i = 0; i < N && state_bounds; ++i) {
    add(LiftedTermKind::kInequality, i,
        MakeAutoDiffCostFunction(RobustStateBoundResidual(problem.state_bounds, rs.rule, nx, c)),
        {{V::kState, i}, {V::kFunnel, i}}, "robust state bounds, knot " + std::to_string(i));
  }
  for (size_t k = 0; k < problem.obstacles.size(); ++k) {
    const CircleObstacle& o = problem.obstacles[k];
    const int last = o.last_knot < 0 ? N - 1 : o.last_knot;
    for (int i = o.first_knot; i <= last; ++i) {
      std::unique_ptr<ceres::CostFunction> f;
      if (analytic) {
        f = std::make_unique<RobustObstacleCostFunction>(o, rs.rule, nx, c);
      } else {
        f = MakeAutoDiffCostFunction(RobustObstacleResidual(o, rs.rule, nx, c));
      }
      add(LiftedTermKind::kInequality, i, std::move(f), {{V::kState, i}, {V::kFunnel, i}},
          "robust obstacle " + std::to_string(k) + ", knot " + std::to_string(i),
          std::vector<double>(rs.rule == RobustRule::kPaper ? 2 * nx : 1,
                              std::max(1e-3, problem.solver.barrier_delta * o.radius * o.radius)));
    }
  }
  for (LiftedTerm& term : MakeRobustOutputTerms(problem, outputs, N, nx, c)) {
    terms.push_back(std::move(term));
  }
  return terms;
}

double* ArgumentPointer(const LiftedArgument& a, TrajectoryVariables* vars,
                        FunnelVariables* funnel) {
  switch (a.variable) {
    case LiftedVariable::kState:
      return vars->state(a.knot);
    case LiftedVariable::kInput:
      return vars->input(a.knot);
    case LiftedVariable::kTimeStep:
      return vars->time_step();
    case LiftedVariable::kRiccati:
      return funnel->P(a.knot);
    case LiftedVariable::kFunnel:
      return funnel->S(a.knot);
  }
  return nullptr;
}

}  // namespace dirtrel
