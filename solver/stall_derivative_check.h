// The plugin's derivatives, checked where a solve stalled.
//
// The solver follows the robot plugin's Jacobian() and Hessian() (dynamics/dynamics_bridge.h);
// it never evaluates the derivatives of Dynamics() itself. A wrong entry therefore shows up only
// as a stall: steps that do not reduce the merit function, an outer loop that ends with "raise
// --max_iterations", a violation that stops falling (status "infeasible"), an inner solver
// that fails without a step ("failed: ..."). So when a solve ends that way, Solve() runs
// dirtrel_check_plugin's check (dirtrel/plugin_check.h, CheckPluginDerivativesAt) at the best
// iterate on a few knots,
//
//   z_k = [x_k; u_k; w = 0]  for  k = round(j (N - 2) / (m - 1)),  j = 0 .. m - 1,
//
// m = min(kStallCheckKnots, N - 1) knots spread over the trajectory (u_k exists for k <= N - 2),
// at w = 0 where the solver linearises. The check's tolerances are the plugin check's own
// (relative 1e-6 for the Jacobian, 1e-5 for the Hessian, stated there); its failed evaluations
// are left out here, since the solve's failed-evaluation count already reports those.
//
//   s.derivative_check = CheckDerivativesAtKnots(robot, s.x, s.u);
//   if (!s.derivative_check.agree) ...   // worst_knot, worst name the knot and the entry
#ifndef DIRTREL_SOLVER_STALL_DERIVATIVE_CHECK_H_
#define DIRTREL_SOLVER_STALL_DERIVATIVE_CHECK_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "dirtrel/robot_model.h"
#include "solver/solution.h"

namespace dirtrel {

// How many knots are checked: each costs one Hessian() and 2 (nx + nu + nw) Jacobian() and
// Dynamics() calls, less than one inner iteration of the solve.
constexpr int kStallCheckKnots = 5;

// The check at the knots above of the states x (N x nx) and inputs u ((N - 1) x nu); `ran` is
// false (nothing checked) without an interval.
DerivativeCheckRecord CheckDerivativesAtKnots(const RobotModel& robot, const Eigen::MatrixXd& x,
                                              const Eigen::MatrixXd& u,
                                              int count = kStallCheckKnots);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_STALL_DERIVATIVE_CHECK_H_
