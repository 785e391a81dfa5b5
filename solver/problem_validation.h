// Checking a Problem against its robot, before anything is built from it.
//
// A problem file (io/problem_file.h) is parsed without knowing the robot, so it cannot know that
// the pendulum has nx = 2 states or that a 3 x 3 Q is wrong. Once the robot plugin is loaded:
//
//   ProblemFile file = LoadProblemFile("data/problems/pendulum.yaml");
//   std::shared_ptr<RobotModel> robot = LoadRobot(file.problem.robot, search_path);
//   ApplyRobotParameters(file.problem, robot.get(), &file.lines);  // m, lc, ... in file order
//   FillDefaults(*robot, &file.problem);        // problem_defaults.h: fills the empty defaults
//   ValidateProblem(file.problem, *robot, &file.lines);             // dimensions, definiteness
//
// Parameters come first because they can change the dimensions (the `linear` robot takes nx, nu
// and nw as parameters). Every failure is an InputError (solver/error.h) of the form
//
//   data/problems/pendulum.yaml:23: field 'lqr.R': must be positive definite (...), but its
//   smallest eigenvalue is -0.1; make every eigenvalue > 0 (...)
//
// naming the file, the line (when `lines` knows it; otherwise the nearest enclosing field that it
// knows, or none), the field as written in the problem file, and what to do.
//
// Conventions the checks use (|M| is the largest absolute entry of M):
//   symmetric               |M - M'| <= 1e-9 max(1, |M|)    (every weight matrix must be)
//   positive semidefinite   lambda_min(M) >= -1e-12 max(1, |M|)
//   positive definite       lambda_min(M) > 0
// Errors about definiteness report lambda_min.
//
// Validation accepts a problem before or after FillDefaults (solver/problem_defaults.h, which
// lists every default that an empty field stands for: x_ref, u_ref, E1, Ql, Rl, QNl, bounds),
// and checks only what is given; an obstacle knot range is checked as written or resolved.
//
// Allowed although odd: a problem with no cost term at all (a pure feasibility problem), and a
// minimum-time weight with a fixed duration (T is constant, so the term does nothing).
#ifndef DIRTREL_SOLVER_PROBLEM_VALIDATION_H_
#define DIRTREL_SOLVER_PROBLEM_VALIDATION_H_

#include <map>
#include <string>

#include "dirtrel/robot_model.h"
#include "dirtrel/robot_outputs.h"
#include "solver/problem.h"

namespace dirtrel {

// Field path -> 1-based source line, as recorded by the problem-file parser
// (ProblemFile::lines). Paths are written as in the file: "lqr.R", "time.min",
// "constraints.obstacles[0].radius", "parameters.A[0,2]".
using FieldLines = std::map<std::string, int>;

// Sets problem.parameters on `robot`, in order (a later value overrides an earlier one).
// Throws InputError "<file>:<line>: field 'parameters.<name>': <the robot's message>" when the
// robot rejects a name or a value; the parameters before the rejected one stay set.
void ApplyRobotParameters(const Problem& problem, RobotModel* robot,
                          const FieldLines* lines = nullptr);

// Checks every size against the robot's nx, nu, nw, every weight matrix for symmetry and
// definiteness, the time bounds, the bounds, the obstacles and the solver settings. Throws
// InputError on the first problem found (see above for the form).
void ValidateProblem(const Problem& problem, const RobotModel& robot,
                     const FieldLines* lines = nullptr);
// The same, with the robot's task-space outputs (plugins/loader.h: RobotOutputsOf; nullptr:
// none), against which the output terms (output_terms.h) are checked: every name must be one
// of them (the message lists them), and every vector and weight the output's size. Without
// outputs, a problem with output terms fails.
void ValidateProblem(const Problem& problem, const RobotModel& robot, const RobotOutputs* outputs,
                     const FieldLines* lines = nullptr);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_PROBLEM_VALIDATION_H_
