// The closed-loop verdict (solver/simulation/success_criterion.h): the swing-up criterion comes
// from the state names, angles are compared modulo 2 pi, and both a success and each kind of
// failure (angle, rate, divergence) are reported with the errors; the per-state mode (the
// default) judges each state against its own tolerance.
#include "solver/simulation/success_criterion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "solver/error.h"

namespace dirtrel {
namespace {

Eigen::VectorXd Vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

TEST(SuccessCriterionTest, SwingUpFromTheStateNames) {
  const SuccessCriterion pendulum = SwingUpCriterion({"theta", "thetadot"});
  EXPECT_EQ(pendulum.angle_states, std::vector<int>{0});
  EXPECT_EQ(pendulum.rate_states, std::vector<int>{1});
  EXPECT_EQ(pendulum.angle_tolerance, 0.1);
  EXPECT_EQ(pendulum.rate_tolerance, 1.0);
  const SuccessCriterion cartpole = SwingUpCriterion({"x", "theta", "xdot", "thetadot"});
  EXPECT_EQ(cartpole.angle_states, std::vector<int>{1});
  EXPECT_EQ(cartpole.rate_states, std::vector<int>{3});
  EXPECT_THROW(SwingUpCriterion({"x0", "x1"}), InputError);
}

TEST(SuccessCriterionTest, SuccessAndFailure) {
  const SuccessCriterion c = SwingUpCriterion({"x", "theta", "xdot", "thetadot"});
  const Eigen::VectorXd goal = Vec({0, M_PI, 0, 0});
  // The cart's position and speed are not judged.
  const Verdict ok = Judge(c, Vec({0.7, M_PI - 0.05, 3.0, 0.5}), goal);
  EXPECT_TRUE(ok.success) << ok.reason;
  EXPECT_NEAR(ok.angle_error, 0.05, 1e-12);
  EXPECT_NEAR(ok.rate_error, 0.5, 1e-12);

  const Verdict off = Judge(c, Vec({0, M_PI + 0.15, 0, 0.1}), goal);
  EXPECT_FALSE(off.success);
  EXPECT_NEAR(off.angle_error, 0.15, 1e-12);
  EXPECT_NE(off.reason.find("angle"), std::string::npos) << off.reason;
}

TEST(SuccessCriterionTest, AnglesWrapAround) {
  const SuccessCriterion c = SwingUpCriterion({"theta", "thetadot"});
  const Eigen::VectorXd goal = Vec({M_PI, 0});
  const Verdict up = Judge(c, Vec({M_PI + 2 * M_PI, 0}), goal);
  EXPECT_TRUE(up.success) << "pi + 2 pi is the goal pi";
  EXPECT_NEAR(up.angle_error, 0.0, 1e-12);
  const Verdict backwards = Judge(c, Vec({-M_PI + 0.02, 0}), goal);
  EXPECT_TRUE(backwards.success) << "-pi + 0.02 is 0.02 from pi";
  EXPECT_NEAR(backwards.angle_error, 0.02, 1e-12);
  const Verdict down = Judge(c, Vec({2 * M_PI, 0}), goal);  // hanging: pi away
  EXPECT_FALSE(down.success);
  EXPECT_NEAR(down.angle_error, M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-3 * M_PI), M_PI, 1e-12);  // (-pi, pi]
  EXPECT_NEAR(WrapAngle(0.5 - 4 * M_PI), 0.5, 1e-12);
}

TEST(SuccessCriterionTest, RateLimit) {
  const SuccessCriterion c = SwingUpCriterion({"theta", "thetadot"});
  const Eigen::VectorXd goal = Vec({M_PI, 0});
  EXPECT_TRUE(Judge(c, Vec({M_PI, 0.99}), goal).success);
  EXPECT_TRUE(Judge(c, Vec({M_PI, -1.0}), goal).success) << "the limit itself is inside";
  const Verdict fast = Judge(c, Vec({M_PI, -1.2}), goal);
  EXPECT_FALSE(fast.success);
  EXPECT_NEAR(fast.rate_error, 1.2, 1e-12);
  EXPECT_NE(fast.reason.find("rate"), std::string::npos) << fast.reason;
  // Configurable tolerances.
  SuccessCriterion loose = c;
  loose.rate_tolerance = 2.0;
  EXPECT_TRUE(Judge(loose, Vec({M_PI, -1.2}), goal).success);
}

TEST(SuccessCriterionTest, DivergedRunsFail) {
  const SuccessCriterion c = SwingUpCriterion({"theta", "thetadot"});
  const Eigen::VectorXd goal = Vec({M_PI, 0});
  EXPECT_FALSE(Judge(c, Vec({std::numeric_limits<double>::quiet_NaN(), 0}), goal).success);
  const Verdict diverged = Judge(c, Vec({M_PI, 0}), goal, /*diverged=*/true);
  EXPECT_FALSE(diverged.success);
  EXPECT_NE(diverged.reason.find("diverged"), std::string::npos);
}

TEST(SuccessCriterionTest, StatesByNameOrIndexAndBadIndices) {
  EXPECT_EQ(FindState({"x", "theta"}, "theta"), 1);
  EXPECT_EQ(FindState({"x", "theta"}, "0"), 0);
  EXPECT_EQ(FindState({"x", "theta"}, "phi"), -1);
  SuccessCriterion c;
  EXPECT_THROW(CheckCriterion(c, 2), InputError) << "nothing judged";
  c.angle_states = {2};
  EXPECT_THROW(CheckCriterion(c, 2), InputError) << "out of range";
  c.angle_states = {0};
  EXPECT_THROW(Judge(c, Vec({0, 0}), Vec({0})), InputError) << "goal of the wrong size";
}

// Per-state mode (a problem's simulation.goal_tolerance): every state is judged against its own
// tolerance, angles modulo 2 pi, .inf not judged; before, only states named theta and
// thetadot could decide, so a robot without them had no default verdict.
TEST(SuccessCriterionTest, PerStateToleranceFromTheProblem) {
  SuccessCriterion c;
  c.goal_tolerance = Vec({0.1, std::numeric_limits<double>::infinity(), 0.5});
  c.angle_states = {0};
  const Eigen::VectorXd goal = Vec({M_PI, 0.0, 1.0});
  // Angle 3 pi = pi modulo 2 pi; state 1 is far off but not judged; state 2 within 0.5.
  const Verdict ok = Judge(c, Vec({3 * M_PI, 100.0, 1.4}), goal);
  EXPECT_TRUE(ok.success) << ok.reason;
  EXPECT_EQ(ok.worst_state, 2);                       // 0.4 / 0.5 beats 0 / 0.1
  EXPECT_NEAR(ok.worst_state_error, 0.4, 1e-12);     // one subtraction: rounding only
  const Verdict off = Judge(c, Vec({M_PI + 0.2, 0.0, 1.0}), goal);
  EXPECT_FALSE(off.success);
  EXPECT_EQ(off.worst_state, 0);
  EXPECT_NE(off.reason.find("final state 0 is 0.2 from the goal > tolerance 0.1"),
            std::string::npos)
      << off.reason;
  EXPECT_FALSE(Judge(c, Vec({M_PI, 0.0, NAN}), goal).success) << "a NaN state fails";
  c.goal_tolerance = Vec({INFINITY, INFINITY, INFINITY});
  EXPECT_THROW(Judge(c, goal, goal), InputError) << "nothing judged";
  c.goal_tolerance = Vec({0.1, 0.1});
  EXPECT_THROW(Judge(c, goal, goal), InputError) << "one tolerance per state";
}

// The default goal tolerance: 0.1 in every state (DefaultGoalTolerance).
TEST(SuccessCriterionTest, DefaultGoalToleranceInEveryState) {
  ASSERT_EQ(DefaultGoalTolerance(4).size(), 4);
  EXPECT_EQ(DefaultGoalTolerance(4).maxCoeff(), kDefaultGoalTolerance);
  EXPECT_EQ(DefaultGoalTolerance(4).minCoeff(), 0.1);
}

}  // namespace
}  // namespace dirtrel
