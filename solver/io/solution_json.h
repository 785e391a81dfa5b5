// solution.json: a Solution (solver/solution.h) as a JSON file, and back.
//
// The field names are a contract: plotting scripts, the simulator and comparison tools read
// them. Add fields freely; never rename or reshape one without changing "format".
//
//   {
//     "format": "dirtrel.solution/1",
//     "robot": "pendulum", "method": "dirtrel", "integrator": "rk4",
//     "N": 51, "nx": 2, "nu": 1, "nw": 1, "h": 0.04,
//     "t": [0, 0.04, ...],                  N times
//     "x": [[...], ...],                    N x nx        (one row per knot)
//     "u": [[...], ...],                    (N-1) x nu
//     "K": [[[...]]],                       N-1 matrices nu x nx  (TVLQR gains)
//     "P": [[[...]]],                       N matrices nx x nx
//     "E": [[[...]]],                       N matrices nx x nx    (only when D was given)
//     "cost": {"total", "nominal", "robust", "robust_algorithm1"},
//     "max_defect", "max_violation", "converged", "status",
//     "outer_iterations", "inner_iterations", "solve_seconds",
//     "parameters": {"m": 1, ...},          robot parameters, in the robot's order
//     "state_names", "input_names", "disturbance_names",
//     "D", "E1", "Q", "R", "QN", "Ql", "Rl", "QNl",   matrices as arrays of rows, empty as []
//     "robust_rule": "support",
//     "inner_solver": "projected",          DIRTREL's inner solver ("" for DIRTRAN)
//     "formulation": "reduced",             DIRTREL's formulation that ran ("" for DIRTRAN)
//     "formulation_requested": "auto",      the one asked for ("" for DIRTRAN)
//     "kkt": {"stationarity", "complementarity"},   first-order optimality at the result
//                                           (constraints/kkt_residual.h; null: not measured)
//     "derivative_check": {"knots", "agree", "worst_knot", "worst", "error_over_tolerance"},
//                                           only after status max_iterations, stalled,
//                                           infeasible or failed: the plugin's derivatives at
//                                           the result
//                                           (solver/stall_derivative_check.h)
//     "history": [{"iteration", "phase", "cost", "max_violation", "rho",
//                  "inner_iterations", "step_norm", "seconds", "stationarity"}, ...]
//   }
//
// Numbers are written with 17 significant digits and read back bit for bit. NaN (and
// infinity, which JSON cannot express) is written as null and read back as NaN: a Solution
// without D has "robust": null.
//
// Reading uses yaml-cpp (JSON is YAML flow syntax) and checks every field's presence and
// shape against N, nx and nu, so a damaged or hand-edited file fails with a message naming the
// file and the field instead of producing a Solution with mismatched sizes.
#ifndef DIRTREL_SOLVER_IO_SOLUTION_JSON_H_
#define DIRTREL_SOLVER_IO_SOLUTION_JSON_H_

#include <string>

#include "solver/solution.h"

namespace dirtrel {

// The value of the "format" field this code writes and accepts.
inline constexpr char kSolutionFormat[] = "dirtrel.solution/1";

// The document described above (pretty-printed, ending with a newline).
std::string SolutionToJson(const Solution& s);

// Writes SolutionToJson(s) to `path` atomically (io/atomic_file.h).
// @throws InputError naming `path` if it cannot be written.
void WriteSolutionJson(const Solution& s, const std::string& path);

// Reads a file written by WriteSolutionJson.
// @throws InputError "<path>: cannot read: ..." if the file cannot be opened,
//         "<path>: not valid JSON: ..." for a syntax error (e.g. a truncated file), and
//         "<path>: field 'x': ..." for a missing field or one of the wrong type or shape
//         (nested fields are named like 'cost.total' or 'history[3].rho').
Solution ReadSolutionJson(const std::string& path);

// The same for the text of such a file (what ReadSolutionJson parses after reading `path`);
// `path` stands for the file in messages. Also refuses YAML anchors, aliases and tags (yaml-cpp
// reads the text; JSON has none) and sizes beyond the input limits (N, nx, nu, nw).
Solution ParseSolutionJson(const std::string& text, const std::string& path);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_IO_SOLUTION_JSON_H_
