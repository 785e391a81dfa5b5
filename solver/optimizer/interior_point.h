// A primal-dual interior-point method for the nonlinear program a PenalizedProblem stands for
// (nlp_blocks.h):
//
//     min_z f(z)   subject to   c(z) = 0,   g(z) - s = 0,   s >= 0,
//
// with slacks s for the inequalities and the barrier -mu sum log s (Wachter & Biegler, "On the
// implementation of an interior-point filter line-search algorithm", Math. Prog. 2006; Nocedal
// & Wright, ch. 19). Multipliers: lambda for c (Lagrangian f + lambda' c) and y >= 0 for g, so
// that a KKT point has grad f + J_c' lambda - J_g' y = 0 and s_i y_i = 0.
//
// Each iteration takes the Newton step on the barrier problem's KKT conditions. With
// Sigma = diag(y / s), eliminating ds and dy leaves
//     [ W + J_g' Sigma J_g + delta_w I   J_c'     ] [ dz      ]   [ -grad L - J_g' b ]
//     [ J_c                              -Delta_c ] [ dlambda ] = [ -c               ]
// with grad L = grad f + J_c' lambda,
// b = Sigma (g - s) - mu / s and the primal-dual regularisation Delta_c =
// diag(delta_c (1 + |grad c_i|^2)), relative to each row's scale (it moves the step, not the
// solution: at dz = 0, dlambda = 0 the constraints hold exactly). Eliminating
// dlambda = Delta_c^-1 (J_c dz + c) leaves one sparse symmetric matrix,
//     W + J_g' Sigma J_g + J_c' Delta_c^-1 J_c + delta_w I,
// which is positive definite exactly when the KKT matrix has the inertia of a descent step
// (n positive, m negative eigenvalues): a failed Cholesky raises delta_w (inertia correction).
// W is the Hessian of the Lagrangian, block by block: each cost term's exact Hessian
// J'J + sum r_i grad^2 r_i, plus lambda_b' c_b's and -y_b' g_b's second derivatives, all from
// central differences of the blocks' exact Jacobians (NlpBlocks::BlockHessian).
// Then ds = J_g dz + g - s and dy = mu / s - y - Sigma ds; the step is cut to keep s and y
// inside by the fraction tau = max(0.99, 1 - mu), and backtracked by a filter line search on
// the infeasibility theta = |c|_1 + |g - s|_1 and the barrier objective phi = f - mu sum log s
// (Wachter & Biegler, section 2.3), with one second-order correction of a rejected full step.
// When no point along the step is acceptable, a restoration phase reduces theta alone
// (Levenberg-Marquardt on the penalised constraints) and the iteration goes on from there; a
// restoration that ends above the tolerance and no more than 10% below where it started, or
// where the previous one ended, stops the method (status stalled: locally infeasible).
// The barrier parameter starts monotone: mu falls (to min(0.2 mu, mu^1.5)) each time the
// barrier problem's KKT error is below 10 mu. That rule lowers mu at a rate set by the
// gradient's scale, which shrinks with the time step, so on a fine mesh mu can reach a small
// value far from the optimum; the fraction to the boundary then cuts every step short. After
// a run of such short steps mu becomes adaptive (Nocedal, Wachter & Waltz 2009, as IPOPT's
// mu_strategy=adaptive): while every iterate is acceptable to a filter of the earlier ones'
// (f, theta) pairs (free mode), each iteration's mu is chosen by the quality function of the
// step it gives (barrier_oracle.h); an iterate that is not acceptable starts a monotone phase
// at mu = 0.8 avg(s y), until an iterate is acceptable again.
//
// Converged: the constraint violation max(|c|_inf, max(0, -g)) at or below `tolerance` and the
// scaled KKT error (stationarity |grad L|_inf / s_d with IPOPT's s_d, and complementarity
// |s y|_inf) at or below `optimality_tolerance`. The multipliers are written into the problem's
// constraint blocks at the end (ConstraintBlock::lambda), and result.kkt is measured with them.
#ifndef DIRTREL_SOLVER_OPTIMIZER_INTERIOR_POINT_H_
#define DIRTREL_SOLVER_OPTIMIZER_INTERIOR_POINT_H_

#include "solver/constraints/augmented_lagrangian.h"
#include "solver/constraints/penalized_problem.h"

namespace dirtrel {

struct InteriorPointOptions {
  double tolerance = 1e-6;             // constraint violation
  double optimality_tolerance = 1e-6;  // scaled stationarity and complementarity
  int max_iterations = 500;
  double mu_initial = 0.1;
  // The barrier parameter: monotone until the fraction to the boundary has cut the step below
  // short_step (of the Newton step) in short_steps_before_adaptive iterations in a row, the
  // sign of a mu too small for the iterate; adaptive from then on (barrier_oracle.h, with its
  // monotone fallback). adaptive_barrier false: monotone throughout.
  bool adaptive_barrier = true;
  int short_steps_before_adaptive = 5;
  double short_step = 0.3;
  // The adaptive barrier's largest centring parameter mu / avg(s y) (IPOPT's default is 100;
  // a smaller bound keeps mu within reach of the iterate's complementarity).
  double sigma_max = 20.0;
  // The equality rows' quasi-definite regularisation, relative: row i gets
  // delta_c (1 + |grad c_i|^2).
  double delta_c = 1e-9;
  // Line search: backtracking steps (halving) before the iteration counts as a failed search.
  int max_backtracks = 40;
  // When a line search finds no acceptable point: at most this many restoration phases, each
  // this many Levenberg-Marquardt iterations on the constraint violation alone.
  int max_restorations = 3;
  int restoration_iterations = 100;
  // Without convergence: leave the best iterate (lowest violation, then objective) in the
  // parameter blocks, or the last one (for a solver that goes on from there; an interrupted
  // solve always leaves the best).
  bool leave_best_iterate = true;
};

// On the problem's current parameter values (the start), in place. The best iterate (lowest
// violation, then objective) is left in the parameter blocks if the solve does not converge
// (unless options.leave_best_iterate is false: then the last one).
// result.outer_iterations counts interior-point iterations, result.inner_iterations the
// factorisations (inertia corrections included); each iteration is reported through
// `on_iteration` with phase "interior_point" and rho = mu.
AugmentedLagrangianResult SolveInteriorPoint(PenalizedProblem* problem,
                                             const InteriorPointOptions& options,
                                             const OuterIterationCallback& on_iteration);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OPTIMIZER_INTERIOR_POINT_H_
