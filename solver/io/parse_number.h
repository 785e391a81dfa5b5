// The one number parser for flag and list values ("1.2", "-inf", "3e-2"): the whole text must
// be a number for strtod, in range, and not NaN. Infinities are accepted; callers that need a
// finite value check std::isfinite themselves (an input bound may be -inf, a mass may not).
#ifndef DIRTREL_SOLVER_IO_PARSE_NUMBER_H_
#define DIRTREL_SOLVER_IO_PARSE_NUMBER_H_

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace dirtrel {

inline bool ParseWholeNumber(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* rest = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &rest);
  if (*rest != '\0' || errno == ERANGE || std::isnan(value)) return false;
  *out = value;
  return true;
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_IO_PARSE_NUMBER_H_
