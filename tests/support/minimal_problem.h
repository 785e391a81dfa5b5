// Test support: a valid pendulum problem file as text, to derive inline cases from.
//
//   const std::string text = MinimalProblemWith("R: [[0.1]]", "R: [[0.0]]");
#ifndef DIRTREL_TESTS_SUPPORT_MINIMAL_PROBLEM_H_
#define DIRTREL_TESTS_SUPPORT_MINIMAL_PROBLEM_H_

#include <string>

#include <gtest/gtest.h>

namespace dirtrel {
namespace testing_support {

// Line 4 is x0, 5 goal, 7 input_bounds, 11 lqr.Q, 12 lqr.R, 13 lqr.QN.
inline constexpr char kMinimalProblem[] = R"(robot: pendulum
knots: 51
time: {min: 1.0, max: 4.0}
x0: [0, 0]
goal: [pi, 0]
constraints:
  input_bounds: {lower: [-3], upper: [3]}
costs:
  minimum_time: 1.0
lqr:
  Q: {diag: [10, 1]}
  R: [[0.1]]
  QN: {diag: [100, 100]}
)";

// kMinimalProblem with the first occurrence of `from` replaced by `to`.
inline std::string MinimalProblemWith(const std::string& from, const std::string& to) {
  std::string text = kMinimalProblem;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace testing_support
}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_MINIMAL_PROBLEM_H_
