#include "solver/simulation/simulation_case.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "common/join.h"
#include "common/split_list.h"
#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/io/output_directory.h"
#include "solver/io/problem_file.h"
#include "solver/io/solution_check.h"
#include "solver/io/solution_json.h"
#include "solver/simulation/disturbance_signal.h"

namespace dirtrel {
namespace {

// The states named or indexed by `flag` ("theta,1", "none", or "" for `default_name`).
std::vector<int> ParseStates(const std::string& flag, const char* flag_name,
                             const char* default_name, const std::vector<std::string>& names) {
  if (flag == "none") return {};
  if (flag.empty()) {
    const int i = FindState(names, default_name);
    return i >= 0 ? std::vector<int>{i} : std::vector<int>{};
  }
  std::vector<int> out;
  for (const std::string& item : SplitList(flag)) {
    const int i = FindState(names, item);
    if (i < 0 || i >= static_cast<int>(names.size())) {
      throw InputError(std::string("--") + flag_name + "=" + flag + ": no state '" + item +
                       "'; the states are " + Join(names) + " (or give 0-based indices)");
    }
    out.push_back(i);
  }
  return out;
}

}  // namespace

void ConfigurePlant(const SimulationCase& c, const SimulationSettings& settings,
                    const ParameterAssignments& extra) {
  ApplyParameters(c.plant.get(), c.plan.parameters, c.path + " (parameters)");
  ApplyParameters(c.plant.get(), settings.options.set, "--set");
  ApplyParameters(c.plant.get(), extra, "plant parameter");
}

SimulationSettings SimulationSettingsOf(const SimulateOptions& options) {
  SimulationSettings settings;
  settings.options = options;
  if (!options.problem.empty()) {
    const ProblemFile file = LoadProblemFile(options.problem);
    settings.u_lower = file.problem.input_bounds.lower;
    settings.u_upper = file.problem.input_bounds.upper;
    settings.bounds_source = options.problem;
    settings.problem_goal = file.problem.goal;
    settings.problem_robot = file.problem.robot;
    settings.robot_configuration = file.problem.robot_configuration;
    settings.check_path = true;
    settings.path = PathConstraintsOf(file.problem);
    settings.simulation = file.problem.simulation;
  }
  if (options.u_lower.size() > 0) settings.u_lower = options.u_lower;
  if (options.u_upper.size() > 0) settings.u_upper = options.u_upper;
  if (options.u_lower.size() > 0 || options.u_upper.size() > 0) settings.bounds_source = "flags";
  return settings;
}

std::vector<SimulationCase> LoadSimulationCases(const SimulationSettings& settings) {
  const SimulateOptions& o = settings.options;
  if (!o.labels.empty() && o.labels.size() != o.solutions.size()) {
    throw InputError("--labels has " + std::to_string(o.labels.size()) + " names for " +
                     std::to_string(o.solutions.size()) + " solutions");
  }
  ClosedLoopOptions options;
  options.substeps = o.substeps;
  options.u_lower = settings.u_lower;
  options.u_upper = settings.u_upper;
  std::vector<SimulationCase> cases;
  for (size_t k = 0; k < o.solutions.size(); ++k) {
    SimulationCase c;
    c.path = o.solutions[k];
    RequireCompleteOutputSet(c.path);
    c.plan = ReadSolutionJson(c.path);
    CheckSolutionNumbers(c.plan, c.path, SolutionUse::kSimulation);
    c.label = o.labels.empty() ? c.plan.method : o.labels[k];
    if (c.label.empty()) c.label = "solution" + std::to_string(k);
    for (const SimulationCase& other : cases) {
      if (other.label == c.label) c.label += "_" + std::to_string(k);
    }
    if (!settings.problem_robot.empty() && settings.problem_robot != c.plan.robot) {
      throw InputError(c.path + ": robot '" + c.plan.robot + "' but --problem=" + o.problem +
                       " is for robot '" + settings.problem_robot + "'");
    }
    c.plant = o.robot_path.empty()
                  ? LoadRobot(c.plan.robot, RobotSearchPath(o.plugin_dir),
                              settings.robot_configuration)
                  : LoadRobotFromFile(o.robot_path, settings.robot_configuration);
    if (c.plant->Name() != c.plan.robot) {
      throw InputError(c.path + ": solved for robot '" + c.plan.robot + "' but --robot_path=" +
                       o.robot_path + " is robot '" + c.plant->Name() + "'");
    }
    ConfigurePlant(c, settings, {});  // the model's dimensions (the linear robot) first
    if (c.plan.state_names.empty()) c.plan.state_names = c.plant->StateNames();
    if (c.plan.input_names.empty()) c.plan.input_names = c.plant->InputNames();
    c.simulator = std::make_unique<ClosedLoopSimulator>(c.plan, options);
    c.goal = settings.problem_goal.size() > 0 ? settings.problem_goal
                                              : Eigen::VectorXd(c.plan.x.row(c.plan.x.rows() - 1));
    if (o.goal.size() > 0) c.goal = o.goal;
    if (c.goal.size() != c.plan.nx) {
      throw InputError("the goal has " + std::to_string(c.goal.size()) + " entries; " + c.path +
                       " has nx = " + std::to_string(c.plan.nx));
    }
    const bool swing_up =
        !o.angle_state.empty() || !o.rate_state.empty() || o.swing_up_tolerance_given;
    if (swing_up) {
      // The swing-up criterion the flags ask for (the other of the two defaults to the state
      // named theta / thetadot, if any).
      c.criterion.angle_states =
          ParseStates(o.angle_state, "angle_state", "theta", c.plan.state_names);
      c.criterion.rate_states =
          ParseStates(o.rate_state, "rate_state", "thetadot", c.plan.state_names);
      c.criterion_source = "swing-up flags";
      if (c.criterion.angle_states.empty() && c.criterion.rate_states.empty()) {
        throw InputError(c.path +
                         ": the swing-up criterion (--angle_state, --rate_state, "
                         "--angle_tolerance, --rate_tolerance) judges no state of robot '" +
                         c.plan.robot + "' (states " + Join(c.plan.state_names) +
                         "; none named theta / thetadot, or both flags none); name them with "
                         "--angle_state and --rate_state, or drop these flags for the "
                         "problem's per-state verdict (docs/problem_files.md, \"Closed-loop "
                         "verdict\")");
      }
    } else {
      // The problem says how to judge: every state against its tolerance, from the
      // `simulation` section or the default.
      c.criterion.goal_tolerance = settings.simulation.goal_tolerance;
      c.criterion.angle_states = settings.simulation.angle_states;
      const std::string where = o.problem.empty() ? std::string("no --problem") : o.problem;
      if (c.criterion.goal_tolerance.size() == 0) {
        c.criterion.goal_tolerance = DefaultGoalTolerance(c.plan.nx);
        c.criterion_source = where + ": the default goal tolerance " +
                             FormatValue(kDefaultGoalTolerance) + " per state";
      } else {
        c.criterion_source = where + ", simulation.goal_tolerance";
      }
    }
    c.criterion.angle_tolerance = o.angle_tolerance;
    c.criterion.rate_tolerance = o.rate_tolerance;
    CheckCriterion(c.criterion, c.plan.nx);
    cases.push_back(std::move(c));
  }
  return cases;
}

SimulationTrial RunTrial(const SimulationCase& c, const SimulationSettings& settings,
                         const ParameterAssignments& extra, std::uint64_t seed) {
  ConfigurePlant(c, settings, extra);
  const DisturbanceSignal w =
      MakeDisturbance(settings.options.disturbance, c.plant->NumDisturbances(), c.plan.D,
                      c.simulator->Duration(), seed);
  SimulationTrial t;
  t.run = c.simulator->Simulate(*c.plant, w);
  t.verdict = Judge(c.criterion, t.run.FinalState(), c.goal, t.run.diverged);
  if (settings.check_path) {
    PathConstraints path = settings.path;
    path.knots = c.plan.N;
    const PathReport report = CheckPath(path, t.run, c.plan.state_names, c.plan.input_names);
    t.verdict.path_checked = true;
    t.verdict.worst_bound_excess = report.worst_bound_excess;
    t.verdict.min_obstacle_clearance = report.min_obstacle_clearance;
    if (t.verdict.success && !report.ok) {
      t.verdict.success = false;
      t.verdict.reason = "the closed loop breaks a constraint of " + settings.options.problem +
                         ": " + report.reason;
    }
  }
  for (const ParameterInfo& p : c.plant->Parameters()) {
    t.plant_parameters.emplace_back(p.name, p.value);
  }
  t.disturbance = w.description();
  return t;
}

std::string CriterionText(const SimulationCase& c, const SimulationSettings& settings) {
  std::string text;
  const auto& names = c.plan.state_names;
  if (c.criterion.goal_tolerance.size() > 0) {  // per state, from the problem file
    for (int j = 0; j < c.criterion.goal_tolerance.size(); ++j) {
      if (!std::isfinite(c.criterion.goal_tolerance[j])) continue;
      const bool angle = std::find(c.criterion.angle_states.begin(), c.criterion.angle_states.end(),
                                   j) != c.criterion.angle_states.end();
      const std::string name = j < static_cast<int>(names.size()) ? names[j] : std::to_string(j);
      text += (text.empty() ? "" : ", ") + std::string(angle ? "|wrap(" : "|") + name + " - " +
              FormatValue(c.goal[j], "%.4g") + (angle ? ")" : "") +
              "| <= " + FormatValue(c.criterion.goal_tolerance[j]);
    }
    return text + " at T (" + c.criterion_source + ")";
  }
  for (int a : c.criterion.angle_states) {
    text += (text.empty() ? "" : ", ") + std::string("|wrap(") + names[a] + " - " +
            FormatValue(c.goal[a], "%.4g") + ")| <= " + FormatValue(c.criterion.angle_tolerance) +
            " rad";
  }
  for (int r : c.criterion.rate_states) {
    text += (text.empty() ? "" : ", ") + std::string("|") + names[r] + " - " +
            FormatValue(c.goal[r], "%.4g") + "| <= " + FormatValue(c.criterion.rate_tolerance);
  }
  return text + " at T";
}

std::string VerdictLine(const SimulationCase& c, const SimulationTrial& t) {
  if (c.criterion.goal_tolerance.size() > 0) {
    const int j = t.verdict.worst_state;
    const std::string name = j >= 0 && j < static_cast<int>(c.plan.state_names.size())
                                 ? c.plan.state_names[j]
                                 : std::to_string(j);
    std::string line = c.label + ": " + (t.verdict.success ? "SUCCESS" : "FAILURE") +
                       " (largest final error, relative to its tolerance: " + name + " " +
                       FormatValue(t.verdict.worst_state_error, "%.4g") + "; " + t.verdict.reason +
                       ")";
    if (t.run.diverged) line += " [" + t.run.message + "]";
    return line;
  }
  std::string line = c.label + ": " + (t.verdict.success ? "SUCCESS" : "FAILURE") +
                     " (final angle error " + FormatValue(t.verdict.angle_error, "%.4g") +
                     " rad, rate error " + FormatValue(t.verdict.rate_error, "%.4g") + "; " +
                     t.verdict.reason + ")";
  if (t.run.diverged) line += " [" + t.run.message + "]";
  return line;
}

std::string OutputFileName(const std::string& stem, const std::string& ext, const SimulationCase& c,
                           size_t cases) {
  return cases == 1 ? stem + "." + ext : stem + "_" + c.label + "." + ext;
}

std::string FormatValue(double v, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, v);
  return buffer;
}

void Warn(const std::string& message) { std::fprintf(stderr, "warning: %s\n", message.c_str()); }

}  // namespace dirtrel
