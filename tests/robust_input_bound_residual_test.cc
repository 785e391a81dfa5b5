// Robust input bounds (paper eq. 31), g >= 0 for every finite side s (u_j - b) of the box,
// with the closed-loop input funnel F = K S (K from P_{i+1}):
//   paper:    g = s (u_j + sigma V_jk - b),  V = (F F' + eps^2 I)^1/2 - eps I
//   support:  g = s (u_j - b) - (sqrt(|row_j F|^2 + eps^2) - eps)
// The values against hand-written closed forms on the linear plugin (nu = 2), the Jacobians of
// the autodiffed functor and of the analytic RobustInputBoundCostFunction against central
// differences on the pendulum and the linear plugin, analytic against autodiff, the funnel of
// zero width (S = 0: knot 0 with E_1 = 0), and wrong Jacobians caught.
#include "solver/residuals/robust_input_bound_residual.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"
#include "tests/support/lifted_fixture.h"
#include "tests/support/wrong_jacobian_test.h"

namespace dirtrel {
namespace {

using testing::LiftedCase;

struct BlockData {
  LiftedCase c;
  Bounds bounds;
  Eigen::MatrixXd S;
  int columns;
  std::vector<std::vector<double>> params;
};

// Linear plugin: u_0 in [-2, 1.5], u_1 <= 0.9 (no lower bound): three sides. Pendulum:
// |u| <= 3. S scaled so the spread is comparable to the distance to the bounds.
BlockData Make(LiftedCase c, unsigned seed, double s_scale = 1.0) {
  BlockData s;
  if (c.nu() == 2) {
    s.bounds.lower = Eigen::Vector2d(-2.0, -kInfinity);
    s.bounds.upper = Eigen::Vector2d(1.5, 0.9);
  } else {
    s.bounds.lower = Eigen::VectorXd::Constant(1, -3.0);
    s.bounds.upper = Eigen::VectorXd::Constant(1, 3.0);
  }
  s.columns = 1 + c.nw();
  std::mt19937 rng(seed);
  s.S = s_scale * testing::RandomMatrix(c.nx(), s.columns, &rng);
  s.params = c.Head();
  s.params.push_back(testing::RowMajor(s.S));
  s.c = std::move(c);
  return s;
}

std::unique_ptr<ceres::CostFunction> Autodiff(const BlockData& s, RobustRule rule,
                                              double eps = kFunnelSpreadEpsilon) {
  return MakeAutoDiffCostFunction(
      RobustInputBoundResidual(s.c.cache, 0, s.c.R, s.bounds, rule, s.columns, eps));
}
std::unique_ptr<ceres::CostFunction> Analytic(const BlockData& s, RobustRule rule,
                                              double eps = kFunnelSpreadEpsilon) {
  return std::make_unique<RobustInputBoundCostFunction>(s.c.cache, 0, s.c.R, s.bounds, rule,
                                                        s.columns, eps);
}

struct Side {
  int j;
  double sign, bound;
};
const std::vector<Side> kLinearSides = {{0, +1.0, -2.0}, {0, -1.0, 1.5}, {1, -1.0, 0.9}};

class RobustInputBoundValueTest : public ::testing::TestWithParam<double> {};

TEST_P(RobustInputBoundValueTest, PaperRuleMatchesClosedForm) {
  const double eps = GetParam();
  const BlockData s = Make(testing::LinearLiftedCase(7), 61);
  const LiftedCase& c = s.c;
  const Eigen::MatrixXd K = testing::LqrGain(c.d.A, c.d.B, c.P_next, c.R);
  const Eigen::MatrixXd F = K * s.S;
  const Eigen::MatrixXd V = testing::SqrtmEps(F * F.transpose(), eps);
  std::vector<double> expected;
  for (const Side& side : kLinearSides) {
    for (int k = 0; k < 2; ++k) {
      for (double sigma : {1.0, -1.0}) {
        expected.push_back(side.sign * (c.u[side.j] + sigma * V(side.j, k) - side.bound));
      }
    }
  }
  // The spread must be visible in the residuals (else the test would not see V at all).
  ASSERT_GT(V.cwiseAbs().maxCoeff(), 0.05);
  for (const auto& cost : {Autodiff(s, RobustRule::kPaper, eps), Analytic(s, RobustRule::kPaper, eps)}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, s.params, &r));
    ASSERT_EQ(r.size(), expected.size());
    // O(1) values; an eigen-decomposition of a 2x2 each side: 1e-12 absolute.
    for (size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(r[k], expected[k], 1e-12) << "residual " << k;
  }
}

TEST_P(RobustInputBoundValueTest, SupportRuleMatchesClosedForm) {
  const double eps = GetParam();
  const BlockData s = Make(testing::LinearLiftedCase(7), 61);
  const LiftedCase& c = s.c;
  const Eigen::MatrixXd K = testing::LqrGain(c.d.A, c.d.B, c.P_next, c.R);
  const Eigen::MatrixXd F = K * s.S;
  std::vector<double> expected;
  for (const Side& side : kLinearSides) {
    const double spread = std::sqrt(F.row(side.j).squaredNorm() + eps * eps) - eps;
    expected.push_back(side.sign * (c.u[side.j] - side.bound) - spread);
  }
  for (const auto& cost : {Autodiff(s, RobustRule::kSupport, eps),
                           Analytic(s, RobustRule::kSupport, eps)}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, s.params, &r));
    ASSERT_EQ(r.size(), size_t(3));
    // O(1) values, a dozen flops: 1e-13 absolute.
    for (size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(r[k], expected[k], 1e-13) << "residual " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Epsilons, RobustInputBoundValueTest,
                         ::testing::Values(kFunnelSpreadEpsilon, 0.05));

TEST(RobustInputBoundTest, SupportRuleIsTheWorstCaseOfThePaperPoints) {
  // |row_j F| >= max_k |V_jk| (a row of the symmetric root has norm sqrt((FF')_jj) = |row_j F|
  // when eps = 0): the support rule is never less conservative than the paper's points.
  const double eps = 1e-12;
  const BlockData s = Make(testing::LinearLiftedCase(7), 61);
  std::vector<double> paper, support;
  ASSERT_TRUE(testing::EvaluateResiduals(*Analytic(s, RobustRule::kPaper, eps), s.params, &paper));
  ASSERT_TRUE(
      testing::EvaluateResiduals(*Analytic(s, RobustRule::kSupport, eps), s.params, &support));
  for (size_t side = 0; side < support.size(); ++side) {
    double min_paper = INFINITY;
    for (int k = 0; k < 4; ++k) min_paper = std::min(min_paper, paper[side * 4 + k]);
    // Rounding: 1e-12.
    EXPECT_GE(min_paper, support[side] - 1e-12) << "side " << side;
  }
}

class RobustInputBoundJacobianTest
    : public ::testing::TestWithParam<std::tuple<RobustRule, bool>> {};

TEST_P(RobustInputBoundJacobianTest, JacobiansMatchCentralDifferences) {
  const RobustRule rule = std::get<0>(GetParam());
  const bool pendulum = std::get<1>(GetParam());
  const BlockData s = pendulum ? Make(testing::PendulumLiftedCase(Integrator::kMidpoint, 3), 67)
                           : Make(testing::LinearLiftedCase(9), 71);
  testing::ExpectJacobiansMatchCentralDifferences(*Analytic(s, rule), *Autodiff(s, rule), s.params);
}

TEST_P(RobustInputBoundJacobianTest, AnalyticAgreesWithAutodiff) {
  const RobustRule rule = std::get<0>(GetParam());
  const bool pendulum = std::get<1>(GetParam());
  const BlockData s = pendulum ? Make(testing::PendulumLiftedCase(Integrator::kRk4, 3), 67)
                           : Make(testing::LinearLiftedCase(9), 71);
  testing::ExpectAnalyticAgreesWithAutodiff(*Analytic(s, rule), *Autodiff(s, rule), s.params);
}

TEST_P(RobustInputBoundJacobianTest, ZeroWidthFunnelIsSmooth) {
  // S = 0 (knot 0 with E_1 = 0): no spread, and finite Jacobians that match differences.
  const RobustRule rule = std::get<0>(GetParam());
  const bool pendulum = std::get<1>(GetParam());
  const BlockData s = pendulum ? Make(testing::PendulumLiftedCase(Integrator::kMidpoint, 3), 67, 0.0)
                           : Make(testing::LinearLiftedCase(9), 71, 0.0);
  for (const auto& cost : {Autodiff(s, rule), Analytic(s, rule)}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, s.params, &r));
    const int reps = rule == RobustRule::kPaper ? 2 * s.c.nu() : 1;
    const auto terms = FiniteBoundTerms(s.bounds.lower, s.bounds.upper);
    ASSERT_EQ(r.size(), terms.size() * reps);
    for (size_t k = 0; k < r.size(); ++k) {
      const BoundTerm& t = terms[k / reps];
      // sqrt(eps^2) - eps: zero up to one rounding of eps (1e-4): 1e-18.
      EXPECT_NEAR(r[k], t.sign * (s.c.u[t.index] - t.bound), 1e-18) << "residual " << k;
    }
    // kJacobianTolerance (1e-6 relative): see jacobian_check.h.
    const auto check = testing::CheckJacobians(*cost, s.params);
    EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
  }
}

INSTANTIATE_TEST_SUITE_P(
    RulesAndRobots, RobustInputBoundJacobianTest,
    ::testing::Combine(::testing::Values(RobustRule::kPaper, RobustRule::kSupport),
                       ::testing::Bool()));

TEST(RobustInputBoundTest, PrefilledCacheGivesTheSameNumbers) {
  BlockData s = Make(testing::LinearLiftedCase(9), 71);
  auto cache = testing::PrefilledCache(s.c, s.params);
  for (RobustRule rule : {RobustRule::kPaper, RobustRule::kSupport}) {
    RobustInputBoundCostFunction prefilled(cache, 0, s.c.R, s.bounds, rule, s.columns);
    // Same computation read from the cache: 1e-14 allows an evaluation-order difference only.
    const auto agree = testing::CompareCostFunctions(prefilled, *Analytic(s, rule), s.params);
    EXPECT_LE(agree.max_error, 1e-14) << agree.worst;
  }
}

// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h), both variants and both rules,
// at the point of JacobiansMatchCentralDifferences.
std::vector<testing::ResidualCase> WrongJacobianCases() {
  const auto s = std::make_shared<const BlockData>(
      Make(testing::PendulumLiftedCase(Integrator::kMidpoint, 3), 67));
  std::vector<testing::ResidualCase> cases;
  for (RobustRule rule : {RobustRule::kPaper, RobustRule::kSupport}) {
    const std::string name = rule == RobustRule::kPaper ? "Paper" : "Support";
    cases.push_back({"Autodiff" + name, [s, rule] { return Autodiff(*s, rule); }, s->params});
    cases.push_back({"Analytic" + name, [s, rule] { return Analytic(*s, rule); }, s->params});
  }
  return cases;
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(RobustInputBound, WrongJacobianTest,
                         ::testing::ValuesIn(WrongJacobianCases()), testing::CaseName);

}  // namespace
}  // namespace dirtrel
