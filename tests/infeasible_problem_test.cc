// Locally infeasible problems (solver/constraints/infeasibility_detector.h), through
// dirtrel_solve: each must end with exit code 4 and status "infeasible", listing the
// constraints that could not be met with their violation, instead of spending the whole
// iteration budget and saying "raise --max_iterations" (before: exit 3).
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "solver/io/solution_json.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_files.h"

namespace dirtrel {
namespace {

using testing::RunResult;

// `problem` (a shipped file) with `from` replaced by `to`.
std::string Variant(const std::string& problem, const std::string& name, const std::string& from,
                    const std::string& to) {
  std::string text = testing::ReadAll(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + problem);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string path = testing::TempPath("infeasible", name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

struct InfeasibleCase {
  const char* name;
  const char* problem;
  const char* from;
  const char* to;
  const char* unmet;  // a constraint the message must list
};

class InfeasibleProblem : public ::testing::TestWithParam<InfeasibleCase> {};

TEST_P(InfeasibleProblem, EndsWithExitCode4AndNamesTheUnmetConstraints) {
  const InfeasibleCase& c = GetParam();
  const std::string out = testing::TempPath("infeasible", c.name);
  const RunResult r = testing::RunCommand(
      testing::Tool("dirtrel_solve") + " --problem=" + Variant(c.problem, c.name, c.from, c.to) +
      " --noplot --out=" + out + " 2>&1");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("infeasible: the constraints cannot be met"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(c.unmet), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("raise\n  --max_iterations"), std::string::npos) << r.output;
  // The plugin's derivatives agree here, so the advice is about the problem itself.
  EXPECT_NE(r.output.find("Check that x0, the goal, the bounds and the obstacles"),
            std::string::npos)
      << r.output;
  const Solution s = ReadSolutionJson(out + "/solution.json");
  EXPECT_EQ(s.status, "infeasible");
  EXPECT_FALSE(s.converged);
  ASSERT_FALSE(s.unmet_constraints.empty());
  // Largest first, and each one really violated (more than the tolerance 1e-6).
  for (size_t k = 0; k < s.unmet_constraints.size(); ++k) {
    EXPECT_GT(s.unmet_constraints[k].second, 1e-6) << s.unmet_constraints[k].first;
    if (k > 0) {
      EXPECT_LE(s.unmet_constraints[k].second, s.unmet_constraints[k - 1].second);
    }
  }
  // Detected early, not at the end of the augmented-Lagrangian loop's 40-iteration budget (the
  // interior point's iterations before it hands over count apart).
  int outer_loop_iterations = 0;
  for (const OuterIterationRecord& rec : s.history) {
    outer_loop_iterations += rec.phase.rfind("interior_point", 0) == 0 ? 0 : 1;
  }
  EXPECT_LT(outer_loop_iterations, 30);
}

INSTANTIATE_TEST_SUITE_P(
    Cli, InfeasibleProblem,
    ::testing::Values(
        // The obstacle contains x0 = (0, 0).
        InfeasibleCase{"obstacle_at_x0", "obstacle.yaml", "center: [1.0, 0.05]",
                       "center: [0.0, 0.0]", "obstacle 0, knot 0"},
        // The obstacle contains the goal (2, 0), at the last of the 41 knots.
        InfeasibleCase{"obstacle_at_goal", "obstacle.yaml", "center: [1.0, 0.05]",
                       "center: [2.0, 0.0]", "obstacle 0, knot 40"},
        // The goal (position 1) lies outside the state bounds (position <= 0.5).
        InfeasibleCase{"goal_outside_bounds", "double_integrator.yaml",
                       "input_bounds: {lower: [-1], upper: [1]}",
                       "input_bounds: {lower: [-1], upper: [1]}\n"
                       "  state_bounds: {lower: [-1, -10], upper: [0.5, 10]}",
                       "state bounds"},
        // Inputs fixed at 0: the double integrator cannot move.
        InfeasibleCase{"inputs_fixed_at_zero", "double_integrator.yaml",
                       "input_bounds: {lower: [-1], upper: [1]}",
                       "input_bounds: {lower: [0], upper: [0]}", "dynamics defect"}),
    [](const ::testing::TestParamInfo<InfeasibleCase>& info) { return info.param.name; });

// A feasible problem is not called infeasible: the shipped double integrator converges.
TEST(InfeasibleProblem, FeasibleProblemStillConverges) {
  const RunResult r = testing::RunCommand(
      testing::Tool("dirtrel_solve") + " --problem=" + DIRTREL_SOURCE_DIR +
      "/data/problems/double_integrator.yaml --noplot --out=" + testing::TempPath("infeasible", "feasible") + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace dirtrel
