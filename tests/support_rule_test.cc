// The support rule of docs/design.md: constraints against brute force: over the 2-D ellipsoid
// {F z : |z| <= 1} (E = F F'), max a'dx = |F' a|, which SmoothNorm (funnel_spread.h) computes up
// to eps; and RobustStateBoundResidual's support rule for a box bound equals the sampled worst
// case of the bound over the ellipsoid. 10^4 points z on the unit circle.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "solver/residuals/autodiff.h"
#include "solver/residuals/funnel_spread.h"
#include "solver/residuals/robust_state_bound_residual.h"
#include "tests/support/jacobian_check.h"
#include "tests/support/lifted_fixture.h"

namespace dirtrel {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSamples = 10000;

// A full-rank, non-axis-aligned F: the ellipsoid is tilted, so neither |a| nor the paper's
// semi-axis points give the support value.
Eigen::Matrix2d ChosenF() {
  Eigen::Matrix2d F;
  F << 1.2, -0.7, 0.9, 0.4;
  return F;
}

std::vector<Eigen::Vector2d> CirclePoints() {
  std::vector<Eigen::Vector2d> z;
  for (int k = 0; k < kSamples; ++k) {
    const double t = 2 * kPi * k / kSamples;
    z.emplace_back(std::cos(t), std::sin(t));
  }
  return z;
}

// Sampling the maximum of |F'a| cos(t - t0) on 10^4 points misses it by at most
// 1 - cos(pi / 10^4) ~ 5e-8 relative; 1e-3 relative as asked leaves a wide margin.
constexpr double kSampleTolerance = 1e-3;

TEST(SupportRuleTest, SupportValueIsTheMaximumOverTheEllipsoid) {
  const Eigen::Matrix2d F = ChosenF();
  const std::vector<Eigen::Vector2d> a_list = {
      Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.8, -1.7),
      Eigen::Vector2d(-2.5, 0.3)};
  const auto z = CirclePoints();
  for (const Eigen::Vector2d& a : a_list) {
    double sampled = -INFINITY;
    for (const auto& zk : z) sampled = std::max(sampled, a.dot(F * zk));
    const double support = (F.transpose() * a).norm();
    EXPECT_NEAR(support, sampled, kSampleTolerance * sampled) << "a = " << a.transpose();
    // Sampling never exceeds the true maximum (rounding: 1e-12).
    EXPECT_LE(sampled, support + 1e-12);
    // SmoothNorm with eps = 1e-12: the same value to within eps.
    const Eigen::Vector2d Fta = F.transpose() * a;
    const double smooth = SmoothNorm<double>(Fta, 1e-12);
    EXPECT_NEAR(smooth, support, 1e-12 + 1e-15 * support);
    EXPECT_NEAR(smooth, sampled, kSampleTolerance * sampled);
  }
}

TEST(SupportRuleTest, SmoothNormUnderestimatesByAtMostEps) {
  const Eigen::Vector2d v(0.3, -0.4);  // |v| = 0.5
  for (double eps : {1e-12, 1e-4, 0.1, 10.0}) {
    const double s = SmoothNorm<double>(v, eps);
    EXPECT_LE(s, 0.5 + 1e-15);
    EXPECT_GE(s, 0.5 - eps - 1e-15);  // 1e-15: rounding
    // Closed form sqrt(0.25 + eps^2) - eps (rounding 1e-15).
    EXPECT_NEAR(s, std::sqrt(0.25 + eps * eps) - eps, 1e-15);
  }
  // Zero at zero (one rounding of eps).
  EXPECT_LE(std::abs(SmoothNorm<double>(Eigen::Vector2d(0.0, 0.0), 1e-4)), 3e-20);
}

TEST(SupportRuleTest, RobustStateBoundIsTheSampledWorstCase) {
  const Eigen::Matrix2d F = ChosenF();
  const Eigen::Vector2d x(0.3, -0.2);
  const double ub0 = 2.5, ub1 = 1.8, lb1 = -2.0;
  Bounds bounds;
  bounds.lower = Eigen::Vector2d(-kInfinity, lb1);
  bounds.upper = Eigen::Vector2d(ub0, ub1);
  auto cost = MakeAutoDiffCostFunction(
      RobustStateBoundResidual(bounds, RobustRule::kSupport, 2, 2, 1e-12));
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, {testing::ToVector(x), testing::RowMajor(F)}, &r));
  // Sides in component order, lower before upper: x_0 <= ub0, x_1 >= lb1, x_1 <= ub1.
  ASSERT_EQ(r.size(), size_t(3));
  // The closed form ub - x_j - |row_j(S)|: the smoothing moves it by at most eps = 1e-12,
  // rounding of O(1) values by 1e-14.
  const double tol = 1e-12 + 1e-14;
  EXPECT_NEAR(r[0], ub0 - x[0] - F.row(0).norm(), tol);
  EXPECT_NEAR(r[1], x[1] - lb1 - F.row(1).norm(), tol);
  EXPECT_NEAR(r[2], ub1 - x[1] - F.row(1).norm(), tol);
  // The sampled worst case of each side over x + F z.
  double worst0 = INFINITY, worst1_lower = INFINITY, worst1_upper = INFINITY;
  for (const auto& zk : CirclePoints()) {
    const Eigen::Vector2d p = x + F * zk;
    worst0 = std::min(worst0, ub0 - p[0]);
    worst1_lower = std::min(worst1_lower, p[1] - lb1);
    worst1_upper = std::min(worst1_upper, ub1 - p[1]);
  }
  // 1e-3 relative (see kSampleTolerance), relative to the spread the rule subtracts.
  EXPECT_NEAR(r[0], worst0, kSampleTolerance * F.row(0).norm());
  EXPECT_NEAR(r[1], worst1_lower, kSampleTolerance * F.row(1).norm());
  EXPECT_NEAR(r[2], worst1_upper, kSampleTolerance * F.row(1).norm());
  // The paper's 2 n points are never worse than the true worst case, and on this tilted
  // ellipsoid they are strictly optimistic: max_k |V_jk| < |row_j(F)|.
  auto paper = MakeAutoDiffCostFunction(
      RobustStateBoundResidual(bounds, RobustRule::kPaper, 2, 2, 1e-12));
  std::vector<double> rp;
  ASSERT_TRUE(testing::EvaluateResiduals(*paper, {testing::ToVector(x), testing::RowMajor(F)}, &rp));
  ASSERT_EQ(rp.size(), size_t(12));
  const double paper_worst0 = *std::min_element(rp.begin(), rp.begin() + 4);
  EXPECT_GT(paper_worst0, worst0 + 0.01);
}

}  // namespace
}  // namespace dirtrel
