// The one number syntax of problem files and of command-line values (--set=m=1.2,
// --sweep=mu:0:0.5:0.001, --u_lower=-3):
//
//   decimal     1.5, -2e-3, +4, .5
//   infinity    .inf, -.inf (YAML's spelling), inf, -inf
//   pi          [-][k*]pi[/k]: pi, -pi, 2*pi, pi/2, -pi/2 (pi is M_PI exactly; 2*pi and pi/2
//               are exact as well)
//
// Blanks around the text are ignored. Refused: everything else, including NaN, hexadecimal
// (0x10), a decimal that overflows to infinity (1e999) and a multiple of pi that does (a factor
// of 400 digits). Callers that need a finite value check std::isfinite themselves (an input
// bound may be -inf, a mass may not). Time is linear in the length of the text, stack use
// constant: a scalar may be as long as the file it is in.
#ifndef DIRTREL_SOLVER_IO_PARSE_NUMBER_H_
#define DIRTREL_SOLVER_IO_PARSE_NUMBER_H_

#include <string>

namespace dirtrel {

// Parses `text` (see above) into *out; returns false, leaving *out alone, if it is not a number.
bool ParseNumber(const std::string& text, double* out);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_IO_PARSE_NUMBER_H_
