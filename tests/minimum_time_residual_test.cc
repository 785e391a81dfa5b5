// MinimumTimeResidual: r = sqrt(2 weight (N - 1) h), so 1/2 r^2 = weight T. The value against
// the closed form, the Jet derivative against d r / d h = weight (N - 1) / r and against
// central differences, and false at h <= 0 (its wrong Jacobians: tests/wrong_jacobian_test.cc).
#include "solver/residuals/minimum_time_residual.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

constexpr double kWeight = 0.8;
constexpr int kIntervals = 20;  // N = 21 knots
constexpr double kH = 0.037;

TEST(MinimumTimeResidual, ValueMatchesClosedForm) {
  auto cost = MakeAutoDiffCostFunction(MinimumTimeResidual(kWeight, kIntervals));
  ASSERT_EQ(cost->num_residuals(), 1);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, {{kH}}, &r));
  // sqrt(2 * 0.8 * 20 * 0.037) = sqrt(1.184); one sqrt and a product: a few ulps.
  EXPECT_NEAR(r[0], std::sqrt(1.184), 1e-15);
  // 1/2 r^2 is the objective weight T = 0.8 * 20 * 0.037 = 0.592 (rounding only).
  EXPECT_NEAR(0.5 * r[0] * r[0], 0.592, 1e-15);
}

TEST(MinimumTimeResidual, JetDerivativeMatchesClosedForm) {
  auto cost = MakeAutoDiffCostFunction(MinimumTimeResidual(kWeight, kIntervals));
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, {{kH}}, &r, &jac));
  // d/dh sqrt(2 w n h) = w n / sqrt(2 w n h) = 16 / sqrt(1.184) ~ 14.7; rounding only, relative.
  const double expected = kWeight * kIntervals / std::sqrt(1.184);
  EXPECT_NEAR(jac[0][0], expected, 1e-14 * expected);
}

TEST(MinimumTimeResidual, JacobianMatchesCentralDifferences) {
  auto cost = MakeAutoDiffCostFunction(MinimumTimeResidual(kWeight, kIntervals));
  // kJacobianTolerance: see tests/support/jacobian_check.h (here r''' ~ 8e3 and the step is
  // 1e-6, so the truncation error s^2 r''' / 6 ~ 1e-9 is well inside it).
  const auto check = testing::CheckJacobians(*cost, {{kH}});
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

TEST(MinimumTimeResidual, ReturnsFalseAtNonPositiveStep) {
  auto cost = MakeAutoDiffCostFunction(MinimumTimeResidual(kWeight, kIntervals));
  for (double h : {0.0, -0.0, -1e-12, -0.5, std::numeric_limits<double>::quiet_NaN()}) {
    std::vector<double> r;
    std::vector<std::vector<double>> jac;
    EXPECT_FALSE(testing::EvaluateResiduals(*cost, {{h}}, &r)) << "h = " << h;
    EXPECT_FALSE(testing::EvaluateResiduals(*cost, {{h}}, &r, &jac)) << "h = " << h << " (jet)";
  }
  // A tiny positive step still evaluates.
  std::vector<double> r;
  EXPECT_TRUE(testing::EvaluateResiduals(*cost, {{1e-300}}, &r));
}

}  // namespace
}  // namespace dirtrel
