#include "solver/reduced/reduced_transcription.h"

#include <utility>
#include <vector>

#include "solver/transcription/transcription.h"

namespace dirtrel {

std::unique_ptr<ReducedDirtrelProblem> MakeReducedDirtrelProblem(
    const Problem& problem, std::shared_ptr<const RobotModel> robot, TrajectoryVariables* vars) {
  auto d = std::make_unique<ReducedDirtrelProblem>();
  d->evaluation = std::make_shared<ReducedEvaluation>(
      std::make_unique<ReducedFunnel>(problem, robot, vars->N()), vars);
  ceres::Problem::Options options;
  options.evaluation_callback = d->evaluation.get();
  d->penalized = std::make_unique<PenalizedProblem>(options);
  AddDirtranTerms(problem, robot, vars, d->penalized.get());
  std::vector<double*> blocks;
  for (int i = 0; i < vars->N(); ++i) blocks.push_back(vars->state(i));
  for (int i = 0; i + 1 < vars->N(); ++i) blocks.push_back(vars->input(i));
  blocks.push_back(vars->time_step());
  const auto& outputs = d->evaluation->funnel().outputs();
  for (int k = 0; k < int(outputs.size()); ++k) {
    const ReducedFunnel::Output& o = outputs[size_t(k)];
    auto f = std::make_unique<ReducedOutputCostFunction>(d->evaluation, k);
    if (o.kind == LiftedTermKind::kCost) {
      d->output_blocks.push_back(d->penalized->AddCost(std::move(f), blocks, o.label, "robust"));
    } else {
      d->output_blocks.push_back(
          d->penalized->AddInequality(std::move(f), blocks, o.label, o.delta));
    }
  }
  d->parameter_blocks = blocks;
  return d;
}

}  // namespace dirtrel
