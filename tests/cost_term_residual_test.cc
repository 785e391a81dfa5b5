// CostTermResidual: r = sqrt(cost_scale) r_cost, for cost_scale 1, 0.25 and 0, wrapping the
// time-weighted RunningCostResidual (h != 1, non-symmetric square roots). 1/2 |r|^2 against
// cost_scale h [e'Qe + f'Rf] computed from Q and R directly, the components against the hand
// product, the Jet Jacobian against central differences, a live change of cost_scale, and a failing
// wrapped cost that makes the wrapper fail (its wrong Jacobians: tests/wrong_jacobian_test.cc).
#include "solver/constraints/cost_term_residual.h"

#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "solver/constraints/penalty_state.h"
#include "solver/residuals/autodiff.h"
#include "solver/residuals/minimum_time_residual.h"
#include "solver/residuals/running_cost_residual.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

// Q = M'M, R = N'N with non-symmetric factors M, N used as the square roots.
Eigen::MatrixXd M() {
  Eigen::MatrixXd m(2, 2);
  m << 1.3, -0.6,  //
      0.4, 0.9;
  return m;
}
Eigen::MatrixXd N() { return Eigen::MatrixXd::Constant(1, 1, 0.7); }
Eigen::VectorXd XRef() { return Eigen::Vector2d(3.14159, 0.0); }
Eigen::VectorXd URef() { return Eigen::VectorXd::Constant(1, -0.5); }
constexpr double kH = 0.052;
const std::vector<std::vector<double>> kParams = {{2.4, 1.7}, {1.9}, {kH}};

// h [e'Qe + f'Rf] with Q = M'M, R = N'N, summed entry by entry.
double HandCost() {
  const Eigen::MatrixXd q = M().transpose() * M(), r = N().transpose() * N();
  const double e[2] = {kParams[0][0] - 3.14159, kParams[0][1]}, f = kParams[1][0] + 0.5;
  double s = r(0, 0) * f * f;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) s += e[i] * q(i, j) * e[j];
  return kH * s;
}

struct Wrapped {
  std::shared_ptr<PenaltyState> state = std::make_shared<PenaltyState>();
  std::unique_ptr<ceres::CostFunction> cost;
  explicit Wrapped(double scale) {
    state->cost_scale = scale;
    cost = std::make_unique<CostTermResidual>(
        MakeAutoDiffCostFunction(RunningCostResidual(M(), N(), XRef(), URef(), true)), state);
  }
};

class CostTermTest : public ::testing::TestWithParam<double> {};

TEST_P(CostTermTest, HalfSquaredNormIsScaledCost) {
  const double scale = GetParam();
  Wrapped w(scale);
  ASSERT_EQ(w.cost->num_residuals(), 3);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*w.cost, kParams, &r));
  double half_sq = 0;
  for (double v : r) half_sq += 0.5 * v * v;
  const double expected = scale * HandCost();
  // Two different sums of the same products: rounding, relative to the unscaled cost (~0.6).
  EXPECT_NEAR(half_sq, expected, 1e-13 * HandCost());
  if (scale == 0.0) {
    for (double v : r) EXPECT_EQ(v, 0.0);
  }
}

TEST_P(CostTermTest, ComponentsAreScaledCostResiduals) {
  const double scale = GetParam();
  Wrapped w(scale);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*w.cost, kParams, &r));
  const Eigen::MatrixXd m = M();
  const double e0 = kParams[0][0] - 3.14159, e1 = kParams[0][1];
  const double base[3] = {m(0, 0) * e0 + m(0, 1) * e1, m(1, 0) * e0 + m(1, 1) * e1,
                          0.7 * (kParams[1][0] + 0.5)};
  for (int i = 0; i < 3; ++i) {
    // sqrt(scale) sqrt(2 h) (S e)_i: a few roundings on |r| < 1.
    EXPECT_NEAR(r[i], std::sqrt(scale) * std::sqrt(2 * kH) * base[i], 1e-15) << "component " << i;
  }
}

TEST_P(CostTermTest, JacobianMatchesCentralDifferences) {
  Wrapped w(GetParam());
  // kJacobianTolerance: see tests/support/jacobian_check.h.
  const auto check = testing::CheckJacobians(*w.cost, kParams);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

INSTANTIATE_TEST_SUITE_P(CostScales, CostTermTest, ::testing::Values(1.0, 0.25, 0.0));

TEST(CostTermResidual, ReadsCurrentCostScale) {
  Wrapped w(1.0);
  std::vector<double> full, quarter;
  ASSERT_TRUE(testing::EvaluateResiduals(*w.cost, kParams, &full));
  w.state->cost_scale = 0.25;
  ASSERT_TRUE(testing::EvaluateResiduals(*w.cost, kParams, &quarter));
  // sqrt(0.25) = 0.5 exactly: the residual halves exactly.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(quarter[i], 0.5 * full[i]) << "component " << i;
}

TEST(CostTermResidual, PropagatesFailureOfWrappedCost) {
  for (double scale : {1.0, 0.25, 0.0}) {
    auto state = std::make_shared<PenaltyState>();
    state->cost_scale = scale;
    auto cost = std::make_unique<CostTermResidual>(
        MakeAutoDiffCostFunction(MinimumTimeResidual(1.0, 10)), state);
    std::vector<double> r;
    std::vector<std::vector<double>> jac;
    EXPECT_FALSE(testing::EvaluateResiduals(*cost, {{-0.1}}, &r)) << "scale " << scale;
    EXPECT_FALSE(testing::EvaluateResiduals(*cost, {{-0.1}}, &r, &jac)) << "scale " << scale;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, {{0.1}}, &r));
    // sqrt(scale) sqrt(2 * 10 * 0.1) = sqrt(2 scale): rounding only.
    EXPECT_NEAR(r[0], std::sqrt(2.0 * scale), 1e-15) << "scale " << scale;
  }
}

}  // namespace
}  // namespace dirtrel
