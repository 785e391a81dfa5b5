// The costs and constraints on task-space outputs (output_terms.h) as residual blocks:
//   terminal costs, terminal equalities     on x_{N-1}          cost / equality
//   running costs                           on (x_i, h), i < N-1 cost
//   obstacles                               on x_i of their knots inequality
// and, for DIRTREL, the robust obstacles on (x_i, S_i) (lifted_terms.h adds them with the
// other robust terms). The outputs are the robot's (plugins/loader.h: RobotOutputsOf), found by
// name.
#ifndef DIRTREL_SOLVER_TRANSCRIPTION_OUTPUT_TRANSCRIPTION_H_
#define DIRTREL_SOLVER_TRANSCRIPTION_OUTPUT_TRANSCRIPTION_H_

#include <memory>
#include <string>
#include <vector>

#include "dirtrel/robot_outputs.h"
#include "solver/constraints/penalized_problem.h"
#include "solver/dynamics/output_bridge.h"
#include "solver/problem.h"
#include "solver/transcription/lifted_terms.h"
#include "solver/transcription/trajectory_variables.h"

namespace dirtrel {

// The output called `name` of `outputs` (a robot with nx states). Throws InputError naming
// the outputs there are when there is no such output (or no outputs at all).
OutputFunction ResolveOutput(const std::shared_ptr<const RobotOutputs>& outputs, int nx,
                             const std::string& name);

// Adds the nominal output terms of `problem` over `vars` to `out`.
void AddOutputTerms(const Problem& problem, const std::shared_ptr<const RobotOutputs>& outputs,
                    TrajectoryVariables* vars, PenalizedProblem* out);

// The robust output obstacles (robust_output_obstacle_residual.h) of `problem`, one term per
// obstacle and knot, over (x_i, S_i); `columns` is the funnel factor's width.
std::vector<LiftedTerm> MakeRobustOutputTerms(const Problem& problem,
                                              const std::shared_ptr<const RobotOutputs>& outputs,
                                              int N, int nx, int columns);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_TRANSCRIPTION_OUTPUT_TRANSCRIPTION_H_
