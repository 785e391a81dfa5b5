#include "solver/simulation/parameter_sweep.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/split_list.h"
#include "solver/error.h"
#include "solver/io/parse_number.h"

namespace dirtrel {
namespace {

double Round12(double v) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.12g", v);
  return std::strtod(text, nullptr);
}

bool ParseFiniteNumber(const std::string& text, double* out) {
  return ParseNumber(text, out) && std::isfinite(*out);
}

}  // namespace

std::vector<double> SweepRange::Values() const {
  std::vector<double> values;
  const double count = std::floor((stop - start) / step + 1e-9);
  for (long k = 0; k <= static_cast<long>(count); ++k) values.push_back(Round12(start + k * step));
  return values;
}

SweepRange ParseSweepRange(const std::string& text, const std::string& what) {
  const std::vector<std::string> parts = SplitList(text, ':');
  const std::string usage = what + "=" + text + ": use name:start:stop:step, e.g. " + what +
                            "=mu:0:0.5:0.001";
  if (parts.size() != 4 || parts[0].empty()) throw InputError(usage);
  SweepRange r;
  r.parameter = parts[0];
  if (!ParseFiniteNumber(parts[1], &r.start) || !ParseFiniteNumber(parts[2], &r.stop) ||
      !ParseFiniteNumber(parts[3], &r.step)) {
    throw InputError(usage + " (start, stop and step must be numbers)");
  }
  if (!(r.step > 0.0)) throw InputError(usage + " (the step must be positive)");
  if (r.stop < r.start) throw InputError(usage + " (stop must not be below start)");
  if ((r.stop - r.start) / r.step > 1e6) throw InputError(usage + " (more than 1e6 values)");
  return r;
}

SweepResult SweepBoundary(const std::vector<double>& values, const std::vector<bool>& success) {
  if (values.size() != success.size()) {
    throw InputError("sweep: " + std::to_string(values.size()) + " values but " +
                     std::to_string(success.size()) + " verdicts");
  }
  SweepResult r;
  r.values = values;
  r.success = success;
  r.boundary = NAN;
  r.first_failure = NAN;
  for (size_t k = 0; k < values.size(); ++k) {
    if (success[k]) {
      ++r.successes;
      if (!r.has_failure) {
        r.has_boundary = true;
        r.boundary = values[k];
      }
    } else if (!r.has_failure) {
      r.has_failure = true;
      r.first_failure = values[k];
    }
  }
  return r;
}

SweepResult RunSweep(const std::vector<double>& values,
                     const std::function<bool(double)>& trial) {
  std::vector<bool> success;
  success.reserve(values.size());
  for (double v : values) success.push_back(trial(v));
  return SweepBoundary(values, success);
}

}  // namespace dirtrel
