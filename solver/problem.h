// Problem: what is asked. A plain struct, filled from a problem file (io/problem_file.h), its
// defaults filled (FillDefaults, problem_defaults.h) and checked against the robot
// (ValidateProblem, problem_validation.h) before anything is built from it. The enums' names
// are in problem_names.h.
//
// Indices are 0-based here: knots x_0..x_{N-1}, inputs u_0..u_{N-2} (the paper's x_1..x_N and
// u_1..u_{N-1}), one time step h for every interval, duration T = (N - 1) h.
#ifndef DIRTREL_SOLVER_PROBLEM_H_
#define DIRTREL_SOLVER_PROBLEM_H_

#include <Eigen/Core>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "dirtrel/robot_configuration.h"
#include "solver/output_terms.h"

namespace dirtrel {

enum class Integrator { kEuler, kMidpoint, kRk4 };
enum class Method { kDirtran, kDirtrel };
// How robust constraints (paper eq. 30, 31) sample the funnel: `paper` applies each constraint
// to x_i +- col(E_i^1/2) and u_i +- col((K_i E_i K_i')^1/2); `support` uses the exact support
// function of the ellipsoid (docs/design.md: constraints).
enum class RobustRule { kPaper, kSupport };
// How inequality constraints enter the least-squares problem (docs/design.md: constraints).
enum class InequalityMethod { kPenalty, kBarrier };
// DIRTREL's inner solver: `ceres` is ceres::Solve's LM with the Riccati and funnel defects
// penalised like every other equality; `projected` is SolveProjectedLm, with P and S
// restored by the exact recursions after every step and those defects held exactly; `auto`
// (default) starts with `ceres` and switches to the other solver when the outer loop stalls
// (AugmentedLagrangianOptions::stall_outer_iterations), at most kAutoInnerSolverStages runs.
// The reduced formulation has no defects: there `projected` and `auto` are the projected LM
// without dependent variables, `ceres` is Ceres' LM, and `quasi_newton` is
// SolveStructuredQuasiNewton (optimizer/structured_quasi_newton.h), which needs the reduced
// formulation (with formulation auto it selects reduced). `interior_point` solves the lifted
// NLP with SolveInteriorPoint (optimizer/interior_point.h) instead of the augmented-Lagrangian
// loop; it needs the lifted formulation (with formulation auto it selects lifted).
enum class InnerSolver { kProjected, kCeres, kAuto, kQuasiNewton, kInteriorPoint };
constexpr int kAutoInnerSolverStages = 3;     // ceres, projected, ceres
constexpr int kAutoStallOuterIterations = 3;  // stalled outer iterations before a switch
// DIRTREL's formulation: `lifted` makes P_i and S_i decision variables tied to the trajectory
// by defect constraints; `reduced` keeps DIRTRAN's variables, with P, K and S computed by the
// recursions and their Jacobians composed by tangent and adjoint sweeps (reduced/); `auto`
// (default) picks one per problem (ChooseFormulation, reduced/formulation_choice.h).
enum class Formulation { kAuto, kReduced, kLifted };
// DIRTRAN's NLP solver (DIRTRAN runs, and DIRTREL's warm start): the augmented-Lagrangian
// outer loop around a least-squares inner solver (constraints/augmented_lagrangian.h), or the
// primal-dual interior-point method with the exact Hessian of the Lagrangian
// (optimizer/interior_point.h), which hands over to the augmented-Lagrangian loop when it does
// not converge. kAuto (default): the interior point for DIRTRAN runs, the augmented-Lagrangian
// loop for DIRTREL's warm start (ResolveNlpSolver).
enum class NlpSolver { kAuto, kAugmentedLagrangian, kInteriorPoint };

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Duration T = (N - 1) h with min_duration <= T <= max_duration; equal bounds fix it.
struct TimeSpec {
  double min_duration = 1.0;  // s
  double max_duration = 1.0;  // s
  bool fixed() const { return min_duration == max_duration; }
};

// sum_i c_i [(x_i - x_ref)' Q (x_i - x_ref) + (u_i - u_ref)' R (u_i - u_ref)], i = 0..N-2,
// with c_i = h when time_weighted, else 1.
struct RunningCost {
  bool enabled = false;
  Eigen::MatrixXd Q, R;
  Eigen::VectorXd x_ref, u_ref;  // empty: the goal, zeros(nu) (FillDefaults)
  bool time_weighted = true;
};

// (x_{N-1} - x_ref)' Q (x_{N-1} - x_ref).
struct TerminalCost {
  bool enabled = false;
  Eigen::MatrixXd Q;
  Eigen::VectorXd x_ref;  // empty: the goal (FillDefaults)
};

// Componentwise lower <= v <= upper; +-infinity where unbounded. A side that the problem file
// leaves out is empty until FillDefaults (problem_defaults.h) fills it with +-infinity.
struct Bounds {
  Eigen::VectorXd lower, upper;
  bool any() const {
    for (int i = 0; i < lower.size(); ++i) {
      if (lower[i] > -kInfinity || upper[i] < kInfinity) return true;
    }
    return false;
  }
};

// The circular (cylindrical) obstacle (x[ix] - cx)^2 + (x[iy] - cy)^2 >= r^2 at knots
// first_knot..last_knot (inclusive). Written g = |p - c|^2 - r^2 >= 0.
//
// The range is kept as the problem file writes it, 0..N-1 or -N..-1 counting from the end
// (-1 = N - 1), until N is final (after command-line overrides); FillDefaults
// (problem_defaults.h) then resolves it to 0-based indices with ResolveKnotIndex.
struct CircleObstacle {
  int ix = 0, iy = 1;
  double cx = 0, cy = 0, radius = 0;
  int first_knot = 0, last_knot = -1;  // default: every knot
};

// A knot index as written (0..N-1, or -N..-1 counting from the end) -> its 0-based index for
// N = `knots`; -1 when it is neither (out of range).
inline int ResolveKnotIndex(int written, int knots) {
  const int resolved = written < 0 ? knots + written : written;
  return resolved >= 0 && resolved < knots ? resolved : -1;
}

// TVLQR weights (paper eq. 13).
struct LqrWeights {
  Eigen::MatrixXd Q, R, QN;
};

// The disturbance set W = {w : w' D^-1 w <= 1}, the initial deviation set E_1, and the weights
// of the robust cost l_W (Algorithm 1).
struct RobustSpec {
  bool defined = false;  // D given
  Eigen::MatrixXd D;
  Eigen::MatrixXd E1;            // empty: zeros(nx, nx), no initial deviation (FillDefaults)
  Eigen::MatrixXd Ql, Rl, QNl;   // empty: lqr.Q, lqr.R, lqr.QN (FillDefaults)
  RobustRule rule = RobustRule::kPaper;
  double weight = 1.0;  // multiplies l_W in the DIRTREL objective
};

struct InitialGuess {
  // linear: positions interpolated from x0 to goal over `duration`, rates consistent with them
  // (robot's NumConfigurations), inputs 0.
  double duration = 0.0;  // s; 0: the middle of the time bounds
};

// The augmented-Lagrangian outer loop's settings that a problem file sets (solver section).
// The outer loop's options (AugmentedLagrangianOptions, constraints/augmented_lagrangian.h)
// extend them, so that these defaults are the only ones.
struct OuterLoopSettings {
  double tolerance = 1e-6;         // max constraint violation at convergence
  int max_outer_iterations = 40;   // augmented-Lagrangian iterations
  int max_inner_iterations = 500;  // Levenberg-Marquardt iterations per inner solve
  int threads = 2;
  double initial_rho = 10.0;
  double rho_growth = 10.0;
  double max_rho = 1e9;
  // Penalty growth when the violation did not fall enough: every block (global), or only the
  // blocks whose violation is above the threshold (per_block).
  bool per_block_penalty = false;
  InequalityMethod inequality_method = InequalityMethod::kPenalty;
  double barrier_mu = 1e-2;  // initial barrier weight (barrier method)
};

// The problem file's solver section: the outer loop's settings and those of the transcription
// and of DIRTREL.
struct SolverSettings : OuterLoopSettings {
  // DIRTREL starts feasible (from DIRTRAN, with P and S by the exact recursions); a larger
  // penalty keeps the robust cost from pulling the lifted defects open at the start.
  double dirtrel_initial_rho = 100.0;
  // The barrier is active where g < delta; delta = barrier_delta x the constraint's natural
  // scale (a quarter of a bound's range, 1 for a one-sided bound, r^2 for an obstacle).
  double barrier_delta = 1.0;
  // DIRTREL's lifted blocks (Riccati, funnel, funnel cost, robust inputs): hand-derived
  // Jacobians of the matrix algebra on top of the Jet-derived linearisation (fast), or
  // DynamicAutoDiffCostFunction through the whole block (the reference).
  bool analytic_lifted_jacobians = true;
  InnerSolver dirtrel_inner_solver = InnerSolver::kAuto;  // of the lifted formulation
  Formulation formulation = Formulation::kAuto;
  NlpSolver nlp_solver = NlpSolver::kAuto;
};

// How dirtrel_simulate judges a closed-loop run of this problem's plan (the `simulation`
// section): the final state within goal_tolerance[j] of goal[j] for every state j (.inf: not
// judged), angle_states compared modulo 2 pi. Not defined, or goal_tolerance left out: the
// default tolerance in every state (kDefaultGoalTolerance, solver/simulation/
// success_criterion.h; docs/problem_files.md, "Closed-loop verdict").
struct SimulationSpec {
  bool defined = false;
  Eigen::VectorXd goal_tolerance;  // nx, state units; empty: the default
  std::vector<int> angle_states;
};

struct Problem {
  std::string source;  // the file it came from, for messages
  std::string robot;
  // The model file and options of `robot: {plugin: ..., file: ..., key: value}`; empty for
  // `robot: <name>` (dirtrel/robot_configuration.h).
  RobotConfiguration robot_configuration;
  // Robot parameters, applied in this order (a value overrides the plugin's default).
  std::vector<std::pair<std::string, double>> parameters;
  Integrator integrator = Integrator::kMidpoint;
  Method method = Method::kDirtran;
  int knots = 51;  // N
  TimeSpec time;

  Eigen::VectorXd x0, goal;
  bool initial_state_constraint = true;   // x_0 = x0
  bool terminal_state_constraint = true;  // x_{N-1} = goal

  double minimum_time_weight = 0.0;  // adds weight * T
  RunningCost running;
  TerminalCost terminal;

  Bounds input_bounds, state_bounds;
  std::vector<CircleObstacle> obstacles;
  OutputTerms outputs;  // costs and constraints on task-space outputs (output_terms.h)

  LqrWeights lqr;
  RobustSpec robust;
  InitialGuess initial_guess;
  SolverSettings solver;
  SimulationSpec simulation;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_PROBLEM_H_
