// Defaults that depend on the robot's dimensions or on the final number of knots, filled once
// the robot is loaded and every override (command-line flags) is applied, before validation:
// an absent E1 becomes zeros(nx, nx), an absent running-cost u_ref zeros(nu), absent bounds
// become +-infinity vectors of the right size, and obstacle knot ranges are resolved.
#ifndef DIRTREL_SOLVER_PROBLEM_DEFAULTS_H_
#define DIRTREL_SOLVER_PROBLEM_DEFAULTS_H_

#include "dirtrel/robot_model.h"
#include "solver/problem.h"

namespace dirtrel {

void FillRobotDefaults(const RobotModel& robot, Problem* problem);

// Resolves every obstacle's knot range against problem->knots (ResolveKnotIndex, problem.h):
// [1, -2] becomes [1, N - 2]. An index out of range for N is left as written, for
// ValidateProblem to report.
void ResolveKnotRanges(Problem* problem);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_PROBLEM_DEFAULTS_H_
