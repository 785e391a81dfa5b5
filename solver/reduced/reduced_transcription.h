// DIRTREL (paper eq. 32) in the reduced formulation: DIRTRAN's decision variables x, u, h
// only. The DIRTRAN terms are as in transcription.h; every robust term is one residual block
// over all of y (reduced_evaluation.h), a cost in the group "robust" or an inequality, with
// the same labels as the lifted formulation's. P, K and S follow from the recursions at every
// evaluation point; there are no Riccati or funnel defects to satisfy.
#ifndef DIRTREL_SOLVER_REDUCED_REDUCED_TRANSCRIPTION_H_
#define DIRTREL_SOLVER_REDUCED_REDUCED_TRANSCRIPTION_H_

#include <memory>
#include <vector>

#include "dirtrel/robot_model.h"
#include "solver/constraints/penalized_problem.h"
#include "solver/problem.h"
#include "solver/reduced/reduced_evaluation.h"
#include "solver/transcription/trajectory_variables.h"

namespace dirtrel {

// Everything a reduced DIRTREL solve optimises over `vars` (which must outlive it). The
// evaluation is the problem's evaluation callback.
struct ReducedDirtrelProblem {
  std::shared_ptr<ReducedEvaluation> evaluation;
  std::unique_ptr<PenalizedProblem> penalized;
  // The residual block of each robust output (parallel to ReducedFunnel::outputs()).
  std::vector<ceres::ResidualBlockId> output_blocks;
  // y's parameter blocks in ReducedFunnel's column order: x_0 .. x_{N-1}, u_0 .. u_{N-2}, h.
  std::vector<double*> parameter_blocks;
};
std::unique_ptr<ReducedDirtrelProblem> MakeReducedDirtrelProblem(
    const Problem& problem, std::shared_ptr<const RobotModel> robot, TrajectoryVariables* vars);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_REDUCED_REDUCED_TRANSCRIPTION_H_
