#include "solver/simulation/gust_monte_carlo.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>
#include <utility>

#include "solver/error.h"
#include "solver/simulation/obstacle_clearance.h"

namespace dirtrel {
namespace {

// What one trial of one plan leaves, written by whichever thread ran it into its own slot.
struct TrialOutcome {
  ObstacleClearance clearance;
  bool diverged = false;
  ClosedLoopTrajectory path;  // only for kept trials
};

void CheckInputs(const std::vector<GustMonteCarloPlan>& plans,
                 const std::vector<CircleObstacle>& obstacles, const GustMonteCarloSpec& spec) {
  if (plans.empty()) throw InputError("gust Monte Carlo: no plans to simulate");
  for (const GustMonteCarloPlan& p : plans) {
    if (p.simulator == nullptr || p.plant == nullptr) {
      throw InputError("gust Monte Carlo: plan '" + p.label + "' has no simulator or plant");
    }
    if (p.plant->NumDisturbances() != 3) {
      throw InputError("gust Monte Carlo: plan '" + p.label + "' runs on robot '" +
                       p.plant->Name() + "' with " + std::to_string(p.plant->NumDisturbances()) +
                       " disturbance channels; the gusts are a world-frame force [w_x, w_y, w_z] "
                       "(3 channels, e.g. the quadrotor)");
    }
  }
  if (obstacles.empty()) {
    throw InputError(
        "gust Monte Carlo: the problem has no obstacles to collide with; give a problem "
        "with constraints.obstacles (e.g. data/problems/quadrotor_forest.yaml)");
  }
  if (spec.amplitudes.empty()) throw InputError("gust Monte Carlo: no gust amplitudes");
  for (double a : spec.amplitudes) {
    if (!(a > 0.0) || !std::isfinite(a)) {
      throw InputError("gust Monte Carlo: amplitude " + std::to_string(a) +
                       " N; give finite amplitudes > 0");
    }
  }
  if (!(spec.vertical >= 0.0) || !std::isfinite(spec.vertical)) {
    throw InputError("gust Monte Carlo: vertical amplitude " + std::to_string(spec.vertical) +
                     " N; give a finite amplitude >= 0");
  }
  if (spec.trials < 1) throw InputError("gust Monte Carlo: give at least 1 trial");
  if (spec.threads < 1) throw InputError("gust Monte Carlo: give at least 1 thread");
}

// Runs work(k) for k = 0 .. count-1 on `threads` threads; the first exception is rethrown here
// after every thread has stopped.
template <typename Work>
void ParallelFor(int count, int threads, const Work& work) {
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (int k = next++; k < count && !failed; k = next++) {
      try {
        work(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  const int n = std::min(threads, count);
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

// The clearances sorted with NaN last.
std::vector<double> Sorted(const std::vector<double>& v) {
  std::vector<double> s = v;
  std::sort(s.begin(), s.end(), [](double a, double b) {
    if (std::isnan(a)) return false;
    if (std::isnan(b)) return true;
    return a < b;
  });
  return s;
}

}  // namespace

double GustMonteCarloCell::MinClearance() const {
  return clearance.empty() ? NAN : Sorted(clearance).front();
}

double GustMonteCarloCell::MedianClearance() const {
  if (clearance.empty()) return NAN;
  const std::vector<double> s = Sorted(clearance);
  const size_t n = s.size();
  return n % 2 == 1 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

double GustMonteCarloCell::MeanClearance() const {
  if (clearance.empty()) return NAN;
  return std::accumulate(clearance.begin(), clearance.end(), 0.0) /
         static_cast<double>(clearance.size());
}

GustMonteCarloResult RunGustMonteCarlo(const std::vector<GustMonteCarloPlan>& plans,
                                       const std::vector<CircleObstacle>& obstacles,
                                       const GustMonteCarloSpec& spec,
                                       const GustProgress& progress) {
  CheckInputs(plans, obstacles, spec);
  const GustGenerator gusts(spec.seed, spec.gusts);
  const int P = static_cast<int>(plans.size());
  const int kept = std::clamp(spec.kept_paths, 0, spec.trials);
  GustMonteCarloResult result;
  result.plans = P;
  result.cells.reserve(spec.amplitudes.size() * P);
  for (size_t a = 0; a < spec.amplitudes.size(); ++a) {
    const Eigen::VectorXd amplitudes = QuadrotorGustAmplitudes(spec.amplitudes[a], spec.vertical);
    // outcomes[k * P + p]: trial k of plan p.
    std::vector<TrialOutcome> outcomes(static_cast<size_t>(spec.trials) * P);
    ParallelFor(spec.trials, spec.threads, [&](int k) {
      const DisturbanceSignal w = gusts.Trial(k, amplitudes);
      for (int p = 0; p < P; ++p) {
        TrialOutcome& out = outcomes[static_cast<size_t>(k) * P + p];
        ClosedLoopTrajectory run = plans[p].simulator->Simulate(*plans[p].plant, w);
        out.clearance = PathClearance(obstacles, run, spec.tolerance);
        out.diverged = run.diverged;
        if (k < kept) out.path = std::move(run);
      }
    });
    std::vector<const GustMonteCarloCell*> finished;
    for (int p = 0; p < P; ++p) {
      GustMonteCarloCell cell;
      cell.amplitude = spec.amplitudes[a];
      cell.plan = p;
      for (int k = 0; k < spec.trials; ++k) {
        TrialOutcome& out = outcomes[static_cast<size_t>(k) * P + p];
        cell.clearance.push_back(out.clearance.clearance);
        cell.closest_obstacle.push_back(out.clearance.obstacle);
        cell.collided.push_back(out.clearance.collides);
        cell.diverged.push_back(out.diverged);
        cell.collisions += out.clearance.collides ? 1 : 0;
        cell.divergences += out.diverged ? 1 : 0;
        if (k < kept) cell.paths.push_back(std::move(out.path));
      }
      result.cells.push_back(std::move(cell));
    }
    for (int p = 0; p < P; ++p) finished.push_back(&result.cells[a * P + p]);
    if (progress) progress(finished);
  }
  return result;
}

}  // namespace dirtrel
