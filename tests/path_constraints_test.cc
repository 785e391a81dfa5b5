// CheckPath (solver/simulation/path_constraints.h): the problem's constraints on every substep
// of a closed-loop run. The cases are built so that every knot is fine and only a substep
// between two knots breaks the constraint: a check at the knots alone (the old verdict looked
// only at the final state) passes all of them.
#include "solver/simulation/path_constraints.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace dirtrel {
namespace {

constexpr int kSubsteps = 4, kKnots = 3;

// A run in the plane (x, y) along y = 0 from x = -1 to x = 1 over t in [0, 2], except that the
// substep at t = 0.75 (between knots 0 and 1) is lifted to y = `bump`.
ClosedLoopTrajectory BumpedRun(double bump) {
  ClosedLoopTrajectory run;
  run.substeps = kSubsteps;
  const int m = (kKnots - 1) * kSubsteps + 1;
  run.x = Eigen::MatrixXd::Zero(m, 2);
  run.u = Eigen::MatrixXd::Zero(kKnots - 1, 1);
  for (int k = 0; k < m; ++k) {
    run.t.push_back(0.25 * k);
    run.x(k, 0) = -1.0 + 0.25 * k;
  }
  run.x(3, 1) = bump;
  return run;
}

PathConstraints Obstacle(int first_knot = 0, int last_knot = -1) {
  PathConstraints c;
  CircleObstacle o;
  o.cx = -0.25;  // the sample at t = 0.75 has x = -0.25
  o.cy = 0.5;
  o.radius = 0.3;
  o.first_knot = first_knot;
  o.last_knot = last_knot;
  c.obstacles = {o};
  c.knots = kKnots;
  return c;
}

const std::vector<std::string> kStates = {"px", "py"}, kInputs = {"f"};

TEST(PathConstraints, ASubstepInsideAnObstacleFailsWithItsClearance) {
  const PathReport r = CheckPath(Obstacle(), BumpedRun(0.4), kStates, kInputs);
  EXPECT_FALSE(r.ok);
  // |(-0.25, 0.4) - (-0.25, 0.5)| - 0.3 = -0.2, exactly as computed (one hypot, rounding only).
  EXPECT_NEAR(r.min_obstacle_clearance, -0.2, 1e-15);
  EXPECT_EQ(r.clearance_where, "obstacle 0 at t = 0.75 s");
  EXPECT_NE(r.reason.find("enters an obstacle"), std::string::npos) << r.reason;
  // Without the bump the path stays 0.5 - 0.3 = 0.2 away.
  const PathReport clear = CheckPath(Obstacle(), BumpedRun(0.0), kStates, kInputs);
  EXPECT_TRUE(clear.ok) << clear.reason;
  EXPECT_NEAR(clear.min_obstacle_clearance, 0.2, 1e-15);
}

TEST(PathConstraints, AnObstacleAppliesOnlyOnItsKnotRange) {
  // Active from knot 1 on: the interval [t_0, t_1] holding the bump is not in its range.
  const PathReport r = CheckPath(Obstacle(1, -1), BumpedRun(0.4), kStates, kInputs);
  EXPECT_TRUE(r.ok) << r.reason;
  EXPECT_TRUE(r.checked_anything);
}

TEST(PathConstraints, AStateBoundExceededBetweenKnotsIsNamed) {
  PathConstraints c;
  c.state_bounds.lower = Eigen::Vector2d(-INFINITY, -0.1);
  c.state_bounds.upper = Eigen::Vector2d(INFINITY, 0.1);
  c.knots = kKnots;
  const PathReport r = CheckPath(c, BumpedRun(0.35), kStates, kInputs);
  EXPECT_FALSE(r.ok);
  EXPECT_NEAR(r.worst_bound_excess, 0.25, 1e-15);  // 0.35 - 0.1
  EXPECT_EQ(r.worst_bound_where, "state 'py' at t = 0.75 s");
}

TEST(PathConstraints, AnInputBeyondItsBoundIsNamed) {
  PathConstraints c;
  c.input_bounds.lower = Eigen::VectorXd::Constant(1, -1.0);
  c.input_bounds.upper = Eigen::VectorXd::Constant(1, 1.0);
  c.knots = kKnots;
  ClosedLoopTrajectory run = BumpedRun(0.0);
  run.u(1, 0) = 1.5;
  const PathReport r = CheckPath(c, run, kStates, kInputs);
  EXPECT_FALSE(r.ok);
  EXPECT_NEAR(r.worst_bound_excess, 0.5, 1e-15);
  EXPECT_EQ(r.worst_bound_where, "input 'f' at t = 1 s");
}

// A problem file's one-sided bound reaches CheckPath with the other side empty (dirtrel_simulate
// reads the file without the robot, before FillDefaults): the empty side bounds nothing.
TEST(PathConstraints, AnEmptySideOfABoundIsUnbounded) {
  PathConstraints c;
  c.state_bounds.upper = Eigen::Vector2d(INFINITY, 0.1);  // lower left out
  c.knots = kKnots;
  const PathReport r = CheckPath(c, BumpedRun(0.35), kStates, kInputs);
  EXPECT_FALSE(r.ok);
  EXPECT_NEAR(r.worst_bound_excess, 0.25, 1e-15);  // 0.35 - 0.1, one subtraction
  EXPECT_EQ(r.worst_bound_where, "state 'py' at t = 0.75 s");
  // Far below any lower bound, but there is none.
  const PathReport below = CheckPath(c, BumpedRun(-100.0), kStates, kInputs);
  EXPECT_TRUE(below.ok) << below.reason;
  EXPECT_EQ(below.worst_bound_excess, 0.0);
}

TEST(PathConstraints, NoConstraintsIsNothingToCheck) {
  PathConstraints c;
  c.knots = kKnots;
  const PathReport r = CheckPath(c, BumpedRun(0.4), kStates, kInputs);
  EXPECT_TRUE(r.ok);
  EXPECT_FALSE(r.checked_anything);
}

}  // namespace
}  // namespace dirtrel
