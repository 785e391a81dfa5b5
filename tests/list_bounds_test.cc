// Every list of a problem file is bounded before anything is built from it (solver/input_limits.h):
// a vector, a matrix's rows, a row and a {diag: [...]} by kMaxDimension (a robot has at most that
// many states, inputs or disturbances), the obstacles by kMaxObstacles, the parameters by
// kMaxParameterValues; then ValidateProblem checks each list against the robot's own dimension.
// Before, {diag: [...]} of n entries became a dense n x n matrix: 250000 entries, well inside the
// 1 MiB file limit, asked for 500 GB and ended in std::bad_alloc (exit 1), or, a little smaller,
// in the out-of-memory killer.
#include <unistd.h>

#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/input_limits.h"
#include "solver/io/problem_file.h"
#include "solver/problem_validation.h"
#include "tests/support/input_error.h"
#include "tests/support/minimal_problem.h"
#include "tests/support/run_command.h"

namespace dirtrel {
namespace {

using testing_support::InputErrorOf;
// The valid pendulum problem (tests/support/minimal_problem.h), and it with one text replaced.
constexpr const char* kProblem = testing_support::kMinimalProblem;
constexpr auto With = &testing_support::MinimalProblemWith;

// "[0, 0, ..., 0]" with n entries.
std::string List(int n, const std::string& entry = "0") {
  std::string out = "[";
  for (int i = 0; i < n; ++i) out += (i ? ", " : "") + entry;
  return out + "]";
}

std::string ParseError(const std::string& text) {
  return InputErrorOf([&] { ParseProblemYaml(text, "big.yaml"); });
}

// Parse, apply the parameters and validate against the named shipped robot.
void Prepare(const std::string& text, const std::string& robot_name) {
  ProblemFile file = ParseProblemYaml(text, "big.yaml");
  const std::shared_ptr<RobotModel> robot =
      LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_" + robot_name + ".so");
  ApplyRobotParameters(file.problem, robot.get(), &file.lines);
  ValidateProblem(file.problem, *robot, &file.lines);
}

void ExpectHas(const std::string& message, const std::string& phrase) {
  EXPECT_NE(message.find(phrase), std::string::npos) << "expected '" << phrase << "' in:\n"
                                                     << message;
}

TEST(ListBounds, HugeDiagonalIsAnErrorNotADenseMatrix) {
  const std::string message =
      ParseError(With("Q: {diag: [10, 1]}", "Q: {diag: " + List(250000) + "}"));
  ExpectHas(message,
            "big.yaml:11: field 'lqr.Q.diag': has 250000 entries, more than the 200 "
            "states, inputs or disturbances a robot may have");
}

TEST(ListBounds, VectorsRowsAndRowLengthsAreBounded) {
  ExpectHas(ParseError(With("x0: [0, 0]", "x0: " + List(100000))),
            "big.yaml:4: field 'x0': has 100000 entries, more than the 200");
  ExpectHas(ParseError(With("R: [[0.1]]", "R: " + List(kMaxDimension + 1, "[0.1]"))),
            "field 'lqr.R': has 201 rows, more than the 200");
  ExpectHas(ParseError(With("R: [[0.1]]", "R: [" + List(kMaxDimension + 1) + "]")),
            "field 'lqr.R[0]': has 201 entries, more than the 200");
  ExpectHas(ParseError(With("input_bounds: {lower: [-3], upper: [3]}",
                            "state_bounds: {lower: " + List(300) + "}")),
            "field 'constraints.state_bounds.lower': has 300 entries");
  // At the bound the parser builds the list; the robot's own dimension decides, and the message
  // says what it expects.
  ExpectHas(InputErrorOf([&] { Prepare(With("x0: [0, 0]", "x0: " + List(200)), "pendulum"); }),
            "field 'x0': has 200 entries, but nx = 2 for robot 'pendulum' (theta, thetadot)");
}

TEST(ListBounds, ObstaclesAndParametersAreBounded) {
  std::string obstacles = "obstacles:\n";
  for (int k = 0; k <= kMaxObstacles; ++k) {
    obstacles += "    - {center: [0.5, 0.2], radius: 0.1, states: [0, 1]}\n";
  }
  ExpectHas(ParseError(With("input_bounds: {lower: [-3], upper: [3]}", obstacles)),
            "field 'constraints.obstacles': has 101 obstacles, more than the 100");
  // Six 200 x 200 diagonal matrices are 240000 values, over kMaxParameterValues = 200000.
  std::string parameters = "parameters:\n";
  for (int k = 0; k < 6; ++k) {
    parameters += "  M" + std::to_string(k) + ": {diag: " + List(200) + "}\n";
  }
  ExpectHas(ParseError(std::string(kProblem) + parameters),
            "field 'parameters.M5': brings the parameters to 240000 values, more than the 200000");
}

TEST(ListBounds, RobotDimensionsSetByParametersAreBounded) {
  const std::string linear = With("robot: pendulum", "robot: linear");
  for (const std::string value : {"201", "1e300", "2.5"}) {
    SCOPED_TRACE(value);
    ExpectHas(
        InputErrorOf([&] { Prepare(linear + "parameters: {nx: " + value + "}\n", "linear"); }),
        "field 'parameters.nx': parameter 'nx' of robot 'linear' must be a positive integer "
        "of at most 200");
  }
}

TEST(ListBounds, StateIndicesOutOfEveryRangeAreRefusedBeforeTheCast) {
  for (const std::string value : {"1e300", ".inf", "-1e300"}) {
    SCOPED_TRACE(value);
    ExpectHas(ParseError(std::string(kProblem) +
                         "simulation: {goal_tolerance: [1, 1], angle_states: [" + value + "]}\n"),
              "field 'simulation.angle_states': entry 0 is not a state index");
  }
}

// Through the program: a problem file just under the 1 MiB limit whose lqr.Q is a diagonal of
// 250000 entries is exit 2 with the field named.
TEST(ListBounds, SolverRejectsAHugeListWithExitTwo) {
  const std::string path =
      ::testing::TempDir() + "dirtrel_list_bounds_" + std::to_string(getpid()) + ".yaml";
  const std::string text = With("Q: {diag: [10, 1]}", "Q: {diag: " + List(250000) + "}");
  ASSERT_LT(text.size(), size_t{1} << 20);
  std::ofstream(path) << text;
  const testing::RunResult r =
      testing::RunCommand(testing::Tool("dirtrel_solve") + " --problem=" + path +
                          " --noplot --out=" + path + ".out 2>&1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  ExpectHas(r.output, path + ":11: field 'lqr.Q.diag': has 250000 entries");
}

}  // namespace
}  // namespace dirtrel
