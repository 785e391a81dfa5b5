// Robust task-space obstacle (paper eq. 30 for c(x) = g_o(h(x)) >= 0) on the closed-form probe
// output (tests/support/probe_outputs.h):
//   paper:    c(x + sigma col_k(V)),  V = (S S' + eps^2 I)^1/2 - eps I
//   support:  c(x) - (sqrt(|S' J_h' grad g_o|^2 + eps^2) - eps)
// Values against hand-written closed forms for each shape, the support rule against the
// sampled worst case of the linearised constraint, the nominal constraint when the funnel has
// no width, Jacobians against central differences (the support rule's through the output's
// second derivatives), and a wrong Jacobian caught.
#include "solver/residuals/robust_output_obstacle_residual.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "solver/residuals/output_obstacle_geometry.h"
#include "tests/support/jacobian_check.h"
#include "tests/support/lifted_fixture.h"
#include "tests/support/probe_outputs.h"
#include "tests/support/wrong_jacobian_test.h"

namespace dirtrel {
namespace {

constexpr double kPi = 3.14159265358979323846;

// h(x) = (0.79, 0.80213, -0.231) at x below.
const Eigen::Vector4d kX(0.3, -0.7, 1.1, 0.9);

OutputObstacle Shape(int which) {
  OutputObstacle o;
  if (which == 0) {
    o.shape = ObstacleShape::kSphere;
    o.center = Eigen::Vector3d(0.5, 0.5, 0.0);
    o.radius = 0.3;
  } else if (which == 1) {
    o.shape = ObstacleShape::kBox;
    o.lower = Eigen::Vector3d(0.0, -1.0, -1.0);
    o.upper = Eigen::Vector3d(0.6, 1.0, 1.0);
  } else {
    o.shape = ObstacleShape::kHalfSpace;
    o.normal = Eigen::Vector3d(0.0, 3.0, 4.0);
    o.offset = 1.0;
  }
  return o;
}

double C(const OutputObstacle& o, const Eigen::VectorXd& x) {
  const Eigen::Vector3d y = testing::ProbeValue(x);
  return ObstacleValue(o, y.data());
}

// grad c = J_h' grad g_o.
Eigen::VectorXd GradC(const OutputObstacle& o, const Eigen::VectorXd& x) {
  const Eigen::Vector3d y = testing::ProbeValue(x);
  Eigen::Vector3d grad;
  ObstacleGradient(o, y.data(), grad.data());
  return testing::ProbeJacobian(x).transpose() * grad;
}

// S (4 x columns) with entries of size `scale`. The box's margin to its next face (0.388 in
// g) stays far above the spread of scale 0.05.
Eigen::MatrixXd Funnel(int columns, unsigned seed, double scale) {
  std::mt19937 rng(seed);
  return scale * testing::RandomMatrix(4, columns, &rng);
}

std::vector<std::vector<double>> Params(const Eigen::MatrixXd& S) {
  return {testing::ToVector(kX), testing::RowMajor(S)};
}

std::unique_ptr<ceres::CostFunction> Cost(int shape, RobustRule rule, int columns,
                                          double eps = kFunnelSpreadEpsilon) {
  return RobustOutputObstacleResidual::Create(testing::ProbeFunction(), Shape(shape), rule, columns,
                                              eps);
}

class RobustOutputObstacleShapeTest : public ::testing::TestWithParam<int> {};

TEST_P(RobustOutputObstacleShapeTest, PaperRuleMatchesClosedForm) {
  const int shape = GetParam();
  const Eigen::MatrixXd S = Funnel(3, 91, 0.05);
  const Eigen::MatrixXd V = testing::SqrtmEps(S * S.transpose(), kFunnelSpreadEpsilon);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(shape, RobustRule::kPaper, 3), Params(S), &r));
  ASSERT_EQ(r.size(), 8u);
  int k = 0;
  for (int col = 0; col < 4; ++col) {
    for (double sigma : {1.0, -1.0}) {
      // O(1) values through a 4x4 eigen-decomposition: 1e-12 absolute.
      EXPECT_NEAR(r[k], C(Shape(shape), kX + sigma * V.col(col)), 1e-12) << "point " << k;
      ++k;
    }
  }
}

TEST_P(RobustOutputObstacleShapeTest, SupportRuleMatchesClosedForm) {
  const int shape = GetParam();
  const Eigen::MatrixXd S = Funnel(3, 91, 0.05);
  const double expected =
      C(Shape(shape), kX) -
      testing::Snorm(S.transpose() * GradC(Shape(shape), kX), kFunnelSpreadEpsilon);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(shape, RobustRule::kSupport, 3), Params(S), &r));
  ASSERT_EQ(r.size(), 1u);
  // O(1) value, a few dozen flops: 1e-14 absolute.
  EXPECT_NEAR(r[0], expected, 1e-14);
}

TEST_P(RobustOutputObstacleShapeTest, ZeroWidthFunnelGivesTheNominalConstraint) {
  const int shape = GetParam();
  const Eigen::MatrixXd S = Eigen::MatrixXd::Zero(4, 3);
  for (RobustRule rule : {RobustRule::kPaper, RobustRule::kSupport}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*Cost(shape, rule, 3), Params(S), &r));
    // sqrt(eps^2) - eps is zero up to one rounding of eps = 1e-4 (1e-20); 1e-15 on O(1) g.
    for (double v : r) EXPECT_NEAR(v, C(Shape(shape), kX), 1e-15);
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, RobustOutputObstacleShapeTest, ::testing::Range(0, 3));

TEST(RobustOutputObstacleTest, SupportRuleIsTheSampledWorstCaseOfTheLinearisation) {
  // S with two columns: the ellipsoid {S z : |z| <= 1} is swept by z on the unit circle.
  const Eigen::MatrixXd S = Funnel(2, 93, 0.1);
  const OutputObstacle o = Shape(0);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(0, RobustRule::kSupport, 2, 1e-12), Params(S), &r));
  const Eigen::VectorXd grad = GradC(o, kX);
  double min_linear = INFINITY;
  const int samples = 10000;
  for (int k = 0; k < samples; ++k) {
    const double t = 2 * kPi * k / samples;
    const Eigen::Vector2d z(std::cos(t), std::sin(t));
    min_linear = std::min(min_linear, C(o, kX) + grad.dot(S * z));
  }
  const double spread = C(o, kX) - min_linear;
  ASSERT_GT(spread, 0.01);
  // Sampling 10^4 points misses the maximum of a cosine by at most 1 - cos(pi / 10^4) ~ 5e-8
  // relative; 1e-3 relative to the spread.
  EXPECT_NEAR(r[0], min_linear, 1e-3 * spread);
}

class RobustOutputObstacleJacobianTest
    : public ::testing::TestWithParam<std::tuple<RobustRule, int, int>> {};

TEST_P(RobustOutputObstacleJacobianTest, JacobianMatchesCentralDifferences) {
  const auto [rule, shape, funnel] = GetParam();
  // Funnels: c = 3 (rank 3 of 4: singular S S'), c = 4 (full rank), S = 0.
  const Eigen::MatrixXd S = funnel == 0
                                ? Funnel(3, 95, 0.05)
                                : (funnel == 1 ? Funnel(4, 97, 0.05) : Eigen::MatrixXd::Zero(4, 3));
  // kJacobianTolerance (1e-6 relative): see jacobian_check.h.
  const auto check = testing::CheckJacobians(*Cost(shape, rule, int(S.cols())), Params(S));
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

INSTANTIATE_TEST_SUITE_P(RulesShapesFunnels, RobustOutputObstacleJacobianTest,
                         ::testing::Combine(::testing::Values(RobustRule::kPaper,
                                                              RobustRule::kSupport),
                                            ::testing::Range(0, 3), ::testing::Range(0, 3)));

// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h), every shape and both rules, at
// the points of JacobianMatchesCentralDifferences.
std::vector<testing::ResidualCase> WrongJacobianCases() {
  const Eigen::MatrixXd S = Funnel(3, 95, 0.05);
  const char* const shapes[] = {"Sphere", "Box", "HalfSpace"};
  std::vector<testing::ResidualCase> cases;
  for (int shape = 0; shape < 3; ++shape) {
    for (RobustRule rule : {RobustRule::kPaper, RobustRule::kSupport}) {
      cases.push_back(
          {std::string(shapes[shape]) + (rule == RobustRule::kPaper ? "Paper" : "Support"),
           [shape, rule] { return Cost(shape, rule, 3); }, Params(S)});
    }
  }
  return cases;
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(RobustOutputObstacle, WrongJacobianTest,
                         ::testing::ValuesIn(WrongJacobianCases()), testing::CaseName);

}  // namespace
}  // namespace dirtrel
