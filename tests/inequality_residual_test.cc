// InequalityResidual on g(z) >= 0, wrapping a coupled nonlinear test constraint g(x) (three
// components), in both PenaltyState modes:
//   penalty (PHR): r = sqrt(rho) max(0, lambda/rho - g), with active and inactive components;
//   barrier:       r = sqrt(mu) sqrt(2 phi(g / delta)), phi(t) = t - 1 - ln t (t < 1), 0 (t >= 1),
//                  and false at g <= 0.
// Values against closed forms and Jet Jacobians against central differences
// (its wrong Jacobians: tests/wrong_jacobian_test.cc).
//
// The Jacobian checks sit away from the kinks: the PHR residual has a kink where
// lambda/rho - g = 0 (we keep |lambda/rho - g| > 1e-4, far beyond the difference step's
// 1e-6 |grad g| change of g), and the barrier's second derivative jumps at t = 1 (we keep
// |t - 1| > 1e-3). Across a kink a central difference averages two one-sided slopes.
#include "solver/constraints/inequality_residual.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "dirtrel/constant.h"
#include "solver/constraints/constraint_block.h"
#include "solver/constraints/penalty_state.h"
#include "solver/residuals/autodiff.h"
#include "tests/support/coupled_constraint.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

using testing_support::CoupledConstraint;

std::vector<double> HandG(const std::vector<double>& x) {
  return {x[0] * x[1] - 0.5, 1.5 - x[0] * x[0] - 0.3 * x[2], std::exp(0.5 * x[1]) - x[2]};
}

constexpr double kRho = 4.0;
const std::vector<double> kLambda = {1.2, 0.4, 3.0};  // lambda / rho = (0.3, 0.1, 0.75)
const std::vector<double> kDelta = {0.8, 2.0, 0.5};
constexpr double kMu = 0.02;

// PHR point: g = (-0.2, 0.87, 0.384): component 0 violated (active), 1 inactive (g > 0.1),
// 2 satisfied but inside lambda/rho (active).
const std::vector<std::vector<double>> kPenaltyPoint = {{0.6, 0.5, 0.9}};
// Barrier point: g = (0.58, 0.48, 1.122), t = g / delta = (0.725, 0.24, 2.244): two barrier
// terms and one beyond delta (zero).
const std::vector<std::vector<double>> kBarrierPoint = {{0.9, 1.2, 0.7}};

struct Fixture {
  std::shared_ptr<ConstraintBlock> block = std::make_shared<ConstraintBlock>();
  std::shared_ptr<PenaltyState> state = std::make_shared<PenaltyState>();
  std::unique_ptr<ceres::CostFunction> cost;

  explicit Fixture(InequalityMode mode) {
    block->kind = ConstraintKind::kInequality;
    block->size = 3;
    block->lambda = kLambda;
    block->delta = kDelta;
    block->rho = kRho;
    state->mu = kMu;
    state->inequality_mode = mode;
    cost = std::make_unique<InequalityResidual>(MakeAutoDiffCostFunction(CoupledConstraint()),
                                                block, state);
  }
};

double Phi(double t) { return t < 1 ? t - 1 - std::log(t) : 0.0; }

// ---- penalty (PHR) mode ----

TEST(InequalityResidualPenalty, ValuesActiveAndInactive) {
  Fixture f(InequalityMode::kPenalty);
  ASSERT_EQ(f.cost->num_residuals(), 3);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, kPenaltyPoint, &r));
  const std::vector<double> g = HandG(kPenaltyPoint[0]);
  ASSERT_LT(g[0], 0.0);                // violated
  ASSERT_GT(g[1], kLambda[1] / kRho);  // inactive
  ASSERT_GT(g[2], 0.0);                // satisfied ...
  ASSERT_LT(g[2], kLambda[2] / kRho);  // ... but active
  // sqrt(rho) (lambda/rho - g) = 2 (0.3 + 0.2) = 1.0 and 2 (0.75 - 0.384...) = 0.73195...;
  // a few roundings (and one exp) on numbers of order 1.
  EXPECT_NEAR(r[0], 1.0, 1e-14);
  EXPECT_EQ(r[1], 0.0);  // inactive: exactly zero
  EXPECT_NEAR(r[2], 2.0 * (0.75 - (std::exp(0.25) - 0.9)), 1e-14);
  // 1/2 r^2 is the PHR term max(0, lambda - rho g)^2 / (2 rho) (plus the constant
  // -lambda^2 / (2 rho), not part of the residual); rounding only.
  for (int i = 0; i < 3; ++i) {
    const double m = std::max(0.0, kLambda[i] - kRho * g[i]);
    EXPECT_NEAR(0.5 * r[i] * r[i], m * m / (2 * kRho), 1e-14) << "component " << i;
  }
}

TEST(InequalityResidualPenalty, ZeroMultiplierIsSquaredHingeAndStateIsReadLive) {
  Fixture f(InequalityMode::kPenalty);
  f.block->lambda = {0.0, 0.0, 0.0};
  f.block->rho = 25.0;
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, kPenaltyPoint, &r));
  // sqrt(rho) max(0, -g) = 5 (0.2, 0, 0); rounding only.
  EXPECT_NEAR(r[0], 5 * 0.2, 1e-14);
  EXPECT_EQ(r[1], 0.0);
  EXPECT_EQ(r[2], 0.0);
}

TEST(InequalityResidualPenalty, JacobianMatchesCentralDifferences) {
  Fixture f(InequalityMode::kPenalty);
  // Away from the kink (see the file comment): |lambda/rho - g| >= 0.366 for every component.
  const std::vector<double> g = HandG(kPenaltyPoint[0]);
  for (int i = 0; i < 3; ++i) ASSERT_GT(std::abs(kLambda[i] / kRho - g[i]), 1e-4) << i;
  // kJacobianTolerance: see tests/support/jacobian_check.h.
  const auto check = testing::CheckJacobians(*f.cost, kPenaltyPoint);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
  // The active rows are -sqrt(rho) grad g_i, the inactive row is zero: d r_0 / d x_0 = -2 x1.
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, kPenaltyPoint, &r, &jac));
  EXPECT_NEAR(jac[0][0], -2.0 * 0.5, 1e-15);  // one product: rounding only
  for (int j = 0; j < 3; ++j) EXPECT_EQ(jac[0][3 + j], 0.0) << "inactive row, column " << j;
}

TEST(InequalityResidualPenalty, InactiveSlopesReportTheLinearValueEverywhere) {
  // PenaltyState::inactive_slopes (the projected LM's piecewise model): no max(0, .), so the
  // inactive row 1 is sqrt(rho) (lambda/rho - g) = 2 (0.1 - 0.87) = -1.54 with the active
  // slope, and the active rows are unchanged.
  Fixture f(InequalityMode::kPenalty);
  std::vector<double> plain, r;
  std::vector<std::vector<double>> plain_jac, jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, kPenaltyPoint, &plain, &plain_jac));
  f.state->inactive_slopes = true;
  ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, kPenaltyPoint, &r, &jac));
  const std::vector<double> g = HandG(kPenaltyPoint[0]);
  EXPECT_NEAR(r[1], 2.0 * (kLambda[1] / kRho - g[1]), 1e-14);  // rounding only
  EXPECT_LT(r[1], -1.5);
  // d r_1 / dx = -sqrt(rho) grad g_1 = -2 (-2 x0, 0, -0.3) = (2.4, 0, 0.6); rounding only.
  EXPECT_NEAR(jac[0][3], 2.4, 1e-14);
  EXPECT_EQ(jac[0][4], 0.0);
  EXPECT_NEAR(jac[0][5], 0.6, 1e-14);
  for (int i : {0, 2}) {
    EXPECT_EQ(r[size_t(i)], plain[size_t(i)]) << "active row " << i;
    for (size_t j = size_t(3 * i); j < size_t(3 * i + 3); ++j) {
      EXPECT_EQ(jac[0][j], plain_jac[0][j]) << "active row " << i;
    }
  }
  // And its Jacobian is the linear residual's everywhere (no kink left to avoid).
  const auto check = testing::CheckJacobians(*f.cost, kPenaltyPoint);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

// ---- barrier mode ----

TEST(InequalityResidualBarrier, ValuesMatchClosedForm) {
  Fixture f(InequalityMode::kBarrier);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, kBarrierPoint, &r));
  const std::vector<double> g = HandG(kBarrierPoint[0]);
  const double t[3] = {g[0] / kDelta[0], g[1] / kDelta[1], g[2] / kDelta[2]};
  ASSERT_LT(t[0], 1.0);
  ASSERT_LT(t[1], 1.0);
  ASSERT_GE(t[2], 1.0);
  for (int i = 0; i < 3; ++i) {
    const double expected = std::sqrt(kMu) * std::sqrt(2 * Phi(t[i]));
    // t - 1 - ln t is well conditioned for |t - 1| > 0.2 (no cancellation): 1e-14 relative.
    EXPECT_NEAR(r[i], expected, 1e-14 * std::max(1e-3, expected)) << "component " << i;
    // And the barrier term itself: 1/2 r^2 = mu phi(t).
    EXPECT_NEAR(0.5 * r[i] * r[i], kMu * Phi(t[i]), 1e-14 * std::max(1e-6, kMu * Phi(t[i])))
        << "component " << i;
  }
  EXPECT_EQ(r[2], 0.0);  // t >= 1: exactly zero
  // phi(0.725) = 0.0466..., phi(0.24) = 0.66712: guard against a wrong reference as well.
  EXPECT_NEAR(Phi(t[0]), 0.725 - 1 - std::log(0.725), 1e-15);
  EXPECT_NEAR(Phi(0.24), 0.66711635564, 1e-10);  // reference to 11 digits
}

TEST(InequalityResidualBarrier, ReturnsFalseAtNonPositiveG) {
  Fixture f(InequalityMode::kBarrier);
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  // g = (0, 0.35, 0.784): exactly on the boundary of component 0.
  const std::vector<std::vector<double>> on_boundary = {{1.0, 0.5, 0.5}};
  ASSERT_EQ(HandG(on_boundary[0])[0], 0.0);
  EXPECT_FALSE(testing::EvaluateResiduals(*f.cost, on_boundary, &r));
  EXPECT_FALSE(testing::EvaluateResiduals(*f.cost, on_boundary, &r, &jac));
  // The PHR point violates component 0 (g = -0.2).
  EXPECT_FALSE(testing::EvaluateResiduals(*f.cost, kPenaltyPoint, &r));
  EXPECT_FALSE(testing::EvaluateResiduals(*f.cost, kPenaltyPoint, &r, &jac));
  // The same cost function in penalty mode evaluates there (the mode is read live).
  f.state->inequality_mode = InequalityMode::kPenalty;
  EXPECT_TRUE(testing::EvaluateResiduals(*f.cost, kPenaltyPoint, &r));
}

TEST(InequalityResidualBarrier, JacobianMatchesCentralDifferences) {
  Fixture f(InequalityMode::kBarrier);
  // Away from t = 1 (see the file comment).
  const std::vector<double> g = HandG(kBarrierPoint[0]);
  for (int i = 0; i < 3; ++i) ASSERT_GT(std::abs(g[i] / kDelta[i] - 1), 1e-3) << i;
  // kJacobianTolerance: see tests/support/jacobian_check.h.
  const auto check = testing::CheckJacobians(*f.cost, kBarrierPoint);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
  // Row 0 by hand: d/dx sqrt(mu) sqrt(2 phi(t)) = sqrt(mu) (1 - 1/t) / sqrt(2 phi(t)) dt/dx,
  // dt/dx0 = x1 / delta_0. Rounding only, relative.
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, kBarrierPoint, &r, &jac));
  const double t0 = g[0] / kDelta[0];
  const double expected = std::sqrt(kMu) * (1 - 1 / t0) / std::sqrt(2 * Phi(t0)) * 1.2 / 0.8;
  EXPECT_NEAR(jac[0][0], expected, 1e-13 * std::abs(expected));
}

}  // namespace
}  // namespace dirtrel
