// Problem files (solver/io/problem_file.h) and their validation against the robot
// (solver/problem_validation.h).
//
// The shipped files in data/problems/ must parse to exactly the values docs/examples.md gives and
// pass validation against their real plugins. Each bad file in tests/data/problems/ has one
// mistake, and its InputError must name the file, the line and the field. Line numbers are
// looked up in the file by content (LineOf), so a comment added above does not break the tests,
// but a message that points at the wrong line does.
#include "solver/io/problem_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/prepare_problem.h"
#include "solver/problem.h"
#include "solver/problem_defaults.h"
#include "solver/problem_validation.h"
#include "tests/support/input_error.h"
#include "tests/support/minimal_problem.h"

namespace dirtrel {
namespace {

std::string ShippedProblem(const std::string& name) {
  return std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + name;
}

std::string BadProblem(const std::string& name) {
  return std::string(DIRTREL_SOURCE_DIR) + "/tests/data/problems/" + name;
}

std::shared_ptr<RobotModel> LoadPlugin(const std::string& name) {
  return LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_" + name + ".so");
}

// The 1-based line of the first line of `path` that contains `needle` (0 if none).
int LineOf(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find(needle) != std::string::npos) return number;
  }
  ADD_FAILURE() << "'" << needle << "' not found in " << path;
  return 0;
}

using testing_support::InputErrorOf;
// The valid pendulum problem (tests/support/minimal_problem.h), and it with one text replaced.
constexpr const char* kMinimal = testing_support::kMinimalProblem;
constexpr auto Minimal = &testing_support::MinimalProblemWith;

// Parses `text` and validates it against the pendulum plugin.
void ParseAndValidatePendulum(const std::string& text) {
  ProblemFile file = ParseProblemYaml(text, "inline.yaml");
  std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  ApplyRobotParameters(file.problem, robot.get(), &file.lines);
  ValidateProblem(file.problem, *robot, &file.lines);
}

// ---------------------------------------------------------------------------------------------
// The shipped problem files.

TEST(ProblemFileTest, PendulumHasTheValuesOfThePaperCode) {
  const std::string path = ShippedProblem("pendulum.yaml");
  const ProblemFile file = LoadProblemFile(path);
  const Problem& p = file.problem;
  EXPECT_EQ(p.source, path);
  EXPECT_EQ(p.robot, "pendulum");
  ASSERT_EQ(p.parameters.size(), 4u);
  EXPECT_EQ(p.parameters[0], std::make_pair(std::string("m"), 1.0));
  EXPECT_EQ(p.parameters[1], std::make_pair(std::string("lc"), 0.5));
  EXPECT_EQ(p.parameters[2], std::make_pair(std::string("b"), 0.1));
  EXPECT_EQ(p.parameters[3], std::make_pair(std::string("g"), 9.81));
  EXPECT_EQ(p.method, Method::kDirtran);
  EXPECT_EQ(p.integrator, Integrator::kMidpoint);
  EXPECT_EQ(p.knots, 51);
  EXPECT_EQ(p.time.min_duration, 1.0);
  EXPECT_EQ(p.time.max_duration, 4.0);
  EXPECT_FALSE(p.time.fixed());
  ASSERT_EQ(p.x0.size(), 2);
  EXPECT_EQ(p.x0, Eigen::Vector2d(0, 0));
  ASSERT_EQ(p.goal.size(), 2);
  EXPECT_EQ(p.goal[0], M_PI);  // exactly, not 3.14159...
  EXPECT_EQ(p.goal[1], 0.0);
  EXPECT_TRUE(p.initial_state_constraint);
  EXPECT_TRUE(p.terminal_state_constraint);
  EXPECT_EQ(p.input_bounds.lower, Eigen::VectorXd::Constant(1, -3.0));
  EXPECT_EQ(p.input_bounds.upper, Eigen::VectorXd::Constant(1, 3.0));
  EXPECT_EQ(p.state_bounds.lower.size(), 0);
  EXPECT_TRUE(p.obstacles.empty());
  EXPECT_EQ(p.minimum_time_weight, 1.0);
  EXPECT_FALSE(p.running.enabled);
  EXPECT_FALSE(p.terminal.enabled);
  EXPECT_EQ(p.lqr.Q, Eigen::Vector2d(10, 1).asDiagonal().toDenseMatrix());
  EXPECT_EQ(p.lqr.R, Eigen::MatrixXd::Constant(1, 1, 0.1));
  EXPECT_EQ(p.lqr.QN, Eigen::MatrixXd(100 * Eigen::MatrixXd::Identity(2, 2)));
  EXPECT_TRUE(p.robust.defined);
  EXPECT_EQ(p.robust.D, Eigen::MatrixXd::Constant(1, 1, 0.04));
  EXPECT_EQ(p.robust.E1.size(), 0);  // default zeros, left for the solver to size
  EXPECT_EQ(p.robust.Ql.size(), 0);  // default lqr's, left for FillDefaults to copy
  EXPECT_EQ(p.robust.Rl.size(), 0);
  EXPECT_EQ(p.robust.QNl.size(), 0);
  EXPECT_EQ(p.robust.rule, RobustRule::kPaper);
  EXPECT_EQ(p.robust.weight, 1.0);
  EXPECT_EQ(p.initial_guess.duration, 2.5);
  EXPECT_EQ(p.solver.tolerance, 1e-6);
  EXPECT_EQ(p.solver.max_outer_iterations, 40);
  EXPECT_EQ(p.solver.max_rho, 1e9);
  EXPECT_EQ(p.solver.inequality_method, InequalityMethod::kPenalty);
  EXPECT_EQ(p.solver.dirtrel_inner_solver, InnerSolver::kAuto);
  // Lines are recorded where the key is written.
  EXPECT_EQ(file.lines.at("lqr.R"), LineOf(path, "  R: [[0.1]]"));
  EXPECT_EQ(file.lines.at("parameters.lc"), LineOf(path, "  lc: 0.5"));
}

TEST(ProblemFileTest, CartpoleHasTheValuesOfThePaperCode) {
  const ProblemFile file = LoadProblemFile(ShippedProblem("cartpole.yaml"));
  const Problem& p = file.problem;
  EXPECT_EQ(p.robot, "cartpole");
  ASSERT_EQ(p.parameters.size(), 5u);
  const std::vector<std::string> names = {"mc", "mp", "l", "g", "mu"};
  const std::vector<double> values = {1.0, 0.2, 0.5, 9.81, 0.0};
  for (size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(p.parameters[i].first, names[i]);
    EXPECT_EQ(p.parameters[i].second, values[i]);
  }
  EXPECT_EQ(p.knots, 101);
  EXPECT_TRUE(p.time.fixed());
  EXPECT_EQ(p.time.min_duration, 5.0);
  EXPECT_EQ(p.time.max_duration, 5.0);
  ASSERT_EQ(p.goal.size(), 4);
  EXPECT_EQ(p.goal[1], M_PI);
  EXPECT_EQ(p.input_bounds.upper, Eigen::VectorXd::Constant(1, 10.0));
  EXPECT_EQ(p.minimum_time_weight, 0.0);
  EXPECT_TRUE(p.running.enabled);
  EXPECT_TRUE(p.running.time_weighted);
  EXPECT_EQ(p.running.Q, Eigen::MatrixXd(0.5 * Eigen::MatrixXd::Identity(4, 4)));
  EXPECT_EQ(p.running.R, Eigen::MatrixXd::Constant(1, 1, 0.05));
  EXPECT_EQ(p.running.x_ref, p.goal);  // given, equal to the goal
  EXPECT_EQ(p.running.u_ref.size(), 0);  // default zeros, left for the solver to size
  EXPECT_FALSE(p.terminal.enabled);
  EXPECT_EQ(p.lqr.Q, Eigen::Vector4d(10, 10, 1, 1).asDiagonal().toDenseMatrix());
  EXPECT_EQ(p.lqr.R, Eigen::MatrixXd::Constant(1, 1, 0.1));  // the code's value, not the paper's
  EXPECT_EQ(p.robust.D, Eigen::MatrixXd::Constant(1, 1, 4.0));
  EXPECT_EQ(p.robust.E1, Eigen::MatrixXd::Zero(4, 4));
  EXPECT_EQ(p.robust.Ql, p.lqr.Q);
  EXPECT_EQ(p.robust.Rl, Eigen::MatrixXd::Constant(1, 1, 1.0));  // differs from lqr.R
  EXPECT_EQ(p.robust.QNl, Eigen::MatrixXd(100 * Eigen::MatrixXd::Identity(4, 4)));
}

// FillDefaults fills what the file left empty from the other fields and the robot, once every
// override is in: a goal or lqr weight changed after parsing is the one the defaults copy, and
// what the file gives is kept.
TEST(ProblemFileTest, FillDefaultsCopiesTheGoalAndTheLqrWeightsAfterOverrides) {
  ProblemFile file = LoadProblemFile(ShippedProblem("pendulum.yaml"));  // no Ql, Rl, QNl, E1
  Problem& p = file.problem;
  std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  ApplyRobotParameters(p, robot.get(), &file.lines);
  p.goal[0] = 3.0;  // overrides after parsing
  p.lqr.Q(0, 0) = 7.0;
  p.terminal.enabled = true;
  p.terminal.Q = Eigen::MatrixXd::Identity(2, 2);
  FillDefaults(*robot, &p);
  EXPECT_EQ(p.terminal.x_ref, Eigen::Vector2d(3.0, 0.0));
  EXPECT_EQ(p.robust.Ql, p.lqr.Q);
  EXPECT_EQ(p.robust.Ql(0, 0), 7.0);
  EXPECT_EQ(p.robust.Rl, p.lqr.R);
  EXPECT_EQ(p.robust.QNl, p.lqr.QN);
  EXPECT_EQ(p.robust.E1, Eigen::MatrixXd::Zero(2, 2));
  EXPECT_EQ(p.state_bounds.lower, Eigen::VectorXd::Constant(2, -kInfinity));
  EXPECT_EQ(p.state_bounds.upper, Eigen::VectorXd::Constant(2, kInfinity));
  EXPECT_NO_THROW(ValidateProblem(p, *robot, &file.lines));

  ProblemFile cartpole = LoadProblemFile(ShippedProblem("cartpole.yaml"));  // x_ref, Rl given
  std::shared_ptr<RobotModel> cart = LoadPlugin("cartpole");
  ApplyRobotParameters(cartpole.problem, cart.get(), &cartpole.lines);
  cartpole.problem.goal[0] = 0.25;
  FillDefaults(*cart, &cartpole.problem);
  EXPECT_EQ(cartpole.problem.running.x_ref, Eigen::Vector4d(0, M_PI, 0, 0));
  EXPECT_EQ(cartpole.problem.running.u_ref, Eigen::VectorXd::Zero(1));
  EXPECT_EQ(cartpole.problem.robust.Rl, Eigen::MatrixXd::Constant(1, 1, 1.0));

  // Without a robust section nothing robust is filled.
  ProblemFile dirtran = LoadProblemFile(ShippedProblem("double_integrator.yaml"));
  std::shared_ptr<RobotModel> linear = LoadPlugin("linear");
  ApplyRobotParameters(dirtran.problem, linear.get(), &dirtran.lines);
  ASSERT_FALSE(dirtran.problem.robust.defined);
  FillDefaults(*linear, &dirtran.problem);
  EXPECT_EQ(dirtran.problem.robust.Ql.size(), 0);
  EXPECT_EQ(dirtran.problem.robust.E1.size(), 0);
}

// A bound with one side left out: the parser leaves that side empty, validation reads it as
// unbounded, and FillDefaults (the one place for this default) makes it -inf / +inf.
TEST(ProblemFileTest, AOneSidedBoundIsFilledByFillDefaults) {
  ProblemFile file =
      ParseProblemYaml(Minimal("{lower: [-3], upper: [3]}", "{upper: [2.5]}"), "inline.yaml");
  Problem& p = file.problem;
  EXPECT_EQ(p.input_bounds.lower.size(), 0);
  EXPECT_EQ(p.input_bounds.upper, Eigen::VectorXd::Constant(1, 2.5));
  std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  ApplyRobotParameters(p, robot.get(), &file.lines);
  EXPECT_NO_THROW(ValidateProblem(p, *robot, &file.lines));
  FillDefaults(*robot, &p);
  EXPECT_EQ(p.input_bounds.lower, Eigen::VectorXd::Constant(1, -kInfinity));
  EXPECT_EQ(p.input_bounds.upper, Eigen::VectorXd::Constant(1, 2.5));
  EXPECT_NO_THROW(ValidateProblem(p, *robot, &file.lines));

  // The side that is given is the one whose size is wrong, and the message says so.
  const std::string message = InputErrorOf(
      [&] { ParseAndValidatePendulum(Minimal("{lower: [-3], upper: [3]}", "{upper: [2.5, 1]}")); });
  EXPECT_NE(message.find("field 'constraints.input_bounds.upper': has 2 entries, but nu = 1"),
            std::string::npos)
      << message;
}

TEST(ProblemFileTest, ObstacleExpandsMatrixParametersInRowMajorOrder) {
  const Problem p = LoadProblemFile(ShippedProblem("obstacle.yaml")).problem;
  ASSERT_EQ(p.parameters.size(), 4u + 16u + 8u + 8u);
  EXPECT_EQ(p.parameters[0].first, "nx");
  EXPECT_EQ(p.parameters[3], std::make_pair(std::string("nq"), 2.0));
  EXPECT_EQ(p.parameters[4].first, "A[0,0]");
  EXPECT_EQ(p.parameters[5].first, "A[0,1]");
  EXPECT_EQ(p.parameters[6], std::make_pair(std::string("A[0,2]"), 1.0));
  EXPECT_EQ(p.parameters[4 + 16 + 2 * 2 + 0], std::make_pair(std::string("B[2,0]"), 1.0));
  EXPECT_EQ(p.parameters.back(), std::make_pair(std::string("G[3,1]"), 1.0));
  ASSERT_EQ(p.obstacles.size(), 1u);
  const CircleObstacle& o = p.obstacles[0];
  EXPECT_EQ(o.cx, 1.0);
  EXPECT_EQ(o.cy, 0.05);
  EXPECT_EQ(o.radius, 0.4);
  EXPECT_EQ(o.ix, 0);
  EXPECT_EQ(o.iy, 1);
  EXPECT_EQ(o.first_knot, 0);  // default: every knot, [0, -1] until N is final
  EXPECT_EQ(o.last_knot, -1);
  Problem resolved = p;
  ResolveKnotRanges(&resolved);  // against knots: 41
  EXPECT_EQ(resolved.obstacles[0].first_knot, 0);
  EXPECT_EQ(resolved.obstacles[0].last_knot, 40);
}

TEST(ProblemFileTest, ShippedProblemsValidateAgainstTheirRobots) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"pendulum.yaml", "pendulum"},
      {"cartpole.yaml", "cartpole"},
      {"double_integrator.yaml", "linear"},
      {"obstacle.yaml", "linear"}};
  for (const auto& [name, plugin] : cases) {
    SCOPED_TRACE(name);
    ProblemFile file = LoadProblemFile(ShippedProblem(name));
    EXPECT_EQ(file.problem.robot, plugin);
    std::shared_ptr<RobotModel> robot = LoadPlugin(plugin);
    EXPECT_NO_THROW({
      ApplyRobotParameters(file.problem, robot.get(), &file.lines);
      ValidateProblem(file.problem, *robot, &file.lines);
    });
    // The solver fills the defaults first (problem_defaults.h), then validates.
    FillDefaults(*robot, &file.problem);
    EXPECT_NO_THROW(ValidateProblem(file.problem, *robot, &file.lines));
  }
}

TEST(ProblemFileTest, ObstacleParametersReshapeTheLinearRobot) {
  ProblemFile file = LoadProblemFile(ShippedProblem("obstacle.yaml"));
  std::shared_ptr<RobotModel> robot = LoadPlugin("linear");
  ApplyRobotParameters(file.problem, robot.get(), &file.lines);
  EXPECT_EQ(robot->NumStates(), 4);
  EXPECT_EQ(robot->NumInputs(), 2);
  EXPECT_EQ(robot->NumDisturbances(), 2);
  // xdot = A x + B u: [vx, vy, ax, ay]. The 1-D default A[0,1] = 1 must have been overwritten.
  const double x[4] = {10, 20, 3, 4}, u[2] = {5, 6}, w[2] = {0, 0};
  double xdot[4];
  ASSERT_TRUE(robot->Dynamics(x, u, w, xdot));
  EXPECT_EQ(xdot[0], 3.0);
  EXPECT_EQ(xdot[1], 4.0);
  EXPECT_EQ(xdot[2], 5.0);
  EXPECT_EQ(xdot[3], 6.0);
}

// ---------------------------------------------------------------------------------------------
// Syntax of values.

TEST(ProblemFileTest, NumbersMayBeMultiplesOfPiAndInfinity) {
  const ProblemFile file = ParseProblemYaml(
      Minimal("x0: [0, 0]", "x0: [pi, -pi, 2*pi, pi/2, -pi/2, 3 * pi / 4, .inf, -.inf, 1.5e-3]"),
      "inline.yaml");
  const Eigen::VectorXd& x0 = file.problem.x0;
  ASSERT_EQ(x0.size(), 9);
  EXPECT_EQ(x0[0], M_PI);
  EXPECT_EQ(x0[1], -M_PI);
  EXPECT_EQ(x0[2], 2 * M_PI);
  EXPECT_EQ(x0[3], M_PI / 2);
  EXPECT_EQ(x0[4], -M_PI / 2);
  EXPECT_EQ(x0[5], 3 * M_PI / 4);
  EXPECT_EQ(x0[6], kInfinity);
  EXPECT_EQ(x0[7], -kInfinity);
  EXPECT_EQ(x0[8], 1.5e-3);
}

TEST(ProblemFileTest, OtherWordsAreNotNumbers) {
  for (const std::string bad :
       {"pie", "2pi", "pi*2", "pi/0", "nan", ".nan", "0x10", "1.5.2", "e5"}) {
    SCOPED_TRACE(bad);
    const std::string message = InputErrorOf([&] {
      ParseProblemYaml(Minimal("goal: [pi, 0]", "goal: [" + bad + ", 0]"), "inline.yaml");
    });
    EXPECT_NE(message.find("inline.yaml:5: field 'goal[0]': '" + bad + "' is not a number"),
              std::string::npos)
        << message;
  }
}

// A scalar as long as the file allows: before, the number parser's std::regex overflowed the
// stack on it (SIGSEGV, exit 139). The message shows only its start.
TEST(ProblemFileTest, AScalarOfAHundredThousandDigitsIsAnErrorNotACrash) {
  const std::string digits(200000, '1');
  const std::string message = InputErrorOf([&] {
    ParseProblemYaml(Minimal("x0: [0, 0]", "x0: [" + digits + ", 0]"), "inline.yaml");
  });
  EXPECT_NE(message.find("inline.yaml:4: field 'x0[0]': '" + digits.substr(0, 40) +
                         "...' (200000 characters) is not a number"),
            std::string::npos)
      << message.substr(0, 300);
  EXPECT_LT(message.size(), 400u);
}

// yaml-cpp 0.7 does not advance past a ',' that begins a document: reading every document
// (YAML::LoadAll) of "," built empty ones until memory ran out (exit 1 with std::bad_alloc, or
// the out-of-memory killer). Found by the problem-file fuzz target (tests/fuzz/).
TEST(ProblemFileTest, ACommaThatBeginsTheFileIsASyntaxError) {
  for (const std::string text : {",", " ,", ",\nrobot: pendulum\n", ", [1]"}) {
    SCOPED_TRACE(text);
    const std::string message = InputErrorOf([&] { ParseProblemYaml(text, "inline.yaml"); });
    EXPECT_NE(message.find("inline.yaml:1:"), std::string::npos) << message;
    EXPECT_NE(message.find(": YAML syntax error: ',' cannot begin a document"), std::string::npos)
        << message;
  }
  // A real second document is still named as one.
  EXPECT_NE(InputErrorOf([&] {
              ParseProblemYaml(std::string(kMinimal) + "---\nknots: 3\n", "a.yaml");
            }).find("a.yaml:14: a second YAML document"),
            std::string::npos);
}

TEST(ProblemFileTest, DiagonalAndRowFormsGiveTheSameMatrix) {
  const Problem rows =
      ParseProblemYaml(Minimal("Q: {diag: [10, 1]}", "Q: [[10, 0], [0, 1]]"), "a.yaml").problem;
  const Problem diag = ParseProblemYaml(kMinimal, "b.yaml").problem;
  EXPECT_EQ(rows.lqr.Q, diag.lqr.Q);
  EXPECT_EQ(rows.lqr.Q(0, 0), 10.0);
  EXPECT_EQ(rows.lqr.Q(0, 1), 0.0);
}

TEST(ProblemFileTest, FlatListOrBareNumberIsNotAMatrix) {
  for (const std::string bad : {"R: [0.1]", "R: 0.1"}) {
    SCOPED_TRACE(bad);
    const std::string message =
        InputErrorOf([&] { ParseProblemYaml(Minimal("R: [[0.1]]", bad), "inline.yaml"); });
    EXPECT_NE(message.find("inline.yaml:12: field 'lqr.R': expected a matrix"), std::string::npos)
        << message;
    EXPECT_NE(message.find("{diag:"), std::string::npos) << message;
  }
}

TEST(ProblemFileTest, NegativeObstacleKnotsCountFromTheEnd) {
  const std::string obstacle =
      "  obstacles:\n    - {center: [0.5, 0.2], radius: 0.3, states: [0, 1], knots: [1, -2]}\n";
  const std::string text = Minimal("constraints:\n", "constraints:\n" + obstacle);
  Problem p = ParseProblemYaml(text, "inline.yaml").problem;
  ASSERT_EQ(p.obstacles.size(), 1u);
  EXPECT_EQ(p.obstacles[0].first_knot, 1);  // as written
  EXPECT_EQ(p.obstacles[0].last_knot, -2);
  ResolveKnotRanges(&p);
  EXPECT_EQ(p.obstacles[0].first_knot, 1);
  EXPECT_EQ(p.obstacles[0].last_knot, 49);  // N - 2 for N = 51

  std::string out_of_range = text;
  out_of_range.replace(out_of_range.find("[1, -2]"), 7, "[1, -52]");
  const std::string message = InputErrorOf([&] { ParseAndValidatePendulum(out_of_range); });
  EXPECT_NE(message.find("inline.yaml:8: field 'constraints.obstacles[0].knots': knot -52 is "
                         "out of range for knots: 51"),
            std::string::npos)
      << message;

  std::string reversed = text;
  reversed.replace(reversed.find("[1, -2]"), 7, "[-2, 1]");
  const std::string reversed_message = InputErrorOf([&] { ParseAndValidatePendulum(reversed); });
  EXPECT_NE(reversed_message.find("field 'constraints.obstacles[0].knots': first knot 49 comes "
                                  "after last knot 1"),
            std::string::npos)
      << reversed_message;
}

// The range is resolved against the final N, not the file's: overriding knots (as
// dirtrel_solve --knots does) before PrepareProblem moves a range counted from the end with it.
TEST(ProblemFileTest, ObstacleKnotsFollowAnOverriddenKnotCount) {
  const std::string obstacle =
      "  obstacles:\n    - {center: [0.5, 0.2], radius: 0.3, states: [0, 1], knots: [-5, -1]}\n";
  ProblemFile file =
      ParseProblemYaml(Minimal("constraints:\n", "constraints:\n" + obstacle), "inline.yaml");
  ASSERT_EQ(file.problem.knots, 51);
  file.problem.knots = 31;
  const PreparedProblem prepared = PrepareProblem(std::move(file), {DIRTREL_PLUGIN_DIR});
  ASSERT_EQ(prepared.problem.obstacles.size(), 1u);
  EXPECT_EQ(prepared.problem.obstacles[0].first_knot, 31 - 5);
  EXPECT_EQ(prepared.problem.obstacles[0].last_knot, 31 - 1);
}

TEST(ProblemFileTest, FixedTimeExcludesMinAndMax) {
  const Problem p =
      ParseProblemYaml(Minimal("{min: 1.0, max: 4.0}", "{fixed: 2.5}"), "inline.yaml").problem;
  EXPECT_TRUE(p.time.fixed());
  EXPECT_EQ(p.time.min_duration, 2.5);
  const std::string message = InputErrorOf([&] {
    ParseProblemYaml(Minimal("{min: 1.0, max: 4.0}", "{min: 1.0, fixed: 2.5}"), "inline.yaml");
  });
  EXPECT_NE(message.find("inline.yaml:3: field 'time': give either {fixed: T} or"),
            std::string::npos)
      << message;
}

TEST(ProblemFileTest, WrongTypesNameTheField) {
  std::string message =
      InputErrorOf([&] { ParseProblemYaml(Minimal("knots: 51", "knots: 5.5"), "inline.yaml"); });
  EXPECT_NE(message.find("inline.yaml:2: field 'knots': expected a whole number, got '5.5'"),
            std::string::npos)
      << message;
  message =
      InputErrorOf([&] { ParseProblemYaml(Minimal("x0: [0, 0]", "x0: {a: 1}"), "inline.yaml"); });
  EXPECT_NE(message.find("inline.yaml:4: field 'x0': expected a list of numbers"),
            std::string::npos)
      << message;
  message = InputErrorOf(
      [&] { ParseProblemYaml(Minimal("knots: 51", "knots: 51\nintegrator: rk5"), "inline.yaml"); });
  EXPECT_NE(message.find("inline.yaml:3: field 'integrator': unknown value 'rk5'; use one of "
                         "euler, midpoint, rk4"),
            std::string::npos)
      << message;
  message = InputErrorOf([&] {
    ParseProblemYaml(Minimal("knots: 51", "knots: 51\nsolver: {dirtrel_inner_solver: sqp}"),
                     "inline.yaml");
  });
  EXPECT_NE(message.find("inline.yaml:3: field 'solver.dirtrel_inner_solver': unknown value "
                         "'sqp'; use one of projected, ceres, auto"),
            std::string::npos)
      << message;
  EXPECT_EQ(ParseProblemYaml(Minimal("knots: 51", "knots: 51\nsolver: {dirtrel_inner_solver: "
                                                  "projected}"),
                             "inline.yaml")
                .problem.solver.dirtrel_inner_solver,
            InnerSolver::kProjected);
  EXPECT_EQ(ParseProblemYaml(Minimal("knots: 51", "knots: 51\nsolver: {dirtrel_inner_solver: "
                                                  "ceres}"),
                             "inline.yaml")
                .problem.solver.dirtrel_inner_solver,
            InnerSolver::kCeres);
  // An empty value is reported on its key's line (yaml-cpp puts it on the next token's).
  message = InputErrorOf([&] { ParseProblemYaml(Minimal("x0: [0, 0]", "x0:"), "inline.yaml"); });
  EXPECT_NE(message.find("inline.yaml:4: field 'x0': expected a list of numbers like [0, 1.5], "
                         "got nothing"),
            std::string::npos)
      << message;
}

TEST(ProblemFileTest, DuplicateKeysAreRefused) {
  const std::string message = InputErrorOf(
      [&] { ParseProblemYaml(Minimal("knots: 51", "knots: 51\nknots: 21"), "inline.yaml"); });
  EXPECT_NE(message.find("inline.yaml:3: duplicate key 'knots' at the top level; it was already "
                         "given on line 2"),
            std::string::npos)
      << message;
}

TEST(ProblemFileTest, UnreadableFileIsAnInputError) {
  const std::string message =
      InputErrorOf([&] { LoadProblemFile("/nonexistent/dirtrel/problem.yaml"); });
  EXPECT_NE(message.find("/nonexistent/dirtrel/problem.yaml: problem file not found"),
            std::string::npos)
      << message;
}

// ---------------------------------------------------------------------------------------------
// The bad files.

TEST(ProblemFileTest, MalformedYamlGivesLineAndColumn) {
  const std::string path = BadProblem("malformed.yaml");
  const std::string message = InputErrorOf([&] { LoadProblemFile(path); });
  EXPECT_NE(message.find(path + ":"), std::string::npos) << message;
  EXPECT_NE(message.find(": YAML syntax error: "), std::string::npos) << message;
  // yaml-cpp notices the unclosed list of x0 at or after its line.
  const std::string prefix = path + ":";
  ASSERT_EQ(message.compare(0, prefix.size(), prefix), 0) << message;
  const int line = std::stoi(message.substr(prefix.size()));
  EXPECT_GE(line, LineOf(path, "x0: [0, 0"));
  EXPECT_LE(line, LineOf(path, "goal:"));
  const size_t column_at = message.find(':', prefix.size()) + 1;
  EXPECT_GE(std::stoi(message.substr(column_at)), 1) << message;
}

TEST(ProblemFileTest, UnknownKeyListsTheKnownKeys) {
  const std::string path = BadProblem("unknown_key.yaml");
  const std::string message = InputErrorOf([&] { LoadProblemFile(path); });
  EXPECT_NE(message.find(path + ":" + std::to_string(LineOf(path, "Qq:")) +
                         ": unknown key 'Qq' in 'costs.running'; known keys: Q, R, x_ref, u_ref, "
                         "time_weighted"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("Did you mean 'Q'?"), std::string::npos) << message;
}

TEST(ProblemFileTest, UnknownTopLevelKeyIsRefused) {
  const std::string message = InputErrorOf(
      [&] { ParseProblemYaml(Minimal("knots: 51", "knots: 51\nintegrtor: rk4"), "inline.yaml"); });
  EXPECT_NE(message.find("inline.yaml:3: unknown key 'integrtor' at the top level; known keys: "
                         "robot, parameters, method, integrator,"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("Did you mean 'integrator'?"), std::string::npos) << message;
}

TEST(ProblemFileTest, WrongMatrixSizeIsFoundByValidation) {
  const std::string path = BadProblem("wrong_matrix_size.yaml");
  ProblemFile file = LoadProblemFile(path);  // parses: the parser does not know nx
  std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  const std::string message =
      InputErrorOf([&] { ValidateProblem(file.problem, *robot, &file.lines); });
  EXPECT_NE(message.find(path + ":" + std::to_string(LineOf(path, "  Q: [[10, 0, 0]")) +
                         ": field 'lqr.Q': is 3 x 3, but must be 2 x 2 since nx = 2 for robot "
                         "'pendulum' (theta, thetadot)"),
            std::string::npos)
      << message;
}

TEST(ProblemFileTest, RNotPositiveDefiniteReportsItsEigenvalue) {
  const std::string path = BadProblem("r_not_pd.yaml");
  ProblemFile file = LoadProblemFile(path);
  std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  const std::string message =
      InputErrorOf([&] { ValidateProblem(file.problem, *robot, &file.lines); });
  EXPECT_NE(message.find(path + ":" + std::to_string(LineOf(path, "  R: [[-0.1]]")) +
                         ": field 'lqr.R': must be positive definite"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("smallest eigenvalue is -0.1;"), std::string::npos) << message;
}

TEST(ProblemFileTest, InvertedTimeBoundsSaySwap) {
  const std::string path = BadProblem("inverted_time.yaml");
  ProblemFile file = LoadProblemFile(path);
  std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  const std::string message =
      InputErrorOf([&] { ValidateProblem(file.problem, *robot, &file.lines); });
  EXPECT_NE(message.find(path + ":" + std::to_string(LineOf(path, "  min: 4.0")) +
                         ": field 'time.min': min 4 s is greater than max 1 s; swap them"),
            std::string::npos)
      << message;
}

TEST(ProblemFileTest, RaggedMatrixNamesTheRow) {
  const std::string path = BadProblem("ragged_matrix.yaml");
  const std::string message = InputErrorOf([&] { LoadProblemFile(path); });
  EXPECT_NE(message.find(path + ":" + std::to_string(LineOf(path, "    - [100]")) +
                         ": field 'lqr.QN': row 1 has 1 entry, but row 0 has 2 entries"),
            std::string::npos)
      << message;
}

TEST(ProblemFileTest, BadPiExpressionNamesTheEntry) {
  const std::string path = BadProblem("bad_pi.yaml");
  const std::string message = InputErrorOf([&] { LoadProblemFile(path); });
  EXPECT_NE(message.find(path + ":" + std::to_string(LineOf(path, "goal: [pi*2")) +
                         ": field 'goal[0]': 'pi*2' is not a number"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("[-][k*]pi[/k]"), std::string::npos) << message;
}

TEST(ProblemFileTest, BadParameterNameIsReportedWithTheRobotsMessage) {
  const std::string path = BadProblem("bad_parameter.yaml");
  ProblemFile file = LoadProblemFile(path);
  std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  const std::string message =
      InputErrorOf([&] { ApplyRobotParameters(file.problem, robot.get(), &file.lines); });
  EXPECT_NE(message.find(path + ":" + std::to_string(LineOf(path, "  xyz: 2.0")) +
                         ": field 'parameters.xyz': robot 'pendulum' has no parameter 'xyz'"),
            std::string::npos)
      << message;
}

TEST(ProblemFileTest, BadParameterValueIsReportedWithTheRobotsMessage) {
  ProblemFile file =
      ParseProblemYaml(Minimal("knots: 51", "parameters: {m: -1}\nknots: 51"), "inline.yaml");
  std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  const std::string message =
      InputErrorOf([&] { ApplyRobotParameters(file.problem, robot.get(), &file.lines); });
  EXPECT_NE(message.find("inline.yaml:2: field 'parameters.m': parameter 'm' of robot "
                         "'pendulum' must be positive"),
            std::string::npos)
      << message;
}

TEST(ProblemFileTest, MissingRequiredSectionIsNamed) {
  const std::string path = BadProblem("missing_lqr.yaml");
  const std::string message = InputErrorOf([&] { LoadProblemFile(path); });
  EXPECT_NE(message.find(path + ": missing required field 'lqr'; add e.g. lqr: {Q:"),
            std::string::npos)
      << message;
}

TEST(ProblemFileTest, UnknownRobotParsesAndFailsOnlyAtLookup) {
  const ProblemFile file = LoadProblemFile(BadProblem("unknown_robot.yaml"));
  EXPECT_EQ(file.problem.robot, "no_such_robot");
  EXPECT_THROW(LoadRobot(file.problem.robot, {DIRTREL_PLUGIN_DIR}), PluginError);
}

// ---------------------------------------------------------------------------------------------
// Validation rules, one case each.

TEST(ProblemValidationTest, AcceptsTheMinimalProblem) {
  EXPECT_NO_THROW(ParseAndValidatePendulum(kMinimal));
}

TEST(ProblemValidationTest, AsymmetricWeightIsRefused) {
  const std::string message = InputErrorOf(
      [&] { ParseAndValidatePendulum(Minimal("Q: {diag: [10, 1]}", "Q: [[10, 1], [0, 1]]")); });
  EXPECT_NE(message.find("inline.yaml:11: field 'lqr.Q': is not symmetric"), std::string::npos)
      << message;
}

TEST(ProblemValidationTest, SemidefiniteIsEnoughForQButNotForD) {
  // [[1, 1], [1, 1]] has eigenvalues 0 and 2: PSD, singular.
  EXPECT_NO_THROW(
      ParseAndValidatePendulum(Minimal("QN: {diag: [100, 100]}", "QN: [[1, 1], [1, 1]]")));
  const std::string message = InputErrorOf(
      [&] { ParseAndValidatePendulum(std::string(kMinimal) + "robust: {D: [[0]]}\n"); });
  EXPECT_NE(message.find("inline.yaml:14: field 'robust.D': must be positive definite"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("smallest eigenvalue is 0;"), std::string::npos) << message;
}

TEST(ProblemValidationTest, NegativeEigenvalueOfQIsReported) {
  // Eigenvalues of [[1, 2], [2, 1]] are 3 and -1.
  const std::string message = InputErrorOf(
      [&] { ParseAndValidatePendulum(Minimal("QN: {diag: [100, 100]}", "QN: [[1, 2], [2, 1]]")); });
  EXPECT_NE(message.find("field 'lqr.QN': must be positive semidefinite"), std::string::npos)
      << message;
  EXPECT_NE(message.find("smallest eigenvalue is -1;"), std::string::npos) << message;
}

TEST(ProblemValidationTest, DirtrelNeedsARobustSection) {
  const std::string message = InputErrorOf(
      [&] { ParseAndValidatePendulum(Minimal("knots: 51", "knots: 51\nmethod: dirtrel")); });
  EXPECT_NE(message.find("inline.yaml:3: field 'method': is 'dirtrel', but the problem has no "
                         "'robust' section"),
            std::string::npos)
      << message;
}

TEST(ProblemValidationTest, BoundsAndStatesAreCheckedAgainstTheRobot) {
  std::string message =
      InputErrorOf([&] { ParseAndValidatePendulum(Minimal("goal: [pi, 0]", "goal: [pi, 0, 0]")); });
  EXPECT_NE(message.find("inline.yaml:5: field 'goal': has 3 entries, but nx = 2"),
            std::string::npos)
      << message;
  message = InputErrorOf([&] {
    ParseAndValidatePendulum(Minimal("{lower: [-3], upper: [3]}", "{lower: [3], upper: [-3]}"));
  });
  EXPECT_NE(message.find("inline.yaml:7: field 'constraints.input_bounds': entry 0 (torque): "
                         "lower 3 is greater than upper -3"),
            std::string::npos)
      << message;
}

TEST(ProblemValidationTest, ObstacleStatesMustBeDistinctStateIndices) {
  const auto with_states = [](const std::string& states) {
    return Minimal("constraints:\n",
                   "constraints:\n  obstacles:\n    - {center: [0, 0], radius: "
                   "0.3, states: " +
                       states + "}\n");
  };
  std::string message = InputErrorOf([&] { ParseAndValidatePendulum(with_states("[0, 2]")); });
  EXPECT_NE(message.find("inline.yaml:8: field 'constraints.obstacles[0].states': state index 2 "
                         "is out of range"),
            std::string::npos)
      << message;
  message = InputErrorOf([&] { ParseAndValidatePendulum(with_states("[1, 1]")); });
  EXPECT_NE(message.find("field 'constraints.obstacles[0].states': uses state 1 twice"),
            std::string::npos)
      << message;
}

TEST(ProblemValidationTest, SolverSettingsMustBeSane) {
  const std::string message = InputErrorOf(
      [&] { ParseAndValidatePendulum(std::string(kMinimal) + "solver: {tolerance: 0}\n"); });
  EXPECT_NE(message.find("inline.yaml:14: field 'solver.tolerance': is 0;"), std::string::npos)
      << message;
}

TEST(ProblemValidationTest, WithoutLinesTheMessageStillNamesFileAndField) {
  ProblemFile file = ParseProblemYaml(Minimal("R: [[0.1]]", "R: [[0.0]]"), "inline.yaml");
  std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  const std::string message = InputErrorOf([&] { ValidateProblem(file.problem, *robot); });
  EXPECT_EQ(message.rfind("inline.yaml: field 'lqr.R': must be positive definite", 0), 0u)
      << message;
}

// The simulation section (SimulationSpec): parsed, and checked against the robot.
TEST(ProblemFileTest, SimulationSectionGivesThePerStateVerdict) {
  const ProblemFile file = ParseProblemYaml(
      std::string(kMinimal) + "simulation: {goal_tolerance: [0.1, .inf], angle_states: [0]}\n",
      "inline.yaml");
  ASSERT_TRUE(file.problem.simulation.defined);
  ASSERT_EQ(file.problem.simulation.goal_tolerance.size(), 2);
  EXPECT_EQ(file.problem.simulation.goal_tolerance[0], 0.1);
  EXPECT_TRUE(std::isinf(file.problem.simulation.goal_tolerance[1]));
  EXPECT_EQ(file.problem.simulation.angle_states, std::vector<int>{0});
  EXPECT_NO_THROW(ParseAndValidatePendulum(std::string(kMinimal) +
                                           "simulation: {goal_tolerance: [0.1, 1]}\n"));
  try {
    ParseAndValidatePendulum(std::string(kMinimal) + "simulation: {goal_tolerance: [0.1]}\n");
    FAIL() << "one tolerance for two states was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'simulation.goal_tolerance': has 1 entry"),
              std::string::npos)
        << e.what();
  }
}

// A section may name the angle states alone: goal_tolerance left out is the default in every
// state (filled by dirtrel_simulate, docs/problem_files.md, "Closed-loop verdict").
TEST(ProblemFileTest, SimulationSectionMayLeaveTheToleranceOut) {
  const ProblemFile file =
      ParseProblemYaml(std::string(kMinimal) + "simulation: {angle_states: [0]}\n", "inline.yaml");
  ASSERT_TRUE(file.problem.simulation.defined);
  EXPECT_EQ(file.problem.simulation.goal_tolerance.size(), 0);
  EXPECT_EQ(file.problem.simulation.angle_states, std::vector<int>{0});
  EXPECT_NO_THROW(
      ParseAndValidatePendulum(std::string(kMinimal) + "simulation: {angle_states: [0]}\n"));
}

}  // namespace
}  // namespace dirtrel
