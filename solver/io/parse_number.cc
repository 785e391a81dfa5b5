#include "solver/io/parse_number.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <regex>

namespace dirtrel {

bool ParseNumber(const std::string& raw, double* out) {
  const size_t begin = raw.find_first_not_of(" \t");
  const size_t end = raw.find_last_not_of(" \t");
  if (begin == std::string::npos) return false;
  const std::string text = raw.substr(begin, end - begin + 1);

  static const std::regex kInf(R"(([-+]?)\.?(inf|Inf|INF))");
  static const std::regex kDecimal(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  static const std::regex kPi(
      R"((-?)\s*(?:(\d+\.?\d*|\.\d+)\s*\*\s*)?pi(?:\s*/\s*(\d+\.?\d*|\.\d+))?)");
  std::smatch match;
  if (std::regex_match(text, match, kInf)) {
    *out = match[1] == "-" ? -std::numeric_limits<double>::infinity()
                           : std::numeric_limits<double>::infinity();
    return true;
  }
  if (std::regex_match(text, kDecimal)) {
    errno = 0;
    const double value = std::strtod(text.c_str(), nullptr);
    if (errno == ERANGE && std::isinf(value)) return false;  // overflow
    *out = value;
    return true;
  }
  if (std::regex_match(text, match, kPi)) {
    const double factor = match[2].matched ? std::strtod(match[2].str().c_str(), nullptr) : 1.0;
    const double divisor = match[3].matched ? std::strtod(match[3].str().c_str(), nullptr) : 1.0;
    if (divisor == 0.0) return false;
    // factor = divisor = 1 gives M_PI exactly; powers of two stay exact.
    const double value = factor * M_PI / divisor;
    *out = match[1] == "-" ? -value : value;
    return true;
  }
  return false;
}

}  // namespace dirtrel
