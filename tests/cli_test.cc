// The dirtrel_solve binary: exit codes (0 converged, 2 bad input, 3 not converged) and error
// messages that name the file, field or knot.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "solver/io/solution_json.h"
#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

using testing::RunResult;

RunResult RunSolver(const std::string& args) {
  return testing::RunCommand(testing::Tool("dirtrel_solve") + " " + args + " 2>&1");
}

std::string BadFile(const std::string& name) {
  return std::string(DIRTREL_SOURCE_DIR) + "/tests/data/problems/" + name;
}

std::string TempDir(const std::string& name) {
  return ::testing::TempDir() + "dirtrel_cli_" + std::to_string(getpid()) + "_" + name;
}

// Each bad problem file: exit code 2 and a message naming the file and what is wrong.
struct BadCase {
  const char* file;
  const char* expected;  // a phrase the message must contain
};

class BadProblemFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadProblemFile, ExitsWithCode2AndSaysWhy) {
  const BadCase& c = GetParam();
  const RunResult r =
      RunSolver("--problem=" + BadFile(c.file) + " --out=" + TempDir(c.file) + " --noplot");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.file), std::string::npos) << "message must name the file:\n"
                                                      << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, BadProblemFile,
    ::testing::Values(BadCase{"malformed.yaml", "YAML syntax error"},
                      BadCase{"unknown_key.yaml", "unknown key"},
                      BadCase{"wrong_matrix_size.yaml", "lqr.Q"},
                      BadCase{"r_not_pd.yaml", "positive definite"},
                      BadCase{"inverted_time.yaml", "time"},
                      BadCase{"ragged_matrix.yaml", "row"},
                      BadCase{"bad_parameter.yaml", "parameters."},
                      BadCase{"missing_lqr.yaml", "lqr"}));

TEST(Cli, UnknownRobotListsTheAvailableOnes) {
  const RunResult r = RunSolver("--problem=" + BadFile("unknown_robot.yaml") +
                                " --out=" + TempDir("unknown_robot") + " --noplot");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no robot named 'no_such_robot'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pendulum"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cartpole"), std::string::npos) << r.output;
}

TEST(Cli, MissingPluginFileIsBadInput) {
  const RunResult r =
      RunSolver("--problem=" + std::string(DIRTREL_SOURCE_DIR) +
                "/data/problems/pendulum.yaml --robot_path=/nonexistent/dirtrel_robot_x.so "
                "--out=" + TempDir("missing_plugin") + " --noplot");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/dirtrel_robot_x.so"), std::string::npos) << r.output;
}

TEST(Cli, NanFromTheDynamicsNamesTheKnot) {
  const RunResult r = RunSolver("--problem=" + BadFile("nan_dynamics.yaml") +
                                " --plugin_dir=" + DIRTREL_TEST_PLUGIN_DIR +
                                " --out=" + TempDir("nan") + " --noplot");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("knot 26"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nan_dynamics"), std::string::npos) << r.output;
}

TEST(Cli, MissingProblemFlagIsBadInput) {
  const RunResult r = RunSolver("--out=" + TempDir("none"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--problem"), std::string::npos) << r.output;
}

TEST(Cli, BadFlagValuesAreBadInput) {
  const std::string pendulum =
      "--problem=" + std::string(DIRTREL_SOURCE_DIR) + "/data/problems/pendulum.yaml";
  for (const char* flag : {"--method=dirtrex", "--integrator=leapfrog", "--knots=1",
                           "--robust_rule=sigma", "--lifted_jacobians=numeric",
                           "--inner_solver=sqp"}) {
    SCOPED_TRACE(flag);
    const RunResult r = RunSolver(pendulum + " " + flag + " --out=" + TempDir("flags"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
  }
}

// A converged solve: exit 0, progress lines, and the output files.
TEST(Cli, PendulumConvergesAndWritesItsOutputs) {
  const std::string out = TempDir("pendulum");
  const RunResult r = RunSolver("--problem=" + std::string(DIRTREL_SOURCE_DIR) +
                                "/data/problems/pendulum.yaml --out=" + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("optimality"), std::string::npos) << "progress lines:\n" << r.output;
  const Solution s = ReadSolutionJson(out + "/solution.json");
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.status, "converged");
  EXPECT_EQ(s.robot, "pendulum");
  EXPECT_EQ(s.N, 51);
  std::ifstream csv(out + "/trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,theta,thetadot,torque");
}

// The pendulum's DIRTRAN with `flags` (an iteration budget too small to converge), into a
// fresh directory `name`: exit 3, and the best iterate is still written, marked as not
// converged with status max_iterations. `run` gets the command's result.
Solution PendulumOutOfIterations(const std::string& name, const std::string& flags,
                                 RunResult* run) {
  const std::string out = TempDir(name);
  *run = RunSolver("--problem=" + std::string(DIRTREL_SOURCE_DIR) +
                   "/data/problems/pendulum.yaml " + flags + " --noplot --out=" + out);
  EXPECT_EQ(run->exit_code, 3) << run->output;
  const Solution s = ReadSolutionJson(out + "/solution.json");
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(s.status, "max_iterations");
  return s;
}

TEST(Cli, NotConvergedStillWritesTheBestIterate) {
  RunResult r;
  const Solution s = PendulumOutOfIterations(
      "budget", "--nlp_solver=augmented_lagrangian --max_iterations=2", &r);
  EXPECT_EQ(s.outer_iterations, 2);
  EXPECT_GT(s.max_violation, 1e-6);
  EXPECT_EQ(s.nlp_solver_stages, std::vector<std::string>{"augmented_lagrangian"});
}

// The default DIRTRAN solver, the interior point, out of iterations (3; the pendulum needs
// about 38): the augmented-Lagrangian loop goes on from its last iterate, here with 2 outer
// iterations, also too few. Both runs are in the counts and the history, in order.
TEST(Cli, InteriorPointHandsOverToTheAugmentedLagrangianLoop) {
  RunResult r;
  const Solution s =
      PendulumOutOfIterations("hand_over", "--max_inner_iterations=3 --max_iterations=2", &r);
  EXPECT_EQ(s.nlp_solver, "interior_point");
  EXPECT_EQ(s.nlp_solver_stages,
            (std::vector<std::string>{"interior_point", "augmented_lagrangian"}));
  EXPECT_EQ(s.outer_iterations, 3 + 2);
  ASSERT_EQ(s.history.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(s.history[size_t(i)].iteration, i + 1);
    EXPECT_EQ(s.history[size_t(i)].phase == "interior_point", i < 3) << s.history[size_t(i)].phase;
  }
  EXPECT_NE(r.output.find("--max_inner_iterations, the interior point's"), std::string::npos)
      << r.output;
}

// DIRTREL on the pendulum with one outer iteration and `flags`, into `out`: not converged.
RunResult OneOuterIterationOfDirtrel(const std::string& out, const std::string& flags) {
  return RunSolver("--problem=" + std::string(DIRTREL_SOURCE_DIR) +
                   "/data/problems/pendulum.yaml --method=dirtrel --max_iterations=1 --noplot " +
                   flags + " --out=" + out);
}

// A solve that runs out of outer iterations says what to try next: here the constraints are
// still violated, so more iterations.
TEST(Cli, NotConvergedSolveSaysWhatToTry) {
  const std::string out = TempDir("dirtrel_budget");
  const RunResult r = OneOuterIterationOfDirtrel(out, "");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("not converged: " + out + "/solution.json holds the best iterate"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("The constraints are still violated"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("raise\n  --max_iterations"), std::string::npos) << r.output;
}

// Feasible (violation 1.2e-2 within a loose 2e-2) but the one inner solve stopped at its
// iteration cap: not converged, and the hint for DIRTREL's stalls.
TEST(Cli, FeasibleButNotConvergedDirtrelSuggestsRefinement) {
  const std::string out = TempDir("dirtrel_stall");
  const RunResult r = OneOuterIterationOfDirtrel(out, "--tolerance=2e-2");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_LE(ReadSolutionJson(out + "/solution.json").max_violation, 2e-2);
  EXPECT_NE(r.output.find("Feasible but not optimal"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("as\n  --initial_guess (mesh refinement)"), std::string::npos)
      << r.output;
  // The default inner solver (auto) is not the projected LM, which is suggested first.
  EXPECT_NE(r.output.find("Try\n  --inner_solver=projected"), std::string::npos) << r.output;
}

// --robust_rule overrides the problem file's robust.rule (paper); solution.json records it.
TEST(Cli, RobustRuleFlagSelectsTheRule) {
  const std::string out = TempDir("rule");
  const RunResult r = RunSolver("--problem=" + std::string(DIRTREL_SOURCE_DIR) +
                                "/data/problems/pendulum.yaml --method=dirtrel "
                                "--robust_rule=support --max_iterations=1 --noplot --out=" + out);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output;
  EXPECT_EQ(ReadSolutionJson(out + "/solution.json").robust_rule, "support");
}

// Warm start from a solution.json: the solve starts at the optimum and converges at once.
TEST(Cli, WarmStartFromASolution) {
  const std::string first = TempDir("warm1"), second = TempDir("warm2");
  const std::string problem =
      "--problem=" + std::string(DIRTREL_SOURCE_DIR) + "/data/problems/pendulum.yaml --noplot";
  ASSERT_EQ(RunSolver(problem + " --out=" + first).exit_code, 0);
  const RunResult r =
      RunSolver(problem + " --initial_guess=" + first + "/solution.json --out=" + second);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Solution a = ReadSolutionJson(first + "/solution.json");
  const Solution b = ReadSolutionJson(second + "/solution.json");
  EXPECT_NEAR(b.h, a.h, 1e-6);
  EXPECT_LT(b.inner_iterations, a.inner_iterations);
}

}  // namespace
}  // namespace dirtrel
