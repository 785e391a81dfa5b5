#include "solver/simulation/sample_mode.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>
#include <utility>

#include <Eigen/Eigenvalues>

#include "solver/error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/json_writer.h"
#include "solver/simulation/disturbance_signal.h"
#include "solver/simulation/funnel_coverage.h"
#include "solver/simulation/funnel_plot.h"

namespace dirtrel {
namespace {

// The largest numerical rank of the plan's E_i (eigenvalues above 1e-10 of the largest).
int MaxRank(const std::vector<Eigen::MatrixXd>& E) {
  int max_rank = 0;
  for (const Eigen::MatrixXd& e : E) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (e + e.transpose()));
    const double top = eig.eigenvalues().cwiseAbs().maxCoeff();
    max_rank = std::max<int>(max_rank,
                             static_cast<int>((eig.eigenvalues().array() > 1e-10 * top).count()));
  }
  return max_rank;
}

// The coverage of `c`'s funnel by the sampled knot states: written into `w`, printed.
void ReportCoverage(const SimulationCase& c, const std::vector<Eigen::MatrixXd>& knot_states,
                    int successes, int samples, JsonWriter* w) {
  const FunnelCoverage all = MeasureFunnelCoverage(c.plan.E, c.plan.x, knot_states);
  w->Key("coverage").BeginObject(JsonWriter::Layout::kInline);
  w->Key("inside").Int(all.inside).Key("total").Int(all.total);
  w->Key("fraction").Number(all.fraction);
  w->Key("inside_range").Int(all.inside_range);
  w->Key("fraction_range").Number(all.fraction_range);
  w->Key("inside_projection").Int(all.inside_projection);
  w->Key("fraction_projection").Number(all.fraction_projection).EndObject();
  std::vector<double> inside(all.inside_per_knot.begin(), all.inside_per_knot.end());
  w->Key("inside_per_knot").Numbers(inside);
  const int max_rank = MaxRank(c.plan.E);
  w->Key("max_rank_E").Int(max_rank);
  std::printf("%s: %d/%d runs succeed\n", c.label.c_str(), successes, samples);
  std::printf(
      "  funnel coverage: %d of %d sampled knot states inside their ellipsoid "
      "(dx' E^+ dx <= 1, off-plane <= %g): fraction %.4f\n",
      all.inside, all.total, CoverageOptions().null_space_tolerance, all.fraction);
  std::printf(
      "  looser: within the ellipsoid's extent along its range %d (%.4f); within "
      "the per-state bands +-sqrt(E_jj) %d (%.4f); largest rank of E_i: %d of %d\n",
      all.inside_range, all.fraction_range, all.inside_projection, all.fraction_projection,
      max_rank, c.plan.nx);
  std::string per_knot;
  int knots_with_outside = 0;
  for (int i = 0; i < c.plan.N; ++i) {
    if (all.inside_per_knot[i] < all.total_per_knot[i]) {
      ++knots_with_outside;
      per_knot += " " + std::to_string(i) + ":" + std::to_string(all.inside_per_knot[i]) + "/" +
                  std::to_string(all.total_per_knot[i]);
    }
  }
  if (knots_with_outside > 10) {
    per_knot = " " + std::to_string(knots_with_outside) + " of " + std::to_string(c.plan.N) +
               " knots (funnel.json: inside_per_knot)";
  }
  std::printf("  knots with samples outside (knot:inside/total):%s\n",
              per_knot.empty() ? " none" : per_knot.c_str());
}

}  // namespace

void RunSampleMode(const std::vector<SimulationCase>& cases, const SimulationSettings& settings) {
  const SimulateOptions& o = settings.options;
  const std::string& parameter = o.sample.parameter;
  const double lo = o.sample.lo, hi = o.sample.hi;
  if (parameter.empty() && !o.disturbance.random()) {
    Warn(
        "--samples without --sample_parameter or a random --disturbance: every sample is the "
        "same run");
  }
  // The parameter values: uniform in [lo, hi], the same for every solution.
  std::mt19937_64 rng(o.seed);
  std::vector<double> values;
  for (int k = 0; k < o.samples; ++k) values.push_back(lo + (hi - lo) * UniformDraw(&rng));

  JsonWriter w;
  w.BeginObject();
  w.Key("format").String("dirtrel.funnel_samples/1");
  w.Key("samples").Int(o.samples);
  w.Key("sample_parameter").String(parameter);
  w.Key("lo").Number(lo);
  w.Key("hi").Number(hi);
  w.Key("disturbance").String(o.disturbance.text);
  w.Key("seed").Int(static_cast<long long>(o.seed));
  w.Key("values").Numbers(values);
  w.Key("null_space_tolerance").Number(CoverageOptions().null_space_tolerance);
  w.Key("results").BeginArray();
  std::printf("\n%d samples%s%s, disturbance %s\n", o.samples,
              parameter.empty() ? "" : (" of " + parameter + " uniform in [").c_str(),
              parameter.empty() ? "" : (FormatValue(lo) + ", " + FormatValue(hi) + "]").c_str(),
              o.disturbance.text.c_str());
  for (const SimulationCase& c : cases) {
    std::vector<ClosedLoopTrajectory> runs;
    std::vector<Eigen::MatrixXd> knot_states;
    std::vector<double> success;
    for (int k = 0; k < o.samples; ++k) {
      ParameterAssignments extra;
      if (!parameter.empty()) extra.emplace_back(parameter, values[k]);
      SimulationTrial t = RunTrial(c, settings, extra, o.seed + 1 + static_cast<std::uint64_t>(k));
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
      ReportCoverage(c, knot_states, successes, o.samples, &w);
    } else {
      w.Key("coverage").Null();
      std::printf("%s: %d/%d runs succeed; no funnel E in %s (solve with robust.D)\n",
                  c.label.c_str(), successes, o.samples, c.path.c_str());
    }
    w.EndObject();
    if (o.plot) {
      std::string message;
      const std::string png = o.out + "/" + OutputFileName("funnel", "png", c, cases.size());
      std::string title = c.plan.robot + " " + c.label + ": funnel and " +
                          std::to_string(o.samples) + " closed-loop samples";
      if (!parameter.empty()) {
        title += " (" + parameter + " in [" + FormatValue(lo) + ", " + FormatValue(hi) + "])";
      }
      if (PlotFunnel(c.plan, runs, title, png, &message)) {
        std::printf("  wrote %s\n", png.c_str());
      } else {
        Warn(message);
      }
    }
  }
  w.EndArray();
  w.EndObject();
  WriteFileAtomically(o.out + "/funnel.json", w.str());
  std::printf("wrote %s/funnel.json\n", o.out.c_str());
}

}  // namespace dirtrel
