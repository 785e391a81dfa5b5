// PathClearance and SegmentClearance (solver/simulation/obstacle_clearance.h): the collision
// test of the gust Monte Carlo. Synthetic paths that graze a circle, enter it, miss it, and
// enter and leave it between two samples, with clearances known in closed form. The rule under
// test: a path collides when its clearance is below -tolerance, so touching is not colliding.
#include "solver/simulation/obstacle_clearance.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "solver/error.h"

namespace dirtrel {
namespace {

CircleObstacle Circle(double cx, double cy, double r) {
  CircleObstacle o;
  o.cx = cx;
  o.cy = cy;
  o.radius = r;
  return o;
}

// A run through the points `p` (x, y), one sample per second, as the states 0 and 1 of a
// 3-state run (state 2 is unused and far from anything, to show that only ix, iy count).
ClosedLoopTrajectory Path(const std::vector<Eigen::Vector2d>& p) {
  ClosedLoopTrajectory run;
  run.substeps = 1;
  run.x = Eigen::MatrixXd::Constant(static_cast<int>(p.size()), 3, 1e6);
  for (size_t k = 0; k < p.size(); ++k) {
    run.t.push_back(static_cast<double>(k));
    run.x(static_cast<int>(k), 0) = p[k].x();
    run.x(static_cast<int>(k), 1) = p[k].y();
  }
  run.u = Eigen::MatrixXd::Zero(static_cast<int>(p.size()) - 1, 1);
  return run;
}

// The tolerance the Monte Carlo uses by default (solver.tolerance, 1e-6 m).
constexpr double kTolerance = 1e-6;

TEST(ObstacleClearance, AGrazingSegmentTouchesWithoutColliding) {
  // Tangent to the unit circle at 35 degrees: the closest point is the tangent point, at
  // distance 1 from the centre up to rounding (a few ulps of the 1 m coordinates, 1e-15).
  const double theta = 35.0 * M_PI / 180.0;
  const Eigen::Vector2d c(2.0, -1.0), n(std::cos(theta), std::sin(theta)), d(-n.y(), n.x());
  const CircleObstacle o = Circle(c.x(), c.y(), 1.0);
  const Eigen::Vector2d touch = c + n;
  const ObstacleClearance r =
      PathClearance({o}, Path({touch - 0.7 * d, touch + 0.4 * d}), kTolerance);
  EXPECT_NEAR(r.clearance, 0.0, 1e-14);
  EXPECT_FALSE(r.collides);
  // The closest point is 0.7 of the way along a segment of length 1.1, sampled at t = 0, 1.
  EXPECT_NEAR(r.time, 0.7 / 1.1, 1e-12);
  // Moved 2 tolerances towards the centre it is inside by 2e-6 m (to 1e-12: rounding plus the
  // second-order sag of the chord, (2e-6)^2 / 2, negligible) and collides.
  const ObstacleClearance in = PathClearance(
      {o}, Path({touch - 2e-6 * n - 0.7 * d, touch - 2e-6 * n + 0.4 * d}), kTolerance);
  EXPECT_NEAR(in.clearance, -2e-6, 1e-12);
  EXPECT_TRUE(in.collides);
  // Half a tolerance inside: within the rule's allowance, not a collision.
  const ObstacleClearance near = PathClearance(
      {o}, Path({touch - 5e-7 * n - 0.7 * d, touch - 5e-7 * n + 0.4 * d}), kTolerance);
  EXPECT_NEAR(near.clearance, -5e-7, 1e-12);
  EXPECT_FALSE(near.collides);
}

TEST(ObstacleClearance, APathThatEntersCollidesWithItsDepth) {
  // From (0, 2) down to (0, 0.5) into the unit circle at the origin: its end is 0.5 inside.
  const ObstacleClearance r =
      PathClearance({Circle(0, 0, 1)}, Path({{0, 2}, {0, 1.25}, {0, 0.5}}), kTolerance);
  EXPECT_DOUBLE_EQ(r.clearance, -0.5);
  EXPECT_TRUE(r.collides);
  EXPECT_EQ(r.obstacle, 0);
  EXPECT_DOUBLE_EQ(r.time, 2.0);
}

TEST(ObstacleClearance, APathThatMissesHasItsDistanceAsClearance) {
  // Along y = 1.5 past the unit circle: 0.5 away at x = 0 (t = 1.5 on the second segment).
  const ObstacleClearance r =
      PathClearance({Circle(0, 0, 1)}, Path({{-3, 1.5}, {-1, 1.5}, {2, 1.5}}), kTolerance);
  EXPECT_DOUBLE_EQ(r.clearance, 0.5);
  EXPECT_FALSE(r.collides);
  EXPECT_NEAR(r.time, 1.0 + 1.0 / 3.0, 1e-15);
}

TEST(ObstacleClearance, EnteringAndLeavingBetweenTwoSamplesIsCaught) {
  // Both samples are outside (|(+-2, 0.5)| = 2.06 > 1), the chord between them passes 0.5 from
  // the centre: 0.5 inside. A check of the samples alone would see clearance 1.06 and pass.
  const std::vector<Eigen::Vector2d> p = {{-2, 0.5}, {2, 0.5}};
  const CircleObstacle o = Circle(0, 0, 1);
  for (const Eigen::Vector2d& q : p) EXPECT_GT(q.norm() - 1.0, 1.0);
  const ObstacleClearance r = PathClearance({o}, Path(p), kTolerance);
  EXPECT_DOUBLE_EQ(r.clearance, -0.5);
  EXPECT_TRUE(r.collides);
  EXPECT_DOUBLE_EQ(r.time, 0.5);
  EXPECT_DOUBLE_EQ(SegmentClearance(p[0], p[1], o), -0.5);
}

TEST(ObstacleClearance, TheClosestObstacleIsReportedAndKnotRangesAreIgnored) {
  // Obstacle 1 is entered on the first segment (x from 4 to 6 at y = 0.2, centre (5, 0),
  // radius 0.5: 0.3 inside); obstacle 0 is 1 m away. Obstacle 1's knot range starts at knot 5,
  // after the whole run: the Monte Carlo applies obstacles over the whole flight.
  CircleObstacle late = Circle(5, 0, 0.5);
  late.first_knot = 5;
  const ObstacleClearance r =
      PathClearance({Circle(0, 3, 1), late}, Path({{4, 0.2}, {6, 0.2}, {0, 1}}), kTolerance);
  EXPECT_EQ(r.obstacle, 1);
  EXPECT_NEAR(r.clearance, -0.3, 1e-15);
  EXPECT_TRUE(r.collides);
}

TEST(ObstacleClearance, LoneSampleEmptyRunAndNoObstacles) {
  // A run that diverged at once: its one sample is checked.
  EXPECT_DOUBLE_EQ(PathClearance({Circle(0, 0, 1)}, Path({{0.25, 0}}), kTolerance).clearance,
                   -0.75);
  ClosedLoopTrajectory empty;
  const ObstacleClearance none = PathClearance({Circle(0, 0, 1)}, empty, kTolerance);
  EXPECT_TRUE(std::isinf(none.clearance));
  EXPECT_FALSE(none.collides);
  EXPECT_FALSE(PathClearance({}, Path({{0, 0}, {1, 0}}), kTolerance).collides);
}

TEST(ObstacleClearance, AnObstacleOnAMissingStateIsAnInputError) {
  CircleObstacle o = Circle(0, 0, 1);
  o.iy = 7;
  EXPECT_THROW(PathClearance({o}, Path({{0, 0}, {1, 0}}), kTolerance), InputError);
}

}  // namespace
}  // namespace dirtrel
