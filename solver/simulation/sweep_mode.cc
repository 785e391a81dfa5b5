#include "solver/simulation/sweep_mode.h"

#include <cstdio>
#include <string>
#include <utility>

#include "solver/io/atomic_file.h"
#include "solver/io/json_writer.h"
#include "solver/simulation/parameter_sweep.h"
#include "solver/simulation/sweep_plot.h"

namespace dirtrel {
namespace {

std::string SweepCsv(const SweepRange& range, const std::vector<double>& values,
                     const std::vector<SweepCurve>& curves,
                     const std::vector<std::vector<double>>& rate_errors) {
  std::string csv = range.parameter;
  for (const auto& curve : curves) {
    csv += "," + curve.label + "_success," + curve.label + "_angle_error," + curve.label +
           "_rate_error";
  }
  csv += "\n";
  for (size_t k = 0; k < values.size(); ++k) {
    csv += FormatValue(values[k], "%.12g");
    for (size_t c = 0; c < curves.size(); ++c) {
      csv += std::string(",") + (curves[c].result.success[k] ? "1" : "0") + "," +
             FormatValue(curves[c].angle_error[k], "%.10g") + "," +
             FormatValue(rate_errors[c][k], "%.10g");
    }
    csv += "\n";
  }
  return csv;
}

std::string SweepJson(const std::vector<SimulationCase>& cases, const SimulationSettings& settings,
                      const std::vector<double>& values, const std::vector<SweepCurve>& curves,
                      const std::vector<std::vector<double>>& rate_errors) {
  const SimulateOptions& o = settings.options;
  const SweepRange& range = o.sweep;
  JsonWriter w;
  w.BeginObject();
  w.Key("format").String("dirtrel.sweep/1");
  w.Key("parameter").String(range.parameter);
  w.Key("start").Number(range.start);
  w.Key("stop").Number(range.stop);
  w.Key("step").Number(range.step);
  w.Key("disturbance").String(o.disturbance.text);
  w.Key("seed").Int(static_cast<long long>(o.seed));
  w.Key("substeps").Int(o.substeps);
  w.Key("criterion").String(CriterionText(cases[0], settings));
  w.Key("values").Numbers(values);
  w.Key("curves").BeginArray();
  for (size_t c = 0; c < curves.size(); ++c) {
    const SweepResult& r = curves[c].result;
    w.BeginObject();
    w.Key("label").String(curves[c].label);
    w.Key("solution").String(cases[c].path);
    w.Key("method").String(cases[c].plan.method);
    w.Key("boundary").Number(r.boundary);            // null when the first run failed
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
  return w.str();
}

void PrintTable(const std::vector<SimulationCase>& cases, const SimulationSettings& settings,
                const std::vector<double>& values, const std::vector<SweepCurve>& curves) {
  const SweepRange& range = settings.options.sweep;
  std::printf("\nsweep of %s from %g to %g step %g (%zu values), disturbance %s\n",
              range.parameter.c_str(), range.start, range.stop, range.step, values.size(),
              settings.options.disturbance.text.c_str());
  std::printf("success: %s\n", CriterionText(cases[0], settings).c_str());
  std::printf("%-14s %22s %15s %12s\n", "solution", "all succeed up to", "first failure",
              "successes");
  for (const auto& curve : curves) {
    const SweepResult& r = curve.result;
    std::printf("%-14s %22s %15s %7d/%-4zu\n", curve.label.c_str(),
                r.has_boundary ? FormatValue(r.boundary, "%.12g").c_str() : "none (first fails)",
                r.has_failure ? FormatValue(r.first_failure, "%.12g").c_str() : "none", r.successes,
                values.size());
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
      changes += std::string(" ") + (curve.result.success[k] ? "success" : "failure") + " from " +
                 FormatValue(values[k], "%.12g") + ";";
    }
    std::printf("  %s: starts with %s at %s;%s\n", curve.label.c_str(),
                curve.result.success[0] ? "success" : "failure",
                FormatValue(values[0], "%.12g").c_str(),
                changes.empty() ? " no change" : changes.c_str());
  }
}

}  // namespace

void RunSweepMode(const std::vector<SimulationCase>& cases, const SimulationSettings& settings) {
  const SimulateOptions& o = settings.options;
  const SweepRange& range = o.sweep;
  const std::string& dir = o.out;
  const std::vector<double> values = range.Values();
  std::vector<SweepCurve> curves;
  std::vector<std::vector<double>> rate_errors;
  for (const SimulationCase& c : cases) {
    SweepCurve curve;
    curve.label = c.label;
    std::vector<double> rates;
    curve.result = RunSweep(values, [&](double v) {
      const SimulationTrial t = RunTrial(c, settings, {{range.parameter, v}}, o.seed);
      curve.angle_error.push_back(t.verdict.angle_error);
      rates.push_back(t.verdict.rate_error);
      return t.verdict.success;
    });
    curves.push_back(std::move(curve));
    rate_errors.push_back(std::move(rates));
  }
  WriteFileAtomically(dir + "/sweep.csv", SweepCsv(range, values, curves, rate_errors));
  WriteFileAtomically(dir + "/sweep.json", SweepJson(cases, settings, values, curves, rate_errors));
  PrintTable(cases, settings, values, curves);
  std::printf("wrote %s/sweep.csv, %s/sweep.json", dir.c_str(), dir.c_str());
  if (o.plot) {
    std::string message;
    const std::string title = cases[0].plan.robot + ": closed-loop success vs " + range.parameter;
    if (PlotSweep(range.parameter, curves, cases[0].criterion.angle_tolerance, title,
                  dir + "/sweep.png", &message)) {
      std::printf(", %s/sweep.png", dir.c_str());
    } else {
      std::printf("\n");
      Warn(message);
    }
  }
  std::printf("\n");
}

}  // namespace dirtrel
