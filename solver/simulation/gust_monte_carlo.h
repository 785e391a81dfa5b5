// RunGustMonteCarlo: the paper's gust study (section 6.3, Tables 1 and 2). Several plans, each
// with its TVLQR controller, fly through the same obstacles under the same random gusts, and
// each trial either collides or does not.
//
// For every amplitude a and trial k = 0 .. trials-1:
//   1. the gust w = GustGenerator(seed).Trial(k, [a, a, vertical])  (gust_signal.h): trial k of
//      the seed, the same signal for every plan;
//   2. each plan's closed loop on its plant (ClosedLoopSimulator: the input clamped to the
//      actuator limits, RK4 substeps);
//   3. its clearance to the obstacles on every segment between substeps and whether it collides
//      (obstacle_clearance.h: clearance < -tolerance).
//
// Trials are independent and run on `threads` threads. Each trial's outcome is stored at its
// own index, so the result (every count, clearance and kept path) is the same bit for bit for
// any number of threads and any schedule.
//
// A run whose dynamics stop being finite (ClosedLoopTrajectory::diverged) ends at its last good
// sample; its path up to there is checked, and it is also counted in `diverged`.
//
// Example:
//   GustMonteCarloSpec spec;
//   spec.amplitudes = {0.1, 0.2, 0.3};
//   spec.threads = 2;
//   const GustMonteCarloResult r =
//       RunGustMonteCarlo({{"dirtran", &simulator, plant.get()}}, problem.obstacles, spec);
//   std::printf("%d of %d collide\n", r.Cell(0, 0).collisions, spec.trials);
//
// THREAD SAFETY: the plants' Dynamics is called from several threads at once, which the plugin
// contract allows (robot_model.h); set the plants' parameters before the call.
#ifndef DIRTREL_SOLVER_SIMULATION_GUST_MONTE_CARLO_H_
#define DIRTREL_SOLVER_SIMULATION_GUST_MONTE_CARLO_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dirtrel/robot_model.h"
#include "solver/problem.h"
#include "solver/simulation/closed_loop_simulator.h"
#include "solver/simulation/gust_signal.h"

namespace dirtrel {

struct GustMonteCarloSpec {
  std::vector<double> amplitudes;  // peak |w_x| = |w_y| per study (N), each > 0
  double vertical = 0.05;          // peak |w_z| (N), >= 0
  int trials = 100;                // per amplitude, >= 1
  int threads = 1;                 // >= 1
  std::uint64_t seed = 1;          // GustGenerator's seed
  double tolerance = 1e-6;         // m: a trial collides when its clearance < -tolerance
  int kept_paths = 0;              // keep the runs of trials 0 .. kept_paths-1 (for plots)
  GustOptions gusts;               // duration (s) and the noise's filter
};

// One plan of the study (not owned).
struct GustMonteCarloPlan {
  std::string label;
  const ClosedLoopSimulator* simulator = nullptr;
  const RobotModel* plant = nullptr;  // with the true parameters already set
};

// The outcome of one plan at one amplitude.
struct GustMonteCarloCell {
  double amplitude = 0.0;
  int plan = 0;                       // index into the plans
  std::vector<double> clearance;      // per trial: the path's smallest clearance (m)
  std::vector<int> closest_obstacle;  // per trial: the obstacle it came closest to
  std::vector<bool> collided;         // per trial: clearance < -tolerance
  std::vector<bool> diverged;         // per trial: the plant's dynamics stopped being finite
  int collisions = 0, divergences = 0;
  std::vector<ClosedLoopTrajectory> paths;  // trials 0 .. kept_paths-1

  // The smallest, the median (mean of the middle two for an even count) and the mean of
  // `clearance` (NaN entries sort last; +inf without obstacles).
  double MinClearance() const;
  double MedianClearance() const;
  double MeanClearance() const;
};

struct GustMonteCarloResult {
  int plans = 0;
  std::vector<GustMonteCarloCell> cells;  // amplitude-major: cells[a * plans + p]
  const GustMonteCarloCell& Cell(int amplitude, int plan) const {
    return cells[static_cast<size_t>(amplitude * plans + plan)];
  }
};

// Called after each amplitude with its cells (one per plan), from the calling thread.
using GustProgress = std::function<void(const std::vector<const GustMonteCarloCell*>& cells)>;

// See above. @throws InputError for an empty plan list or amplitudes, a plan without a
// simulator or a plant, a plant whose disturbance is not 3 channels (the world-frame force
// [w_x, w_y, w_z]), no obstacles, trials < 1, threads < 1, an amplitude <= 0; and whatever a
// simulation throws (rethrown on the calling thread).
GustMonteCarloResult RunGustMonteCarlo(const std::vector<GustMonteCarloPlan>& plans,
                                       const std::vector<CircleObstacle>& obstacles,
                                       const GustMonteCarloSpec& spec,
                                       const GustProgress& progress = nullptr);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_GUST_MONTE_CARLO_H_
