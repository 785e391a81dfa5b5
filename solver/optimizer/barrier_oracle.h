// The barrier parameter of one interior-point iteration, chosen by the quality function of the
// step it gives (Nocedal, Wachter & Waltz, "Adaptive barrier update strategies for nonlinear
// interior methods", SIAM J. Optim. 2009; IPOPT's default "quality-function" oracle).
//
// The Newton step of the barrier problem is affine in mu: with the centring parameter
// sigma = mu / avg(s y),
//     d(sigma) = d_aff + sigma d_cen,
// where d_aff is the step for mu = 0 and d_cen the step that the right-hand side
// avg(s y) / s alone gives (one factorisation, two solves). For each sigma the step is cut by
// the fraction to the boundary (alpha_p on the slacks s, alpha_d on their multipliers y), and
//     q(sigma) = (1 - alpha_d)^2 |grad L|^2 / n + (1 - alpha_p)^2 |(c, g - s)|^2 / m
//              + |(s + alpha_p ds) .* (y + alpha_d dy)|^2 / n_s
// predicts the KKT error after the step: the linearised dual and primal infeasibility left by
// the cut steps, and the complementarity reached. sigma minimises q by a golden-section search,
// on (sigma_min, 1) or (1, sigma_max) after q's slope at 1 says on which side.
//
// A small sigma drives the slacks to their bounds quickly; a sigma near 1 keeps the iterate
// centred where the fraction to the boundary would otherwise cut the step short. The
// monotone rule (mu falls only once the barrier problem is solved) instead lowers mu
// at a rate that depends on the gradient's scale, which shrinks with the time step: a fine
// mesh then reaches a small mu far from the optimum, where every step is cut short.
#ifndef DIRTREL_SOLVER_OPTIMIZER_BARRIER_ORACLE_H_
#define DIRTREL_SOLVER_OPTIMIZER_BARRIER_ORACLE_H_

#include <Eigen/Core>

namespace dirtrel {

// The slacks' and multipliers' parts of the two steps, and the current residuals' squared
// norms with their counts.
struct BarrierOracleInput {
  Eigen::VectorXd s, y;            // current slacks and their multipliers (> 0)
  Eigen::VectorXd ds_aff, dy_aff;  // step for mu = 0
  Eigen::VectorXd ds_cen, dy_cen;  // step for the centring right-hand side avg(s y) / s
  double dual_squared = 0.0;       // |grad L|^2
  double primal_squared = 0.0;     // |c|^2 + |g - s|^2
  int num_variables = 1, num_constraints = 0;
  double tau = 0.99;  // fraction to the boundary
};

// q(sigma) as above.
double BarrierQuality(const BarrierOracleInput& in, double sigma);

// The sigma in [sigma_min, sigma_max] that the search finds (8 golden sections, relative
// tolerance 1e-2 on sigma, as IPOPT's defaults).
double ChooseCentring(const BarrierOracleInput& in, double sigma_min, double sigma_max);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OPTIMIZER_BARRIER_ORACLE_H_
