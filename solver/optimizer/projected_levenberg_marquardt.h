// Levenberg-Marquardt on a problem whose variables split into free ones y and dependent ones p
// = p(y), held by equality residuals c(y, p) = 0 that a projection restores exactly: the inner
// solver of DIRTREL, where p are the lifted P_i, S_i and c the Riccati and funnel defects.
//
// It minimises F(y) = 1/2 |r(y, p(y))|^2 over the other residuals r. Each iteration
//   1. evaluates r, c and their Jacobians J = [J_y J_p], C = [C_y C_p] once, and solves the
//      equality-constrained damped Gauss-Newton model
//          minimise 1/2 |r + J dz|^2 + mu/2 dy' D dy   subject to   C dz = 0
//      through its KKT system
//          [ J'J + mu D   C' ] [ dz ]   [ -J'r ]
//          [ C            0  ] [ nu ] = [  0   ]
//      with D = diag(J_y'J_y) clamped to [1e-6, 1e32] on the free columns and 0 on the
//      dependent ones (Marquardt scaling as in Ceres' LM). Because C_p is invertible, dp is the
//      linearised response of p to dy, so dz is the Gauss-Newton step of F(y) itself. The
//      system is solved as a quasi-definite one (C'C added to the leading block, -1e-10 I in
//      the lower one, which is then eliminated: CHOLMOD's Cholesky of J'J + mu D +
//      (1 + 1e10) C'C, kkt_assembly.h), with iterative refinement; then dp is recomputed
//      from dy through C_p dp = -C_y dy (sparse LU), so that the model's predicted decrease is
//      that of the linearised projection to working precision;
//   2. moves to z + dz and calls `project`, which replaces p by p(y + dy) (the exact
//      recursions): the trial point satisfies c = 0 again (a second-order correction, Nocedal
//      & Wright section 15.5);
//   3. accepts the trial point if the actual decrease of F is at least 1e-3 of the decrease the
//      model predicts, and updates mu by Nielsen's rule, as Ceres does;
//   4. with penalised inequalities r_i = sqrt(rho) max(0, a_i - g_i) (PHR), models them
//      piecewise. Where such a row is inactive its Jacobian row is zero, so the Gauss-Newton
//      model cannot see a step that activates it, and at large rho such steps are what LM
//      rejects: the rise of F that the model did not predict comes from the rows newly active.
//      So the residuals report the linear value
//      l_i = sqrt(rho) (a_i - g_i) and its slope everywhere (PenaltyState::inactive_slopes),
//      and r_i = max(0, l_i) is taken here. Each inactive row that the step crosses
//      (l_i + dl_i dz > 0) joins a working set, and the step is solved again with those rows
//      in the model as (l_i + dl_i dz)^2, which stops the step at their bound instead of
//      through it; at most 10 passes. The set is emptied at every accepted point, and kept
//      while mu grows after a rejected step, unless with it the piecewise model predicts no
//      decrease (a row far inside its bound then pulls the shorter step towards it): that
//      step is solved again without a set. The ratio's prediction is the piecewise model,
//      max(0, .) on every inequality row.
// Penalising c instead (plain LM on |r|^2 + rho |c|^2) turns each step's second-order defect
// into a rise of the merit function; at the large rho that tight defects need, the trust region
// collapses and LM crawls (the Maratos effect), one cause of DIRTREL's stalls under Ceres' LM
// (docs/benchmarks.md). This solver removes it for the lifted defects only: the robust constraints,
// which also depend on p, stay penalised, and where they are active at large rho the same
// crawl remains. Penalising c with a fixed weight and damping every column also fails: where
// another penalty outweighs the defect weight, or mu is large, the step's dp is no longer p's
// response to dy and the projection undoes it.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_PROJECTED_LEVENBERG_MARQUARDT_H_
#define DIRTREL_SOLVER_CONSTRAINTS_PROJECTED_LEVENBERG_MARQUARDT_H_

#include <functional>
#include <string>
#include <vector>

#include <ceres/problem.h>

namespace dirtrel {

struct ProjectedLmOptions {
  int max_iterations = 500;
  // Converged when an accepted step changes F by at most function_tolerance * F, or when
  // |dy| <= parameter_tolerance (|y| + parameter_tolerance).
  double function_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
  double initial_mu = 1e-4;  // Ceres' initial trust region radius 1e4
  // The dependent parameter blocks p, which `project` rewrites, and the residual blocks c that
  // define them. The number of residuals in c must equal the size of p.
  std::vector<const double*> projected_blocks;
  std::vector<ceres::ResidualBlockId> projected_residuals;
  // The penalised inequalities' residual blocks (among the free ones), evaluated with
  // PenaltyState::inactive_slopes, i.e. without their max(0, .), which is taken here (step 4
  // above). Empty: every row as Ceres evaluates it, one quadratic model.
  std::vector<ceres::ResidualBlockId> inequality_residuals;
  // Polled once per iteration; true stops the solve (the current iterate is kept).
  std::function<bool()> stop_requested;
};

struct ProjectedLmSummary {
  bool converged = false;
  bool failed = false;          // no evaluation possible at the start, or bad options
  std::string message;
  int successful_steps = 0;
  int unsuccessful_steps = 0;
  int working_set_rows = 0;     // inactive inequality rows taken into the model (step 4)
  double initial_cost = 0.0;    // F after the initial projection
  double final_cost = 0.0;
  int iterations() const { return successful_steps + unsuccessful_steps; }
};

// `project` rewrites the dependent parameter blocks in place from the others; it returns false
// if it cannot (e.g. NaN from the dynamics), which rejects the trial step. It is also applied
// to the starting point. The problem's parameter values hold the best accepted iterate on
// return.
ProjectedLmSummary SolveProjectedLm(ceres::Problem* problem, const std::function<bool()>& project,
                                    const ProjectedLmOptions& options);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_PROJECTED_LEVENBERG_MARQUARDT_H_
