// dirtrel_simulate: the closed loop of a solved plan on the true nonlinear plant.
//
//   dirtrel_simulate --solution=out/pendulum_dirtrel/solution.json
//       --problem=data/problems/pendulum.yaml --set=m=1.2 --out=out/sim
//   dirtrel_simulate --solution=A/solution.json,B/solution.json --labels=dirtran,dirtrel
//       --problem=data/problems/cartpole.yaml --sweep=mu:0:0.5:0.001 --out=out/sweep
//   dirtrel_simulate --solution=out/pendulum_dirtrel/solution.json
//       --problem=data/problems/pendulum.yaml --samples=25 --sample_parameter=m:0.8:1.2
//       --out=out/funnel
//
// The controller is the plan's u = clamp(u_i - K_i (x(t_i) - x_i), U), held on each interval;
// the plant is the robot's continuous dynamics (RK4 substeps) with the parameters of --set (and
// of a sweep or a sample) and the disturbance of --disturbance (solver/simulation/).
//
// Every run writes DIR/simulation.csv and DIR/simulation.json (simulation_<label>.* for several
// solutions) and prints a verdict line. --sweep adds sweep.csv, sweep.json, sweep.png and a
// printed table; --samples adds funnel.png (funnel_<label>.png), funnel.json and the coverage
// fraction; --compare adds compare.png.
//
// Exit codes: 0 the simulations ran (a failed swing-up is a result, success = false, not an
// error); 2 bad input (unreadable solution or problem file, unknown parameter, malformed
// flag, a missing plugin).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gflags/gflags.h>

#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/json_writer.h"
#include "solver/io/output_directory.h"
#include "solver/io/parse_number.h"
#include "solver/io/problem_file.h"
#include "solver/io/solution_check.h"
#include "solver/io/solution_json.h"
#include "solver/simulation/closed_loop_output.h"
#include "solver/simulation/closed_loop_simulator.h"
#include "solver/simulation/comparison_plot.h"
#include "solver/simulation/disturbance_spec.h"
#include "solver/simulation/funnel_coverage.h"
#include "solver/simulation/funnel_plot.h"
#include "solver/simulation/parameter_sweep.h"
#include "solver/simulation/path_constraints.h"
#include "solver/simulation/plant_parameters.h"
#include "solver/simulation/success_criterion.h"
#include "solver/simulation/sweep_plot.h"
#include "solver/tools/tool_main.h"

DEFINE_string(solution, "",
              "solution.json to simulate; a comma-separated list simulates several (e.g. DIRTRAN "
              "and DIRTREL) under identical conditions. Required.");
DEFINE_string(labels, "", "Names of the solutions in outputs, comma-separated (default: method).");
DEFINE_string(problem, "",
              "Problem file: the actuator limits U (constraints.input_bounds), the goal, and "
              "the robot's model file and options (robot: {plugin: urdf, file: ...}).");
DEFINE_string(u_lower, "", "Input lower bounds, comma-separated (overrides --problem; -inf ok).");
DEFINE_string(u_upper, "", "Input upper bounds, comma-separated (overrides --problem; inf ok).");
DEFINE_string(goal, "",
              "Goal state, comma-separated (overrides --problem; default: the plan's last knot).");
DEFINE_string(set, "",
              "True plant parameters, name=value[,name=value...] (e.g. m=1.2 or mu=0.1); the "
              "controller keeps the plan's K, u, x.");
DEFINE_string(disturbance, "none",
              "none | constant:w1,.. | ellipsoid (uniform in W) | ellipsoid:boundary | "
              "noise:a1,.. (band-limited, peak |w_j| = a_j).");
DEFINE_uint64(seed, 1, "Seed of the random disturbances and parameter samples.");
DEFINE_int32(substeps, 20, "RK4 substeps per knot interval.");
DEFINE_string(sweep, "", "Parameter sweep name:start:stop:step, e.g. mu:0:0.5:0.001.");
DEFINE_int32(samples, 0, "Number of sampled closed-loop runs for the funnel plot (Fig. 2).");
DEFINE_string(sample_parameter, "",
              "Parameter drawn uniformly per sample, name:lo:hi (e.g. m:0.8:1.2).");
DEFINE_bool(compare, false, "Write compare.png: the plans (and their closed loops) overlaid.");
DEFINE_string(out, "out/simulate", "Output directory.");
DEFINE_double(angle_tolerance, 0.1, "Success: |wrap(angle(T) - goal)| <= this (rad).");
DEFINE_double(rate_tolerance, 1.0, "Success: |rate(T) - goal| <= this (rad/s).");
DEFINE_string(angle_state, "",
              "States judged as angles (modulo 2 pi): names or indices, comma-separated, or "
              "none (default: the state named theta).");
DEFINE_string(rate_state, "",
              "States judged as rates: names or indices, comma-separated, or none (default: the "
              "state named thetadot).");
DEFINE_string(plugin_dir, "",
              "Robot plugin directories, colon-separated, searched before $DIRTREL_ROBOT_PATH "
              "and the default directory next to this program (../lib/dirtrel/robots).");
DEFINE_string(robot_path, "", "Load the robot from this plugin file instead of by name.");
DEFINE_bool(plot, true, "Write the PNG plots (needs gnuplot).");

namespace {

using dirtrel::InputError;

constexpr int kExitOk = 0;
using dirtrel::kExitBadInput;

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

double ParseDouble(const std::string& text, const std::string& what) {
  double v = 0.0;
  if (!dirtrel::ParseWholeNumber(text, &v)) {
    throw InputError(what + ": '" + text + "' is not a number");
  }
  return v;
}

Eigen::VectorXd ParseVector(const std::string& text, const std::string& what) {
  const std::vector<std::string> items = SplitList(text);
  Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
  for (size_t i = 0; i < items.size(); ++i) v[i] = ParseDouble(items[i], what);
  return v;
}

std::string Format(double v, const char* format = "%.6g") {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, v);
  return buffer;
}

// One solution and the plant it runs on.
struct Case {
  std::string label, path;
  dirtrel::Solution plan;
  std::shared_ptr<dirtrel::RobotModel> plant;
  std::unique_ptr<dirtrel::ClosedLoopSimulator> simulator;
  Eigen::VectorXd goal;
  dirtrel::SuccessCriterion criterion;
};

// Everything the runs share.
struct Settings {
  Eigen::VectorXd u_lower, u_upper;
  std::string bounds_source;  // where the input limits came from
  dirtrel::ParameterAssignments set;
  dirtrel::DisturbanceSpec disturbance;
  // --problem's state and input bounds and obstacles, checked on every substep of every run.
  bool check_path = false;
  dirtrel::PathConstraints path;
  // --problem's `simulation` section: the per-state verdict (unless --angle_state or
  // --rate_state is given).
  dirtrel::SimulationSpec simulation;
};

// A run's outcome.
struct Trial {
  dirtrel::ClosedLoopTrajectory run;
  dirtrel::Verdict verdict;
  dirtrel::ParameterAssignments plant_parameters;
  std::string disturbance;
};

// The plant as the plan's model, then --set, then `extra` (a sweep value or a sample).
void ConfigurePlant(const Case& c, const Settings& settings,
                    const dirtrel::ParameterAssignments& extra) {
  dirtrel::ApplyParameters(c.plant.get(), c.plan.parameters, c.path + " (parameters)");
  dirtrel::ApplyParameters(c.plant.get(), settings.set, "--set");
  dirtrel::ApplyParameters(c.plant.get(), extra, "plant parameter");
}

Trial RunTrial(const Case& c, const Settings& settings,
               const dirtrel::ParameterAssignments& extra, std::uint64_t seed) {
  ConfigurePlant(c, settings, extra);
  const dirtrel::DisturbanceSignal w = dirtrel::MakeDisturbance(
      settings.disturbance, c.plant->NumDisturbances(), c.plan.D, c.simulator->Duration(), seed);
  Trial t;
  t.run = c.simulator->Simulate(*c.plant, w);
  t.verdict = dirtrel::Judge(c.criterion, t.run.FinalState(), c.goal, t.run.diverged);
  if (settings.check_path) {
    dirtrel::PathConstraints path = settings.path;
    path.knots = c.plan.N;
    const dirtrel::PathReport report =
        dirtrel::CheckPath(path, t.run, c.plan.state_names, c.plan.input_names);
    t.verdict.path_checked = true;
    t.verdict.worst_bound_excess = report.worst_bound_excess;
    t.verdict.min_obstacle_clearance = report.min_obstacle_clearance;
    if (t.verdict.success && !report.ok) {
      t.verdict.success = false;
      t.verdict.reason = "the closed loop breaks a constraint of " + FLAGS_problem + ": " +
                         report.reason;
    }
  }
  for (const dirtrel::ParameterInfo& p : c.plant->Parameters()) {
    t.plant_parameters.emplace_back(p.name, p.value);
  }
  t.disturbance = w.description();
  return t;
}

std::vector<int> ParseStates(const std::string& flag, const char* flag_name,
                             const char* default_name, const std::vector<std::string>& names) {
  if (flag == "none") return {};
  if (flag.empty()) {
    const int i = dirtrel::FindState(names, default_name);
    return i >= 0 ? std::vector<int>{i} : std::vector<int>{};
  }
  std::vector<int> out;
  for (const std::string& item : SplitList(flag)) {
    const int i = dirtrel::FindState(names, item);
    if (i < 0 || i >= static_cast<int>(names.size())) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(std::string("--") + flag_name + "=" + flag + ": no state '" + item +
                       "'; the states are " + known + " (or give 0-based indices)");
    }
    out.push_back(i);
  }
  return out;
}

std::string CriterionText(const Case& c) {
  std::string text;
  const auto& names = c.plan.state_names;
  if (c.criterion.goal_tolerance.size() > 0) {  // per state, from the problem file
    for (int j = 0; j < c.criterion.goal_tolerance.size(); ++j) {
      if (!std::isfinite(c.criterion.goal_tolerance[j])) continue;
      const bool angle = std::find(c.criterion.angle_states.begin(),
                                   c.criterion.angle_states.end(), j) !=
                         c.criterion.angle_states.end();
      const std::string name = j < static_cast<int>(names.size()) ? names[j] : std::to_string(j);
      text += (text.empty() ? "" : ", ") + std::string(angle ? "|wrap(" : "|") + name + " - " +
              Format(c.goal[j], "%.4g") + (angle ? ")" : "") + "| <= " +
              Format(c.criterion.goal_tolerance[j]);
    }
    return text + " at T (" + FLAGS_problem + ", simulation.goal_tolerance)";
  }
  for (int a : c.criterion.angle_states) {
    text += (text.empty() ? "" : ", ") + std::string("|wrap(") + names[a] + " - " +
            Format(c.goal[a], "%.4g") + ")| <= " + Format(c.criterion.angle_tolerance) + " rad";
  }
  for (int r : c.criterion.rate_states) {
    text += (text.empty() ? "" : ", ") + std::string("|") + names[r] + " - " +
            Format(c.goal[r], "%.4g") + "| <= " + Format(c.criterion.rate_tolerance);
  }
  return text + " at T";
}

std::string VerdictLine(const Case& c, const Trial& t) {
  if (c.criterion.goal_tolerance.size() > 0) {
    const int j = t.verdict.worst_state;
    const std::string name = j >= 0 && j < static_cast<int>(c.plan.state_names.size())
                                 ? c.plan.state_names[j]
                                 : std::to_string(j);
    std::string line = c.label + ": " + (t.verdict.success ? "SUCCESS" : "FAILURE") +
                       " (largest final error, relative to its tolerance: " + name + " " +
                       Format(t.verdict.worst_state_error, "%.4g") + "; " + t.verdict.reason + ")";
    if (t.run.diverged) line += " [" + t.run.message + "]";
    return line;
  }
  std::string line = c.label + ": " + (t.verdict.success ? "SUCCESS" : "FAILURE") +
                     " (final angle error " + Format(t.verdict.angle_error, "%.4g") +
                     " rad, rate error " + Format(t.verdict.rate_error, "%.4g") + "; " +
                     t.verdict.reason + ")";
  if (t.run.diverged) line += " [" + t.run.message + "]";
  return line;
}

std::string FileName(const std::string& stem, const std::string& ext, const Case& c,
                     size_t cases) {
  return cases == 1 ? stem + "." + ext : stem + "_" + c.label + "." + ext;
}

void Warn(const std::string& message) { std::fprintf(stderr, "warning: %s\n", message.c_str()); }

// `configuration`: the problem file's model file and robot options (empty without --problem).
std::vector<Case> LoadCases(const Settings& settings, const Eigen::VectorXd& problem_goal,
                            const std::string& problem_robot,
                            const dirtrel::RobotConfiguration& configuration) {
  const std::vector<std::string> paths = SplitList(FLAGS_solution);
  const std::vector<std::string> labels = SplitList(FLAGS_labels);
  if (!labels.empty() && labels.size() != paths.size()) {
    throw InputError("--labels has " + std::to_string(labels.size()) + " names for " +
                     std::to_string(paths.size()) + " solutions");
  }
  dirtrel::ClosedLoopOptions options;
  options.substeps = FLAGS_substeps;
  options.u_lower = settings.u_lower;
  options.u_upper = settings.u_upper;
  std::vector<Case> cases;
  for (size_t k = 0; k < paths.size(); ++k) {
    Case c;
    c.path = paths[k];
    dirtrel::RequireCompleteOutputSet(c.path);
    c.plan = dirtrel::ReadSolutionJson(c.path);
    dirtrel::CheckSolutionNumbers(c.plan, c.path, dirtrel::SolutionUse::kSimulation);
    c.label = labels.empty() ? c.plan.method : labels[k];
    if (c.label.empty()) c.label = "solution" + std::to_string(k);
    for (const Case& other : cases) {
      if (other.label == c.label) c.label += "_" + std::to_string(k);
    }
    if (!problem_robot.empty() && problem_robot != c.plan.robot) {
      throw InputError(c.path + ": robot '" + c.plan.robot + "' but --problem=" + FLAGS_problem +
                       " is for robot '" + problem_robot + "'");
    }
    c.plant = FLAGS_robot_path.empty()
                  ? dirtrel::LoadRobot(c.plan.robot, dirtrel::RobotSearchPath(FLAGS_plugin_dir),
                                       configuration)
                  : dirtrel::LoadRobotFromFile(FLAGS_robot_path, configuration);
    if (c.plant->Name() != c.plan.robot) {
      throw InputError(c.path + ": solved for robot '" + c.plan.robot + "' but --robot_path=" +
                       FLAGS_robot_path + " is robot '" + c.plant->Name() + "'");
    }
    ConfigurePlant(c, settings, {});  // the model's dimensions (the linear robot) first
    if (c.plan.state_names.empty()) c.plan.state_names = c.plant->StateNames();
    if (c.plan.input_names.empty()) c.plan.input_names = c.plant->InputNames();
    c.simulator = std::make_unique<dirtrel::ClosedLoopSimulator>(c.plan, options);
    c.goal = problem_goal.size() > 0 ? problem_goal
                                     : Eigen::VectorXd(c.plan.x.row(c.plan.x.rows() - 1));
    if (!FLAGS_goal.empty()) c.goal = ParseVector(FLAGS_goal, "--goal");
    if (c.goal.size() != c.plan.nx) {
      throw InputError("the goal has " + std::to_string(c.goal.size()) + " entries; " + c.path +
                       " has nx = " + std::to_string(c.plan.nx));
    }
    const bool states_flagged = !FLAGS_angle_state.empty() || !FLAGS_rate_state.empty();
    if (settings.simulation.defined && !states_flagged) {
      // The problem says how to judge: every state against its tolerance.
      c.criterion.goal_tolerance = settings.simulation.goal_tolerance;
      c.criterion.angle_states = settings.simulation.angle_states;
    } else {
      c.criterion.angle_states =
          ParseStates(FLAGS_angle_state, "angle_state", "theta", c.plan.state_names);
      c.criterion.rate_states =
          ParseStates(FLAGS_rate_state, "rate_state", "thetadot", c.plan.state_names);
    }
    c.criterion.angle_tolerance = FLAGS_angle_tolerance;
    c.criterion.rate_tolerance = FLAGS_rate_tolerance;
    if (c.criterion.goal_tolerance.size() == 0 && c.criterion.angle_states.empty() &&
        c.criterion.rate_states.empty()) {
      throw InputError(c.path + ": robot '" + c.plan.robot +
                       "' has no states named theta / thetadot; say which states decide success "
                       "with --angle_state and --rate_state, or give the problem a section "
                       "simulation: {goal_tolerance: [one per state]}");
    }
    dirtrel::CheckCriterion(c.criterion, c.plan.nx);
    cases.push_back(std::move(c));
  }
  return cases;
}

// The single run per solution: simulation.csv / .json and a verdict line.
std::vector<Trial> RunSingle(const std::vector<Case>& cases, const Settings& settings,
                             const std::string& dir) {
  std::vector<Trial> trials;
  for (const Case& c : cases) {
    Trial t = RunTrial(c, settings, {}, FLAGS_seed);
    dirtrel::ClosedLoopRecord record;
    record.label = c.label;
    record.solution_path = c.path;
    record.robot = c.plan.robot;
    record.method = c.plan.method;
    record.state_names = c.plan.state_names;
    record.input_names = c.plan.input_names;
    record.plant_parameters = t.plant_parameters;
    record.disturbance = t.disturbance;
    record.seed = FLAGS_seed;
    record.criterion = c.criterion;
    record.goal = c.goal;
    record.verdict = t.verdict;
    record.run = t.run;
    const std::string csv = dir + "/" + FileName("simulation", "csv", c, cases.size());
    const std::string json = dir + "/" + FileName("simulation", "json", c, cases.size());
    dirtrel::WriteFileAtomically(csv, dirtrel::ClosedLoopCsv(record));
    dirtrel::WriteFileAtomically(json, dirtrel::ClosedLoopJson(record));
    std::printf("%s\n", VerdictLine(c, t).c_str());
    std::printf("  wrote %s, %s\n", csv.c_str(), json.c_str());
    trials.push_back(std::move(t));
  }
  return trials;
}

void RunSweep(const std::vector<Case>& cases, const Settings& settings,
              const dirtrel::SweepRange& range, const std::string& dir) {
  const std::vector<double> values = range.Values();
  std::vector<dirtrel::SweepCurve> curves;
  std::vector<std::vector<double>> rate_errors;
  for (const Case& c : cases) {
    dirtrel::SweepCurve curve;
    curve.label = c.label;
    std::vector<double> rates;
    curve.result = dirtrel::RunSweep(values, [&](double v) {
      const Trial t = RunTrial(c, settings, {{range.parameter, v}}, FLAGS_seed);
      curve.angle_error.push_back(t.verdict.angle_error);
      rates.push_back(t.verdict.rate_error);
      return t.verdict.success;
    });
    curves.push_back(std::move(curve));
    rate_errors.push_back(std::move(rates));
  }

  // sweep.csv
  std::string csv = range.parameter;
  for (const auto& curve : curves) {
    csv += "," + curve.label + "_success," + curve.label + "_angle_error," + curve.label +
           "_rate_error";
  }
  csv += "\n";
  for (size_t k = 0; k < values.size(); ++k) {
    csv += Format(values[k], "%.12g");
    for (size_t c = 0; c < curves.size(); ++c) {
      csv += std::string(",") + (curves[c].result.success[k] ? "1" : "0") + "," +
             Format(curves[c].angle_error[k], "%.10g") + "," + Format(rate_errors[c][k], "%.10g");
    }
    csv += "\n";
  }
  dirtrel::WriteFileAtomically(dir + "/sweep.csv", csv);

  // sweep.json
  dirtrel::JsonWriter w;
  w.BeginObject();
  w.Key("format").String("dirtrel.sweep/1");
  w.Key("parameter").String(range.parameter);
  w.Key("start").Number(range.start);
  w.Key("stop").Number(range.stop);
  w.Key("step").Number(range.step);
  w.Key("disturbance").String(settings.disturbance.text);
  w.Key("seed").Int(static_cast<long long>(FLAGS_seed));
  w.Key("substeps").Int(FLAGS_substeps);
  w.Key("criterion").String(CriterionText(cases[0]));
  w.Key("values").Numbers(values);
  w.Key("curves").BeginArray();
  for (size_t c = 0; c < curves.size(); ++c) {
    const dirtrel::SweepResult& r = curves[c].result;
    w.BeginObject();
    w.Key("label").String(curves[c].label);
    w.Key("solution").String(cases[c].path);
    w.Key("method").String(cases[c].plan.method);
    w.Key("boundary").Number(r.boundary);  // null when the first run failed
    w.Key("first_failure").Number(r.first_failure);  // null when none failed
    w.Key("successes").Int(r.successes);
    w.Key("runs").Int(static_cast<long long>(values.size()));
    std::vector<double> success(r.success.begin(), r.success.end());
    w.Key("success").Numbers(success);
    w.Key("angle_error").Numbers(curves[c].angle_error);
    w.Key("rate_error").Numbers(rate_errors[c]);
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  dirtrel::WriteFileAtomically(dir + "/sweep.json", w.str());

  // The table.
  std::printf("\nsweep of %s from %g to %g step %g (%zu values), disturbance %s\n",
              range.parameter.c_str(), range.start, range.stop, range.step, values.size(),
              settings.disturbance.text.c_str());
  std::printf("success: %s\n", CriterionText(cases[0]).c_str());
  std::printf("%-14s %22s %15s %12s\n", "solution", "all succeed up to", "first failure",
              "successes");
  for (const auto& curve : curves) {
    const dirtrel::SweepResult& r = curve.result;
    std::printf("%-14s %22s %15s %7d/%-4zu\n", curve.label.c_str(),
                r.has_boundary ? Format(r.boundary, "%.12g").c_str() : "none (first fails)",
                r.has_failure ? Format(r.first_failure, "%.12g").c_str() : "none",
                r.successes, values.size());
  }
  for (const auto& curve : curves) {
    std::string changes;
    int shown = 0;
    for (size_t k = 1; k < values.size(); ++k) {
      if (curve.result.success[k] == curve.result.success[k - 1]) continue;
      if (++shown > 8) {
        changes += " ...";
        break;
      }
      changes += std::string(" ") + (curve.result.success[k] ? "success" : "failure") +
                 " from " + Format(values[k], "%.12g") + ";";
    }
    std::printf("  %s: starts with %s at %s;%s\n", curve.label.c_str(),
                curve.result.success[0] ? "success" : "failure",
                Format(values[0], "%.12g").c_str(), changes.empty() ? " no change" : changes.c_str());
  }
  std::printf("wrote %s/sweep.csv, %s/sweep.json", dir.c_str(), dir.c_str());
  if (FLAGS_plot) {
    std::string message;
    const std::string title = cases[0].plan.robot + ": closed-loop success vs " + range.parameter;
    if (dirtrel::PlotSweep(range.parameter, curves, cases[0].criterion.angle_tolerance, title,
                           dir + "/sweep.png", &message)) {
      std::printf(", %s/sweep.png", dir.c_str());
    } else {
      std::printf("\n");
      Warn(message);
    }
  }
  std::printf("\n");
}

// --sample_parameter=name:lo:hi.
struct SampleSpec {
  std::string parameter;  // empty: no parameter is sampled
  double lo = 0.0, hi = 0.0;
};

SampleSpec ParseSampleSpec() {
  SampleSpec spec;
  if (FLAGS_samples < 0) throw InputError("--samples must be positive");
  if (FLAGS_sample_parameter.empty()) return spec;
  std::vector<std::string> parts;
  size_t start = 0;
  const std::string& s = FLAGS_sample_parameter;
  for (size_t colon; (colon = s.find(':', start)) != std::string::npos; start = colon + 1) {
    parts.push_back(s.substr(start, colon - start));
  }
  parts.push_back(s.substr(start));
  if (parts.size() != 3 || parts[0].empty()) {
    throw InputError("--sample_parameter=" + s + ": use name:lo:hi, e.g. m:0.8:1.2");
  }
  spec.parameter = parts[0];
  spec.lo = ParseDouble(parts[1], "--sample_parameter");
  spec.hi = ParseDouble(parts[2], "--sample_parameter");
  if (!(spec.hi >= spec.lo)) throw InputError("--sample_parameter: hi must not be below lo");
  if (FLAGS_samples == 0) throw InputError("--sample_parameter needs --samples=N (e.g. 25)");
  return spec;
}

void RunSamples(const std::vector<Case>& cases, const Settings& settings,
                const SampleSpec& spec, const std::string& dir) {
  const std::string& parameter = spec.parameter;
  const double lo = spec.lo, hi = spec.hi;
  if (parameter.empty() && !settings.disturbance.random()) {
    Warn("--samples without --sample_parameter or a random --disturbance: every sample is the "
         "same run");
  }
  // The parameter values: uniform in [lo, hi], the same for every solution.
  std::mt19937_64 rng(FLAGS_seed);
  std::vector<double> values;
  for (int k = 0; k < FLAGS_samples; ++k) values.push_back(lo + (hi - lo) * dirtrel::UniformDraw(&rng));

  dirtrel::JsonWriter w;
  w.BeginObject();
  w.Key("format").String("dirtrel.funnel_samples/1");
  w.Key("samples").Int(FLAGS_samples);
  w.Key("sample_parameter").String(parameter);
  w.Key("lo").Number(lo);
  w.Key("hi").Number(hi);
  w.Key("disturbance").String(settings.disturbance.text);
  w.Key("seed").Int(static_cast<long long>(FLAGS_seed));
  w.Key("values").Numbers(values);
  w.Key("null_space_tolerance").Number(dirtrel::CoverageOptions().null_space_tolerance);
  w.Key("results").BeginArray();
  std::printf("\n%d samples%s%s, disturbance %s\n", FLAGS_samples,
              parameter.empty() ? "" : (" of " + parameter + " uniform in [").c_str(),
              parameter.empty() ? "" : (Format(lo) + ", " + Format(hi) + "]").c_str(),
              settings.disturbance.text.c_str());
  for (const Case& c : cases) {
    std::vector<dirtrel::ClosedLoopTrajectory> runs;
    std::vector<Eigen::MatrixXd> knot_states;
    std::vector<double> success;
    for (int k = 0; k < FLAGS_samples; ++k) {
      dirtrel::ParameterAssignments extra;
      if (!parameter.empty()) extra.emplace_back(parameter, values[k]);
      Trial t = RunTrial(c, settings, extra, FLAGS_seed + 1 + static_cast<std::uint64_t>(k));
      success.push_back(t.verdict.success ? 1.0 : 0.0);
      knot_states.push_back(t.run.KnotStates());
      runs.push_back(std::move(t.run));
    }
    const int successes = static_cast<int>(std::count(success.begin(), success.end(), 1.0));
    w.BeginObject();
    w.Key("label").String(c.label);
    w.Key("solution").String(c.path);
    w.Key("success").Numbers(success);
    w.Key("successes").Int(successes);
    if (c.plan.E.size() == static_cast<size_t>(c.plan.N)) {
      const dirtrel::FunnelCoverage all =
          dirtrel::MeasureFunnelCoverage(c.plan.E, c.plan.x, knot_states);
      w.Key("coverage").BeginObject(dirtrel::JsonWriter::Layout::kInline);
      w.Key("inside").Int(all.inside).Key("total").Int(all.total);
      w.Key("fraction").Number(all.fraction);
      w.Key("inside_range").Int(all.inside_range);
      w.Key("fraction_range").Number(all.fraction_range);
      w.Key("inside_projection").Int(all.inside_projection);
      w.Key("fraction_projection").Number(all.fraction_projection).EndObject();
      std::vector<double> inside(all.inside_per_knot.begin(), all.inside_per_knot.end());
      w.Key("inside_per_knot").Numbers(inside);
      int max_rank = 0;
      for (const Eigen::MatrixXd& E : c.plan.E) {
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (E + E.transpose()));
        const double top = eig.eigenvalues().cwiseAbs().maxCoeff();
        max_rank = std::max<int>(
            max_rank, static_cast<int>((eig.eigenvalues().array() > 1e-10 * top).count()));
      }
      w.Key("max_rank_E").Int(max_rank);
      std::printf("%s: %d/%d runs succeed\n", c.label.c_str(), successes, FLAGS_samples);
      std::printf("  funnel coverage: %d of %d sampled knot states inside their ellipsoid "
                  "(dx' E^+ dx <= 1, off-plane <= %g): fraction %.4f\n",
                  all.inside, all.total, dirtrel::CoverageOptions().null_space_tolerance,
                  all.fraction);
      std::printf("  looser: within the ellipsoid's extent along its range %d (%.4f); within "
                  "the per-state bands +-sqrt(E_jj) %d (%.4f); largest rank of E_i: %d of %d\n",
                  all.inside_range, all.fraction_range, all.inside_projection,
                  all.fraction_projection, max_rank, c.plan.nx);
      std::string per_knot;
      int knots_with_outside = 0;
      for (int i = 0; i < c.plan.N; ++i) {
        if (all.inside_per_knot[i] < all.total_per_knot[i]) {
          ++knots_with_outside;
          per_knot += " " + std::to_string(i) + ":" + std::to_string(all.inside_per_knot[i]) +
                      "/" + std::to_string(all.total_per_knot[i]);
        }
      }
      if (knots_with_outside > 10) {
        per_knot = " " + std::to_string(knots_with_outside) + " of " + std::to_string(c.plan.N) +
                   " knots (funnel.json: inside_per_knot)";
      }
      std::printf("  knots with samples outside (knot:inside/total):%s\n",
                  per_knot.empty() ? " none" : per_knot.c_str());
    } else {
      w.Key("coverage").Null();
      std::printf("%s: %d/%d runs succeed; no funnel E in %s (solve with robust.D)\n",
                  c.label.c_str(), successes, FLAGS_samples, c.path.c_str());
    }
    w.EndObject();
    if (FLAGS_plot) {
      std::string message;
      const std::string png = dir + "/" + FileName("funnel", "png", c, cases.size());
      std::string title = c.plan.robot + " " + c.label + ": funnel and " +
                          std::to_string(FLAGS_samples) + " closed-loop samples";
      if (!parameter.empty()) title += " (" + parameter + " in [" + Format(lo) + ", " + Format(hi) + "])";
      if (dirtrel::PlotFunnel(c.plan, runs, title, png, &message)) {
        std::printf("  wrote %s\n", png.c_str());
      } else {
        Warn(message);
      }
    }
  }
  w.EndArray();
  w.EndObject();
  dirtrel::WriteFileAtomically(dir + "/funnel.json", w.str());
  std::printf("wrote %s/funnel.json\n", dir.c_str());
}

int Run() {
  if (FLAGS_solution.empty()) {
    throw InputError("--solution is required, e.g. --solution=out/pendulum/solution.json");
  }
  Settings settings;
  settings.set = dirtrel::ParseParameterAssignments(FLAGS_set, "--set");
  settings.disturbance = dirtrel::ParseDisturbanceSpec(FLAGS_disturbance, "--disturbance");
  // Every flag is checked before the first run.
  const dirtrel::SweepRange sweep =
      FLAGS_sweep.empty() ? dirtrel::SweepRange() : dirtrel::ParseSweepRange(FLAGS_sweep, "--sweep");
  const SampleSpec samples = ParseSampleSpec();

  Eigen::VectorXd problem_goal;
  std::string problem_robot;
  dirtrel::RobotConfiguration robot_configuration;
  if (!FLAGS_problem.empty()) {
    const dirtrel::ProblemFile file = dirtrel::LoadProblemFile(FLAGS_problem);
    settings.u_lower = file.problem.input_bounds.lower;
    settings.u_upper = file.problem.input_bounds.upper;
    settings.bounds_source = FLAGS_problem;
    problem_goal = file.problem.goal;
    problem_robot = file.problem.robot;
    robot_configuration = file.problem.robot_configuration;
    settings.check_path = true;
    settings.path = dirtrel::PathConstraintsOf(file.problem);
    settings.simulation = file.problem.simulation;
  }
  if (!FLAGS_u_lower.empty()) settings.u_lower = ParseVector(FLAGS_u_lower, "--u_lower");
  if (!FLAGS_u_upper.empty()) settings.u_upper = ParseVector(FLAGS_u_upper, "--u_upper");
  if (!FLAGS_u_lower.empty() || !FLAGS_u_upper.empty()) settings.bounds_source = "flags";

  std::vector<Case> cases = LoadCases(settings, problem_goal, problem_robot, robot_configuration);
  for (const Case& c : cases) {
    for (const std::string* name : {&sweep.parameter, &samples.parameter}) {  // both const
      if (!name->empty() && !dirtrel::HasParameter(*c.plant, *name)) {
        std::string known;
        for (const auto& p : c.plant->Parameters()) known += (known.empty() ? "" : ", ") + p.name;
        throw InputError("robot '" + c.plan.robot + "' has no parameter '" + *name +
                         "' to sweep or sample; its parameters: " + known);
      }
    }
  }
  const std::string dir = FLAGS_out;
  dirtrel::EnsureDirectory(dir);

  const Case& first = cases[0];
  std::string bounds = "unbounded";
  if (settings.u_lower.size() > 0 || settings.u_upper.size() > 0) {
    bounds = "[";
    for (int j = 0; j < first.plan.nu; ++j) {
      const double l = settings.u_lower.size() ? settings.u_lower[j] : -INFINITY;
      const double u = settings.u_upper.size() ? settings.u_upper[j] : INFINITY;
      bounds += (j ? ", " : "") + Format(l) + ".." + Format(u);
    }
    bounds += "] (" + settings.bounds_source + ")";
  } else {
    Warn("no input bounds: the simulated actuator is unlimited (give --problem, or --u_lower "
         "and --u_upper)");
  }
  std::printf("dirtrel_simulate: %s, %zu solution(s), %d RK4 substeps per interval, input "
              "limits %s\n", first.plan.robot.c_str(), cases.size(), FLAGS_substeps,
              bounds.c_str());
  std::printf("plant: --set '%s', disturbance %s, seed %llu; success: %s\n", FLAGS_set.c_str(),
              settings.disturbance.text.c_str(), static_cast<unsigned long long>(FLAGS_seed),
              CriterionText(first).c_str());

  const std::vector<Trial> trials = RunSingle(cases, settings, dir);
  if (FLAGS_compare) {
    std::vector<dirtrel::ComparedPlan> plans;
    for (size_t k = 0; k < cases.size(); ++k) {
      plans.push_back({cases[k].label, &cases[k].plan, &trials[k].run});
    }
    std::string message;
    const std::string title = first.plan.robot + ": planned (solid) and closed loop (dashed)";
    if (FLAGS_plot && dirtrel::PlotComparison(plans, settings.u_lower, settings.u_upper, title,
                                              dir + "/compare.png", &message)) {
      std::printf("wrote %s/compare.png\n", dir.c_str());
    } else if (FLAGS_plot) {
      Warn(message);
    }
  }
  if (!FLAGS_sweep.empty()) RunSweep(cases, settings, sweep, dir);
  if (FLAGS_samples > 0) RunSamples(cases, settings, samples, dir);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return dirtrel::ToolMain(
      argc, argv,
      "simulates a solved plan and its TVLQR controller on the true nonlinear plant\n"
      "  dirtrel_simulate --solution=DIR/solution.json --problem=FILE [--set=m=1.2]\n"
      "                   [--disturbance=noise:2] [--sweep=mu:0:0.5:0.001]\n"
      "                   [--samples=25 --sample_parameter=m:0.8:1.2] [--out=DIR]\n"
      "exit codes: 0 simulated (a failed swing-up is success=false, still 0), 2 bad input,\n"
      "1 unexpected internal error",
      Run);
}
