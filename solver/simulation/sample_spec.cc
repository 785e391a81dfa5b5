// ParseSampleSpec: name:lo:hi with both bounds finite numbers (parse_number.h) and lo <= hi
// (sample_spec.h).
#include "solver/simulation/sample_spec.h"

#include <cmath>
#include <vector>

#include "common/split_list.h"
#include "solver/error.h"
#include "solver/io/parse_number.h"

namespace dirtrel {
namespace {

// A finite number: the draws are uniform in [lo, hi].
double ParseBound(const std::string& text) {
  double v = 0.0;
  if (!ParseNumber(text, &v) || !std::isfinite(v)) {
    throw InputError("--sample_parameter: '" + text + "' is not a finite number");
  }
  return v;
}

}  // namespace

SampleSpec ParseSampleSpec(const std::string& text, int samples) {
  SampleSpec spec;
  if (samples < 0) throw InputError("--samples must be positive");
  if (text.empty()) return spec;
  const std::vector<std::string> parts = SplitList(text, ':');
  if (parts.size() != 3 || parts[0].empty()) {
    throw InputError("--sample_parameter=" + text + ": use name:lo:hi, e.g. m:0.8:1.2");
  }
  spec.parameter = parts[0];
  spec.lo = ParseBound(parts[1]);
  spec.hi = ParseBound(parts[2]);
  if (!(spec.hi >= spec.lo)) throw InputError("--sample_parameter: hi must not be below lo");
  if (samples == 0) throw InputError("--sample_parameter needs --samples=N (e.g. 25)");
  return spec;
}

}  // namespace dirtrel
