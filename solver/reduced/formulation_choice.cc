#include "solver/reduced/formulation_choice.h"

#include "solver/linalg/packed_symmetric.h"
#include "solver/residuals/bound_terms.h"
#include "solver/transcription/dirtrel_transcription.h"

namespace dirtrel {

FormulationCost EstimateFormulationCost(const Problem& problem, const RobotModel& robot) {
  const double N = problem.knots, nx = robot.NumStates(), nu = robot.NumInputs();
  const double c = double(InitialFunnelFactor(problem.robust.E1).cols()) + robot.NumDisturbances();
  const double np = PackedSize(int(nx)), ny = nx + nu + 1;
  const bool paper = problem.robust.rule == RobustRule::kPaper;
  // Robust rows per interval: the funnel cost, the input bounds, the state bounds.
  double rows = (nx + nu) * c;
  if (problem.input_bounds.lower.size() > 0) {
    rows +=
        double(FiniteBoundTerms(problem.input_bounds.lower, problem.input_bounds.upper).size()) *
        (paper ? 2 * nu : 1);
  }
  if (problem.state_bounds.lower.size() > 0) {
    rows +=
        double(FiniteBoundTerms(problem.state_bounds.lower, problem.state_bounds.upper).size()) *
        (paper ? 2 * nx : 1);
  }
  double m = (N - 1) * rows + nx * c;
  for (const CircleObstacle& o : problem.obstacles) {
    const double last = o.last_knot < 0 ? N - 1 : o.last_knot;
    m += (last - o.first_knot + 1) * (paper ? 2 * nx : 1);
  }
  const double n = N * nx + (N - 1) * nu + 1;
  const double stage = ny + np + nx * c;
  FormulationCost cost;
  cost.lifted_flops = N * stage * stage * stage / 3.0;
  cost.reduced_flops = m * n * n + n * n * n / 3.0;
  return cost;
}

Formulation ChooseFormulation(const Problem& problem, const RobotModel& robot) {
  if (problem.solver.formulation != Formulation::kAuto) return problem.solver.formulation;
  const FormulationCost cost = EstimateFormulationCost(problem, robot);
  return cost.reduced_flops <= cost.lifted_flops ? Formulation::kReduced : Formulation::kLifted;
}

}  // namespace dirtrel
