// A number for an error message: up to 10 significant digits, as `std::ostream` writes them
// (1e+300, 0.1, 3.141592654).
#ifndef DIRTREL_COMMON_FORMAT_NUMBER_H_
#define DIRTREL_COMMON_FORMAT_NUMBER_H_

#include <sstream>
#include <string>

namespace dirtrel {

inline std::string FormatNumber(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

}  // namespace dirtrel

#endif  // DIRTREL_COMMON_FORMAT_NUMBER_H_
