// GustGenerator (solver/simulation/gust_signal.h): the seeded gusts of the quadrotor's Monte
// Carlo study. Checked: each channel's peak is its amplitude (to rounding); the energy below
// the cutoff (2.5 Hz) is the fraction the filter's own response predicts, while unfiltered
// white noise has about the bandwidth ratio 0.05 there (so the check tells the two apart); a
// seed and a trial number give the same gust every time, in any order; amplitudes scale one
// shape; misuse throws.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "solver/error.h"
#include "solver/simulation/disturbance_signal.h"
#include "solver/simulation/gust_signal.h"

namespace dirtrel {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// |DFT_m(v)|^2 for m = 0 .. n / 2 (the one-sided periodogram, up to a constant).
std::vector<double> Periodogram(const Eigen::VectorXd& v) {
  const int n = static_cast<int>(v.size());
  std::vector<double> power(n / 2 + 1, 0.0);
  for (int m = 0; m <= n / 2; ++m) {
    std::complex<double> sum = 0.0;
    for (int k = 0; k < n; ++k) sum += v[k] * std::polar(1.0, -2.0 * M_PI * m * k / n);
    power[m] = std::norm(sum) * (m == 0 || 2 * m == n ? 1.0 : 2.0);
  }
  return power;
}

// The fraction of sum(power) in bins m with frequency m / (n dt) <= f.
double FractionBelow(const std::vector<double>& power, int n, double dt, double f) {
  double below = 0.0, total = 0.0;
  for (size_t m = 0; m < power.size(); ++m) {
    total += power[m];
    if (m / (n * dt) <= f) below += power[m];
  }
  return below / total;
}

TEST(GustSignalTest, SamplesCoverTheDuration) {
  const GustGenerator gusts(1);
  EXPECT_EQ(gusts.NumSamples(), 301);  // 0, 0.01, ..., 3 s
  const Eigen::MatrixXd w = gusts.TrialSamples(0, QuadrotorGustAmplitudes(0.3));
  EXPECT_EQ(w.rows(), 301);
  EXPECT_EQ(w.cols(), 3);
}

TEST(GustSignalTest, PeakIsTheAmplitudePerChannel) {
  const GustGenerator gusts(2026);
  for (const double a : {0.1, 0.2, 0.3, 0.4, 0.5}) {
    const Eigen::VectorXd amplitude = QuadrotorGustAmplitudes(a);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::MatrixXd w = gusts.TrialSamples(trial, amplitude);
      for (int j = 0; j < 3; ++j) {
        // The rescaling is w * (a / peak), one rounding, and reading a sample back through the
        // linear interpolation of DisturbanceSignal::At another two: within 4 ulps of a.
        EXPECT_NEAR(w.col(j).cwiseAbs().maxCoeff(), amplitude[j], 4 * kEps * amplitude[j])
            << "amplitude " << a << ", trial " << trial << ", channel " << j;
      }
      // Between the samples the signal is interpolated, so it never exceeds the peak.
      const DisturbanceSignal signal = gusts.Trial(trial, amplitude);
      for (int k = 0; k < 300; ++k) {
        const Eigen::VectorXd mid = signal.At((k + 0.5) * 0.01);
        EXPECT_LE(mid.cwiseAbs().maxCoeff(), amplitude.maxCoeff() * (1 + 4 * kEps));
      }
    }
  }
  // A channel with amplitude 0 is 0.
  const Eigen::MatrixXd still = gusts.TrialSamples(0, Eigen::Vector3d(0.3, 0.0, 0.05));
  EXPECT_EQ(still.col(1).cwiseAbs().maxCoeff(), 0.0);
}

TEST(GustSignalTest, MostEnergyIsBelowTheCutoff) {
  const GustGenerator gusts(7);
  const int n = gusts.NumSamples();
  const double dt = gusts.options().noise.sample_time;
  const double cutoff = gusts.options().noise.cutoff / (2 * dt);  // 0.05 of 50 Hz: 2.5 Hz
  ASSERT_NEAR(cutoff, 2.5, 1e-12);

  // The prediction, exact for unit white noise through the filter h: the output's
  // autocorrelation is R(d) = sum_k h_k h_{k+d}, and a record of n samples has the expected
  // periodogram E|X_m|^2 = sum_{|d| < n} (n - |d|) R(d) cos(2 pi m d / n) (the filter's
  // |H(f)|^2 smeared by the record's finite length, which moves some power above the cutoff).
  const std::vector<double> taps = WindowedSincLowPass(48, 0.05);
  const int order = static_cast<int>(taps.size()) - 1;
  std::vector<double> R(order + 1, 0.0);
  for (int d = 0; d <= order; ++d) {
    for (int k = 0; k + d <= order; ++k) R[d] += taps[k] * taps[k + d];
  }
  std::vector<double> expected(n / 2 + 1);
  for (int m = 0; m <= n / 2; ++m) {
    double sum = n * R[0];
    for (int d = 1; d <= order; ++d) sum += 2.0 * (n - d) * R[d] * std::cos(2 * M_PI * m * d / n);
    expected[m] = sum * (m == 0 || 2 * m == n ? 1.0 : 2.0);
  }
  const double predicted = FractionBelow(expected, n, dt, cutoff);

  // Measured: the periodograms of 100 trials x 3 channels, summed.
  const int trials = 100;
  std::vector<double> power(n / 2 + 1, 0.0);
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::MatrixXd w = gusts.TrialSamples(trial, Eigen::Vector3d::Ones());
    for (int j = 0; j < 3; ++j) {
      const std::vector<double> p = Periodogram(w.col(j));
      for (size_t m = 0; m < p.size(); ++m) power[m] += p[m];
    }
  }
  const double measured = FractionBelow(power, n, dt, cutoff);
  // Predicted 0.878 below the cutoff: the filter's transition band is wide (49 Hamming taps
  // at 100 Hz roll off over about 6 Hz). Measured 0.874 here, 0.870 to 0.874 with five other
  // seeds: the sum of 300 periodograms varies by about 0.002, and rescaling each trial to its
  // peak lowers the fraction by about 0.005 (a trial strong at low frequencies has a larger
  // peak, so it is scaled down more). 0.015 covers both with room.
  EXPECT_NEAR(measured, predicted, 0.015) << "predicted " << predicted;
  EXPECT_GT(measured, 0.85);
  // Below 2.5 times the cutoff: 0.993 to 0.994 with the same six seeds.
  EXPECT_GT(FractionBelow(power, n, dt, 2.5 * cutoff), 0.98);

  // The check can tell: the same periodograms of unfiltered white noise put about
  // 2.5 / 50 = 0.05 of the power below the cutoff.
  std::mt19937_64 rng(7);
  std::vector<double> white_power(n / 2 + 1, 0.0);
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::VectorXd white(n);
    for (int k = 0; k < n; ++k) white[k] = GaussianDraw(&rng);
    const std::vector<double> p = Periodogram(white);
    for (size_t m = 0; m < p.size(); ++m) white_power[m] += p[m];
  }
  EXPECT_LT(FractionBelow(white_power, n, dt, cutoff), 0.1);
}

TEST(GustSignalTest, SameSeedSameGustsInAnyOrder) {
  const Eigen::VectorXd amplitude = QuadrotorGustAmplitudes(0.4);
  const GustGenerator a(42), b(42), other(43);
  // b draws trial 5 first: trial 0 does not depend on what was drawn before.
  const Eigen::MatrixXd b5 = b.TrialSamples(5, amplitude);
  const Eigen::MatrixXd a0 = a.TrialSamples(0, amplitude);
  const Eigen::MatrixXd b0 = b.TrialSamples(0, amplitude);
  EXPECT_EQ((a0 - b0).cwiseAbs().maxCoeff(), 0.0) << "same seed, same trial: bit for bit";
  EXPECT_EQ((a.TrialSamples(5, amplitude) - b5).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT((a0 - b5).cwiseAbs().maxCoeff(), 0.1) << "another trial, another gust";
  EXPECT_GT((a0 - other.TrialSamples(0, amplitude)).cwiseAbs().maxCoeff(), 0.1)
      << "another seed, another gust";
  EXPECT_NE(a.TrialSeed(0), other.TrialSeed(0));
  EXPECT_NE(a.TrialSeed(0), a.TrialSeed(1));
  // One shape per trial, at every amplitude: 0.2 N is twice 0.1 N (to rounding).
  const Eigen::MatrixXd weak = a.TrialSamples(3, QuadrotorGustAmplitudes(0.1, 0.05));
  const Eigen::MatrixXd strong = a.TrialSamples(3, QuadrotorGustAmplitudes(0.2, 0.05));
  EXPECT_LT((strong.leftCols(2) - 2 * weak.leftCols(2)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ((strong.col(2) - weak.col(2)).cwiseAbs().maxCoeff(), 0.0);
}

TEST(GustSignalTest, MisuseThrows) {
  const GustGenerator gusts(1);
  EXPECT_THROW(gusts.Trial(-1, QuadrotorGustAmplitudes(0.1)), InputError);
  EXPECT_THROW(gusts.Trial(0, Eigen::Vector3d(-0.1, 0.1, 0.05)), InputError);
  GustOptions no_time;
  no_time.duration = 0.0;
  EXPECT_THROW(GustGenerator(1, no_time), InputError);
  GustOptions no_step;
  no_step.noise.sample_time = -0.01;
  EXPECT_THROW(GustGenerator(1, no_step), InputError);
}

}  // namespace
}  // namespace dirtrel
