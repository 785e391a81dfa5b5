// Solution: what came back. A plain struct; io/solution_json.h writes and reads it.
//
// Shapes (row-major, 0-based knots): x N x nx, u (N-1) x nu, K[i] nu x nx (i < N-1),
// P[i] nx x nx (i < N), E[i] nx x nx (i < N, when the problem defines D).
#ifndef DIRTREL_SOLVER_SOLUTION_H_
#define DIRTREL_SOLVER_SOLUTION_H_

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace dirtrel {

// One line of the outer (augmented-Lagrangian) loop.
struct OuterIterationRecord {
  int iteration = 0;
  std::string phase;          // "feasibility", "optimality" or "barrier"
  double cost = 0.0;          // objective (costs only, no penalty terms)
  double max_violation = 0.0; // max constraint violation (scaled form, docs/design.md: constraints)
  double rho = 0.0;
  int inner_iterations = 0;
  double step_norm = 0.0;     // inf-norm of the change of the decision variables
  double seconds = 0.0;       // since the solve started
  std::string worst;          // label of the most violated constraint block
  // Residual evaluations inside this iteration's inner solve that failed (a block returned
  // false or a non-finite value; constraints/evaluation_failures.h), and the last one
  // ("dynamics defect, interval 12 at [x_12]"), empty when there were none.
  long long failed_evaluations = 0;
  std::string last_failed_evaluation;
  // First-order optimality at the end of the iteration: the scaled stationarity of
  // constraints/kkt_residual.h; NaN where it is not measured (the lifted projected solver).
  double stationarity = std::numeric_limits<double>::quiet_NaN();
};

// The robot plugin's derivatives checked at the iterate where a solve stalled
// (solver/stall_derivative_check.h): the knots checked, whether the plugin's Jacobian and Hessian
// agree there with central differences of its Dynamics, and the worst disagreement.
struct DerivativeCheckRecord {
  bool ran = false;          // false: the solve converged, or stopped on a signal
  std::vector<int> knots;    // the knots checked, z = [x_k; u_k; w = 0]
  bool agree = true;         // every check passed at every knot
  int worst_knot = -1;       // the knot of the worst error (-1 while every error is 0)
  std::string worst;         // the plugin check's message for it, naming output and input
  double worst_ratio = 0.0;  // that error over its tolerance (> 1: they disagree)
};

struct Solution {
  std::string robot, method, integrator;
  int N = 0, nx = 0, nu = 0, nw = 0;
  double h = 0.0;
  std::vector<double> t;      // N times, t_i = i h
  Eigen::MatrixXd x;          // N x nx
  Eigen::MatrixXd u;          // (N-1) x nu
  std::vector<Eigen::MatrixXd> K;  // N-1, nu x nx
  std::vector<Eigen::MatrixXd> P;  // N, nx x nx
  std::vector<Eigen::MatrixXd> E;  // N, nx x nx (empty when D is not given)

  // Objective of the method that solved it: nominal (+ robust for DIRTREL).
  double cost_total = 0.0;
  double cost_nominal = 0.0;
  // l_W (Algorithm 1). NaN (written as null) when D is not given. For DIRTREL, `robust` is the
  // value of the lifted funnel S; `robust_algorithm1` recomputes it from the nominal
  // trajectory by a separate straight implementation of Algorithm 1.
  double cost_robust = std::numeric_limits<double>::quiet_NaN();
  double cost_robust_algorithm1 = std::numeric_limits<double>::quiet_NaN();

  double max_defect = 0.0;    // max_i ||x_{i+1} - f_h(x_i, u_i, 0)||_inf, state units
  double max_violation = 0.0; // max violation of every constraint, as the solver measures it
  // The KKT residual at the result (constraints/kkt_residual.h): scaled stationarity and
  // complementarity; NaN where not measured.
  double kkt_stationarity = std::numeric_limits<double>::quiet_NaN();
  double kkt_complementarity = std::numeric_limits<double>::quiet_NaN();
  bool converged = false;
  std::string status;         // "converged", "max_iterations", "stalled" (auto: an earlier
                              // run that stalled ended best), "infeasible", "interrupted",
                              // "failed: ..."
  int outer_iterations = 0;
  int inner_iterations = 0;
  double solve_seconds = 0.0;  // the whole solve, including a DIRTREL's DIRTRAN warm start
  // DIRTREL only: the DIRTRAN warm start run first (when no initial guess was given), and the
  // DIRTREL part alone. outer_iterations / inner_iterations count the DIRTREL part.
  int warm_start_outer_iterations = 0;
  int warm_start_inner_iterations = 0;
  double warm_start_seconds = 0.0;
  bool warm_start_converged = false;
  double dirtrel_seconds = 0.0;

  std::vector<std::pair<std::string, double>> parameters;  // robot parameters used
  std::vector<std::string> state_names, input_names, disturbance_names;
  Eigen::MatrixXd D, E1, Q, R, QN, Ql, Rl, QNl;
  std::string robust_rule;    // "paper" or "support" (DIRTREL)
  std::string inner_solver;   // "ceres", "projected" or "auto" (DIRTREL; empty for DIRTRAN)
  // DIRTREL: the inner solver of each augmented-Lagrangian run, in order (one entry unless
  // inner_solver is "auto" and a run stalled).
  std::vector<std::string> inner_solver_stages;
  // DIRTREL: the formulation that ran, "reduced" or "lifted" (empty for DIRTRAN), and the
  // one asked for ("auto", "reduced" or "lifted").
  std::string formulation, formulation_requested;
  // DIRTRAN's NLP solver (DIRTRAN runs and DIRTREL's warm start): "augmented_lagrangian" or
  // "interior_point".
  std::string nlp_solver;
  // The NLP solver of each DIRTRAN run, in order: ["interior_point", "augmented_lagrangian"]
  // when the interior point did not converge and the augmented-Lagrangian loop went on from
  // its best iterate; empty when DIRTREL started from an initial guess.
  std::vector<std::string> nlp_solver_stages;
  std::vector<OuterIterationRecord> history;
  // Status "infeasible": each constraint block not met at x, u, h and its violation, largest
  // first (README, "Exit codes").
  std::vector<std::pair<std::string, double>> unmet_constraints;
  // Failed residual evaluations over the whole solve and the last one (as in the records).
  long long failed_evaluations = 0;
  std::string last_failed_evaluation;
  // Status max_iterations, stalled, infeasible or failed in the outer loop: the plugin's
  // derivatives at the result.
  DerivativeCheckRecord derivative_check;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SOLUTION_H_
