// Fuzz target: dirtrel_simulate's flags through ParseSimulateFlags, the parser the program
// calls, and what it builds from the parsed specs without a robot (the sweep's values, the
// disturbance signal).
//
// The input is lines "flag=value" (tests/fuzz/corpus/simulate_flags/); the value of a numeric
// flag must be one gflags would take (a whole int32 number; a decimal for the tolerances),
// else the line is skipped, since gflags refuses it before the parser runs (exit 2). A rejected
// input is an InputError, caught here; everything else is a finding.
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "solver/error.h"
#include "solver/simulation/disturbance_spec.h"
#include "solver/simulation/simulate_flags.h"

namespace {

bool ToInt(const std::string& text, int* out) {
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || value < std::numeric_limits<int>::min() ||
      value > std::numeric_limits<int>::max()) {
    return false;
  }
  *out = static_cast<int>(value);
  return true;
}

bool ToDouble(const std::string& text, double* out) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') return false;
  *out = value;
  return true;
}

// One "flag=value" line into `f`; unknown flags and values gflags would refuse are skipped.
void Set(const std::string& flag, const std::string& value, dirtrel::SimulateFlags* f) {
  std::string* const texts[] = {
      &f->solution,    &f->labels,     &f->problem,     &f->u_lower, &f->u_upper,
      &f->goal,        &f->set,        &f->disturbance, &f->sweep,   &f->sample_parameter,
      &f->angle_state, &f->rate_state, &f->gusts};
  const char* const text_names[] = {
      "solution",    "labels", "problem",          "u_lower",     "u_upper",    "goal", "set",
      "disturbance", "sweep",  "sample_parameter", "angle_state", "rate_state", "gusts"};
  for (size_t i = 0; i < sizeof(texts) / sizeof(texts[0]); ++i) {
    if (flag == text_names[i]) *texts[i] = value;
  }
  if (flag == "seed" && !value.empty() && value[0] != '-') {
    char* end = nullptr;
    errno = 0;
    const unsigned long long seed = std::strtoull(value.c_str(), &end, 10);
    if (*end == '\0' && errno == 0) f->seed = seed;
  }
  if (flag == "substeps") ToInt(value, &f->substeps);
  if (flag == "samples") ToInt(value, &f->samples);
  if (flag == "trials") ToInt(value, &f->trials);
  if (flag == "threads") ToInt(value, &f->threads);
  if (flag == "gust_paths") ToInt(value, &f->gust_paths);
  if (flag == "gust_z") ToDouble(value, &f->gust_z);
  if (flag == "angle_tolerance") ToDouble(value, &f->angle_tolerance);
  if (flag == "rate_tolerance") ToDouble(value, &f->rate_tolerance);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dirtrel::SimulateFlags flags;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    const size_t eq = line.find('=');
    if (eq != std::string::npos) Set(line.substr(0, eq), line.substr(eq + 1), &flags);
    start = end + 1;
  }
  try {
    const dirtrel::SimulateOptions o = dirtrel::ParseSimulateFlags(flags);
    if (!o.sweep.parameter.empty()) o.sweep.Values();
    // The signal of one run of 2 s, one channel per value given (one for the ellipsoids, with
    // D = I as the solution's disturbance set).
    const int nw =
        o.disturbance.values.size() > 0 ? static_cast<int>(o.disturbance.values.size()) : 1;
    const dirtrel::DisturbanceSignal w =
        dirtrel::MakeDisturbance(o.disturbance, nw, Eigen::MatrixXd::Identity(nw, nw), 2.0, o.seed);
    for (double t = 0.0; t <= 2.0; t += 0.25) w.At(t);
  } catch (const dirtrel::InputError&) {
  }
  return 0;
}
