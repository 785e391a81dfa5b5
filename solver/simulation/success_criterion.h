// SuccessCriterion: did a closed-loop run reach the goal?
//
// The verdict looks at the final state x(T) (the problem's path constraints are checked
// separately, on every substep: path_constraints.h). Two modes:
//
// Per state (the default, for every robot): state j succeeds when
//
//   |x_j(T) - goal_j| <= goal_tolerance[j]   (wrapped to (-pi, pi] for the angle_states;
//                                             .inf: not judged)
//
// with the tolerances of the problem's `simulation` section, or kDefaultGoalTolerance in
// every state (DefaultGoalTolerance) when it has none.
//
// Swing-up (with any of dirtrel_simulate's --angle_state, --rate_state, --angle_tolerance,
// --rate_tolerance): for every angle state a and every rate state r,
//
//   |wrap(x_a(T) - goal_a)| <= angle_tolerance     (wrap to (-pi, pi]: angles modulo 2 pi)
//   |x_r(T) - goal_r|       <= rate_tolerance
//
// SwingUpCriterion finds them by the state names "theta" and "thetadot": within 0.1 rad and
// 1 rad/s. For the pendulum [theta, thetadot] that is states 0 and 1; for the cart-pole
// [x, theta, xdot, thetadot] states 1 and 3 (the cart's position is not judged).
//
// In either mode a diverged run, or a non-finite final state, fails.
//
// Example:
//   SuccessCriterion c;
//   c.goal_tolerance = DefaultGoalTolerance(nx);
//   Verdict v = Judge(c, run.FinalState(), goal);
//   if (!v.success) std::cout << v.reason << "\n";
//
// WARNING: fix the criterion before a sweep, and use the same one for every method compared:
// the boundaries of a sweep move with the tolerances.
#ifndef DIRTREL_SOLVER_SIMULATION_SUCCESS_CRITERION_H_
#define DIRTREL_SOLVER_SIMULATION_SUCCESS_CRITERION_H_

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace dirtrel {

struct SuccessCriterion {
  std::vector<int> angle_states;  // compared modulo 2 pi
  std::vector<int> rate_states;   // compared directly
  double angle_tolerance = 0.1;   // rad
  double rate_tolerance = 1.0;    // rad/s (state units per second)
  // Per-state mode (a problem file's `simulation` section, SimulationSpec, or
  // DefaultGoalTolerance): when not empty (nx entries), state j succeeds when
  // |x_j(T) - goal_j| <= goal_tolerance[j] (wrapped for the angle_states; .inf: not judged),
  // and rate_states and the two tolerances above are not used. It fits every robot, not only
  // one with states named theta and thetadot.
  Eigen::VectorXd goal_tolerance;
};

// The verdict on one run.
struct Verdict {
  bool success = false;
  double angle_error = 0.0;  // max over angle states of |wrap(x_a - goal_a)|, rad
  double rate_error = 0.0;   // max over rate states of |x_r - goal_r|
  std::string reason;        // why it failed, or "within tolerances"
  // The problem's constraints along the whole closed-loop path (path_constraints.h), when a
  // problem was given: the worst bound excess (0: none) and the smallest obstacle clearance
  // (infinity: no obstacle); a violation fails the run.
  // Per-state mode: the state with the largest error relative to its tolerance, and that error.
  int worst_state = -1;
  double worst_state_error = 0.0;
  bool path_checked = false;
  double worst_bound_excess = 0.0;
  double min_obstacle_clearance = std::numeric_limits<double>::infinity();
};

// `angle` - 2 pi k in (-pi, pi].
double WrapAngle(double angle);

// The state named `name` in `state_names`, or an integer index written as text ("1"); -1 if
// neither.
int FindState(const std::vector<std::string>& state_names, const std::string& name);

// The goal tolerance of every state when the problem has no `simulation` section (or the
// section no goal_tolerance), in the state's own units (rad, m, rad/s, m/s, ...): the angle
// tolerance of the swing-up criterion, applied to every state, and small beside the moves the
// shipped plans make (pi rad for a swing-up, 12.5 m for the quadrotor). Documented in
// docs/problem_files.md, "Closed-loop verdict".
constexpr double kDefaultGoalTolerance = 0.1;

// kDefaultGoalTolerance in each of the nx states.
Eigen::VectorXd DefaultGoalTolerance(int nx);

// The swing-up criterion: angle state "theta" and rate state "thetadot", tolerances 0.1 rad
// and 1 rad/s.
// @throws InputError if there is no state called theta or thetadot (say --angle_state and
//         --rate_state then).
SuccessCriterion SwingUpCriterion(const std::vector<std::string>& state_names);

// @throws InputError if an index is out of range, goal has the wrong size, or no state is
//         judged at all.
void CheckCriterion(const SuccessCriterion& criterion, int nx);

// The verdict for final state `x_final` against `goal` (both nx). A non-finite x_final, or
// `diverged`, fails.
Verdict Judge(const SuccessCriterion& criterion, const Eigen::VectorXd& x_final,
              const Eigen::VectorXd& goal, bool diverged = false);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_SUCCESS_CRITERION_H_
