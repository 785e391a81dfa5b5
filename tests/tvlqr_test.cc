// SolveTvlqr (solver/lqr/tvlqr.h) against two oracles that do not use its recursion:
//   - the scalar integrator x+ = x + u with q = r = 1, whose discrete algebraic Riccati
//     equation p = q + p - p^2 / (r + p) has the closed form p = (1 + sqrt(5)) / 2 (the golden
//     ratio) and gain k = p / (1 + p) = 1 / p;
//   - a time-varying 2-state, 1-input system solved as one dense least-squares problem in the
//     stacked inputs (the batch form of LQR): from each knot i, the optimal cost is x_i' P_i x_i
//     and the optimal first input is -K_i x_i, for every x_i.
#include "solver/lqr/tvlqr.h"

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "solver/error.h"

namespace dirtrel {
namespace {

Linearization Scalar(double a, double b) {
  Linearization l;
  l.A = Eigen::MatrixXd::Constant(1, 1, a);
  l.B = Eigen::MatrixXd::Constant(1, 1, b);
  l.G = Eigen::MatrixXd::Zero(1, 0);
  l.f = Eigen::VectorXd::Zero(1);
  return l;
}

TEST(TvlqrTest, ScalarIntegratorConvergesToTheGoldenRatio) {
  const double golden = 0.5 * (1.0 + std::sqrt(5.0));
  const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
  // Started at the fixed point, every P_i is the fixed point and every K_i = 1 / p (to
  // rounding: each step is a handful of operations on numbers of order 1).
  const std::vector<Linearization> lin(10, Scalar(1.0, 1.0));
  const TvlqrResult at_fixed_point = SolveTvlqr(lin, one, one, golden * one);
  ASSERT_EQ(at_fixed_point.P.size(), 11u);
  ASSERT_EQ(at_fixed_point.K.size(), 10u);
  for (int i = 0; i <= 10; ++i) EXPECT_NEAR(at_fixed_point.P[i](0, 0), golden, 1e-14) << i;
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(at_fixed_point.K[i](0, 0), 1.0 / golden, 1e-14) << i;

  // From P_N = 0 the error contracts by (a - b k)^2 = (1 - 1/p)^2 ~ 0.146 per step: after 40
  // steps it is below 1e-30, so P_0 is the closed form to rounding.
  const std::vector<Linearization> long_horizon(40, Scalar(1.0, 1.0));
  const TvlqrResult from_zero = SolveTvlqr(long_horizon, one, one, 0.0 * one);
  EXPECT_EQ(from_zero.P[40](0, 0), 0.0);
  EXPECT_EQ(from_zero.K[39](0, 0), 0.0);           // the last input has no future cost to reduce
  EXPECT_NEAR(from_zero.P[39](0, 0), 1.0, 1e-15);  // q alone
  EXPECT_NEAR(from_zero.P[0](0, 0), golden, 1e-13);
  EXPECT_NEAR(from_zero.K[0](0, 0), 1.0 / golden, 1e-13);
  // A plausible mistake, K = (R + B'PB)^-1 B'P without A, matters here: a = 1 hides it, so
  // the closed form with a = 2 (p = 2 + sqrt(5) for q = r = 1: p^2 - 4p - 1 = 0).
  const std::vector<Linearization> unstable(60, Scalar(2.0, 1.0));
  const TvlqrResult u = SolveTvlqr(unstable, one, one, 0.0 * one);
  const double p2 = 2.0 + std::sqrt(5.0);
  EXPECT_NEAR(u.P[0](0, 0), p2, 1e-12 * p2);
  EXPECT_NEAR(u.K[0](0, 0), 2.0 * p2 / (1.0 + p2), 1e-12);
}

// The cost from knot `first` with the inputs stacked as U = (u_first, ..., u_{n-1}) and the
// states as X = (x_first, ..., x_n) = Phi x + Gamma U:
//   J = X' Qbar X + U' Rbar U,  Qbar = diag(Q, ..., Q, QN),  Rbar = diag(R, ..., R),
// a quadratic in U with Hessian H = Gamma' Qbar Gamma + Rbar. Its minimiser is
// U = -H^-1 Gamma' Qbar Phi x and its minimum x' (Phi' Qbar Phi - Phi' Qbar Gamma H^-1 Gamma'
// Qbar Phi) x: one dense solve, no recursion.
struct BatchLqr {
  Eigen::MatrixXd P;  // minimum = x' P x
  Eigen::MatrixXd K;  // u_first = -K x
};

BatchLqr SolveBatch(const std::vector<Linearization>& lin, int first, const Eigen::MatrixXd& Q,
                    const Eigen::MatrixXd& R, const Eigen::MatrixXd& QN) {
  const int n = static_cast<int>(lin.size()), steps = n - first;
  const int nx = static_cast<int>(Q.rows()), nu = static_cast<int>(R.rows());
  // X = (x_first, ..., x_n): (steps + 1) nx rows.
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Zero((steps + 1) * nx, nx);
  Eigen::MatrixXd Gamma = Eigen::MatrixXd::Zero((steps + 1) * nx, steps * nu);
  Phi.topRows(nx).setIdentity();
  for (int k = 0; k < steps; ++k) {
    const Linearization& l = lin[first + k];
    Phi.middleRows((k + 1) * nx, nx) = l.A * Phi.middleRows(k * nx, nx);
    Gamma.middleRows((k + 1) * nx, nx) = l.A * Gamma.middleRows(k * nx, nx);
    Gamma.block((k + 1) * nx, k * nu, nx, nu) += l.B;
  }
  Eigen::MatrixXd Qbar = Eigen::MatrixXd::Zero((steps + 1) * nx, (steps + 1) * nx);
  Eigen::MatrixXd Rbar = Eigen::MatrixXd::Zero(steps * nu, steps * nu);
  for (int k = 0; k < steps; ++k) {
    Qbar.block(k * nx, k * nx, nx, nx) = Q;
    Rbar.block(k * nu, k * nu, nu, nu) = R;
  }
  Qbar.block(steps * nx, steps * nx, nx, nx) = QN;
  const Eigen::MatrixXd H = Gamma.transpose() * Qbar * Gamma + Rbar;
  const Eigen::MatrixXd gain = H.ldlt().solve(Gamma.transpose() * Qbar * Phi);
  BatchLqr out;
  out.K = gain.topRows(nu);
  out.P = Phi.transpose() * Qbar * Phi - Phi.transpose() * Qbar * Gamma * gain;
  out.P = 0.5 * (out.P + out.P.transpose());
  return out;
}

TEST(TvlqrTest, MatchesADenseSolveOfTheStackedLqrProblemAtEveryKnot) {
  // A lightly damped oscillator whose dynamics change from knot to knot (A_i, B_i vary).
  const int n = 12;
  std::vector<Linearization> lin;
  for (int i = 0; i < n; ++i) {
    Linearization l;
    const double w = 1.0 + 0.1 * i, h = 0.2;
    l.A.resize(2, 2);
    l.A << 1.0, h, -w * w * h, 1.0 - 0.05 * h;
    l.B.resize(2, 1);
    l.B << 0.5 * h * h, h * (1.0 + 0.2 * std::sin(i));
    l.G = Eigen::MatrixXd::Zero(2, 1);
    l.f = Eigen::VectorXd::Zero(2);
    lin.push_back(l);
  }
  Eigen::MatrixXd Q(2, 2), R(1, 1), QN(2, 2);
  Q << 2.0, 0.3, 0.3, 1.0;
  R << 0.5;
  QN << 10.0, 1.0, 1.0, 4.0;
  const TvlqrResult r = SolveTvlqr(lin, Q, R, QN);
  ASSERT_EQ(r.P.size(), size_t(n + 1));
  ASSERT_EQ(r.K.size(), size_t(n));
  EXPECT_EQ(r.P[n], QN);
  // Both sides are exact up to rounding (a 12-step recursion against one dense LDLT solve of
  // a positive definite Hessian of at most 12 x 12): 1e-10 relative leaves orders of margin
  // above rounding, and a wrong term changes the numbers in their leading digits.
  for (int i = 0; i < n; ++i) {
    SCOPED_TRACE("knot " + std::to_string(i));
    const BatchLqr batch = SolveBatch(lin, i, Q, R, QN);
    EXPECT_LE((r.P[i] - batch.P).norm(), 1e-10 * batch.P.norm());
    EXPECT_LE((r.K[i] - batch.K).norm(), 1e-10 * std::max(1.0, batch.K.norm()));
  }
  // The case means something: the gains vary along the horizon and are far from zero.
  EXPECT_GT((r.K[0] - r.K[n - 1]).norm(), 0.1);
  EXPECT_GT(r.K[0].norm(), 0.5);
}

TEST(TvlqrTest, RefusesAnIndefiniteInputWeightNamingTheKnot) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
  const std::vector<Linearization> lin(3, Scalar(1.0, 1.0));
  try {
    SolveTvlqr(lin, one, -1.0 * one, 0.0 * one);  // R + B'PB = -1 at the last interval
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("not positive definite at knot 2"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace dirtrel
