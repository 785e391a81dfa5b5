// The defaults of a Problem that depend on other fields, on the robot's dimensions or on the
// final number of knots: the one place they are filled. A problem file leaves them empty
// (io/problem_file.h), and PrepareProblem fills them once the robot is loaded and every override
// (command-line flags) is applied, before validation:
//
//   running.x_ref, terminal.x_ref   empty -> goal
//   running.u_ref                   empty -> zeros(nu)
//   robust.E1                       empty -> zeros(nx, nx)   (robust.defined only)
//   robust.Ql, Rl, QNl              empty -> lqr.Q, lqr.R, lqr.QN
//   input_bounds, state_bounds      empty lower / upper -> -inf / +inf vectors (a bound left
//                                   out, or one side of it)
//   obstacles[k] knot ranges        as written (-1 = N - 1) -> 0-based (ResolveKnotRanges),
//   outputs.obstacles[k] ranges     likewise
// (an output cost's empty ref means zeros; the transcription fills it, knowing the output's
// size)
//
// A value that is already there is kept. Member defaults that depend on nothing (knots 51,
// solver.tolerance 1e-6, ...) are in problem.h.
#ifndef DIRTREL_SOLVER_PROBLEM_DEFAULTS_H_
#define DIRTREL_SOLVER_PROBLEM_DEFAULTS_H_

#include "dirtrel/robot_model.h"
#include "solver/problem.h"

namespace dirtrel {

void FillDefaults(const RobotModel& robot, Problem* problem);

// Resolves every obstacle's knot range against problem->knots (ResolveKnotIndex, problem.h):
// [1, -2] becomes [1, N - 2]. An index out of range for N is left as written, for
// ValidateProblem to report.
void ResolveKnotRanges(Problem* problem);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_PROBLEM_DEFAULTS_H_
