// dirtrel_solve --list_robots: every robot on the search path with its dimensions, names,
// parameters and file; --plugin_dir, $DIRTREL_ROBOT_PATH and --robot_path add to it; plugins that
// do not load are skipped with a warning, and the listing still exits 0.
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

using testing::RunResult;

// Runs dirtrel_solve with `args`, with $DIRTREL_ROBOT_PATH set to `robot_path_env` (empty:
// unset, so that the developer's environment does not leak into the test).
RunResult RunSolve(const std::string& args, const std::string& robot_path_env = "",
                   bool merge_stderr = true) {
  const std::string env = robot_path_env.empty()
                              ? "env -u DIRTREL_ROBOT_PATH "
                              : "env DIRTREL_ROBOT_PATH='" + robot_path_env + "' ";
  return testing::RunCommand(env + testing::Tool("dirtrel_solve") + " " + args +
                             (merge_stderr ? " 2>&1" : " 2>/dev/null"));
}

// The block of `output` that describes robot `name`: from its header line to the next header.
std::string Block(const std::string& output, const std::string& name) {
  const size_t begin = output.find("\n" + name + " (nx ");
  if (begin == std::string::npos) return "";
  size_t end = begin + 1;
  // Robot headers start a line without indentation; the next one (or "N robots") ends the block.
  while ((end = output.find('\n', end)) != std::string::npos && end + 1 < output.size() &&
         output[end + 1] == ' ') {
    ++end;
  }
  return output.substr(begin + 1, end == std::string::npos ? std::string::npos : end - begin);
}

const std::string kPluginDir = DIRTREL_PLUGIN_DIR;
const std::string kTestPluginDir = DIRTREL_TEST_PLUGIN_DIR;

// The number of dirtrel_robot_*.so files in kPluginDir: a robot added to robots/ adds one.
int ShippedRobotCount() {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kPluginDir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("dirtrel_robot_", 0) == 0 && entry.path().extension() == ".so") ++count;
  }
  return count;
}

TEST(ListRobots, ListsTheShippedRobotsWithDimensionsNamesParametersAndFiles) {
  const RunResult r = RunSolve("--list_robots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Without --problem: --list_robots is handled first.
  EXPECT_EQ(r.output.find("--problem is required"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("robot plugin search path: "), std::string::npos) << r.output;

  const std::string pendulum = Block(r.output, "pendulum");
  ASSERT_FALSE(pendulum.empty()) << r.output;
  EXPECT_NE(pendulum.find("pendulum (nx 2, nu 1, nw 1)"), std::string::npos) << pendulum;
  EXPECT_NE(pendulum.find("file          " + kPluginDir + "/dirtrel_robot_pendulum.so"),
            std::string::npos)
      << pendulum;
  EXPECT_NE(pendulum.find("states        theta, thetadot"), std::string::npos) << pendulum;
  EXPECT_NE(pendulum.find("inputs        torque"), std::string::npos) << pendulum;
  EXPECT_NE(pendulum.find("disturbances  added_mass"), std::string::npos) << pendulum;
  // A parameter line: name, value, unit, description.
  EXPECT_NE(pendulum.find("    m          = 1          kg"), std::string::npos) << pendulum;

  const std::string cartpole = Block(r.output, "cartpole");
  ASSERT_FALSE(cartpole.empty()) << r.output;
  EXPECT_NE(cartpole.find("cartpole (nx 4, nu 1, nw 1)"), std::string::npos) << cartpole;
  EXPECT_NE(cartpole.find(kPluginDir + "/dirtrel_robot_cartpole.so"), std::string::npos)
      << cartpole;
  EXPECT_NE(cartpole.find("states        x, theta, xdot, thetadot"), std::string::npos) << cartpole;
  EXPECT_NE(cartpole.find("    g          = 9.81       m/s^2"), std::string::npos) << cartpole;

  const std::string linear = Block(r.output, "linear");
  ASSERT_FALSE(linear.empty()) << r.output;
  EXPECT_NE(linear.find("linear (nx 2, nu 1, nw 1)"), std::string::npos) << linear;
  EXPECT_NE(linear.find(kPluginDir + "/dirtrel_robot_linear.so"), std::string::npos) << linear;

  // The test plugins are not on the default path.
  EXPECT_EQ(r.output.find("wrong_derivative"), std::string::npos) << r.output;
}

TEST(ListRobots, PluginDirAddsTheTestRobotsAndWarnsAboutBrokenPlugins) {
  const RunResult r = RunSolve("--list_robots --plugin_dir=" + kTestPluginDir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string wrong = Block(r.output, "wrong_derivative");
  ASSERT_FALSE(wrong.empty()) << r.output;
  EXPECT_NE(wrong.find("wrong_derivative (nx 2, nu 1, nw 1)"), std::string::npos) << wrong;
  EXPECT_NE(wrong.find(kTestPluginDir + "/dirtrel_robot_wrong_derivative.so"), std::string::npos)
      << wrong;
  EXPECT_NE(wrong.find("states        position, velocity"), std::string::npos) << wrong;
  EXPECT_NE(Block(r.output, "nan_dynamics").find(kTestPluginDir), std::string::npos) << r.output;
  // The shipped robots are still listed (the default directory comes last).
  EXPECT_NE(Block(r.output, "pendulum").find(kPluginDir), std::string::npos) << r.output;
  // The plugin without a factory and the one with a wrong ABI version are skipped, by name.
  EXPECT_NE(r.output.find("warning: skipped: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dirtrel_robot_no_factory.so"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dirtrel_robot_wrong_abi.so"), std::string::npos) << r.output;
  // The warnings go to stderr: stdout alone is the listing.
  const RunResult quiet = RunSolve("--list_robots --plugin_dir=" + kTestPluginDir, "", false);
  EXPECT_EQ(quiet.output.find("warning"), std::string::npos) << quiet.output;
}

TEST(ListRobots, EnvironmentVariableAddsDirectories) {
  const RunResult r = RunSolve("--list_robots", kTestPluginDir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(Block(r.output, "wrong_derivative").find(kTestPluginDir), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(kTestPluginDir + ", " + kPluginDir), std::string::npos)
      << "search path: $DIRTREL_ROBOT_PATH, then the default directory\n"
      << r.output;
}

TEST(ListRobots, RobotPathIsListedFirst) {
  const std::string file = kTestPluginDir + "/dirtrel_robot_wrong_derivative.so";
  const RunResult r = RunSolve("--list_robots --robot_path=" + file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const size_t wrong = r.output.find("\nwrong_derivative (nx 2");
  const size_t pendulum = r.output.find("\npendulum (nx 2");
  ASSERT_NE(wrong, std::string::npos) << r.output;
  ASSERT_NE(pendulum, std::string::npos) << r.output;
  EXPECT_LT(wrong, pendulum) << r.output;
  // The --robot_path file, then every shipped robot.
  const std::string count = "\n" + std::to_string(1 + ShippedRobotCount()) + " robots\n";
  EXPECT_NE(r.output.find(count), std::string::npos) << "expected the line" << count << r.output;
}

TEST(ListRobots, MissingRobotPathIsBadInput) {
  const RunResult r = RunSolve("--list_robots --robot_path=/nonexistent/dirtrel_robot_x.so");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/dirtrel_robot_x.so' does not exist"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace dirtrel
