// Checks a robot plugin against itself, for any robot: dimensions and names, finite values, and
// first and second derivatives against central differences of its own dynamics. The test suite
// (tests/plugin_derivatives_test.cc) and the command-line tool dirtrel_check_plugin
// (solver/tools/) run exactly this check; it is installed as <dirtrel/plugin_check.h> with its
// library (CMake target dirtrel::plugin_check) so that a plugin author can call it from their
// own tests too.
//
//   PluginCheckReport report = CheckPluginDerivatives(robot, /*samples=*/25, /*seed=*/1);
//   if (!report.ok()) std::cerr << report.Summary();
//
// At `samples` seeded random points z = (x, u, w), x and u entries uniform in [-1.5, 1.5] and
// w entries in [-0.5, 0.5], and at the same (x, u) with w = 0 (where the solver linearises),
// it checks:
//
//   structure     Name() is not empty; StateNames/InputNames/DisturbanceNames have nx/nu/nw
//                 entries, none empty, no name twice in one list; NumConfigurations() is 0 or
//                 nx/2; 0 < nx <= kMaxRobotDimension, 0 <= nu, nw <= kMaxRobotDimension;
//                 parameter names non-empty and unique, their values finite
//   evaluation    Dynamics, Jacobian and Hessian return true and only finite numbers
//   values        the xdot of Jacobian() and of Hessian() equal that of Dynamics()
//   Jacobian      d f_i / d z_j  against central differences of Dynamics(), for the Jacobian
//                 of Jacobian() and that of Hessian() (the solver uses both)
//   Hessian       d^2 f_i / d z_j d z_k  against central differences of Jacobian() in z_k
//   symmetry      H[i][j][k] = H[i][j][k] with j and k swapped
//
// and, when the robot has task-space outputs (dirtrel/robot_outputs.h), for each output at the
// same points: names non-empty and unique and sizes > 0 (structure); Output, OutputJacobian and
// OutputHessian return true and finite numbers; the same y from all three; d h / d x against
// central differences of Output() (for the Jacobians of both derivative entry points), the
// Hessian against central differences of OutputJacobian(), and its symmetry, with the same
// tolerances as the dynamics.
//
// Every error is relative, |analytic - reference| / max(1, |reference|), so a check means
// "absolute near zero, relative for large entries". The worst error over all checks, measured
// as a multiple of its tolerance, is reported with the output component and the inputs named,
// e.g. "d f[thetadot] / d u[torque]: analytic 4 vs numeric 2 at x = [...] ...", and so is the
// worst error of each check.
//
// WARNING: the box [-1.5, 1.5] is in the robot's own units. A robot whose dynamics are not
// defined everywhere there (a pole, a square root of a negative number) fails "evaluation"; make
// Dynamics return false only where the physics really ends, or smooth it
// (docs/design.md: versions).
//
// What it cannot check: thread safety (a plugin that writes to shared scratch space passes here
// and fails under Ceres' threads) and physical correctness (a wrong sign in a consistent model
// has consistent derivatives).
//
// Free of gtest, so that a command-line tool can use it too; compiled in plugins/plugin_check.cc.
#ifndef DIRTREL_PLUGIN_CHECK_H_
#define DIRTREL_PLUGIN_CHECK_H_

#include <string>
#include <vector>

#include "dirtrel/robot_model.h"
#include "dirtrel/robot_outputs.h"

namespace dirtrel {

// Central differences with step s = 1e-6 max(1, |z_j|) of a smooth f: truncation error
// s^2 |f'''| / 6 ~ 1e-13 and rounding error eps |f| / s ~ 1e-10 (f, f''' of order 1-100 on the
// sampled box), so 1e-6 relative to max(1, |J|) leaves three orders of margin and still catches
// any wrong entry above ~1e-6.
constexpr double kPluginJacobianTolerance = 1e-6;
// The Hessian is compared with central differences of an exact (to rounding) Jacobian, with
// the same step: rounding error eps |J| / s ~ 1e-10 |J|, where |J| can exceed |H| by the
// inverse of a small mass or length; 1e-5 keeps the same margin for that ratio up to ~100.
constexpr double kPluginHessianTolerance = 1e-5;
// Two evaluations of the same quantity (H[j][k] against H[k][j]; xdot from different entry
// points) are exact to rounding, ~1e-15 relative; 1e-10 allows for a differently ordered
// analytic formula and still catches every real mistake.
constexpr double kPluginConsistencyTolerance = 1e-10;
// Half-width of the box that state and input entries are drawn from.
constexpr double kPluginSampleRange = 1.5;
// Half-width for disturbance entries. Disturbances are small perturbations by design (the
// funnel linearises in w at w = 0), and a wider box can reach poles that are outside every
// robot's physical domain: the pendulum's f_1 ~ 1 / (m + w) at added mass w = -m = -1, where
// central differences (not the plugin) lose accuracy within ~0.01 of the pole.
constexpr double kPluginDisturbanceRange = 0.5;

struct PluginCheckReport {
  std::string robot;                  // Name() of the checked robot
  int points = 0;                     // evaluation points checked (2 per sample: w and w = 0)
  std::vector<std::string> problems;  // structural and evaluation failures, one message each
  double max_jacobian_error = 0.0;    // worst relative errors of each numeric check
  double max_hessian_error = 0.0;
  double max_symmetry_error = 0.0;
  double max_consistency_error = 0.0;
  int outputs = 0;  // task-space outputs checked
  double max_output_jacobian_error = 0.0;
  double max_output_hessian_error = 0.0;
  double worst_ratio = 0.0;  // the worst error over all checks / its tolerance
  std::string worst;         // message of that error, naming the output and the input(s)
  // The message of the worst error of each numeric check (empty while that error is 0).
  std::string worst_jacobian, worst_hessian, worst_symmetry, worst_consistency;
  std::string worst_output_jacobian, worst_output_hessian;
  // The first structure_problems entries of `problems` are structural (dimensions, names,
  // parameters); the rest are evaluation failures at sample points.
  int structure_problems = 0;

  bool jacobian_ok() const { return max_jacobian_error <= kPluginJacobianTolerance; }
  bool hessian_ok() const { return max_hessian_error <= kPluginHessianTolerance; }
  bool symmetry_ok() const { return max_symmetry_error <= kPluginConsistencyTolerance; }
  bool consistency_ok() const { return max_consistency_error <= kPluginConsistencyTolerance; }
  bool output_jacobian_ok() const { return max_output_jacobian_error <= kPluginJacobianTolerance; }
  bool output_hessian_ok() const { return max_output_hessian_error <= kPluginHessianTolerance; }
  bool ok() const {
    return problems.empty() && jacobian_ok() && hessian_ok() && symmetry_ok() && consistency_ok() &&
           output_jacobian_ok() && output_hessian_ok();
  }

  // One human-readable paragraph: verdict, worst errors, problems.
  std::string Summary() const;
};

// Checks `robot` at `samples` seeded random points, each also with w = 0 (see the top of this
// file). The same seed gives the same points, so a failure can be reproduced.
// `range` and `disturbance_range` set the sample box: x, u entries uniform in [-range, range],
// w entries in [-disturbance_range, disturbance_range] (defaults: the test suite's box).
PluginCheckReport CheckPluginDerivatives(const RobotModel& robot, int samples, unsigned seed,
                                         double range = kPluginSampleRange,
                                         double disturbance_range = kPluginDisturbanceRange);
// The same, also checking `outputs` (the robot's task-space outputs; nullptr: none) at the
// same points.
PluginCheckReport CheckPluginDerivatives(const RobotModel& robot, const RobotOutputs* outputs,
                                         int samples, unsigned seed,
                                         double range = kPluginSampleRange,
                                         double disturbance_range = kPluginDisturbanceRange);

// The evaluation and derivative checks above at the given points z = [x; u; w] only (each of
// nx + nu + nw entries; a point of another size is reported as a problem), after the structure
// check. The solver runs it at the knots of an iterate where a solve stalled
// (solver/stall_derivative_check.h).
PluginCheckReport CheckPluginDerivativesAt(const RobotModel& robot,
                                           const std::vector<std::vector<double>>& points);

}  // namespace dirtrel

#endif  // DIRTREL_PLUGIN_CHECK_H_
