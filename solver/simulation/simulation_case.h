// The pieces every dirtrel_simulate mode shares: the solutions loaded with their plants
// (SimulationCase), what the runs have in common (SimulationSettings), and one closed-loop
// trial with its verdict (SimulationTrial, RunTrial).
//
//   SimulationSettings settings = SimulationSettingsOf(options);   // reads options.problem
//   std::vector<SimulationCase> cases = LoadSimulationCases(settings);
//   SimulationTrial t = RunTrial(cases[0], settings, {{"m", 1.2}}, options.seed);
//   std::printf("%s\n", VerdictLine(cases[0], t).c_str());
#ifndef DIRTREL_SOLVER_SIMULATION_SIMULATION_CASE_H_
#define DIRTREL_SOLVER_SIMULATION_SIMULATION_CASE_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dirtrel/robot_configuration.h"
#include "dirtrel/robot_model.h"
#include "solver/problem.h"
#include "solver/simulation/closed_loop_simulator.h"
#include "solver/simulation/path_constraints.h"
#include "solver/simulation/plant_parameters.h"
#include "solver/simulation/simulate_options.h"
#include "solver/simulation/success_criterion.h"
#include "solver/solution.h"

namespace dirtrel {

// Everything the runs share: the options, and what the problem file (if any) adds.
struct SimulationSettings {
  SimulateOptions options;
  Eigen::VectorXd u_lower, u_upper;  // the input limits in force (empty: unbounded)
  std::string bounds_source;         // where they came from: the problem file or "flags"
  Eigen::VectorXd problem_goal;      // empty without a problem
  std::string problem_robot;         // empty without a problem
  // The problem's model file and robot options (empty without a problem): solution files
  // record the robot's name only.
  RobotConfiguration robot_configuration;
  // The problem's state and input bounds and obstacles, checked on every substep of every run.
  bool check_path = false;
  PathConstraints path;
  // The problem's `simulation` section: the per-state verdict (unless angle_state or
  // rate_state is given). Not defined, or without goal_tolerance: DefaultGoalTolerance.
  SimulationSpec simulation;
};

// Reads options.problem (when given) and applies the u_lower / u_upper overrides.
// @throws InputError for an unreadable or malformed problem file.
SimulationSettings SimulationSettingsOf(const SimulateOptions& options);

// One solution and the plant it runs on.
struct SimulationCase {
  std::string label, path;
  Solution plan;
  std::shared_ptr<RobotModel> plant;
  std::unique_ptr<ClosedLoopSimulator> simulator;
  Eigen::VectorXd goal;
  SuccessCriterion criterion;
  std::string criterion_source;  // where the criterion came from, for CriterionText
};

// Loads every options.solutions file, its robot plugin and simulator, its goal and success
// criterion (the swing-up one with options.angle_state / rate_state; otherwise per state, from
// the problem's `simulation` section or DefaultGoalTolerance). Labels are unique (a repeated one
// gets "_<k>"). @throws InputError or PluginError for an unreadable solution, a robot mismatch, a
// goal of the wrong size, unknown states.
std::vector<SimulationCase> LoadSimulationCases(const SimulationSettings& settings);

// Sets c's plant to the plan's parameters, then options.set, then `extra` (a sweep value or a
// sample). @throws InputError if the robot refuses one.
void ConfigurePlant(const SimulationCase& c, const SimulationSettings& settings,
                    const ParameterAssignments& extra);

// A run's outcome.
struct SimulationTrial {
  ClosedLoopTrajectory run;
  Verdict verdict;
  ParameterAssignments plant_parameters;  // the plant's parameters during the run
  std::string disturbance;                // its description
};

// The closed loop of `c` on its plant with the plan's parameters, then options.set, then
// `extra` (a sweep value or a sample), under options.disturbance drawn with `seed`; judged by
// c.criterion and, with a problem, along its path constraints.
SimulationTrial RunTrial(const SimulationCase& c, const SimulationSettings& settings,
                         const ParameterAssignments& extra, std::uint64_t seed);

// The success criterion in words: "|wrap(theta - 3.142)| <= 0.1 rad, |thetadot - 0| <= 1 at T"
// (swing-up), "|x - 0| <= 0.1, ... at T (<problem>: the default goal tolerance 0.1 per state)".
std::string CriterionText(const SimulationCase& c, const SimulationSettings& settings);

// "<label>: SUCCESS (final angle error ..., rate error ...; <reason>)".
std::string VerdictLine(const SimulationCase& c, const SimulationTrial& t);

// "<stem>.<ext>" for one solution, "<stem>_<label>.<ext>" for several.
std::string OutputFileName(const std::string& stem, const std::string& ext, const SimulationCase& c,
                           size_t cases);

// "%.6g" (or `format`) of v.
std::string FormatValue(double v, const char* format = "%.6g");

// "warning: <message>" on stderr.
void Warn(const std::string& message);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_SIMULATION_CASE_H_
