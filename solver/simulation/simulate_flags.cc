// ParseSimulateFlags: each flag's text parsed by its own parser, the counts and tolerances
// range-checked (simulate_flags.h).
#include "solver/simulation/simulate_flags.h"

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/format_number.h"
#include "common/split_list.h"
#include "solver/error.h"
#include "solver/input_limits.h"
#include "solver/io/parse_number.h"
#include "solver/simulation/disturbance_spec.h"
#include "solver/simulation/parameter_sweep.h"
#include "solver/simulation/plant_parameters.h"
#include "solver/simulation/sample_spec.h"

namespace dirtrel {
namespace {

// A comma-separated list of numbers; an empty text is the empty vector. At most kMaxDimension
// entries (one per input or state), checked before the vector is built.
Eigen::VectorXd ParseVector(const std::string& text, const std::string& what) {
  const std::vector<std::string> items = SplitList(text);
  if (items.size() > static_cast<size_t>(kMaxDimension)) {
    throw InputError(
        what + ": " + std::to_string(items.size()) + " numbers, more than the " +
        std::to_string(kMaxDimension) +
        " states or inputs a robot may have (docs/problem_files.md, \"Input limits\")");
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
  for (size_t i = 0; i < items.size(); ++i) {
    if (!ParseNumber(items[i], &v[static_cast<Eigen::Index>(i)])) {
      throw InputError(what + ": '" + items[i] + "' is not a number");
    }
  }
  return v;
}

void CheckRange(const char* flag, long long value, long long lo, long long hi,
                const std::string& what) {
  if (value < lo || value > hi) {
    throw InputError(std::string("--") + flag + "=" + std::to_string(value) + ": give " +
                     std::to_string(lo) + " to " + std::to_string(hi) + " " + what +
                     " (docs/problem_files.md, \"Input limits\")");
  }
}

void CheckTolerance(const char* flag, double value) {
  if (!(value >= 0.0)) {
    throw InputError(std::string("--") + flag + "=" + FormatNumber(value) +
                     ": give a tolerance >= 0 (.inf: not judged)");
  }
}

// --gusts: 1 to kMaxGustAmplitudes peak forces, each finite and > 0.
std::vector<double> ParseGustAmplitudes(const std::string& text) {
  const std::vector<std::string> items = SplitList(text);
  if (items.size() > static_cast<size_t>(kMaxGustAmplitudes)) {
    throw InputError("--gusts: " + std::to_string(items.size()) + " amplitudes, more than " +
                     std::to_string(kMaxGustAmplitudes) +
                     " (docs/problem_files.md, \"Input limits\"); run several studies");
  }
  std::vector<double> amplitudes;
  for (const std::string& item : items) {
    double a = 0.0;
    if (!ParseNumber(item, &a) || !(a > 0.0) || !std::isfinite(a) || a > kMaxMagnitude) {
      throw InputError("--gusts=" + text + ": '" + item +
                       "' is not a peak gust force > 0 (N, at most " + kMaxMagnitudeText +
                       "); give comma-separated amplitudes, e.g. --gusts=0.1,0.2,0.3,0.4,0.5");
    }
    amplitudes.push_back(a);
  }
  if (amplitudes.empty()) {
    throw InputError("--gusts=" + text + ": no amplitudes; give e.g. --gusts=0.1,0.2,0.3");
  }
  return amplitudes;
}

}  // namespace

SimulateOptions ParseSimulateFlags(const SimulateFlags& f) {
  if (f.solution.empty()) {
    throw InputError("--solution is required, e.g. --solution=out/pendulum/solution.json");
  }
  CheckRange("substeps", f.substeps, 1, kMaxSubsteps, "RK4 substeps per knot interval");
  CheckRange("samples", f.samples, 0, kMaxSamples, "sampled runs");
  CheckTolerance("angle_tolerance", f.angle_tolerance);
  CheckTolerance("rate_tolerance", f.rate_tolerance);
  CheckRange("trials", f.trials, 1, kMaxSamples, "gust trials per amplitude");
  CheckRange("threads", f.threads, 1, kMaxThreads, "threads");
  CheckRange("gust_paths", f.gust_paths, 0, f.trials, "kept gust paths (at most --trials)");
  if (!(f.gust_z >= 0.0) || !std::isfinite(f.gust_z) || f.gust_z > kMaxMagnitude) {
    throw InputError("--gust_z=" + FormatNumber(f.gust_z) +
                     ": give the vertical gust's peak force, finite and >= 0 (N), e.g. 0.05");
  }
  SimulateOptions o;
  if (!f.gusts.empty()) {
    o.gusts.amplitudes = ParseGustAmplitudes(f.gusts);
    if (f.disturbance != "none" && !f.disturbance.empty()) {
      throw InputError("--gusts with --disturbance=" + f.disturbance +
                       ": the gust Monte Carlo draws its own disturbances; drop --disturbance");
    }
  }
  o.gusts.vertical = f.gust_z;
  o.gusts.trials = f.trials;
  o.gusts.threads = f.threads;
  o.gusts.kept_paths = f.gust_paths;
  if (f.collision_tolerance_given) {
    if (!(f.collision_tolerance >= 0.0) || !std::isfinite(f.collision_tolerance)) {
      throw InputError("--collision_tolerance=" + FormatNumber(f.collision_tolerance) +
                       ": give a depth >= 0 in m that a path may enter an obstacle without "
                       "counting as a collision (default: the problem's solver.tolerance)");
    }
    o.gusts.tolerance = f.collision_tolerance;
  }
  o.solutions = SplitList(f.solution);
  o.labels = SplitList(f.labels);
  o.set = ParseParameterAssignments(f.set, "--set");
  o.set_text = f.set;
  o.disturbance = ParseDisturbanceSpec(f.disturbance, "--disturbance");
  if (!f.sweep.empty()) o.sweep = ParseSweepRange(f.sweep, "--sweep");
  o.samples = f.samples;
  o.sample = ParseSampleSpec(f.sample_parameter, f.samples);
  o.problem = f.problem;
  o.u_lower = ParseVector(f.u_lower, "--u_lower");
  o.u_upper = ParseVector(f.u_upper, "--u_upper");
  o.goal = ParseVector(f.goal, "--goal");
  o.seed = f.seed;
  o.substeps = f.substeps;
  o.compare = f.compare;
  o.out = f.out;
  o.angle_tolerance = f.angle_tolerance;
  o.rate_tolerance = f.rate_tolerance;
  o.swing_up_tolerance_given = f.angle_tolerance_given || f.rate_tolerance_given;
  o.angle_state = f.angle_state;
  o.rate_state = f.rate_state;
  o.plugin_dir = f.plugin_dir;
  o.robot_path = f.robot_path;
  o.plot = f.plot;
  return o;
}

}  // namespace dirtrel
