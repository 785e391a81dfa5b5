// Robust circular obstacle (paper eq. 30 for g(x) = |p - c|^2 - r^2 >= 0, p = (x[ix], x[iy])):
//   paper:    g(x + sigma col_k(V)),  V = (S S' + eps^2 I)^1/2 - eps I
//   support:  g(x) - (sqrt(|S' grad g|^2 + eps^2) - eps),  grad g = 2 (p - c) in (ix, iy)
// Values against hand-written closed forms, the support rule against the sampled worst case of
// the linearised g and bracketing the sampled worst case of the true g, Jacobians against
// central differences (also at S = 0), and a wrong Jacobian caught.
#include "solver/residuals/robust_obstacle_residual.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"
#include "tests/support/lifted_fixture.h"
#include "tests/support/wrong_jacobian_test.h"

namespace dirtrel {
namespace {

constexpr double kPi = 3.14159265358979323846;

CircleObstacle Obstacle() {
  CircleObstacle o;
  o.ix = 0;
  o.iy = 1;
  o.cx = 1.0;
  o.cy = -0.5;
  o.radius = 0.4;
  return o;
}

double G(const CircleObstacle& o, const Eigen::VectorXd& x) {
  const double dx = x[o.ix] - o.cx, dy = x[o.iy] - o.cy;
  return dx * dx + dy * dy - o.radius * o.radius;
}

Eigen::VectorXd Gradient(const CircleObstacle& o, const Eigen::VectorXd& x) {
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(x.size());
  grad[o.ix] = 2 * (x[o.ix] - o.cx);
  grad[o.iy] = 2 * (x[o.iy] - o.cy);
  return grad;
}

struct BlockData {
  int nx = 4, columns = 3;
  Eigen::VectorXd x;
  Eigen::MatrixXd S;
  std::vector<std::vector<double>> params() const {
    return {testing::ToVector(x), testing::RowMajor(S)};
  }
};

// A planar point robot x = (px, py, vx, vy) next to the obstacle.
BlockData Make(int columns, unsigned seed, double s_scale = 0.3) {
  BlockData s;
  s.columns = columns;
  s.x = Eigen::Vector4d(0.2, 0.6, 0.3, -0.1);
  std::mt19937 rng(seed);
  s.S = s_scale * testing::RandomMatrix(4, columns, &rng);
  return s;
}

std::unique_ptr<ceres::CostFunction> Cost(const BlockData& s, RobustRule rule,
                                          double eps = kFunnelSpreadEpsilon) {
  return MakeAutoDiffCostFunction(RobustObstacleResidual(Obstacle(), rule, s.nx, s.columns, eps));
}

std::unique_ptr<ceres::CostFunction> Analytic(const BlockData& s, RobustRule rule,
                                              double eps = kFunnelSpreadEpsilon) {
  return std::make_unique<RobustObstacleCostFunction>(Obstacle(), rule, s.nx, s.columns, eps);
}

class RobustObstacleValueTest : public ::testing::TestWithParam<double> {};

TEST_P(RobustObstacleValueTest, PaperRuleMatchesClosedForm) {
  const double eps = GetParam();
  const BlockData s = Make(3, 91);
  const CircleObstacle o = Obstacle();
  const Eigen::MatrixXd V = testing::SqrtmEps(s.S * s.S.transpose(), eps);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(s, RobustRule::kPaper, eps), s.params(), &r));
  ASSERT_EQ(r.size(), size_t(8));
  int k = 0;
  for (int col = 0; col < 4; ++col) {
    for (double sigma : {1.0, -1.0}) {
      // O(1) values through a 4x4 eigen-decomposition: 1e-12 absolute.
      EXPECT_NEAR(r[k], G(o, s.x + sigma * V.col(col)), 1e-12) << "point " << k;
      ++k;
    }
  }
}

TEST_P(RobustObstacleValueTest, SupportRuleMatchesClosedForm) {
  const double eps = GetParam();
  const BlockData s = Make(3, 91);
  const CircleObstacle o = Obstacle();
  const double expected =
      G(o, s.x) - testing::Snorm(s.S.transpose() * Gradient(o, s.x), eps);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(s, RobustRule::kSupport, eps), s.params(), &r));
  ASSERT_EQ(r.size(), size_t(1));
  // O(1) value, a dozen flops: 1e-14 absolute.
  EXPECT_NEAR(r[0], expected, 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Epsilons, RobustObstacleValueTest,
                         ::testing::Values(kFunnelSpreadEpsilon, 0.05));

TEST(RobustObstacleTest, SupportRuleIsTheSampledWorstCase) {
  // S with two columns: the ellipsoid {S z : |z| <= 1} is swept by z on the unit circle.
  const BlockData s = Make(2, 93, 0.1);
  const CircleObstacle o = Obstacle();
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(s, RobustRule::kSupport, 1e-12), s.params(), &r));
  const Eigen::VectorXd grad = Gradient(o, s.x);
  const int samples = 10000;
  double min_linear = INFINITY, min_true = INFINITY;
  for (int k = 0; k < samples; ++k) {
    const double t = 2 * kPi * k / samples;
    const Eigen::Vector2d z(std::cos(t), std::sin(t));
    const Eigen::VectorXd d = s.S * z;
    min_linear = std::min(min_linear, G(o, s.x) + grad.dot(d));
    min_true = std::min(min_true, G(o, s.x + d));
  }
  const double spread = G(o, s.x) - min_linear;
  ASSERT_GT(spread, 0.05);
  // The first-order support value is the linearised worst case: sampling on 10^4 points
  // misses the maximum of a cosine by at most 1 - cos(pi / 10^4) ~ 5e-8 relative; 1e-3
  // relative to the spread as asked.
  EXPECT_NEAR(r[0], min_linear, 1e-3 * spread);
  // g is convex with Hessian 2 I in (px, py): g(x + d) = g(x) + grad'd + |d_xy|^2, so the
  // true worst case lies between the support value and the support value + sigma_max(S_xy)^2.
  Eigen::MatrixXd S_xy(2, 2);
  S_xy << s.S.row(0), s.S.row(1);
  const double sigma_max = Eigen::JacobiSVD<Eigen::MatrixXd>(S_xy).singularValues()[0];
  EXPECT_GE(min_true, r[0] - 1e-12);  // rounding
  EXPECT_LE(min_true, r[0] + sigma_max * sigma_max + 1e-6 * spread);  // + sampling
}

class RobustObstacleJacobianTest : public ::testing::TestWithParam<std::tuple<RobustRule, int>> {
};

TEST_P(RobustObstacleJacobianTest, JacobianMatchesCentralDifferences) {
  const RobustRule rule = std::get<0>(GetParam());
  // Shapes: c = 3 (rank 3 of 4: singular S S'), c = 4 (full rank), S = 0.
  const int shape = std::get<1>(GetParam());
  const BlockData s = shape == 0 ? Make(3, 95) : (shape == 1 ? Make(4, 97) : Make(3, 95, 0.0));
  // kJacobianTolerance (1e-6 relative): see jacobian_check.h.
  testing::ExpectJacobiansMatchCentralDifferences(*Analytic(s, rule), *Cost(s, rule), s.params());
}

TEST_P(RobustObstacleJacobianTest, AnalyticAgreesWithAutodiff) {
  const RobustRule rule = std::get<0>(GetParam());
  const int shape = std::get<1>(GetParam());
  const BlockData s = shape == 0 ? Make(3, 95) : (shape == 1 ? Make(4, 97) : Make(3, 95, 0.0));
  testing::ExpectAnalyticAgreesWithAutodiff(*Analytic(s, rule), *Cost(s, rule), s.params());
}

INSTANTIATE_TEST_SUITE_P(RulesAndShapes, RobustObstacleJacobianTest,
                         ::testing::Combine(::testing::Values(RobustRule::kPaper,
                                                              RobustRule::kSupport),
                                            ::testing::Range(0, 3)));

TEST(RobustObstacleTest, ZeroWidthFunnelGivesTheNominalConstraint) {
  const BlockData s = Make(3, 95, 0.0);
  for (RobustRule rule : {RobustRule::kPaper, RobustRule::kSupport}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*Cost(s, rule), s.params(), &r));
    // sqrt(eps^2) - eps is zero up to one rounding of eps = 1e-4 (1e-20); 1e-15 on O(1) g.
    for (double v : r) EXPECT_NEAR(v, G(Obstacle(), s.x), 1e-15);
  }
}

// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h), both rules, at the point of
// JacobianMatchesCentralDifferences.
std::vector<testing::ResidualCase> WrongJacobianCases() {
  const BlockData s = Make(3, 95);
  std::vector<testing::ResidualCase> cases;
  for (RobustRule rule : {RobustRule::kPaper, RobustRule::kSupport}) {
    const std::string name = rule == RobustRule::kPaper ? "Paper" : "Support";
    cases.push_back({name, [s, rule] { return Cost(s, rule); }, s.params()});
    cases.push_back({name + "Analytic", [s, rule] { return Analytic(s, rule); }, s.params()});
  }
  return cases;
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(RobustObstacle, WrongJacobianTest,
                         ::testing::ValuesIn(WrongJacobianCases()), testing::CaseName);

}  // namespace
}  // namespace dirtrel
