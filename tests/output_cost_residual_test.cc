// OutputCostResidual: r = sqrt(c) W^1/2 (h(x) - ref), 1/2 |r|^2 = c 1/2 (h - ref)' W (h - ref),
// on the closed-form probe output (tests/support/probe_outputs.h): the cost against the closed
// form with and without time weighting, the Jacobian against central differences, a wrong
// Jacobian caught, and a non-positive time step refused.
#include "solver/residuals/output_cost_residual.h"

#include <gtest/gtest.h>

#include <vector>

#include "solver/linalg/symmetric_sqrt.h"
#include "tests/support/jacobian_check.h"
#include "tests/support/probe_outputs.h"
#include "tests/support/wrong_jacobian_test.h"

namespace dirtrel {
namespace {

const Eigen::Vector4d kX(0.3, -0.7, 1.1, 0.9);
const Eigen::Vector3d kRef(0.5, 0.2, -0.1);

Eigen::Matrix3d Weight() {
  Eigen::Matrix3d W;
  W << 4, 1, 0, 1, 3, 0.5, 0, 0.5, 2;  // symmetric positive definite
  return W;
}

std::unique_ptr<ceres::CostFunction> Cost(bool time_weighted) {
  return OutputCostResidual::Create(testing::ProbeFunction(), SymmetricSqrt(Weight()), kRef,
                                    time_weighted);
}

std::vector<std::vector<double>> Params(bool time_weighted, double h = 0.04) {
  std::vector<std::vector<double>> p = {{kX[0], kX[1], kX[2], kX[3]}};
  if (time_weighted) p.push_back({h});
  return p;
}

double HalfSquaredNorm(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return 0.5 * s;
}

TEST(OutputCostResidualTest, CostIsHalfTheWeightedSquareOfTheError) {
  const Eigen::Vector3d e = testing::ProbeValue(kX) - kRef;
  const double expected = 0.5 * e.dot(Weight() * e);
  for (const bool weighted : {false, true}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*Cost(weighted), Params(weighted), &r));
    ASSERT_EQ(r.size(), 3u);
    // A 3x3 square root by eigen-decomposition, O(1) numbers: 1e-13 relative.
    EXPECT_NEAR(HalfSquaredNorm(r), (weighted ? 0.04 : 1.0) * expected, 1e-13 * expected);
  }
}

TEST(OutputCostResidualTest, JacobianMatchesCentralDifferences) {
  for (const bool weighted : {false, true}) {
    // kJacobianTolerance (1e-6 relative): see jacobian_check.h.
    const auto check = testing::CheckJacobians(*Cost(weighted), Params(weighted));
    EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
  }
}

// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h), with and without the time
// weight, at the points of JacobianMatchesCentralDifferences.
std::vector<testing::ResidualCase> WrongJacobianCases() {
  return {{"TimeWeighted", [] { return Cost(true); }, Params(true)},
          {"NotTimeWeighted", [] { return Cost(false); }, Params(false)}};
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(OutputCost, WrongJacobianTest, ::testing::ValuesIn(WrongJacobianCases()),
                         testing::CaseName);

TEST(OutputCostResidualTest, ANonPositiveTimeStepIsRefused) {
  std::vector<double> r;
  EXPECT_FALSE(testing::EvaluateResiduals(*Cost(true), Params(true, 0.0), &r));
}

}  // namespace
}  // namespace dirtrel
