#include "solver/simulation/gust_signal.h"

#include <cmath>
#include <string>

#include "solver/error.h"

namespace dirtrel {

namespace {

// SplitMix64's finaliser (Steele, Lea and Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014): a bijection of 64-bit words that spreads nearby inputs apart.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

Eigen::VectorXd QuadrotorGustAmplitudes(double horizontal, double vertical) {
  return Eigen::Vector3d(horizontal, horizontal, vertical);
}

GustGenerator::GustGenerator(std::uint64_t seed, const GustOptions& options)
    : seed_(seed), options_(options) {
  if (!(options.duration > 0.0)) {
    throw InputError("gusts: the duration must be positive, got " +
                     std::to_string(options.duration) + " s");
  }
  if (!(options.noise.sample_time > 0.0)) {
    throw InputError("gusts: the sample time must be positive, got " +
                     std::to_string(options.noise.sample_time) + " s");
  }
}

std::uint64_t GustGenerator::TrialSeed(int trial) const {
  return Mix(Mix(seed_) ^ static_cast<std::uint64_t>(trial));
}

int GustGenerator::NumSamples() const {
  // As DisturbanceSignal::BandLimitedNoise counts them: t = 0, dt, ..., up to the duration.
  return static_cast<int>(std::ceil(options_.duration / options_.noise.sample_time - 1e-9)) + 1;
}

DisturbanceSignal GustGenerator::Trial(int trial, const Eigen::VectorXd& amplitudes) const {
  if (trial < 0) {
    throw InputError("gusts: trial numbers start at 0, got " + std::to_string(trial));
  }
  return DisturbanceSignal::BandLimitedNoise(amplitudes, options_.duration, TrialSeed(trial),
                                             options_.noise);
}

Eigen::MatrixXd GustGenerator::TrialSamples(int trial, const Eigen::VectorXd& amplitudes) const {
  const DisturbanceSignal w = Trial(trial, amplitudes);
  Eigen::MatrixXd samples(NumSamples(), amplitudes.size());
  for (int k = 0; k < samples.rows(); ++k) {
    samples.row(k) = w.At(k * options_.noise.sample_time).transpose();
  }
  return samples;
}

}  // namespace dirtrel
