// Terminal funnel cost r = sqrt(2 w) Q_N^l^1/2 S_N: the value against a hand-written closed
// form, 1/2 |r|^2 against w Tr(Q_N^l E_N) (Algorithm 1, line 14), the Jacobian against central
// differences and against its closed form sqrt(2 w) Q_N^l^1/2 (x) I_c, and a wrong Jacobian
// caught.
#include "solver/residuals/terminal_funnel_cost_residual.h"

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
  Eigen::MatrixXd QNl, sqrt_QNl, S;
  int nx = 3, columns = 4;
  double weight = 1.3;
};

BlockData Make(unsigned seed) {
  BlockData s;
  std::mt19937 rng(seed);
  s.QNl = testing::RandomSpd(s.nx, &rng);
  s.sqrt_QNl = testing::SqrtPsd(s.QNl);
  s.S = testing::RandomMatrix(s.nx, s.columns, &rng);
  return s;
}

std::unique_ptr<ceres::CostFunction> Cost(const BlockData& s) {
  return MakeAutoDiffCostFunction(TerminalFunnelCostResidual(s.sqrt_QNl, s.columns, s.weight));
}

TEST(TerminalFunnelCostTest, ValueMatchesClosedForm) {
  const BlockData s = Make(51);
  auto cost = Cost(s);
  ASSERT_EQ(cost->num_residuals(), 12);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, {testing::RowMajor(s.S)}, &r));
  const Eigen::MatrixXd expected = std::sqrt(2 * s.weight) * s.sqrt_QNl * s.S;
  for (int row = 0; row < s.nx; ++row) {
    for (int c = 0; c < s.columns; ++c) {
      // O(1) entries, three products each: 1e-14 absolute.
      EXPECT_NEAR(r[row * s.columns + c], expected(row, c), 1e-14) << row << "," << c;
    }
  }
  double half_sq = 0.0;
  for (double v : r) half_sq += 0.5 * v * v;
  const double trace_form = s.weight * (s.QNl * s.S * s.S.transpose()).trace();
  // O(10) sum of squares: 1e-12 relative.
  EXPECT_NEAR(half_sq, trace_form, 1e-12 * std::max(1.0, trace_form));
}

TEST(TerminalFunnelCostTest, JacobianMatchesCentralDifferencesAndClosedForm) {
  const BlockData s = Make(53);
  auto cost = Cost(s);
  const std::vector<std::vector<double>> p = {testing::RowMajor(s.S)};
  // kJacobianTolerance (1e-6 relative): see jacobian_check.h.
  const auto check = testing::CheckJacobians(*cost, p);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, p, &r, &jac));
  const int n = s.nx * s.columns;
  const double scale = std::sqrt(2 * s.weight);
  for (int row = 0; row < s.nx; ++row) {
    for (int c = 0; c < s.columns; ++c) {
      for (int k = 0; k < s.nx; ++k) {
        for (int c2 = 0; c2 < s.columns; ++c2) {
          const double expected = c == c2 ? scale * s.sqrt_QNl(row, k) : 0.0;
          // Linear in S: the Jet derivative is the coefficient itself, to rounding (1e-15).
          EXPECT_NEAR(jac[0][(row * s.columns + c) * n + k * s.columns + c2], expected, 1e-15);
        }
      }
    }
  }
}

// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h), at the point of
// JacobianMatchesCentralDifferencesAndClosedForm.
std::vector<testing::ResidualCase> WrongJacobianCases() {
  const BlockData s = Make(53);
  return {{"Autodiff", [s] { return Cost(s); }, {testing::RowMajor(s.S)}}};
}

using testing::WrongJacobianTest;
INSTANTIATE_TEST_SUITE_P(TerminalFunnelCost, WrongJacobianTest,
                         ::testing::ValuesIn(WrongJacobianCases()), testing::CaseName);

}  // namespace
}  // namespace dirtrel
