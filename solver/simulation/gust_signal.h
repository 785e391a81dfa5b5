// GustGenerator: the seeded wind gusts of a Monte Carlo study, one signal per trial.
//
// Each gust is band-limited noise (DisturbanceSignal::BandLimitedNoise): white Gaussian noise
// sampled every 0.01 s, low-pass filtered by a 49-tap FIR with cutoff 0.05 of the Nyquist
// frequency (2.5 Hz at 0.01 s), over the whole duration, then rescaled per channel so that
// max_t |w_j(t)| equals the amplitude a_j. These are the paper's gusts for the quadrotor
// (section 6.3): x and y amplitudes 0.1 to 0.5 N, z fixed at 0.05 N, over 3 s.
//
// Example:
//   const GustGenerator gusts(/*seed=*/42);
//   for (int trial = 0; trial < 100; ++trial) {
//     const DisturbanceSignal w = gusts.Trial(trial, QuadrotorGustAmplitudes(0.3));
//     ... simulate DIRTRAN's and DIRTREL's closed loops with the same w ...
//   }
//
// Trial k's signal depends on (seed, k) only: any thread may draw any trial in any order and
// get the same gust, and so does every controller. At every amplitude, trial k has the same
// shape (the same white noise), scaled: a trial that collides at 0.3 N is the same gust as at
// 0.2 N, only stronger.
#ifndef DIRTREL_SOLVER_SIMULATION_GUST_SIGNAL_H_
#define DIRTREL_SOLVER_SIMULATION_GUST_SIGNAL_H_

#include <cstdint>

#include <Eigen/Core>

#include "solver/simulation/disturbance_signal.h"

namespace dirtrel {

// [a, a, vertical]: a world-frame gust force with peak a in x and y and `vertical` in z (N).
Eigen::VectorXd QuadrotorGustAmplitudes(double horizontal, double vertical = 0.05);

struct GustOptions {
  double duration = 3.0;  // s
  NoiseOptions noise;     // sample time 0.01 s, 48th-order FIR, cutoff 0.05 of Nyquist
};

class GustGenerator {
 public:
  // @throws InputError if the duration or the sample time is not positive.
  explicit GustGenerator(std::uint64_t seed, const GustOptions& options = GustOptions());

  // The gust of trial `trial` (>= 0), peak |w_j| = amplitudes[j] (a channel with amplitude 0
  // is 0). @throws InputError for a negative trial or a negative amplitude.
  DisturbanceSignal Trial(int trial, const Eigen::VectorXd& amplitudes) const;

  // Trial(trial, amplitudes) at its sample times 0, dt, ..., duration: one row per time, one
  // column per channel.
  Eigen::MatrixXd TrialSamples(int trial, const Eigen::VectorXd& amplitudes) const;

  // The noise seed of trial `trial`: a SplitMix64 hash of (seed, trial), so that trials of
  // nearby seeds do not share noise.
  std::uint64_t TrialSeed(int trial) const;

  int NumSamples() const;
  const GustOptions& options() const { return options_; }

 private:
  std::uint64_t seed_;
  GustOptions options_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_GUST_SIGNAL_H_
