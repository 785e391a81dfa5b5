// Funnel defect c = S_{i+1} - Acl S_i - [0, G D^1/2], Acl = A - B K, K from P_{i+1}: the value
// against a hand-written closed form on the linear plugin, the Jacobians of the autodiffed
// functor and of the analytic FunnelDefectCostFunction against central differences on the
// pendulum, analytic against autodiff, the prefilled cache path, and wrong Jacobians caught.
#include "solver/residuals/funnel_defect_residual.h"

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

// D (nw x nw) positive definite, chosen; its root by eigen-decomposition.
Eigen::MatrixXd DisturbanceSet(int nw) {
  if (nw == 1) return Eigen::MatrixXd::Constant(1, 1, 0.09);
  Eigen::MatrixXd D(2, 2);
  D << 0.5, 0.1, 0.1, 0.3;
  return D;
}

struct BlockData {
  LiftedCase c;
  Eigen::MatrixXd sqrt_D, S, S_next;
  int columns;
  std::vector<std::vector<double>> params;
};

// columns = r + nw with r = 1 (a rank-1 E_1).
BlockData Make(LiftedCase c, unsigned seed) {
  BlockData s;
  s.columns = 1 + c.nw();
  s.sqrt_D = testing::SqrtPsd(DisturbanceSet(c.nw()));
  std::mt19937 rng(seed);
  s.S = testing::RandomMatrix(c.nx(), s.columns, &rng);
  s.S_next = testing::RandomMatrix(c.nx(), s.columns, &rng);
  s.params = c.Head();
  s.params.push_back(testing::RowMajor(s.S));
  s.params.push_back(testing::RowMajor(s.S_next));
  s.c = std::move(c);
  return s;
}

std::unique_ptr<ceres::CostFunction> Autodiff(const BlockData& s,
                                              std::shared_ptr<const LinearizationCache> cache = {}) {
  return MakeAutoDiffCostFunction(FunnelDefectResidual(cache ? cache : s.c.cache, 0, s.c.R,
                                                       s.sqrt_D, s.columns));
}
std::unique_ptr<ceres::CostFunction> Analytic(const BlockData& s,
                                              std::shared_ptr<const LinearizationCache> cache = {}) {
  return std::make_unique<FunnelDefectCostFunction>(cache ? cache : s.c.cache, 0, s.c.R, s.sqrt_D,
                                                    s.columns);
}

TEST(FunnelDefectTest, ValueMatchesClosedFormOnLinearSystem) {
  const BlockData s = Make(testing::LinearLiftedCase(7), 21);
  const LiftedCase& c = s.c;
  // Hand-written: closed-form midpoint A_d, B_d, G_d; K of eq. 13; T = [0, D^1/2].
  const Eigen::MatrixXd K = testing::LqrGain(c.d.A, c.d.B, c.P_next, c.R);
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(2, s.columns);
  T.rightCols(2) = s.sqrt_D;
  const Eigen::MatrixXd expected = s.S_next - (c.d.A - c.d.B * K) * s.S - c.d.G * T;
  // The column layout is what Algorithm 1 needs: the G D^1/2 term enters only the last nw.
  ASSERT_EQ(s.columns, 3);
  for (const auto& cost : {Autodiff(s), Analytic(s)}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, s.params, &r));
    ASSERT_EQ(r.size(), size_t(9));
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        // O(1) entries, a few dozen flops: 1e-13 absolute.
        EXPECT_NEAR(r[row * 3 + col], expected(row, col), 1e-13) << row << "," << col;
      }
    }
  }
}

TEST(FunnelDefectTest, VanishesOnThePropagatedFunnel) {
  BlockData s = Make(testing::LinearLiftedCase(7), 21);
  const LiftedCase& c = s.c;
  const Eigen::MatrixXd K = testing::LqrGain(c.d.A, c.d.B, c.P_next, c.R);
  Eigen::MatrixXd next = (c.d.A - c.d.B * K) * s.S;
  next.rightCols(2) += c.d.G * s.sqrt_D;
  s.params[5] = testing::RowMajor(next);
  for (const auto& cost : {Autodiff(s), Analytic(s)}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, s.params, &r));
    // Rounding of O(1) quantities: 1e-13.
    for (double v : r) EXPECT_NEAR(v, 0.0, 1e-13);
  }
}

class FunnelDefectPendulumTest : public ::testing::TestWithParam<Integrator> {};

TEST_P(FunnelDefectPendulumTest, JacobiansMatchCentralDifferences) {
  const BlockData s = Make(testing::PendulumLiftedCase(GetParam(), 3), 17);
  testing::ExpectJacobiansMatchCentralDifferences(*Analytic(s), *Autodiff(s), s.params);
}

TEST_P(FunnelDefectPendulumTest, AnalyticAgreesWithAutodiff) {
  const BlockData s = Make(testing::PendulumLiftedCase(GetParam(), 3), 17);
  testing::ExpectAnalyticAgreesWithAutodiff(*Analytic(s), *Autodiff(s), s.params);
}

INSTANTIATE_TEST_SUITE_P(Integrators, FunnelDefectPendulumTest,
                         ::testing::Values(Integrator::kEuler, Integrator::kMidpoint,
                                           Integrator::kRk4));

TEST(FunnelDefectTest, JacobiansOnLinearSystemWithTwoInputsAndDisturbances) {
  const BlockData s = Make(testing::LinearLiftedCase(9), 23);
  testing::ExpectJacobiansMatchCentralDifferences(*Analytic(s), *Autodiff(s), s.params);
  testing::ExpectAnalyticAgreesWithAutodiff(*Analytic(s), *Autodiff(s), s.params);
}

TEST(FunnelDefectTest, PrefilledCacheGivesTheSameNumbers) {
  const BlockData s = Make(testing::PendulumLiftedCase(Integrator::kRk4, 3), 17);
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
      Make(testing::PendulumLiftedCase(Integrator::kMidpoint, 3), 17));
  return {{"Autodiff", [s] { return Autodiff(*s); }, s->params},
          {"Analytic", [s] { return Analytic(*s); }, s->params}};
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(FunnelDefect, WrongJacobianTest, ::testing::ValuesIn(WrongJacobianCases()),
                         testing::CaseName);

}  // namespace
}  // namespace dirtrel
