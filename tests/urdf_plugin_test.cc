// The urdf plugin through the loader and problem files: the bare plugin is the built-in two-link
// arm; a configuration (model file and options) reaches the plugin's configured factory; a
// plugin without one refuses a configuration by name; the plugin's own errors come back as
// PluginErrors; `robot: {plugin, file, ...}` parses, with relative files resolved against the
// problem file's directory; data/problems/two_link_swing.yaml prepares and DIRTRAN solves it;
// the configured iiwa passes the derivative check every plugin passes.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <tuple>

#include "dirtrel/plugin_check.h"
#include "plugins/loader.h"
#include "solver/io/problem_file.h"
#include "solver/prepare_problem.h"
#include "solver/solve.h"

namespace dirtrel {
namespace {

const std::string kPluginDir = DIRTREL_PLUGIN_DIR;
const std::string kUrdfPlugin = kPluginDir + "/dirtrel_robot_urdf.so";
const std::string kRobots = std::string(DIRTREL_SOURCE_DIR) + "/data/robots/";

std::string PluginErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e.what();
  }
  return "(no PluginError)";
}

RobotConfiguration Configuration(const std::string& file, const std::string& frame) {
  RobotConfiguration c;
  c.model_file = kRobots + file;
  c.options["disturbance_frame"] = frame;
  return c;
}

TEST(UrdfPluginTest, TheBarePluginIsTheBuiltInTwoLinkArm) {
  const auto robot = LoadRobotFromFile(kUrdfPlugin);
  EXPECT_EQ(robot->Name(), "urdf");
  EXPECT_EQ(robot->NumStates(), 4);
  EXPECT_EQ(robot->NumInputs(), 2);
  EXPECT_EQ(robot->DisturbanceNames(),
            (std::vector<std::string>{"tip_force_x", "tip_force_y", "tip_force_z"}));
}

TEST(UrdfPluginTest, AConfigurationReachesTheConfiguredFactory) {
  const auto iiwa = LoadRobotFromFile(kUrdfPlugin, Configuration("iiwa14.urdf", "weight_link"));
  EXPECT_EQ(iiwa->NumStates(), 14);
  EXPECT_EQ(iiwa->InputNames()[6], "iiwa_joint_7_torque");
  const auto by_name = LoadRobot("urdf", {kPluginDir}, Configuration("pendulum.urdf", "bob"));
  EXPECT_EQ(by_name->NumStates(), 2);
}

TEST(UrdfPluginTest, APluginWithoutConfiguredFactoryRefusesAConfiguration) {
  const std::string message = PluginErrorOf([] {
    LoadRobotFromFile(kPluginDir + "/dirtrel_robot_pendulum.so",
                      Configuration("pendulum.urdf", "bob"));
  });
  EXPECT_NE(message.find("dirtrel_robot_pendulum.so' takes no model file or options (it does "
                         "not export 'dirtrel_create_configured_robot_v1')"),
            std::string::npos)
      << message;
  // Without a configuration it loads as before.
  EXPECT_EQ(LoadRobotFromFile(kPluginDir + "/dirtrel_robot_pendulum.so")->Name(), "pendulum");
}

TEST(UrdfPluginTest, ThePluginsOwnErrorsBecomePluginErrors) {
  std::string message =
      PluginErrorOf([] { LoadRobotFromFile(kUrdfPlugin, Configuration("two_link.urdf", "hand")); });
  EXPECT_NE(message.find("dirtrel_robot_urdf.so': "), std::string::npos) << message;
  EXPECT_NE(message.find("no link named 'hand'. The links of this URDF are: base, upper_arm, "
                         "forearm, tip"),
            std::string::npos)
      << message;
  message = PluginErrorOf(
      [] { LoadRobotFromFile(kUrdfPlugin, Configuration("no_such_arm.urdf", "tip")); });
  EXPECT_NE(message.find("no_such_arm.urdf' cannot be read"), std::string::npos) << message;
}

TEST(UrdfPluginTest, RobotMapInAProblemFile) {
  const std::string rest =
      "knots: 5\ntime: {fixed: 1}\nx0: [0, 0]\ngoal: [0, 0]\n"
      "lqr: {Q: {diag: [1, 1]}, R: [[1]], QN: {diag: [1, 1]}}\n";
  ProblemFile f = ParseProblemYaml(
      "robot: {plugin: urdf, file: ../robots/arm.urdf, disturbance_frame: tip}\n" + rest,
      "data/problems/p.yaml");
  EXPECT_EQ(f.problem.robot, "urdf");
  EXPECT_EQ(f.problem.robot_configuration.model_file, "data/robots/arm.urdf");
  EXPECT_EQ(f.problem.robot_configuration.options.at("disturbance_frame"), "tip");
  f = ParseProblemYaml("robot: {plugin: urdf, file: /abs/arm.urdf}\n" + rest, "p.yaml");
  EXPECT_EQ(f.problem.robot_configuration.model_file, "/abs/arm.urdf");
  f = ParseProblemYaml("robot: pendulum\n" + rest, "p.yaml");
  EXPECT_TRUE(f.problem.robot_configuration.empty());
  try {
    ParseProblemYaml("robot: {file: arm.urdf}\n" + rest, "p.yaml");
    ADD_FAILURE() << "no error without plugin:";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("the 'robot' map needs 'plugin'"), std::string::npos)
        << e.what();
  }
}

TEST(UrdfPluginTest, TheTwoLinkSwingProblemPrepares) {
  const PreparedProblem p = PrepareProblem(
      LoadProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/two_link_swing.yaml"),
      {kPluginDir});
  EXPECT_EQ(p.robot->Name(), "urdf");
  EXPECT_EQ(p.robot->NumStates(), 4);
  EXPECT_EQ(p.robot->DisturbanceNames()[0], "tip_force_x");
}

// DIRTRAN solves the shipped problem: the swing-up in T = 0.9098 s at the torque limits
// (the interior point, the default, and IPOPT on the same transcription both end at
// 0.909772 s: docs/benchmarks.md's dirtrel_benchmark --mode=nlp; the augmented-Lagrangian loop
// stops at 0.950 s). The tolerance 0.01 s allows another build's rounding to stop elsewhere in
// the same basin; a different local minimum (0.950 s, or 1.50 s from other time bounds) would
// fail it.
TEST(UrdfPluginTest, DirtranSolvesTheTwoLinkSwing) {
  PreparedProblem p = PrepareProblem(
      LoadProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/two_link_swing.yaml"),
      {kPluginDir});
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_NEAR(s.h * (p.problem.knots - 1), 0.9098, 0.01);
  EXPECT_LT(s.max_defect, 1e-6);  // the solver's default tolerance on constraint violation
}

// The check of tests/plugin_derivatives_test.cc on the configured robots (the bare plugin is
// checked there with the others). Fewer samples for the iiwa: its Hessian has 14 * 24 * 24
// entries, each checked by central differences.
TEST(UrdfPluginTest, ConfiguredRobotsPassTheDerivativeCheck) {
  for (const auto& [file, frame, samples] :
       {std::tuple<std::string, std::string, int>{"pendulum.urdf", "bob", 25},
        {"iiwa14.urdf", "weight_link", 5}}) {
    SCOPED_TRACE(file);
    const auto robot = LoadRobotFromFile(kUrdfPlugin, Configuration(file, frame));
    const auto outputs = RobotOutputsOf(robot);
    ASSERT_NE(outputs, nullptr);
    const PluginCheckReport report =
        CheckPluginDerivatives(*robot, outputs.get(), samples, 20240611);
    EXPECT_TRUE(report.ok()) << report.Summary();
    // Two outputs (position, velocity) per link.
    EXPECT_EQ(report.outputs, file == "pendulum.urdf" ? 6 : 24);
    std::printf("%s: Jacobian error %.2e, Hessian error %.2e, outputs %.2e / %.2e\n", file.c_str(),
                report.max_jacobian_error, report.max_hessian_error,
                report.max_output_jacobian_error, report.max_output_hessian_error);
  }
}

}  // namespace
}  // namespace dirtrel
