// Funnel cost r = sqrt(2 w) [Q^l^1/2 S ; R^l^1/2 K S], K from P_{i+1} and the LQR weight R:
// the value against a hand-written closed form on the linear plugin, 1/2 |r|^2 against the
// trace form w Tr((Q^l + K'R^l K) E) of eq. 29, the Jacobians of the autodiffed functor and of
// the analytic FunnelCostCostFunction against central differences on the pendulum, analytic
// against autodiff, the prefilled cache path, and wrong Jacobians caught.
#include "solver/residuals/funnel_cost_residual.h"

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
  Eigen::MatrixXd Ql, Rl, sqrt_Ql, sqrt_Rl, S;
  int columns;
  double weight = 0.7;
  std::vector<std::vector<double>> params;
};

// Robust-cost weights different from the LQR weights (Algorithm 1 keeps both); S with r = 2
// columns of E_1 plus nw.
BlockData Make(LiftedCase c, unsigned seed) {
  BlockData s;
  std::mt19937 rng(seed);
  const int nx = c.nx(), nu = c.nu();
  s.columns = 2 + c.nw();
  s.Ql = testing::RandomSpd(nx, &rng);
  s.Rl = 0.5 * testing::RandomSpd(nu, &rng);
  s.sqrt_Ql = testing::SqrtPsd(s.Ql);
  s.sqrt_Rl = testing::SqrtPsd(s.Rl);
  s.S = testing::RandomMatrix(nx, s.columns, &rng);
  s.params = c.Head();
  s.params.push_back(testing::RowMajor(s.S));
  s.c = std::move(c);
  return s;
}

std::unique_ptr<ceres::CostFunction> Autodiff(const BlockData& s,
                                              std::shared_ptr<const LinearizationCache> cache = {}) {
  return MakeAutoDiffCostFunction(FunnelCostResidual(cache ? cache : s.c.cache, 0, s.c.R,
                                                     s.sqrt_Ql, s.sqrt_Rl, s.columns, s.weight));
}
std::unique_ptr<ceres::CostFunction> Analytic(const BlockData& s,
                                              std::shared_ptr<const LinearizationCache> cache = {}) {
  return std::make_unique<FunnelCostCostFunction>(cache ? cache : s.c.cache, 0, s.c.R, s.sqrt_Ql,
                                                  s.sqrt_Rl, s.columns, s.weight);
}

TEST(FunnelCostTest, ValueMatchesClosedFormOnLinearSystem) {
  const BlockData s = Make(testing::LinearLiftedCase(7), 31);
  const LiftedCase& c = s.c;
  const Eigen::MatrixXd K = testing::LqrGain(c.d.A, c.d.B, c.P_next, c.R);
  const double scale = std::sqrt(2.0 * s.weight);
  const Eigen::MatrixXd top = scale * s.sqrt_Ql * s.S, bottom = scale * s.sqrt_Rl * K * s.S;
  const Eigen::MatrixXd E = s.S * s.S.transpose();
  const double trace_form = s.weight * ((s.Ql + K.transpose() * s.Rl * K) * E).trace();
  ASSERT_EQ(s.columns, 4);
  for (const auto& cost : {Autodiff(s), Analytic(s)}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, s.params, &r));
    ASSERT_EQ(r.size(), size_t((3 + 2) * 4));
    for (int col = 0; col < 4; ++col) {
      // O(1) entries, a few dozen flops: 1e-13 absolute.
      for (int row = 0; row < 3; ++row) EXPECT_NEAR(r[row * 4 + col], top(row, col), 1e-13);
      for (int row = 0; row < 2; ++row) {
        EXPECT_NEAR(r[(3 + row) * 4 + col], bottom(row, col), 1e-13);
      }
    }
    // 1/2 |r|^2 is the robust-cost term of eq. 29 times the weight; O(10) sum: 1e-12.
    double half_sq = 0.0;
    for (double v : r) half_sq += 0.5 * v * v;
    EXPECT_NEAR(half_sq, trace_form, 1e-12 * std::max(1.0, trace_form));
  }
}

class FunnelCostPendulumTest : public ::testing::TestWithParam<Integrator> {};

TEST_P(FunnelCostPendulumTest, JacobiansMatchCentralDifferences) {
  const BlockData s = Make(testing::PendulumLiftedCase(GetParam(), 3), 37);
  testing::ExpectJacobiansMatchCentralDifferences(*Analytic(s), *Autodiff(s), s.params);
}

TEST_P(FunnelCostPendulumTest, AnalyticAgreesWithAutodiff) {
  const BlockData s = Make(testing::PendulumLiftedCase(GetParam(), 3), 37);
  testing::ExpectAnalyticAgreesWithAutodiff(*Analytic(s), *Autodiff(s), s.params);
}

INSTANTIATE_TEST_SUITE_P(Integrators, FunnelCostPendulumTest,
                         ::testing::Values(Integrator::kEuler, Integrator::kMidpoint,
                                           Integrator::kRk4));

TEST(FunnelCostTest, JacobiansOnLinearSystemWithTwoInputs) {
  const BlockData s = Make(testing::LinearLiftedCase(9), 41);
  testing::ExpectJacobiansMatchCentralDifferences(*Analytic(s), *Autodiff(s), s.params);
  testing::ExpectAnalyticAgreesWithAutodiff(*Analytic(s), *Autodiff(s), s.params);
}

TEST(FunnelCostTest, PrefilledCacheGivesTheSameNumbers) {
  const BlockData s = Make(testing::PendulumLiftedCase(Integrator::kRk4, 3), 37);
  auto cache = testing::PrefilledCache(s.c, s.params);
  // Same computation read from the cache: 1e-14 allows an evaluation-order difference only.
  auto agree = testing::CompareCostFunctions(*Analytic(s, cache), *Analytic(s), s.params);
  EXPECT_LE(agree.max_error, 1e-14) << agree.worst;
  agree = testing::CompareCostFunctions(*Autodiff(s, cache), *Autodiff(s), s.params);
  EXPECT_LE(agree.max_error, 1e-14) << agree.worst;
}

// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h), both variants, at the point
// of JacobiansMatchCentralDifferences.
std::vector<testing::ResidualCase> WrongJacobianCases() {
  const auto s = std::make_shared<const BlockData>(
      Make(testing::PendulumLiftedCase(Integrator::kMidpoint, 3), 37));
  return {{"Autodiff", [s] { return Autodiff(*s); }, s->params},
          {"Analytic", [s] { return Analytic(*s); }, s->params}};
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(FunnelCost, WrongJacobianTest, ::testing::ValuesIn(WrongJacobianCases()),
                         testing::CaseName);

}  // namespace
}  // namespace dirtrel
