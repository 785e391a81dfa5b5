// Riccati defect c = pack(P_i) - pack(Q + K'RK + Acl' P_{i+1} Acl), K = (R + B'P_{i+1}B)^-1
// B'P_{i+1}A: the value against a hand-written closed form on the linear plugin (midpoint
// A_d, B_d in closed form), the Jacobians of the autodiffed functor and of the analytic
// RiccatiDefectCostFunction against central differences on the pendulum, analytic against
// autodiff, the prefilled cache path against the on-the-spot one, and wrong Jacobians caught.
#include "solver/residuals/riccati_defect_residual.h"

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

std::vector<std::vector<double>> Params(const LiftedCase& c, const Eigen::MatrixXd& P_i) {
  auto p = c.Head();
  p.push_back(testing::Packed(P_i));
  return p;
}

std::unique_ptr<ceres::CostFunction> Autodiff(const LiftedCase& c) {
  return MakeAutoDiffCostFunction(RiccatiDefectResidual(c.cache, 0, c.Q, c.R));
}
std::unique_ptr<ceres::CostFunction> Analytic(const LiftedCase& c) {
  return std::make_unique<RiccatiDefectCostFunction>(c.cache, 0, c.Q, c.R);
}

TEST(RiccatiDefectTest, ValueMatchesClosedFormOnLinearSystem) {
  const LiftedCase c = testing::LinearLiftedCase(7);
  std::mt19937 rng(11);
  const Eigen::MatrixXd P_i = testing::RandomSpd(3, &rng);
  // Hand-written: closed-form midpoint A_d, B_d, then eq. 13.
  const Eigen::MatrixXd K = testing::LqrGain(c.d.A, c.d.B, c.P_next, c.R);
  const Eigen::MatrixXd Acl = c.d.A - c.d.B * K;
  const Eigen::MatrixXd predicted = c.Q + K.transpose() * c.R * K + Acl.transpose() * c.P_next * Acl;
  const std::vector<double> expected_pred = testing::Packed(predicted);
  const std::vector<double> packed_P_i = testing::Packed(P_i);
  for (const auto& cost : {Autodiff(c), Analytic(c)}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, Params(c, P_i), &r));
    ASSERT_EQ(r.size(), size_t(6));
    for (int k = 0; k < 6; ++k) {
      // Entries O(10); a few dozen flops in a different order: 1e-12 absolute.
      EXPECT_NEAR(r[k], packed_P_i[k] - expected_pred[k], 1e-12) << "entry " << k;
    }
    // At the Riccati fixed point P_i = predicted the defect vanishes (same rounding bound).
    std::vector<double> r0;
    ASSERT_TRUE(testing::EvaluateResiduals(*cost, Params(c, predicted), &r0));
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(r0[k], 0.0, 1e-12) << "entry " << k;
  }
}

TEST(RiccatiDefectTest, ValueUsesTheGivenR) {
  // K must come from R: a different R changes the defect by the closed-form amount.
  LiftedCase c = testing::LinearLiftedCase(7);
  c.R *= 3.0;
  std::mt19937 rng(11);
  const Eigen::MatrixXd P_i = testing::RandomSpd(3, &rng);
  const Eigen::MatrixXd K = testing::LqrGain(c.d.A, c.d.B, c.P_next, c.R);
  const Eigen::MatrixXd Acl = c.d.A - c.d.B * K;
  const std::vector<double> expected = testing::Packed(
      P_i - (c.Q + K.transpose() * c.R * K + Acl.transpose() * c.P_next * Acl));
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*Analytic(c), Params(c, P_i), &r));
  // As above: 1e-12 absolute on O(10) entries.
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(r[k], expected[k], 1e-12);
}

class RiccatiDefectPendulumTest : public ::testing::TestWithParam<Integrator> {};

TEST_P(RiccatiDefectPendulumTest, JacobiansMatchCentralDifferences) {
  const LiftedCase c = testing::PendulumLiftedCase(GetParam(), 3);
  std::mt19937 rng(5);
  const auto p = Params(c, testing::RandomSpd(2, &rng));
  testing::ExpectJacobiansMatchCentralDifferences(*Analytic(c), *Autodiff(c), p);
}

TEST_P(RiccatiDefectPendulumTest, AnalyticAgreesWithAutodiff) {
  const LiftedCase c = testing::PendulumLiftedCase(GetParam(), 3);
  std::mt19937 rng(5);
  const auto p = Params(c, testing::RandomSpd(2, &rng));
  testing::ExpectAnalyticAgreesWithAutodiff(*Analytic(c), *Autodiff(c), p);
}

INSTANTIATE_TEST_SUITE_P(Integrators, RiccatiDefectPendulumTest,
                         ::testing::Values(Integrator::kEuler, Integrator::kMidpoint,
                                           Integrator::kRk4));

TEST(RiccatiDefectTest, JacobiansOnLinearSystemWithTwoInputs) {
  // nu = 2: the 2x2 solve in K (and its derivative) is exercised, dA/dh != 0.
  const LiftedCase c = testing::LinearLiftedCase(9);
  std::mt19937 rng(13);
  const auto p = Params(c, testing::RandomSpd(3, &rng));
  testing::ExpectJacobiansMatchCentralDifferences(*Analytic(c), *Autodiff(c), p);
  testing::ExpectAnalyticAgreesWithAutodiff(*Analytic(c), *Autodiff(c), p);
}

TEST(RiccatiDefectTest, PrefilledCacheGivesTheSameNumbers) {
  const LiftedCase c = testing::PendulumLiftedCase(Integrator::kRk4, 3);
  std::mt19937 rng(5);
  const auto p = Params(c, testing::RandomSpd(2, &rng));
  auto cache = testing::PrefilledCache(c, p);
  RiccatiDefectCostFunction prefilled(cache, 0, c.Q, c.R);
  auto autodiff_prefilled = MakeAutoDiffCostFunction(RiccatiDefectResidual(cache, 0, c.Q, c.R));
  // Same Compute on the same point, read from the cache instead of recomputed: identical up to
  // nothing; 1e-14 allows for an evaluation-order difference only.
  auto agree = testing::CompareCostFunctions(prefilled, *Analytic(c), p);
  EXPECT_LE(agree.max_error, 1e-14) << agree.worst;
  agree = testing::CompareCostFunctions(*autodiff_prefilled, *Autodiff(c), p);
  EXPECT_LE(agree.max_error, 1e-14) << agree.worst;
}

// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h), both variants, at the point
// of JacobiansMatchCentralDifferences.
std::vector<testing::ResidualCase> WrongJacobianCases() {
  const auto c =
      std::make_shared<const LiftedCase>(testing::PendulumLiftedCase(Integrator::kMidpoint, 3));
  std::mt19937 rng(5);
  const auto p = Params(*c, testing::RandomSpd(2, &rng));
  return {{"Autodiff", [c] { return Autodiff(*c); }, p},
          {"Analytic", [c] { return Analytic(*c); }, p}};
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(RiccatiDefect, WrongJacobianTest,
                         ::testing::ValuesIn(WrongJacobianCases()), testing::CaseName);

}  // namespace
}  // namespace dirtrel
