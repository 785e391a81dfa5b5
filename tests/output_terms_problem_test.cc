// The problem-file keys for task-space outputs (solver/io/output_terms_schema.h) and their
// validation against the robot's outputs (ValidateProblem with outputs): every key parses to
// the Problem's fields; an unknown output name, a wrong size, a malformed obstacle and a robot
// without outputs are InputErrors that name the file, the line, the field and what to write.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/io/problem_file.h"
#include "solver/prepare_problem.h"
#include "tests/support/input_error.h"

namespace dirtrel {
namespace {

// The problem stands in data/problems/, so that the URDF path resolves as in a shipped file.
const std::string kSource = std::string(DIRTREL_SOURCE_DIR) + "/data/problems/outputs_test.yaml";

const std::string kHead =
    R"(robot: {plugin: urdf, file: ../robots/two_link.urdf, disturbance_frame: tip}
knots: 11
time: {min: 0.5, max: 3.0}
x0: [0, 0, 0, 0]
goal: [3.14, 0, 0, 0]
lqr: {Q: {diag: [1, 1, 1, 1]}, R: {diag: [1, 1]}, QN: {diag: [1, 1, 1, 1]}}
)";

const std::string kTerms = R"(constraints:
  terminal_state: false
  terminal_outputs:
    - {output: tip.position, value: [0, 0, 3]}
  output_obstacles:
    - {output: tip.position, box: {lower: [0.5, -1, -1], upper: [1, 1, 1]}, knots: [1, -2]}
    - {output: forearm.position, sphere: {center: [1, 0, 0], radius: 0.25}}
    - {output: tip.position, half_space: {normal: [0, 0, 1], offset: -3.5}}
costs:
  terminal_outputs:
    - {output: tip.velocity, W: {diag: [10, 10, 10]}}
  running_outputs:
    - {output: tip.position, W: {diag: [1, 0, 1]}, ref: [0, 0, 3], time_weighted: false}
)";

PreparedProblem Prepare(const std::string& text) {
  return PrepareProblem(ParseProblemYaml(text, kSource), {DIRTREL_PLUGIN_DIR});
}

using testing_support::InputErrorOf;

void ExpectContains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

TEST(OutputTermsProblemTest, EveryKeyParsesAndValidates) {
  const PreparedProblem p = Prepare(kHead + kTerms);
  const OutputTerms& t = p.problem.outputs;
  ASSERT_EQ(t.terminal_equalities.size(), 1u);
  EXPECT_EQ(t.terminal_equalities[0].output, "tip.position");
  EXPECT_EQ(t.terminal_equalities[0].value, Eigen::Vector3d(0, 0, 3));
  ASSERT_EQ(t.obstacles.size(), 3u);
  EXPECT_EQ(t.obstacles[0].shape, ObstacleShape::kBox);
  EXPECT_EQ(t.obstacles[0].upper, Eigen::Vector3d(1, 1, 1));
  // [1, -2] resolved for N = 11 by FillDefaults.
  EXPECT_EQ(t.obstacles[0].first_knot, 1);
  EXPECT_EQ(t.obstacles[0].last_knot, 9);
  EXPECT_EQ(t.obstacles[1].shape, ObstacleShape::kSphere);
  EXPECT_EQ(t.obstacles[1].radius, 0.25);
  EXPECT_EQ(t.obstacles[1].last_knot, 10);  // default: every knot
  EXPECT_EQ(t.obstacles[2].shape, ObstacleShape::kHalfSpace);
  EXPECT_EQ(t.obstacles[2].offset, -3.5);
  ASSERT_EQ(t.terminal_costs.size(), 1u);
  EXPECT_EQ(t.terminal_costs[0].W(2, 2), 10.0);
  EXPECT_EQ(t.terminal_costs[0].ref.size(), 0);  // zeros
  EXPECT_FALSE(t.terminal_costs[0].time_weighted);
  ASSERT_EQ(t.running_costs.size(), 1u);
  EXPECT_FALSE(t.running_costs[0].time_weighted);
  EXPECT_EQ(t.running_costs[0].ref, Eigen::Vector3d(0, 0, 3));
}

TEST(OutputTermsProblemTest, AnUnknownOutputNamesTheFieldAndListsTheOutputs) {
  std::string text = kHead + kTerms;
  text.replace(text.find("tip.velocity"), 12, "tip.velocty");
  const std::string message = InputErrorOf([&] { Prepare(text); });
  ExpectContains(message, kSource + ":17: field 'costs.terminal_outputs[0].output'");
  ExpectContains(message, "has no output 'tip.velocty'");
  ExpectContains(message, "tip.velocity");  // listed
  ExpectContains(message, "Write one of these names");
}

TEST(OutputTermsProblemTest, WrongSizesNameTheFieldAndTheOutputsSize) {
  std::string text = kHead + kTerms;
  text.replace(text.find("value: [0, 0, 3]"), 16, "value: [0, 3]");
  std::string message = InputErrorOf([&] { Prepare(text); });
  ExpectContains(message, "field 'constraints.terminal_outputs[0].value'");
  ExpectContains(message, "has 2 entries, but output 'tip.position' of robot 'urdf' has 3");

  text = kHead + kTerms;
  text.replace(text.find("W: {diag: [10, 10, 10]}"), 23, "W: {diag: [10, 10]}");
  message = InputErrorOf([&] { Prepare(text); });
  ExpectContains(message, "field 'costs.terminal_outputs[0].W'");
  ExpectContains(message, "must be 3 x 3");

  text = kHead + kTerms;
  text.replace(text.find("center: [1, 0, 0]"), 17, "center: [1, 0]");
  message = InputErrorOf([&] { Prepare(text); });
  ExpectContains(message, "field 'constraints.output_obstacles[1].sphere.center'");
}

TEST(OutputTermsProblemTest, MalformedObstaclesAreClearErrors) {
  const auto with = [](const std::string& from, const std::string& to) {
    std::string text = kHead + kTerms;
    text.replace(text.find(from), from.size(), to);
    return InputErrorOf([&] { Prepare(text); });
  };
  ExpectContains(with("sphere: {center: [1, 0, 0], radius: 0.25}",
                      "sphere: {center: [1, 0, 0], radius: 0.25}, box: {lower: [0, 0, 0], "
                      "upper: [1, 1, 1]}"),
                 "has more than one shape; give exactly one of sphere");
  ExpectContains(with("sphere: {center: [1, 0, 0], radius: 0.25}", "cylinder: {}"),
                 "unknown key 'cylinder' in 'constraints.output_obstacles[1]'");
  ExpectContains(with("upper: [1, 1, 1]", "upper: [0.4, 1, 1]"),
                 "lower 0.5 is not below upper 0.4");
  ExpectContains(with("radius: 0.25", "radius: -1"), "give a positive radius");
  ExpectContains(with("normal: [0, 0, 1]", "normal: [0, 0, 0]"), "is zero; give a normal");
  ExpectContains(with("knots: [1, -2]", "knots: [1, 40]"),
                 "field 'constraints.output_obstacles[0].knots': knot 40 is out of range");
}

TEST(OutputTermsProblemTest, ARobotWithoutOutputsRefusesOutputTerms) {
  const std::string text = R"(robot: cartpole
knots: 11
time: {min: 0.5, max: 3.0}
x0: [0, 0, 0, 0]
goal: [0, 3.14, 0, 0]
lqr: {Q: {diag: [1, 1, 1, 1]}, R: [[1]], QN: {diag: [1, 1, 1, 1]}}
costs:
  terminal_outputs: [{output: pole.tip, W: [[1]]}]
)";
  const std::string message = InputErrorOf([&] { Prepare(text); });
  ExpectContains(message, "field 'costs.terminal_outputs[0].output'");
  ExpectContains(message, "robot 'cartpole' has no task-space outputs");
}

}  // namespace
}  // namespace dirtrel
