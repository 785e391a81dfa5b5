// The problem's constraints checked along a closed-loop run, on every RK4 substep, not only
// at the knots: a plan that meets every constraint at its knots can still cut a corner of an
// obstacle between them, and the closed loop on another plant leaves the plan anyway.
//
//   state bounds   excess = max(lower_j - x_j, x_j - upper_j, 0)           (state units)
//   input bounds   the same on the input held over each interval
//   obstacles      clearance = |(x_ix, x_iy) - c| - r  (distance units; < 0 is inside)
//
// An obstacle's knot range [first, last] applies to the samples at those knots and to the
// substeps of the intervals between two of them. The report gives the worst excess and the
// smallest clearance with where they happened ("state 'x' at t = 1.25 s", "obstacle 0 at
// t = 2.10 s"); a run passes when no excess is above `tolerance` and no clearance below
// -tolerance.
//
// Example:
//   PathConstraints c = PathConstraintsOf(problem);
//   PathReport r = CheckPath(c, run, state_names, input_names);
//   if (!r.ok) std::cout << r.reason << "\n";
#ifndef DIRTREL_SOLVER_SIMULATION_PATH_CONSTRAINTS_H_
#define DIRTREL_SOLVER_SIMULATION_PATH_CONSTRAINTS_H_

#include <limits>
#include <string>
#include <vector>

#include "solver/problem.h"
#include "solver/simulation/closed_loop_simulator.h"

namespace dirtrel {

struct PathConstraints {
  Bounds state_bounds, input_bounds;  // empty: none; one side empty: unbounded there
  std::vector<CircleObstacle> obstacles;
  int knots = 0;                      // of the plan (resolves the obstacles' knot ranges)
  double tolerance = 1e-6;
};

struct PathReport {
  bool ok = true;
  bool checked_anything = false;
  double worst_bound_excess = 0.0;
  std::string worst_bound_where;  // "" when there are no bounds
  double min_obstacle_clearance = std::numeric_limits<double>::infinity();
  std::string clearance_where;    // "" when there are no obstacles
  std::string reason;             // why it failed, or ""
};

// The constraints of `problem` (its state and input bounds and obstacles).
PathConstraints PathConstraintsOf(const Problem& problem);

PathReport CheckPath(const PathConstraints& constraints, const ClosedLoopTrajectory& run,
                     const std::vector<std::string>& state_names,
                     const std::vector<std::string>& input_names);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_PATH_CONSTRAINTS_H_
