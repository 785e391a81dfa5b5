// Powell's damped BFGS update of a symmetric curvature model B (Nocedal & Wright, Procedure
// 18.2). For a step s and the change t of the gradient along it,
//
//   theta = 1                                  if s't >= 0.2 s'Bs
//         = 0.8 s'Bs / (s'Bs - s't)            otherwise
//   q     = theta t + (1 - theta) B s          (so that s'q >= 0.2 s'Bs > 0)
//   B    <- B - (Bs)(Bs)' / s'Bs + q q' / s'q
//
// The damping keeps B positive definite when it was, also for a pair that violates the
// curvature condition s't > 0 (a gradient that falls along the step, e.g. where a penalised
// inequality switches off). B may start positive semidefinite (a Gauss-Newton J'J of
// fewer rows than columns): where s'Bs is not positive the update adds q = t only if s't > 0,
// so B stays positive semidefinite; a pair with neither is skipped.
#ifndef DIRTREL_SOLVER_OPTIMIZER_DAMPED_BFGS_H_
#define DIRTREL_SOLVER_OPTIMIZER_DAMPED_BFGS_H_

#include <Eigen/Core>

namespace dirtrel {

enum class BfgsUpdate { kUpdated, kDamped, kSkipped };

// Updates B (n x n, symmetric) in place with the pair (s, t).
BfgsUpdate DampedBfgsUpdate(const Eigen::VectorXd& s, const Eigen::VectorXd& t, Eigen::MatrixXd* B);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OPTIMIZER_DAMPED_BFGS_H_
