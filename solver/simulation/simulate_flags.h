// dirtrel_simulate's flags as text -> SimulateOptions (simulate_options.h), every value checked
// before the first run. The program fills SimulateFlags from gflags; the flag parsers' fuzz
// target (tests/fuzz/) fills it from its input, so both go through ParseSimulateFlags.
//
//   SimulateFlags f;
//   f.solution = "out/pendulum/solution.json";
//   f.sweep = "m:0.5:2:0.01";
//   SimulateOptions o = ParseSimulateFlags(f);   // o.sweep.parameter == "m"
//
// Text forms: --solution, --labels comma-separated; --u_lower, --u_upper, --goal
// comma-separated numbers (parse_number.h, -inf and inf allowed); --set name=value,...
// (plant_parameters.h); --disturbance (disturbance_spec.h); --sweep name:start:stop:step
// (parameter_sweep.h); --sample_parameter name:lo:hi (sample_mode.h); --gusts comma-separated
// amplitudes in N (gust_mode.h). Limits (solver/input_limits.h): 1 <= substeps <= kMaxSubsteps,
// 0 <= samples <= kMaxSamples, the tolerances >= 0; 1 to kMaxGustAmplitudes amplitudes, each
// finite and > 0, --gust_z finite and >= 0, 1 <= trials <= kMaxSamples, 1 <= threads <=
// kMaxThreads, 0 <= gust_paths <= trials, --collision_tolerance finite and >= 0; --gusts and a
// --disturbance other than none exclude each other.
#ifndef DIRTREL_SOLVER_SIMULATION_SIMULATE_FLAGS_H_
#define DIRTREL_SOLVER_SIMULATION_SIMULATE_FLAGS_H_

#include <cstdint>
#include <string>

#include "solver/simulation/simulate_options.h"

namespace dirtrel {

// One member per flag of dirtrel_simulate, as given (defaults: SimulateOptions').
struct SimulateFlags {
  std::string solution, labels, problem, u_lower, u_upper, goal, set;
  std::string disturbance = "none";
  std::uint64_t seed = SimulateOptions().seed;
  int substeps = SimulateOptions().substeps;
  std::string sweep;
  int samples = 0;
  std::string sample_parameter;
  bool compare = false;
  // The gust Monte Carlo: --gusts (empty: none), --gust_z, --trials, --threads, --gust_paths.
  std::string gusts;
  double gust_z = GustStudyOptions().vertical;
  int trials = GustStudyOptions().trials;
  int threads = GustStudyOptions().threads;
  int gust_paths = GustStudyOptions().kept_paths;
  double collision_tolerance = 1e-6;
  bool collision_tolerance_given = false;  // else the problem's solver.tolerance
  std::string out = "out/simulate";
  double angle_tolerance = SimulateOptions().angle_tolerance;
  double rate_tolerance = SimulateOptions().rate_tolerance;
  // Whether --angle_tolerance / --rate_tolerance were given (at any value): they ask for the
  // swing-up criterion.
  bool angle_tolerance_given = false, rate_tolerance_given = false;
  std::string angle_state, rate_state, plugin_dir, robot_path;
  bool plot = true;
};

// @throws InputError naming the flag, e.g. "--sweep=mu:0:1: use name:start:stop:step, e.g.
//         --sweep=mu:0:0.5:0.001", "--substeps=0: give 1 to 10000 RK4 substeps per interval".
SimulateOptions ParseSimulateFlags(const SimulateFlags& flags);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_SIMULATE_FLAGS_H_
