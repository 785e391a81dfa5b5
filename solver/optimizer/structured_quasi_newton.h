// A trust-region (Levenberg-Marquardt) solver for F(y) = 1/2 |r_s(y)|^2 + 1/2 |r_d(y)|^2, where
// r_s are sparse Ceres residual blocks and r_d a DenseResidualPart: the reduced formulation's
// quasi-Newton step (docs/design.md: reduced).
//
// The model of F at y is
//   m(p) = F + g'p + 1/2 p'(J_s'J_s + B)p,     g = J_s'r_s + J_d'r_d,
// exact Gauss-Newton on the sparse part and a curvature model B of the dense part. B starts
// as J_d'J_d at the first iterate (the Gauss-Newton matrix, formed once per solve) and is
// updated after every accepted step by damped BFGS (damped_bfgs.h) with the pair
//   s = p,  t = J_d'r_d (y + p) - J_d'r_d (y),
// so that later iterations need only J_d'r_d (one adjoint sweep), not J_d. Each iteration
// solves (J_s'J_s + B + mu D) p = -g by a dense Cholesky factorisation, D = diag(J_s'J_s + B)
// clamped to [1e-6, 1e32] (Marquardt scaling), accepts y + p if the actual decrease of F is
// at least 1e-3 of m's, and updates mu by Nielsen's rule, as Ceres' LM does.
#ifndef DIRTREL_SOLVER_OPTIMIZER_STRUCTURED_QUASI_NEWTON_H_
#define DIRTREL_SOLVER_OPTIMIZER_STRUCTURED_QUASI_NEWTON_H_

#include <ceres/problem.h>

#include <functional>
#include <string>
#include <vector>

#include "solver/optimizer/dense_residual_part.h"

namespace dirtrel {

struct StructuredQuasiNewtonOptions {
  int max_iterations = 500;
  // Converged when an accepted step changes F by at most function_tolerance * F, when
  // |p| <= parameter_tolerance (|y| + parameter_tolerance), or when max |g| <=
  // gradient_tolerance.
  double function_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
  double gradient_tolerance = 1e-12;
  double initial_mu = 1e-4;  // Ceres' initial trust region radius 1e4
  // y: the parameter blocks, in the dense part's column order. Blocks that the problem holds
  // constant keep their values (their columns are left out of the step).
  std::vector<double*> parameter_blocks;
  // The sparse part's residual blocks (every other block of the problem is ignored).
  std::vector<ceres::ResidualBlockId> sparse_residuals;
  // Polled once per iteration; true stops the solve (the current iterate is kept).
  std::function<bool()> stop_requested;
};

struct StructuredQuasiNewtonSummary {
  bool converged = false;
  bool failed = false;  // no evaluation possible at the start
  std::string message;
  int successful_steps = 0;
  int unsuccessful_steps = 0;
  int damped_updates = 0;   // BFGS pairs that needed Powell's damping
  int skipped_updates = 0;  // pairs that could not update B
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations() const { return successful_steps + unsuccessful_steps; }
};

// The problem's parameter values hold the best accepted iterate on return.
StructuredQuasiNewtonSummary SolveStructuredQuasiNewton(
    ceres::Problem* problem, DenseResidualPart* dense, const StructuredQuasiNewtonOptions& options);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OPTIMIZER_STRUCTURED_QUASI_NEWTON_H_
