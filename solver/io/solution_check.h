// Checking that a solution.json read back (io/solution_json.h) can drive a warm start or a
// closed-loop simulation. The reader checks the JSON's shape; this checks the numbers, with
// one rule for every tool that reads a plan (dirtrel_solve --initial_guess, dirtrel_simulate
// --solution):
//
//   h          finite, > 0, and (N - 1) h <= kMaxMagnitude
//   x, u       N x nx and (N-1) x nu, every entry finite with |v| <= kMaxMagnitude
//   K          (gains only) N-1 matrices nu x nx, the same rule
//
// A null in the file reads as NaN and is reported as "null or NaN". The message names the
// file, the field, the knot and the entry (with the state or input name when the file has
// it), e.g.
//
//   out/p/solution.json: field 'x' knot 3 entry 1 (thetadot) is null or NaN; every entry
//   must be a finite number of magnitude at most 1e+09; the plan is damaged: solve again
//
// (limits in solver/input_limits.h).
#ifndef DIRTREL_SOLVER_IO_SOLUTION_CHECK_H_
#define DIRTREL_SOLVER_IO_SOLUTION_CHECK_H_

#include <string>

#include "solver/solution.h"

namespace dirtrel {

enum class SolutionUse { kInitialGuess, kSimulation };

// @throws InputError on the first entry that breaks the rule above; kSimulation also checks K.
void CheckSolutionNumbers(const Solution& s, const std::string& source, SolutionUse use);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_IO_SOLUTION_CHECK_H_
