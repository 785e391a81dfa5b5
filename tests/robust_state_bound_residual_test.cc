// Robust state bounds (paper eq. 30), g >= 0 for every finite side s (x_j - b) of the box,
// over the funnel E = S S':
//   paper:    g = s (x_j + sigma V_jk - b),  V = (S S' + eps^2 I)^1/2 - eps I
//   support:  g = s (x_j - b) - (sqrt(|row_j S|^2 + eps^2) - eps)
// Values against hand-written closed forms, Jacobians against central differences (including
// a rank-deficient funnel, where the plain square root is not differentiable, and S = 0), and
// a wrong Jacobian caught.
#include "solver/residuals/robust_state_bound_residual.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"
#include "tests/support/lifted_fixture.h"
#include "tests/support/wrong_jacobian_test.h"

namespace dirtrel {
namespace {

struct BlockData {
  int nx, columns;
  Bounds bounds;
  Eigen::VectorXd x;
  Eigen::MatrixXd S;
  std::vector<std::vector<double>> params() const {
    return {testing::ToVector(x), testing::RowMajor(S)};
  }
};

// nx = 3: x_0 in [-1, 1], x_1 <= 2, x_2 >= -2 (four sides). nx = 2 (the pendulum's size):
// |x_0| <= 3, x_1 <= 4.
BlockData Make(int nx, int columns, unsigned seed, double s_scale = 0.5) {
  BlockData s;
  s.nx = nx;
  s.columns = columns;
  if (nx == 3) {
    s.bounds.lower = Eigen::Vector3d(-1.0, -kInfinity, -2.0);
    s.bounds.upper = Eigen::Vector3d(1.0, 2.0, kInfinity);
    s.x = Eigen::Vector3d(0.2, 1.1, -0.7);
  } else {
    s.bounds.lower = Eigen::Vector2d(-3.0, -kInfinity);
    s.bounds.upper = Eigen::Vector2d(3.0, 4.0);
    s.x = Eigen::Vector2d(0.7, -1.3);
  }
  std::mt19937 rng(seed);
  s.S = s_scale * testing::RandomMatrix(nx, columns, &rng);
  return s;
}

std::unique_ptr<ceres::CostFunction> Cost(const BlockData& s, RobustRule rule,
                                          double eps = kFunnelSpreadEpsilon) {
  return MakeAutoDiffCostFunction(RobustStateBoundResidual(s.bounds, rule, s.nx, s.columns, eps));
}

class RobustStateBoundValueTest : public ::testing::TestWithParam<double> {};

TEST_P(RobustStateBoundValueTest, PaperRuleMatchesClosedForm) {
  const double eps = GetParam();
  const BlockData s = Make(3, 4, 81);
  const Eigen::MatrixXd V = testing::SqrtmEps(s.S * s.S.transpose(), eps);
  std::vector<double> expected;
  for (const BoundTerm& t : FiniteBoundTerms(s.bounds.lower, s.bounds.upper)) {
    for (int k = 0; k < 3; ++k) {
      for (double sigma : {1.0, -1.0}) {
        expected.push_back(t.sign * (s.x[t.index] + sigma * V(t.index, k) - t.bound));
      }
    }
  }
  ASSERT_EQ(expected.size(), size_t(4 * 6));
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(s, RobustRule::kPaper, eps), s.params(), &r));
  ASSERT_EQ(r.size(), expected.size());
  // O(1) values, a 3x3 eigen-decomposition each side: 1e-12 absolute.
  for (size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(r[k], expected[k], 1e-12) << "residual " << k;
}

TEST_P(RobustStateBoundValueTest, SupportRuleMatchesClosedForm) {
  const double eps = GetParam();
  const BlockData s = Make(3, 4, 81);
  std::vector<double> expected;
  for (const BoundTerm& t : FiniteBoundTerms(s.bounds.lower, s.bounds.upper)) {
    const double spread = std::sqrt(s.S.row(t.index).squaredNorm() + eps * eps) - eps;
    expected.push_back(t.sign * (s.x[t.index] - t.bound) - spread);
  }
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(s, RobustRule::kSupport, eps), s.params(), &r));
  ASSERT_EQ(r.size(), size_t(4));
  // O(1) values, a dozen flops: 1e-14 absolute.
  for (size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(r[k], expected[k], 1e-14) << "residual " << k;
}

INSTANTIATE_TEST_SUITE_P(Epsilons, RobustStateBoundValueTest,
                         ::testing::Values(kFunnelSpreadEpsilon, 0.05));

TEST(RobustStateBoundTest, HandWrittenNumbers) {
  // nx = 2, S = [3 4; 0 0] so |row_0| = 5, row_1 = 0. The smoothed semi-axis is
  // sqrt(25 + eps^2) - eps = 5 - eps + O(eps^2), with eps = 1e-12.
  const double eps = 1e-12, five = 5.0 - eps;
  BlockData s = Make(2, 2, 1);
  s.S << 3.0, 4.0, 0.0, 0.0;
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(s, RobustRule::kSupport, eps), s.params(), &r));
  ASSERT_EQ(r.size(), size_t(3));
  // Sides: x_0 >= -3, x_0 <= 3, x_1 <= 4, with x = (0.7, -1.3). Rounding of O(1): 1e-14.
  EXPECT_NEAR(r[0], 0.7 + 3.0 - five, 1e-14);
  EXPECT_NEAR(r[1], 3.0 - 0.7 - five, 1e-14);
  EXPECT_NEAR(r[2], 4.0 + 1.3 - 0.0, 1e-14);
  // Paper rule: S S' = diag(25, 0), V = diag(5 - eps, 0): points x_0 +- (5 - eps) on side 0.
  // Through a 2x2 eigen-decomposition: 1e-13.
  ASSERT_TRUE(testing::EvaluateResiduals(*Cost(s, RobustRule::kPaper, eps), s.params(), &r));
  ASSERT_EQ(r.size(), size_t(12));
  EXPECT_NEAR(r[0], 0.7 + five + 3.0, 1e-13);  // side 0, k = 0, +
  EXPECT_NEAR(r[1], 0.7 - five + 3.0, 1e-13);  // side 0, k = 0, -
  EXPECT_NEAR(r[2], 0.7 + 3.0, 1e-13);         // side 0, k = 1 (zero axis)
  EXPECT_NEAR(r[4], 3.0 - 0.7 - five, 1e-13);  // side 1, k = 0, +
  EXPECT_NEAR(r[8], 4.0 + 1.3, 1e-13);         // side 2, k = 0
}

struct Shape {
  int nx, columns;
  double scale;
};

class RobustStateBoundJacobianTest
    : public ::testing::TestWithParam<std::tuple<RobustRule, int>> {};

// Shapes: nx = 2 full rank, nx = 2 rank 1 (c = 1), nx = 3 rank 2, nx = 3 with S = 0.
const Shape kShapes[] = {{2, 2, 0.5}, {2, 1, 0.5}, {3, 2, 0.5}, {3, 4, 0.0}};

TEST_P(RobustStateBoundJacobianTest, JacobianMatchesCentralDifferences) {
  const RobustRule rule = std::get<0>(GetParam());
  const Shape shape = kShapes[std::get<1>(GetParam())];
  const BlockData s = Make(shape.nx, shape.columns, 83, shape.scale);
  // kJacobianTolerance (1e-6 relative): see jacobian_check.h. Near a singular S S' the paper
  // rule's derivative scales like 1/eps, so the regularisation is what makes this pass.
  const auto check = testing::CheckJacobians(*Cost(s, rule), s.params());
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

INSTANTIATE_TEST_SUITE_P(RulesAndShapes, RobustStateBoundJacobianTest,
                         ::testing::Combine(::testing::Values(RobustRule::kPaper,
                                                              RobustRule::kSupport),
                                            ::testing::Range(0, 4)));

// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h), both rules, at the point of
// JacobianMatchesCentralDifferences.
std::vector<testing::ResidualCase> WrongJacobianCases() {
  const BlockData s = Make(3, 4, 83);
  std::vector<testing::ResidualCase> cases;
  for (RobustRule rule : {RobustRule::kPaper, RobustRule::kSupport}) {
    cases.push_back({rule == RobustRule::kPaper ? "Paper" : "Support",
                     [s, rule] { return Cost(s, rule); }, s.params()});
  }
  return cases;
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(RobustStateBound, WrongJacobianTest,
                         ::testing::ValuesIn(WrongJacobianCases()), testing::CaseName);

}  // namespace
}  // namespace dirtrel
