// The plugin's derivatives checked where a solve stalled (solver/stall_derivative_check.h): the
// knots it picks, a wrong Jacobian entry named at its knot, no alarm for right derivatives, and
// end to end a stalled solve with a wrong Jacobian whose warning and solution.json name the
// entry (before: status infeasible with advice about obstacles and bounds, and no word of it).
#include "solver/stall_derivative_check.h"

#include <memory>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "plugins/loader.h"
#include "solver/io/solution_json.h"
#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

std::shared_ptr<RobotModel> TestRobot(const std::string& name) {
  return LoadRobotFromFile(std::string(DIRTREL_TEST_PLUGIN_DIR) + "/dirtrel_robot_" + name + ".so");
}

// A trajectory of N knots for a robot with nx states and nu inputs, away from zero.
void Trajectory(int N, int nx, int nu, Eigen::MatrixXd* x, Eigen::MatrixXd* u) {
  *x = Eigen::MatrixXd::Constant(N, nx, 0.3);
  *u = Eigen::MatrixXd::Constant(N - 1, nu, -0.2);
  for (int i = 0; i < N; ++i) x->row(i) *= 1.0 + 0.01 * i;
}

TEST(StallDerivativeCheck, SpreadsTheKnotsOverTheIntervals) {
  const std::shared_ptr<RobotModel> pendulum =
      LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_pendulum.so");
  Eigen::MatrixXd x, u;
  Trajectory(51, 2, 1, &x, &u);
  // k = round(j 49 / 4): the first and the last interval and three between.
  EXPECT_EQ(CheckDerivativesAtKnots(*pendulum, x, u).knots, (std::vector<int>{0, 12, 25, 37, 49}));
  Trajectory(3, 2, 1, &x, &u);
  EXPECT_EQ(CheckDerivativesAtKnots(*pendulum, x, u).knots, (std::vector<int>{0, 1}));
  Trajectory(2, 2, 1, &x, &u);
  EXPECT_EQ(CheckDerivativesAtKnots(*pendulum, x, u).knots, (std::vector<int>{0}));
  // No interval, nothing to check.
  EXPECT_FALSE(CheckDerivativesAtKnots(*pendulum, x.topRows(1), u.topRows(0)).ran);
}

TEST(StallDerivativeCheck, RightDerivativesAgree) {
  const std::shared_ptr<RobotModel> pendulum =
      LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_pendulum.so");
  Eigen::MatrixXd x, u;
  Trajectory(21, 2, 1, &x, &u);
  const DerivativeCheckRecord c = CheckDerivativesAtKnots(*pendulum, x, u);
  EXPECT_TRUE(c.ran);
  EXPECT_TRUE(c.agree) << c.worst;
  // The plugin check's own tolerances (dirtrel/plugin_check.h) leave orders of margin.
  EXPECT_LT(c.worst_ratio, 1.0) << c.worst;
}

TEST(StallDerivativeCheck, NamesTheWrongEntryAndItsKnot) {
  const std::shared_ptr<RobotModel> wrong = TestRobot("wrong_derivative");
  Eigen::MatrixXd x, u;
  Trajectory(21, 2, 1, &x, &u);
  const DerivativeCheckRecord c = CheckDerivativesAtKnots(*wrong, x, u);
  EXPECT_TRUE(c.ran);
  EXPECT_FALSE(c.agree);
  // The error 0.5 is the same at every knot relative to max(1, |gain|), gain = 1 + p^2 / 10
  // growing with the position p = 0.3 (1 + 0.01 k): the largest relative error is at the
  // smallest gain, knot 0.
  EXPECT_EQ(c.worst_knot, 0);
  EXPECT_EQ(c.worst.rfind("d f[velocity] / d u[force]: analytic ", 0), 0u) << c.worst;
  EXPECT_GT(c.worst_ratio, 1.0);
}

TEST(StallDerivativeCheck, StalledSolveWarnsAndRecordsIt) {
  const std::string out = ::testing::TempDir() + "dirtrel_stall_derivative_check";
  const std::string command =
      testing::Tool("dirtrel_solve") + " --problem=" + DIRTREL_SOURCE_DIR +
      "/tests/data/problems/wrong_jacobian_stall.yaml --plugin_dir=" + DIRTREL_TEST_PLUGIN_DIR +
      " --noplot --out=" + out;
  const testing::RunResult stderr_only = testing::RunCommand(command + " 2>&1 >/dev/null");
  EXPECT_EQ(stderr_only.exit_code, 4) << stderr_only.output;  // the stall: status infeasible
  EXPECT_NE(stderr_only.output.find("warning: the robot plugin's derivatives disagree with "
                                    "central differences of its\n  dynamics at knot 0 of the "
                                    "result (knots 0, 5, 10, 14, 19 checked, w = 0): d "
                                    "f[velocity] / d u[force]: analytic -1 vs numeric 1 at x = "
                                    "[0, 0], u = [0], w = [0]"),
            std::string::npos)
      << stderr_only.output;
  const Solution s = ReadSolutionJson(out + "/solution.json");
  EXPECT_EQ(s.status, "infeasible");
  EXPECT_TRUE(s.derivative_check.ran);
  EXPECT_FALSE(s.derivative_check.agree);
  EXPECT_EQ(s.derivative_check.worst_knot, 0);
  EXPECT_EQ(s.derivative_check.knots, (std::vector<int>{0, 5, 10, 14, 19}));
  EXPECT_EQ(s.derivative_check.worst.rfind("d f[velocity] / d u[force]: analytic -1 vs ", 0), 0u)
      << s.derivative_check.worst;
  // |-1 - 1| / max(1, 1) = 2 over the Jacobian tolerance 1e-6.
  EXPECT_NEAR(s.derivative_check.worst_ratio, 2e6, 1e3);
}

// The same stall ends with status infeasible; its advice on stdout points at the plugin, not at
// x0, the goal, the bounds and the obstacles (before: that advice alone, for a feasible problem).
TEST(StallDerivativeCheck, InfeasibleVerdictWithWrongDerivativesPointsAtThePlugin) {
  const std::string out = ::testing::TempDir() + "dirtrel_stall_infeasible_advice";
  const testing::RunResult stdout_only = testing::RunCommand(
      testing::Tool("dirtrel_solve") + " --problem=" + DIRTREL_SOURCE_DIR +
      "/tests/data/problems/wrong_jacobian_stall.yaml --plugin_dir=" + DIRTREL_TEST_PLUGIN_DIR +
      " --noplot --out=" + out + " 2>/dev/null");
  EXPECT_EQ(stdout_only.exit_code, 4) << stdout_only.output;
  EXPECT_NE(stdout_only.output.find("infeasible: the constraints cannot be met"), std::string::npos)
      << stdout_only.output;
  EXPECT_NE(stdout_only.output.find("The robot plugin's derivatives disagree with its dynamics"),
            std::string::npos)
      << stdout_only.output;
  EXPECT_NE(stdout_only.output.find("Fix the\n  plugin first"), std::string::npos)
      << stdout_only.output;
  EXPECT_EQ(stdout_only.output.find("Check that x0, the goal"), std::string::npos)
      << stdout_only.output;
}

// A stall with right derivatives (a NaN region, tests/failed_evaluations_test.cc) says they
// agree, on stdout, and warns about nothing.
TEST(StallDerivativeCheck, StallWithRightDerivativesSaysTheyAgree) {
  const std::string out = ::testing::TempDir() + "dirtrel_stall_right_derivatives";
  const testing::RunResult r = testing::RunCommand(
      testing::Tool("dirtrel_solve") + " --problem=" + DIRTREL_SOURCE_DIR +
      "/tests/data/problems/nan_region.yaml --plugin_dir=" + DIRTREL_TEST_PLUGIN_DIR +
      " --noplot --out=" + out + " 2>&1");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("The robot plugin's derivatives agree with central differences"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("disagree"), std::string::npos) << r.output;
  const Solution s = ReadSolutionJson(out + "/solution.json");
  EXPECT_TRUE(s.derivative_check.ran);
  EXPECT_TRUE(s.derivative_check.agree) << s.derivative_check.worst;
}

// A converged solve checks nothing and writes no derivative_check.
TEST(StallDerivativeCheck, ConvergedSolveChecksNothing) {
  const std::string out = ::testing::TempDir() + "dirtrel_converged_no_check";
  const testing::RunResult r =
      testing::RunCommand(testing::Tool("dirtrel_solve") + " --problem=" + DIRTREL_SOURCE_DIR +
                          "/data/problems/double_integrator.yaml --noplot --out=" + out + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("derivatives"), std::string::npos) << r.output;
  const Solution s = ReadSolutionJson(out + "/solution.json");
  EXPECT_FALSE(s.derivative_check.ran);
}

}  // namespace
}  // namespace dirtrel
