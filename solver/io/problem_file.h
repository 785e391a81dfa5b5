// Problem files: YAML -> Problem (solver/problem.h).
//
// A problem file says what to solve. The shipped ones are in data/problems/; a minimal one:
//
//   robot: pendulum                  # plugin name (required); or, for a plugin that reads a
//                                    # model file: {plugin: urdf, file: arm.urdf, key: value}
//                                    # (file relative to this file's directory)
//   knots: 51                        # N >= 2 (required)
//   time: {min: 1.0, max: 4.0}       # or {fixed: T} (required)
//   x0: [0, 0]                       # (required)
//   goal: [pi, 0]                    # (required)
//   constraints: {input_bounds: {lower: [-3], upper: [3]}}
//   costs: {minimum_time: 1.0}
//   lqr: {Q: {diag: [10, 1]}, R: [[0.1]], QN: {diag: [100, 100]}}   # (required)
//
// The full schema (every key, its default, its meaning) is documented key by key in
// data/problems/pendulum.yaml and data/problems/cartpole.yaml; in short:
//
//   robot, parameters {name: number | matrix}, method (dirtran | dirtrel),
//   integrator (euler | midpoint | rk4), knots, time {min, max | fixed}, x0, goal,
//   constraints {initial_state, terminal_state, input_bounds {lower, upper},
//                state_bounds {lower, upper}, obstacles [{center, radius, states, knots}]},
//   costs {minimum_time, running {Q, R, x_ref, u_ref, time_weighted}, terminal {Q, x_ref}},
//   lqr {Q, R, QN}, robust {D, E1, Ql, Rl, QNl, rule, weight}, initial_guess {duration},
//   solver {tolerance, max_outer_iterations, max_inner_iterations, threads, initial_rho,
//           rho_growth, max_rho, inequality_method, barrier_mu, barrier_delta}
//
// Values:
//   number   1.5, -2e-3, .inf, -.inf, or a multiple of pi written [-][k*]pi[/k]:
//            pi, -pi, 2*pi, pi/2, -pi/2 (pi is M_PI exactly, 2*pi and pi/2 exact as well)
//   vector   a list of numbers: [0, pi]
//   matrix   a list of rows, [[10, 0], [0, 1]], or its diagonal, {diag: [10, 1]}; a 1 x 1
//            matrix is [[0.1]] or {diag: [0.1]}. A bare number or a flat list is refused (is
//            [10, 1] a row, a column or a diagonal?).
//   parameters: a matrix-valued parameter M expands to the entries "M[i,j]" (0-based), row by
//            row, in document order with the other parameters (the `linear` robot's A, B, G).
//
// Defaults: a key that is absent keeps the Problem's member default (problem.h). Defaults that
// depend on other fields (x_ref = goal, robust Ql, Rl, QNl = lqr Q, R, QN), on the robot's
// dimensions (u_ref, E1 zeros, absent bounds unbounded) or on the final `knots` (obstacle knot
// ranges, kept as written: negative indices count from the end, -1 = N - 1; absent: every
// knot) are left empty here, since flags may still override what they depend on;
// FillDefaults (solver/problem_defaults.h) fills them all.
//
// What this layer checks: YAML syntax, unknown or duplicate keys at every level (typos in a
// weight name must not silently fall back to a default), types, required fields, ragged
// matrices. What it cannot check without the robot (sizes, definiteness) is ValidateProblem's
// job. Every error is an InputError "<file>:<line>[:<col>]: ..." naming the field and the fix:
//
//   pendulum.yaml:17: unknown key 'Qq' in 'costs.running'; known keys: Q, R, x_ref, u_ref,
//   time_weighted. Did you mean 'Q'?
#ifndef DIRTREL_SOLVER_IO_PROBLEM_FILE_H_
#define DIRTREL_SOLVER_IO_PROBLEM_FILE_H_

#include <map>
#include <string>

#include "solver/problem.h"

namespace dirtrel {

// A parsed problem and where each field was written, for the messages of later checks
// (ValidateProblem, ApplyRobotParameters take `&lines`).
struct ProblemFile {
  Problem problem;
  // Field path -> 1-based line. Paths join map keys with '.' and list elements with [i]:
  // "lqr.R", "lqr.R[0]" (a row), "lqr.R[0][0]", "constraints.obstacles[1].radius",
  // "goal[0]"; expanded matrix parameters are "parameters.A[0,2]".
  std::map<std::string, int> lines;
};

// Reads and parses the problem file at `path`; problem.source = path. Throws InputError if the
// file cannot be read or its content is not a valid problem file (see above).
ProblemFile LoadProblemFile(const std::string& path);

// Parses problem-file text; `source_name` stands for the file in messages and Problem::source.
ProblemFile ParseProblemYaml(const std::string& text, const std::string& source_name);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_IO_PROBLEM_FILE_H_
