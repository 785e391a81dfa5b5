// A solve whose cost is not finite is no answer: status "failed: non-finite cost", exit code 3,
// and a message saying which part overflows and what to change, not "raise --max_iterations".
// Every input here is inside the input limits (docs/problem_files.md, "Input limits"): an
// unstable scalar system x' = 10^4 x + u + w with zero TVLQR weights, so K = 0 and the funnel
// grows by about 2 10^4 per interval until it overflows. Before: DIRTRAN was reported so only
// when converged, and DIRTREL ended as "max_iterations" with a cost of inf and the advice to
// raise --max_iterations.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "solver/io/solution_json.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_files.h"

namespace dirtrel {
namespace {

std::string UnstableProblem() {
  const std::string path = testing::TempPath("non_finite", "unstable.yaml");
  std::ofstream(path) << "robot: linear\n"
                         "parameters: {nx: 1, nu: 1, nw: 1, nq: 0, \"A[0,0]\": 10000, "
                         "\"B[0,0]\": 1, \"G[0,0]\": 1}\n"
                         "knots: 51\n"
                         "time: {fixed: 1.0}\n"
                         "x0: [0]\n"
                         "goal: [0]\n"
                         "lqr: {Q: [[0]], R: [[1]], QN: [[0]]}\n"
                         "robust: {D: [[1]], Ql: [[1]]}\n";
  return path;
}

void ExpectNonFiniteCostFailure(const std::string& method, const std::string& flags) {
  const std::string out = testing::TempPath("non_finite", method);
  const testing::RunResult r =
      testing::RunCommand(testing::Tool("dirtrel_solve") + " --problem=" + UnstableProblem() +
                          " --method=" + method + " " + flags + " --noplot --out=" + out + " 2>&1");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("failed: the cost is not finite"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("l_W overflows: the funnel grows without bound"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("raise\n  --max_iterations"), std::string::npos) << r.output;
  const Solution s = ReadSolutionJson(out + "/solution.json");
  EXPECT_EQ(s.status, "failed: non-finite cost");
  EXPECT_FALSE(s.converged);
}

// DIRTRAN's trajectory (x = u = 0) is optimal; its l_W by Algorithm 1 is not a number.
TEST(NonFiniteCost, DirtranWithAnOverflowingFunnelFails) {
  ExpectNonFiniteCostFailure("dirtran", "");
}

// DIRTREL's objective itself is not finite: no step helps, so the budget runs out.
TEST(NonFiniteCost, DirtrelWithAnOverflowingFunnelFails) {
  ExpectNonFiniteCostFailure("dirtrel", "--max_iterations=3");
}

}  // namespace
}  // namespace dirtrel
