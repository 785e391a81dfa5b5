// SimulateOptions: what one dirtrel_simulate call asks for, as plain values (the program's
// flags parsed; see solver/tools/dirtrel_simulate.cc for their text forms).
//
//   SimulateOptions o;
//   o.solutions = {"out/pendulum_dirtrel/solution.json"};
//   o.problem = "data/problems/pendulum.yaml";
//   o.set = ParseParameterAssignments("m=1.2", "--set");
//   o.out = "out/sim";
//   Simulate(o);   // simulate.h
#ifndef DIRTREL_SOLVER_SIMULATION_SIMULATE_OPTIONS_H_
#define DIRTREL_SOLVER_SIMULATION_SIMULATE_OPTIONS_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solver/simulation/disturbance_spec.h"
#include "solver/simulation/parameter_sweep.h"
#include "solver/simulation/plant_parameters.h"
#include "solver/simulation/sample_spec.h"

namespace dirtrel {

// The gust Monte Carlo (gust_mode.h): --gusts, --gust_z, --trials, --threads, --gust_paths.
struct GustStudyOptions {
  std::vector<double> amplitudes;  // peak horizontal gusts (N); empty: no gust Monte Carlo
  double vertical = 0.05;          // peak vertical gust (N)
  int trials = 100;                // per amplitude
  int threads = 1;                 // the result does not depend on it
  int kept_paths = 0;              // trials 0 .. kept_paths-1 written to gust_paths.csv
  // m: a trial collides when its clearance is below -tolerance; unset: the problem's
  // solver.tolerance.
  std::optional<double> tolerance;
};

struct SimulateOptions {
  std::vector<std::string> solutions;  // solution.json files, simulated under equal conditions
  std::vector<std::string> labels;     // their names in outputs; empty: each plan's method
  std::string problem;                 // problem file (input bounds, goal, path, verdict) or ""
  // Input limits U; non-empty overrides the problem's input_bounds (-inf / inf: unbounded).
  Eigen::VectorXd u_lower, u_upper;
  Eigen::VectorXd goal;          // empty: the problem's goal, else the plan's last knot
  ParameterAssignments set;      // true plant parameters; the controller keeps the plan
  std::string set_text;          // `set` as written, for the printed header
  DisturbanceSpec disturbance;   // default: none
  std::uint64_t seed = 1;        // of random disturbances and parameter samples
  int substeps = 20;             // RK4 substeps per knot interval
  SweepRange sweep;              // parameter empty: no sweep
  int samples = 0;               // funnel samples (0: none)
  SampleSpec sample;             // the parameter drawn per sample
  bool compare = false;          // compare.png: the plans and closed loops overlaid
  GustStudyOptions gusts;        // the gust Monte Carlo (amplitudes empty: none)
  std::string out;               // the output directory (created if missing)
  // The swing-up success criterion (success_criterion.h), used when angle_state or rate_state
  // is not empty or swing_up_tolerance_given; otherwise the verdict is per state, from the
  // problem's `simulation` section or the default goal tolerance.
  double angle_tolerance = 0.1;  // rad
  double rate_tolerance = 1.0;   // state units / s
  bool swing_up_tolerance_given = false;  // --angle_tolerance or --rate_tolerance was given
  // States judged as angles / rates: names or indices, comma-separated, "none", or "" (the
  // state named theta / thetadot).
  std::string angle_state, rate_state;
  std::string plugin_dir;  // colon-separated, searched first
  std::string robot_path;  // non-empty: this plugin file instead of the plan's robot
  bool plot = true;        // the PNG plots (gnuplot)
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_SIMULATE_OPTIONS_H_
