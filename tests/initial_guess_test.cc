// The initial guesses (solver/transcription/initial_guess.h): the duration rule, the linear
// guess with rates consistent with the interpolated configurations, and the warm start from a
// previous solution resampled to another N, each against values worked out by hand.
#include "solver/transcription/initial_guess.h"

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "plugins/loader.h"
#include "solver/error.h"

namespace dirtrel {
namespace {

std::shared_ptr<RobotModel> LoadPlugin(const std::string& name) {
  return LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_" + name + ".so");
}

// The pendulum swing-up: x = [theta, thetadot], one configuration.
Problem Pendulum(int knots) {
  Problem p;
  p.robot = "pendulum";
  p.knots = knots;
  p.time.min_duration = 1.0;
  p.time.max_duration = 4.0;
  p.x0 = Eigen::Vector2d(0.0, 0.0);
  p.goal = Eigen::Vector2d(M_PI, 0.0);
  return p;
}

TEST(InitialGuessTest, DurationIsFixedGivenClampedOrTheMiddle) {
  Problem p = Pendulum(5);
  EXPECT_EQ(InitialDuration(p), 2.5);  // (1 + 4) / 2
  p.initial_guess.duration = 3.0;
  EXPECT_EQ(InitialDuration(p), 3.0);
  p.initial_guess.duration = 9.0;
  EXPECT_EQ(InitialDuration(p), 4.0);  // clamped to the bounds
  p.time.min_duration = p.time.max_duration = 2.0;
  EXPECT_EQ(InitialDuration(p), 2.0);  // a fixed duration wins
}

TEST(InitialGuessTest, LinearGuessInterpolatesConfigurationsWithConsistentRates) {
  const Problem p = Pendulum(5);
  const std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  ASSERT_EQ(robot->NumConfigurations(), 1);
  const TrajectoryVariables v = LinearInitialGuess(p, *robot);
  ASSERT_EQ(v.N(), 5);
  EXPECT_DOUBLE_EQ(v.h(), 2.5 / 4);
  // theta_i = i pi / 4; thetadot = pi / 2.5 inside, and x0, goal (rate 0) at the ends.
  for (int i = 0; i < 5; ++i) {
    SCOPED_TRACE("knot " + std::to_string(i));
    const Eigen::VectorXd x = v.StateVector(i);
    EXPECT_NEAR(x[0], i * M_PI / 4, 1e-15);
    EXPECT_NEAR(x[1], (i == 0 || i == 4) ? 0.0 : M_PI / 2.5, 1e-15);
  }
  // Consistent: the interior rate is the configurations' finite difference over h.
  EXPECT_NEAR(v.StateVector(2)[1], (v.StateVector(3)[0] - v.StateVector(2)[0]) / v.h(), 1e-14);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(v.InputVector(i)[0], 0.0) << i;
}

// A previous solution of the pendulum with N = 5, h = 0.5 (T = 2): theta = t, thetadot = 1,
// u = 10 t at the interval midpoints.
Solution Previous() {
  Solution s;
  s.robot = "pendulum";
  s.N = 5;
  s.nx = 2;
  s.nu = 1;
  s.h = 0.5;
  s.x.resize(5, 2);
  s.u.resize(4, 1);
  for (int i = 0; i < 5; ++i) s.x.row(i) << 0.5 * i, 1.0;
  for (int i = 0; i < 4; ++i) s.u(i, 0) = 10.0 * 0.5 * (i + 0.5);
  return s;
}

TEST(InitialGuessTest, WarmStartKeepsTheSameNAndResamplesAnother) {
  const std::shared_ptr<RobotModel> robot = LoadPlugin("pendulum");
  const Solution previous = Previous();
  const TrajectoryVariables same = GuessFromSolution(Pendulum(5), *robot, previous, "prev.json");
  EXPECT_EQ(same.h(), 0.5);
  EXPECT_EQ(same.StateMatrix(), previous.x);
  EXPECT_EQ(same.InputMatrix(), previous.u);

  // N = 9 over the same T = 2 (h = 0.25): linear trajectories are reproduced at the new knots,
  // inputs at the new midpoints t = 0.125, 0.375, ... where they lie between two old
  // midpoints (t in [0.25, 1.75]) and held at the nearest one outside.
  const TrajectoryVariables finer = GuessFromSolution(Pendulum(9), *robot, previous, "prev.json");
  ASSERT_EQ(finer.N(), 9);
  EXPECT_DOUBLE_EQ(finer.h(), 0.25);
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(finer.StateVector(i)[0], 0.25 * i, 1e-15) << i;
    EXPECT_EQ(finer.StateVector(i)[1], 1.0) << i;
  }
  for (int i = 0; i < 8; ++i) {
    const double t = 0.25 * (i + 0.5);
    const double expected = 10.0 * std::min(1.75, std::max(0.25, t));
    EXPECT_NEAR(finer.InputVector(i)[0], expected, 1e-13) << "interval " << i;
  }

  // The previous duration is clamped into the new problem's bounds.
  Problem short_bounds = Pendulum(5);
  short_bounds.time.min_duration = 0.5;
  short_bounds.time.max_duration = 1.0;
  EXPECT_EQ(GuessFromSolution(short_bounds, *robot, previous, "prev.json").h(), 0.25);
}

TEST(InitialGuessTest, WarmStartFromAnotherRobotSaysWhatToDo) {
  const std::shared_ptr<RobotModel> cartpole = LoadPlugin("cartpole");
  Problem p = Pendulum(5);
  p.robot = "cartpole";
  try {
    GuessFromSolution(p, *cartpole, Previous(), "prev.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("prev.json: the initial guess is for nx = 2, nu = 1"), std::string::npos)
        << message;
    EXPECT_NE(message.find("warm-start from a solution of the same robot"), std::string::npos)
        << message;
  }
}

}  // namespace
}  // namespace dirtrel
