// The one wrong-Jacobian test, run over every residual type: each case corrupts every entry of
// every parameter block in turn, by 1e-3 max(1, |J_ij|) (a relative error of 1e-3, far above
// the check's 1e-6 (jacobian_check.h) and far below a typical typo), and the Jacobian check
// must flag each one. Structurally zero entries (off-diagonal weights, inactive rows, a zero
// cost scale) are included: a spurious entry there is caught too.
//
// A residual's test file lists its cases next to its own fixtures and instantiates the test
// with them:
//
//   using testing::WrongJacobianTest;
//   std::vector<testing::ResidualCase> Cases() {
//     return {{"Analytic", [] { return std::make_unique<MyCostFunction>(...); }, {{0.1, 2.0}}}};
//   }
//   INSTANTIATE_TEST_SUITE_P(MyResidual, WrongJacobianTest, ::testing::ValuesIn(Cases()),
//                            testing::CaseName);
//
// This header defines a test (TEST_P), so a test executable includes it from one file only.
#ifndef DIRTREL_TESTS_SUPPORT_WRONG_JACOBIAN_TEST_H_
#define DIRTREL_TESTS_SUPPORT_WRONG_JACOBIAN_TEST_H_

#include <ceres/cost_function.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace testing {

struct ResidualCase {
  std::string name;
  // A fresh block each call: the test wraps one per corrupted entry.
  std::function<std::unique_ptr<ceres::CostFunction>()> make;
  std::vector<std::vector<double>> params;  // a point away from every kink (max, |.|, branch)
};

inline void PrintTo(const ResidualCase& c, std::ostream* os) { *os << c.name; }

inline std::string CaseName(const ::testing::TestParamInfo<ResidualCase>& info) {
  return info.param.name;
}

class WrongJacobianTest : public ::testing::TestWithParam<ResidualCase> {};

TEST_P(WrongJacobianTest, EveryWrongEntryIsCaught) {
  const ResidualCase& c = GetParam();
  const std::unique_ptr<ceres::CostFunction> right = c.make();
  // The unmodified block passes, so a flagged entry below is the corruption's doing.
  const JacobianCheck baseline = CheckJacobians(*right, c.params);
  ASSERT_TRUE(baseline.ok()) << baseline.worst;
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(EvaluateResiduals(*right, c.params, &r, &jac));
  int entries = 0;
  for (size_t b = 0; b < c.params.size(); ++b) {
    const int cols = static_cast<int>(c.params[b].size());
    for (int i = 0; i < right->num_residuals(); ++i) {
      for (int j = 0; j < cols; ++j) {
        const double entry = jac[b][static_cast<size_t>(i) * cols + j];
        const WrongJacobian wrong(c.make(), static_cast<int>(b), i, j,
                                  1e-3 * std::max(1.0, std::abs(entry)));
        const JacobianCheck check = CheckJacobians(wrong, c.params);
        EXPECT_TRUE(check.evaluated);
        EXPECT_FALSE(check.ok()) << "a wrong d r_" << i << " / d p" << b << "_" << j
                                 << " went unnoticed";
        ++entries;
      }
    }
  }
  EXPECT_GT(entries, 0);
}

}  // namespace testing
}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_WRONG_JACOBIAN_TEST_H_
