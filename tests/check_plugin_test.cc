// dirtrel_check_plugin, the command a plugin author runs before the solver: it passes on every
// shipped robot (found in DIRTREL_PLUGIN_DIR when the test runs, so a robot added later is
// covered), fails on the test plugin with a deliberately wrong derivative and names the output
// and the input, and reports bad input with exit code 2.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <boost/filesystem.hpp>
#include <gtest/gtest.h>

#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

using testing::RunResult;

RunResult RunCheck(const std::string& args) {
  return testing::RunCommand(testing::Tool("dirtrel_check_plugin") + " " + args + " 2>&1");
}

std::vector<std::string> ShippedPlugins() {
  namespace fs = boost::filesystem;
  std::vector<std::string> files;
  for (fs::directory_iterator it(DIRTREL_PLUGIN_DIR), end; it != end; ++it) {
    const std::string name = it->path().filename().string();
    if (name.rfind("dirtrel_robot_", 0) == 0 && it->path().extension() == ".so") {
      files.push_back(it->path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The first line of `output` that starts with `prefix` (empty if none).
std::string Line(const std::string& output, const std::string& prefix) {
  size_t begin = 0;
  while (begin < output.size()) {
    const size_t end = output.find('\n', begin);
    const std::string line = output.substr(begin, end == std::string::npos ? end : end - begin);
    if (line.rfind(prefix, 0) == 0) return line;
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return "";
}

const std::string kWrongDerivative =
    std::string(DIRTREL_TEST_PLUGIN_DIR) + "/dirtrel_robot_wrong_derivative.so";

TEST(CheckPlugin, PassesOnEveryShippedRobot) {
  const std::vector<std::string> files = ShippedPlugins();
  ASSERT_GE(files.size(), 3u) << "expected pendulum, cartpole and linear in " << DIRTREL_PLUGIN_DIR;
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    const RunResult r = RunCheck(file);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("PASS: "), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("FAIL"), std::string::npos) << r.output;
    // The report says what was checked.
    for (const char* line : {"  robot ", "  dimensions     nx = ", "  states ", "  inputs ",
                             "  disturbances ", "  parameters", "Jacobian vs central differences",
                             "Hessian vs central differences", "Hessian symmetry"}) {
      EXPECT_NE(r.output.find(line), std::string::npos) << "no '" << line << "' in\n" << r.output;
    }
  }
}

TEST(CheckPlugin, ReportsTheRobotItChecked) {
  const RunResult r = RunCheck(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_pendulum.so");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("robot          pendulum (robot ABI version 1)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("nx = 2, nu = 1, nw = 1, nq = 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("states         theta, thetadot"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("    m          = 1          kg"), std::string::npos) << r.output;
  // The test suite's points by default: 25 samples, each also at w = 0.
  EXPECT_NE(r.output.find("sample points  50: 25 random"), std::string::npos) << r.output;
}

TEST(CheckPlugin, ChecksSeveralFilesAtOnce) {
  std::string args;
  for (const auto& file : ShippedPlugins()) args += file + " ";
  const RunResult r = RunCheck(args + "--samples=3");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("PASS: pendulum"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("PASS: cartpole"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("PASS: linear"), std::string::npos) << r.output;
}

TEST(CheckPlugin, FailsOnAWrongDerivativeNamingTheOutputAndTheInput) {
  const RunResult r = RunCheck(kWrongDerivative);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL: wrong_derivative"), std::string::npos) << r.output;
  // The Jacobian row fails with the plugin's error 0.5, the other rows pass (the error is a
  // constant offset, which the differences of the Hessian check cancel).
  EXPECT_EQ(Line(r.output, "  Jacobian vs central differences"),
            "  Jacobian vs central differences            5.0e-01     1.0e-06   FAIL")
      << r.output;
  for (const char* row :
       {"  structure", "  evaluation", "  xdot of", "  Hessian vs", "  Hessian symmetry"}) {
    const std::string line = Line(r.output, row);
    ASSERT_GE(line.size(), 4u) << "no row '" << row << "' in\n" << r.output;
    EXPECT_EQ(line.substr(line.size() - 4), "PASS") << line;
  }
  // d f_1 / d u: output f[velocity], input u[force].
  EXPECT_NE(r.output.find("worst Jacobian error: d f[velocity] / d u[force]: analytic"),
            std::string::npos)
      << r.output;
}

TEST(CheckPlugin, BadInputIsExitCode2) {
  RunResult r = RunCheck("/nonexistent/dirtrel_robot_nothing.so");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'/nonexistent/dirtrel_robot_nothing.so' does not exist"),
            std::string::npos)
      << r.output;

  r = RunCheck("");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no plugin file given"), std::string::npos) << r.output;

  r = RunCheck(std::string(DIRTREL_TEST_PLUGIN_DIR) + "/dirtrel_robot_no_factory.so");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a dirtrel robot plugin"), std::string::npos) << r.output;

  r = RunCheck(std::string(DIRTREL_TEST_PLUGIN_DIR) + "/dirtrel_robot_wrong_abi.so");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("robot ABI version"), std::string::npos) << r.output;

  r = RunCheck(kWrongDerivative + " --samples=0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = RunCheck(kWrongDerivative + " --samples=many");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = RunCheck(kWrongDerivative + " --no_such_flag=1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(CheckPlugin, BadInputOutranksAFailure) {
  const RunResult r = RunCheck(kWrongDerivative + " /nonexistent/dirtrel_robot_nothing.so");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("FAIL: wrong_derivative"), std::string::npos) << r.output;
}

TEST(CheckPlugin, SameSeedSameReport) {
  const RunResult a = RunCheck(kWrongDerivative + " --samples=4 --seed=7");
  const RunResult b = RunCheck(kWrongDerivative + " --samples=4 --seed=7");
  const RunResult c = RunCheck(kWrongDerivative + " --samples=4 --seed=8");
  EXPECT_EQ(a.output, b.output);
  EXPECT_NE(a.output, c.output);
  EXPECT_NE(a.output.find("sample points  8: 4 random (x, u, w) with seed 7"), std::string::npos)
      << a.output;
}

}  // namespace
}  // namespace dirtrel

namespace dirtrel {
namespace {

const std::string kNanDynamics =
    std::string(DIRTREL_TEST_PLUGIN_DIR) + "/dirtrel_robot_nan_dynamics.so";

// Before: the SDK turned the NaN into `false`, and the report said only "returned false" and
// then "Fix the derivative named above" although no derivative was wrong.
TEST(CheckPlugin, NanInXdotIsNamedAndTheAdviceFitsIt) {
  const RunResult r = RunCheck(kNanDynamics);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("Dynamics() gave a non-finite output: f[x] = nan"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("run it again with a narrower sample box (--range and "
                          "--disturbance_range)."),
            std::string::npos)
      << r.output;
  // A narrower sample box is a flag, not a rebuild (before: "... --disturbance_range, rebuild").
  EXPECT_EQ(r.output.find("--disturbance_range, rebuild"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Fix the derivative named above"), std::string::npos) << r.output;
}

// x in [-0.4, 0.4] stays where sqrt(0.5 - x) is defined: the same plugin passes.
TEST(CheckPlugin, TheSampleBoxIsSetByFlags) {
  const RunResult r = RunCheck(kNanDynamics + " --range=0.4 --disturbance_range=0.1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("x, u entries in [-0.4, 0.4], w entries in [-0.1, 0.1]"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(RunCheck(kNanDynamics + " --range=0").exit_code, 2);
  EXPECT_EQ(RunCheck(kNanDynamics + " --range=nan").exit_code, 2);
}

}  // namespace
}  // namespace dirtrel
