// The adaptive barrier's quality function and its centring search
// (solver/optimizer/barrier_oracle.h), on inputs whose answers are known by hand or by a
// dense scan.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "solver/optimizer/barrier_oracle.h"

namespace dirtrel {
namespace {

// One slack s = 1, y = 2, one variable, one constraint; the steps make the slack and its
// multiplier hit zero at known lengths.
BarrierOracleInput OneSlack() {
  BarrierOracleInput in;
  in.s = Eigen::VectorXd::Constant(1, 1.0);
  in.y = Eigen::VectorXd::Constant(1, 2.0);
  in.ds_aff = Eigen::VectorXd::Constant(1, -2.0);  // alone: alpha_p = tau / 2
  in.dy_aff = Eigen::VectorXd::Constant(1, -1.0);  // alone: alpha_d = 1 (y + dy = 1 > 0.01 y)
  in.ds_cen = Eigen::VectorXd::Constant(1, 1.0);
  in.dy_cen = Eigen::VectorXd::Constant(1, 0.5);
  in.dual_squared = 4.0;
  in.primal_squared = 9.0;
  in.num_variables = 1;
  in.num_constraints = 1;
  in.tau = 0.99;
  return in;
}

// sigma = 0: alpha_p = 0.99 / 2 = 0.495, alpha_d = 1, so
// q = 0 * 4 + (0.505)^2 * 9 + ((1 - 0.99) * (2 - 1))^2.
TEST(BarrierOracle, QualityAtTheAffineStepMatchesTheHandValue) {
  const double expected = 0.505 * 0.505 * 9.0 + 0.01 * 0.01;
  EXPECT_NEAR(BarrierQuality(OneSlack(), 0.0), expected, 1e-14);
}

// sigma = 2: ds = 0, dy = 0, so both steps are full (alpha = 1): no infeasibility left and the
// complementarity stays s y = 2: q = 4.
TEST(BarrierOracle, QualityWithFullStepsIsTheComplementarityLeft) {
  EXPECT_NEAR(BarrierQuality(OneSlack(), 2.0), 4.0, 1e-14);
}

// The golden-section search against a dense scan of q on random problems (20 slacks, steps of
// either sign): the sigma it returns gives q within 10% of its smallest value over
// [1e-6, 100]. q is piecewise smooth, with a kink wherever the slack or multiplier that limits
// a fraction-to-the-boundary step changes, and 8 sections can end on the piece next to the
// minimum's: 8% above it at worst over these 50 trials. Returning sigma = 1 regardless fails
// this in about a third of them.
TEST(BarrierOracle, SearchFindsNearlyTheBestCentringOfADenseScan) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.1, 2.0), any(-2.0, 2.0);
  int close = 0;
  const int trials = 50;
  for (int t = 0; t < trials; ++t) {
    BarrierOracleInput in;
    const int m = 20;
    in.s.resize(m);
    in.y.resize(m);
    in.ds_aff.resize(m);
    in.dy_aff.resize(m);
    in.ds_cen.resize(m);
    in.dy_cen.resize(m);
    for (int i = 0; i < m; ++i) {
      in.s[i] = pos(rng);
      in.y[i] = pos(rng);
      in.ds_aff[i] = any(rng);
      in.dy_aff[i] = -in.y[i] + 0.5 * any(rng);
      in.ds_cen[i] = 0.2 * pos(rng);
      in.dy_cen[i] = 0.2 * pos(rng);
    }
    in.dual_squared = 10.0 * pos(rng);
    in.primal_squared = 10.0 * pos(rng);
    in.num_variables = 30;
    in.num_constraints = 10;
    const double sigma = ChooseCentring(in, 1e-6, 100.0);
    ASSERT_GE(sigma, 1e-6);
    ASSERT_LE(sigma, 100.0);
    double lo = INFINITY;
    for (double x = 1e-6; x <= 100.0; x *= 1.01) lo = std::min(lo, BarrierQuality(in, x));
    close += BarrierQuality(in, sigma) <= 1.1 * lo;
  }
  EXPECT_EQ(close, trials);
}

// Where q falls past 1 the search goes above 1; where it rises, below.
TEST(BarrierOracle, SearchGoesToTheSideWhereQualityFalls) {
  // The affine step would cut the multiplier step short (y = 2, dy = -12 + sigma): below
  // sigma = 10.02 part of the dual infeasibility (weight 400) is left, above it the step is
  // full and q = (sigma - 10)^2, so q's minimum is just above 10 and q(1) = 400 (1 - 1.98/11)^2
  // + (2 - 1.98)^2 = 269. The search above 1 has a resolution of about 2 (8 sections of
  // [1, 100]), where q is at most 4.
  BarrierOracleInput in = OneSlack();
  in.ds_aff.setZero();
  in.ds_cen.setZero();
  in.dy_aff[0] = -12.0;
  in.dy_cen[0] = 1.0;
  in.dual_squared = 400.0;
  in.primal_squared = 0.0;
  const double up = ChooseCentring(in, 1e-6, 100.0);
  EXPECT_GT(up, 8.0);
  EXPECT_LT(up, 12.0);
  EXPECT_NEAR(BarrierQuality(in, 1.0), 400.0 * std::pow(1.0 - 1.98 / 11.0, 2) + 0.02 * 0.02, 1e-9);
  EXPECT_LT(BarrierQuality(in, up), 4.0);
  // Nothing to remove and the steps full at every sigma: q = ((0.5 + sigma)(1 + sigma / 2))^2
  // rises with sigma, so the search ends at the small end.
  BarrierOracleInput flat = OneSlack();
  flat.dual_squared = flat.primal_squared = 0.0;
  flat.ds_aff[0] = -0.5;
  EXPECT_LT(ChooseCentring(flat, 1e-6, 100.0), 0.05);
}

}  // namespace
}  // namespace dirtrel
