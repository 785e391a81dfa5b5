// ObstacleClearance: how close a closed-loop path comes to the problem's circular obstacles
// (vertical cylinders |p_xy - c| >= r), and whether it enters one: the collision test of the
// gust Monte Carlo (gust_monte_carlo.h).
//
// The path is the polyline through its samples (every RK4 substep). Each segment [a, b] between
// two consecutive samples is tested against each circle (c, r) at its point closest to c:
//
//   s = clamp(((c - a) . (b - a)) / |b - a|^2, 0, 1),   q = a + s (b - a)
//   clearance(segment) = |q - c| - r                  (m; < 0: the segment is inside)
//
// so a path that enters and leaves a circle between two samples (both samples outside) is
// caught as well. The path's clearance is the smallest over its segments and obstacles; a single
// sample (a run that diverged at once) is a segment of length 0.
//
// Every obstacle applies over the whole run, whatever knot range the problem gives it: the
// problem leaves the fixed end knots out of its constraints, but a tree is there for the whole
// flight.
//
// Collision rule: the path collides when its clearance is below -tolerance. A path that only
// touches a circle (clearance 0 up to rounding, about 1e-15 m at metre scale) does not collide;
// the Monte Carlo passes the problem's solver.tolerance (1e-6 m by default), so that a plan that
// meets its obstacles to the solver's tolerance is not counted as hitting them.
//
// Between two samples the true path curves away from the chord by at most about
// |x_dd| dt^2 / 8: with 20 substeps of the quadrotor's 0.05 s intervals (dt = 2.5 ms) and
// accelerations of 10 m/s^2, under 1e-5 m.
//
// Example:
//   const ObstacleClearance c = PathClearance(problem.obstacles, run, /*tolerance=*/1e-6);
//   if (c.collides) std::printf("enters obstacle %d at t = %g s\n", c.obstacle, c.time);
#ifndef DIRTREL_SOLVER_SIMULATION_OBSTACLE_CLEARANCE_H_
#define DIRTREL_SOLVER_SIMULATION_OBSTACLE_CLEARANCE_H_

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "solver/problem.h"
#include "solver/simulation/closed_loop_simulator.h"

namespace dirtrel {

struct ObstacleClearance {
  double clearance = std::numeric_limits<double>::infinity();  // m; +inf: no obstacles
  int obstacle = -1;      // the obstacle closest to the path (index into the list), -1: none
  double time = 0.0;      // s: when the path is closest to it (interpolated on the segment)
  bool collides = false;  // clearance < -tolerance
};

// |q - c| - r for the point q of the segment [a, b] closest to the obstacle's centre.
double SegmentClearance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const CircleObstacle& obstacle);

// The smallest clearance of `run`'s path (the states obstacle.ix, obstacle.iy of every sample)
// to every obstacle, and whether it collides (see above). A run with no samples has clearance
// +inf. @throws InputError if an obstacle names a state the run does not have.
ObstacleClearance PathClearance(const std::vector<CircleObstacle>& obstacles,
                                const ClosedLoopTrajectory& run, double tolerance);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_OBSTACLE_CLEARANCE_H_
