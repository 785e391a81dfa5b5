#include "solver/simulation/simulate.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "common/join.h"
#include "solver/error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/output_directory.h"
#include "solver/simulation/closed_loop_output.h"
#include "solver/simulation/comparison_plot.h"
#include "solver/simulation/gust_mode.h"
#include "solver/simulation/sample_mode.h"
#include "solver/simulation/simulation_case.h"
#include "solver/simulation/sweep_mode.h"

namespace dirtrel {
namespace {

// The swept and the sampled parameter must exist on every plant.
void CheckParameterNames(const std::vector<SimulationCase>& cases, const SimulateOptions& o) {
  for (const SimulationCase& c : cases) {
    for (const std::string* name : {&o.sweep.parameter, &o.sample.parameter}) {
      if (!name->empty() && !HasParameter(*c.plant, *name)) {
        std::vector<std::string> known;
        for (const auto& p : c.plant->Parameters()) known.push_back(p.name);
        throw InputError("robot '" + c.plan.robot + "' has no parameter '" + *name +
                         "' to sweep or sample; its parameters: " + Join(known));
      }
    }
  }
}

// The two header lines: robot, solutions, substeps, input limits; plant, disturbance, verdict.
void PrintHeader(const std::vector<SimulationCase>& cases, const SimulationSettings& settings) {
  const SimulateOptions& o = settings.options;
  const SimulationCase& first = cases[0];
  std::string bounds = "unbounded";
  if (settings.u_lower.size() > 0 || settings.u_upper.size() > 0) {
    bounds = "[";
    for (int j = 0; j < first.plan.nu; ++j) {
      const double l = settings.u_lower.size() ? settings.u_lower[j] : -INFINITY;
      const double u = settings.u_upper.size() ? settings.u_upper[j] : INFINITY;
      bounds += (j ? ", " : "") + FormatValue(l) + ".." + FormatValue(u);
    }
    bounds += "] (" + settings.bounds_source + ")";
  } else {
    Warn(
        "no input bounds: the simulated actuator is unlimited (give --problem, or --u_lower "
        "and --u_upper)");
  }
  std::printf(
      "dirtrel_simulate: %s, %zu solution(s), %d RK4 substeps per interval, input "
      "limits %s\n",
      first.plan.robot.c_str(), cases.size(), o.substeps, bounds.c_str());
  std::printf("plant: --set '%s', disturbance %s, seed %llu; success: %s\n", o.set_text.c_str(),
              o.disturbance.text.c_str(), static_cast<unsigned long long>(o.seed),
              CriterionText(first, settings).c_str());
}

// The single run per solution: simulation.csv / .json and a verdict line.
std::vector<SimulationTrial> RunSingle(const std::vector<SimulationCase>& cases,
                                       const SimulationSettings& settings) {
  const SimulateOptions& o = settings.options;
  std::vector<SimulationTrial> trials;
  for (const SimulationCase& c : cases) {
    SimulationTrial t = RunTrial(c, settings, {}, o.seed);
    ClosedLoopRecord record;
    record.label = c.label;
    record.solution_path = c.path;
    record.robot = c.plan.robot;
    record.method = c.plan.method;
    record.state_names = c.plan.state_names;
    record.input_names = c.plan.input_names;
    record.plant_parameters = t.plant_parameters;
    record.disturbance = t.disturbance;
    record.seed = o.seed;
    record.criterion = c.criterion;
    record.goal = c.goal;
    record.verdict = t.verdict;
    record.run = t.run;
    const std::string csv = o.out + "/" + OutputFileName("simulation", "csv", c, cases.size());
    const std::string json = o.out + "/" + OutputFileName("simulation", "json", c, cases.size());
    WriteFileAtomically(csv, ClosedLoopCsv(record));
    WriteFileAtomically(json, ClosedLoopJson(record));
    std::printf("%s\n", VerdictLine(c, t).c_str());
    std::printf("  wrote %s, %s\n", csv.c_str(), json.c_str());
    trials.push_back(std::move(t));
  }
  return trials;
}

// compare.png: every plan (solid) and its closed loop (dashed).
void RunCompareMode(const std::vector<SimulationCase>& cases,
                    const std::vector<SimulationTrial>& trials,
                    const SimulationSettings& settings) {
  std::vector<ComparedPlan> plans;
  for (size_t k = 0; k < cases.size(); ++k) {
    plans.push_back({cases[k].label, &cases[k].plan, &trials[k].run});
  }
  std::string message;
  const std::string title = cases[0].plan.robot + ": planned (solid) and closed loop (dashed)";
  const std::string png = settings.options.out + "/compare.png";
  if (PlotComparison(plans, settings.u_lower, settings.u_upper, title, png, &message)) {
    std::printf("wrote %s\n", png.c_str());
  } else {
    Warn(message);
  }
}

}  // namespace

void Simulate(const SimulateOptions& options) {
  const SimulationSettings settings = SimulationSettingsOf(options);
  CheckGustMode(settings);
  const std::vector<SimulationCase> cases = LoadSimulationCases(settings);
  CheckParameterNames(cases, options);
  EnsureDirectory(options.out);
  PrintHeader(cases, settings);
  const std::vector<SimulationTrial> trials = RunSingle(cases, settings);
  if (options.compare && options.plot) RunCompareMode(cases, trials, settings);
  if (!options.sweep.parameter.empty()) RunSweepMode(cases, settings);
  if (options.samples > 0) RunSampleMode(cases, settings);
  if (!options.gusts.amplitudes.empty()) RunGustMode(cases, settings);
}

}  // namespace dirtrel
