#include "solver/simulation/gust_mode.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "common/join.h"
#include "solver/error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/json_writer.h"
#include "solver/simulation/gust_monte_carlo.h"

namespace dirtrel {
namespace {

constexpr const char* kCollisionRule =
    "a trial collides when its closed-loop path, as the polyline through every RK4 substep, "
    "comes closer than -tolerance to any obstacle circle (clearance |q - c| - r at the point q "
    "of each segment closest to the centre c), over the whole flight";

std::string StateName(const SimulationCase& c, int j) {
  return j >= 0 && j < static_cast<int>(c.plan.state_names.size()) ? c.plan.state_names[j]
                                                                   : "x" + std::to_string(j);
}

// "" for a converged plan, else " (NOT converged: <status>)".
std::string ConvergenceNote(const SimulationCase& c) {
  if (c.plan.converged) return "";
  return " (NOT converged: " + (c.plan.status.empty() ? std::string("no status") : c.plan.status) +
         ")";
}

GustMonteCarloSpec SpecOf(const std::vector<SimulationCase>& cases,
                          const SimulationSettings& settings) {
  const SimulateOptions& o = settings.options;
  GustMonteCarloSpec spec;
  spec.amplitudes = o.gusts.amplitudes;
  spec.vertical = o.gusts.vertical;
  spec.trials = o.gusts.trials;
  spec.threads = o.gusts.threads;
  spec.seed = o.seed;
  spec.tolerance = o.gusts.tolerance.value_or(settings.path.tolerance);
  spec.kept_paths = o.gusts.kept_paths;
  // One gust for every plan: drawn over the longest plan.
  spec.gusts.duration = 0.0;
  for (const SimulationCase& c : cases) {
    spec.gusts.duration = std::max(spec.gusts.duration, c.simulator->Duration());
  }
  return spec;
}

std::string GustCsv(const std::vector<SimulationCase>& cases, const GustMonteCarloResult& r) {
  std::string csv =
      "amplitude,label,trials,collisions,diverged,min_clearance,median_clearance,"
      "mean_clearance\n";
  for (const GustMonteCarloCell& cell : r.cells) {
    csv += FormatValue(cell.amplitude, "%.12g") + "," + cases[cell.plan].label + "," +
           std::to_string(cell.clearance.size()) + "," + std::to_string(cell.collisions) + "," +
           std::to_string(cell.divergences) + "," + FormatValue(cell.MinClearance(), "%.9g") + "," +
           FormatValue(cell.MedianClearance(), "%.9g") + "," +
           FormatValue(cell.MeanClearance(), "%.9g") + "\n";
  }
  return csv;
}

std::vector<double> AsNumbers(const std::vector<bool>& v) {
  return std::vector<double>(v.begin(), v.end());
}

std::string GustJson(const std::vector<SimulationCase>& cases, const SimulationSettings& settings,
                     const GustMonteCarloSpec& spec, const GustMonteCarloResult& r) {
  const SimulateOptions& o = settings.options;
  JsonWriter w;
  w.BeginObject();
  w.Key("format").String("dirtrel.gusts/1");
  w.Key("problem").String(o.problem);
  w.Key("seed").Int(static_cast<long long>(o.seed));
  w.Key("trials").Int(spec.trials);
  w.Key("vertical").Number(spec.vertical);
  w.Key("duration").Number(spec.gusts.duration);
  w.Key("substeps").Int(o.substeps);
  w.Key("tolerance").Number(spec.tolerance);
  w.Key("collision_rule").String(kCollisionRule);
  w.Key("plant").String(o.set_text);
  w.Key("amplitudes").Numbers(spec.amplitudes);
  w.Key("obstacles").BeginArray();
  for (const CircleObstacle& ob : settings.path.obstacles) {
    w.BeginObject(JsonWriter::Layout::kInline);
    w.Key("center").Numbers({ob.cx, ob.cy});
    w.Key("radius").Number(ob.radius);
    w.Key("states").Numbers({static_cast<double>(ob.ix), static_cast<double>(ob.iy)});
    w.EndObject();
  }
  w.EndArray();
  w.Key("plans").BeginArray();
  for (const SimulationCase& c : cases) {
    w.BeginObject(JsonWriter::Layout::kInline);
    w.Key("label").String(c.label);
    w.Key("solution").String(c.path);
    w.Key("method").String(c.plan.method);
    w.Key("converged").Bool(c.plan.converged);
    w.Key("status").String(c.plan.status);
    w.EndObject();
  }
  w.EndArray();
  w.Key("cells").BeginArray();
  for (const GustMonteCarloCell& cell : r.cells) {
    w.BeginObject();
    w.Key("amplitude").Number(cell.amplitude);
    w.Key("label").String(cases[cell.plan].label);
    w.Key("trials").Int(static_cast<long long>(cell.clearance.size()));
    w.Key("collisions").Int(cell.collisions);
    w.Key("diverged").Int(cell.divergences);
    w.Key("min_clearance").Number(cell.MinClearance());
    w.Key("median_clearance").Number(cell.MedianClearance());
    w.Key("mean_clearance").Number(cell.MeanClearance());
    w.Key("collided").Numbers(AsNumbers(cell.collided));
    w.Key("diverged_trials").Numbers(AsNumbers(cell.diverged));
    w.Key("clearance").Numbers(cell.clearance);
    w.Key("closest_obstacle")
        .Numbers(std::vector<double>(cell.closest_obstacle.begin(), cell.closest_obstacle.end()));
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

std::string PathsCsv(const std::vector<SimulationCase>& cases, const SimulationSettings& settings,
                     const GustMonteCarloResult& r) {
  const CircleObstacle& ob = settings.path.obstacles.front();
  std::string csv = "amplitude,label,trial,t," + StateName(cases[0], ob.ix) + "," +
                    StateName(cases[0], ob.iy) + "\n";
  for (const GustMonteCarloCell& cell : r.cells) {
    const std::string prefix =
        FormatValue(cell.amplitude, "%.12g") + "," + cases[cell.plan].label + ",";
    for (size_t k = 0; k < cell.paths.size(); ++k) {
      const ClosedLoopTrajectory& run = cell.paths[k];
      for (int s = 0; s < run.NumSamples(); ++s) {
        csv += prefix + std::to_string(k) + "," + FormatValue(run.t[s], "%.9g") + "," +
               FormatValue(run.x(s, ob.ix), "%.9g") + "," + FormatValue(run.x(s, ob.iy), "%.9g") +
               "\n";
      }
    }
  }
  return csv;
}

// "dirtran 37 (clearance min -0.12 m, median 0.03 m), ..." for one amplitude.
void PrintProgress(const std::vector<SimulationCase>& cases,
                   const std::vector<const GustMonteCarloCell*>& cells, int trials,
                   double seconds) {
  std::string parts;
  for (const GustMonteCarloCell* cell : cells) {
    parts += (parts.empty() ? "" : "; ") + cases[cell->plan].label + " " +
             std::to_string(cell->collisions) + "/" + std::to_string(trials) +
             " collide (clearance min " + FormatValue(cell->MinClearance(), "%.3g") +
             " m, median " + FormatValue(cell->MedianClearance(), "%.3g") + " m)";
    if (cell->divergences > 0) parts += ", " + std::to_string(cell->divergences) + " diverged";
  }
  std::printf("gusts %s N: %s [%.1f s]\n", FormatValue(cells.front()->amplitude).c_str(),
              parts.c_str(), seconds);
  std::fflush(stdout);
}

void PrintTable(const std::vector<SimulationCase>& cases, const GustMonteCarloSpec& spec,
                const GustMonteCarloResult& r) {
  std::printf("\ncollisions per %d trials (peak gust |w_x| = |w_y| = a, |w_z| = %s N; seed %llu)\n",
              spec.trials, FormatValue(spec.vertical).c_str(),
              static_cast<unsigned long long>(spec.seed));
  std::printf("%-8s", "a (N)");
  for (const SimulationCase& c : cases) std::printf(" %14s", c.label.c_str());
  std::printf("\n");
  for (size_t a = 0; a < spec.amplitudes.size(); ++a) {
    std::printf("%-8s", FormatValue(spec.amplitudes[a]).c_str());
    for (int p = 0; p < r.plans; ++p) {
      const GustMonteCarloCell& cell = r.Cell(static_cast<int>(a), p);
      std::string text = std::to_string(cell.collisions);
      if (cell.divergences > 0) text += " (" + std::to_string(cell.divergences) + " div)";
      std::printf(" %14s", text.c_str());
    }
    std::printf("\n");
  }
  for (const SimulationCase& c : cases) {
    if (!c.plan.converged) {
      std::printf("  %s: %s is not a converged plan%s; its best iterate was flown\n",
                  c.label.c_str(), c.path.c_str(), ConvergenceNote(c).c_str());
    }
  }
}

}  // namespace

void CheckGustMode(const SimulationSettings& settings) {
  const SimulateOptions& o = settings.options;
  if (o.gusts.amplitudes.empty()) return;
  if (o.problem.empty()) {
    throw InputError(
        "--gusts needs --problem=FILE, a problem file with the obstacles to collide with "
        "(constraints.obstacles), e.g. --problem=data/problems/quadrotor_forest.yaml");
  }
  if (settings.path.obstacles.empty()) {
    throw InputError("--gusts: " + o.problem +
                     " has no obstacles (constraints.obstacles), so no trial can collide; give "
                     "a problem with obstacles, e.g. data/problems/quadrotor_forest.yaml");
  }
}

void RunGustMode(const std::vector<SimulationCase>& cases, const SimulationSettings& settings) {
  CheckGustMode(settings);
  const SimulateOptions& o = settings.options;
  std::vector<GustMonteCarloPlan> plans;
  for (const SimulationCase& c : cases) {
    ConfigurePlant(c, settings, {});  // before the threads start: they only call Dynamics
    plans.push_back({c.label, c.simulator.get(), c.plant.get()});
  }
  const GustMonteCarloSpec spec = SpecOf(cases, settings);
  std::vector<std::string> amplitudes;
  for (double a : spec.amplitudes) amplitudes.push_back(FormatValue(a));
  std::printf(
      "\ngust Monte Carlo: %d trials per amplitude, peak |w_x| = |w_y| in {%s} N, |w_z| = %s N, "
      "over %s s, seed %llu, %d thread(s)\n",
      spec.trials, Join(amplitudes).c_str(), FormatValue(spec.vertical).c_str(),
      FormatValue(spec.gusts.duration).c_str(), static_cast<unsigned long long>(spec.seed),
      spec.threads);
  const std::string source =
      o.gusts.tolerance ? std::string("--collision_tolerance") : o.problem + ", solver.tolerance";
  std::printf(
      "collision: clearance below -%s m (%s) on any segment between RK4 substeps, %zu "
      "obstacles, the whole flight\n",
      FormatValue(spec.tolerance).c_str(), source.c_str(), settings.path.obstacles.size());
  for (const SimulationCase& c : cases) {
    if (!c.plan.converged) {
      Warn(c.label + ": " + c.path + " is not a converged plan" + ConvergenceNote(c) +
           "; its best iterate is flown");
    }
  }
  auto start = std::chrono::steady_clock::now();
  const GustMonteCarloResult result =
      RunGustMonteCarlo(plans, settings.path.obstacles, spec,
                        [&](const std::vector<const GustMonteCarloCell*>& cells) {
                          const auto now = std::chrono::steady_clock::now();
                          PrintProgress(cases, cells, spec.trials,
                                        std::chrono::duration<double>(now - start).count());
                          start = now;
                        });
  WriteFileAtomically(o.out + "/gusts.csv", GustCsv(cases, result));
  WriteFileAtomically(o.out + "/gusts.json", GustJson(cases, settings, spec, result));
  PrintTable(cases, spec, result);
  std::printf("wrote %s/gusts.csv, %s/gusts.json", o.out.c_str(), o.out.c_str());
  if (spec.kept_paths > 0) {
    WriteFileAtomically(o.out + "/gust_paths.csv", PathsCsv(cases, settings, result));
    std::printf(", %s/gust_paths.csv", o.out.c_str());
  }
  std::printf("\n");
}

}  // namespace dirtrel
