// The running cost's second derivative (running_cost_residual.h), by hand:
//
//   r = s(h) v,   v = [Q^1/2 (x - x_ref); R^1/2 (u - u_ref)] = A (z - z_ref),   z = (x, u),
//   s = sqrt(2 h) (time-weighted) or sqrt(2),
//
// so with weights w, since v is linear in z,
//
//   H_zz = 0,   H_zh = s'(h) A' w,   H_hh = s''(h) w' v,   s' = 1 / s,   s'' = -1 / s^3
//
// (all zero when the cost is not time-weighted). Coordinates: x (nx), u (nu), h (1).
#ifndef DIRTREL_SOLVER_RESIDUALS_RUNNING_COST_HESSIAN_H_
#define DIRTREL_SOLVER_RESIDUALS_RUNNING_COST_HESSIAN_H_

#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "solver/residuals/running_cost_residual.h"
#include "solver/residuals/weighted_hessian.h"

namespace dirtrel {

class RunningCostHessian final : public WeightedHessian {
 public:
  // The second derivative of `residual`'s components.
  explicit RunningCostHessian(RunningCostResidual residual) : r_(std::move(residual)) {}

  bool Evaluate(double const* const* p, const double* w, Eigen::MatrixXd* hessian) const override {
    const Eigen::Index nx = r_.x_ref().size(), nu = r_.u_ref().size(), n = nx + nu + 1;
    hessian->setZero(n, n);
    if (!r_.time_weighted()) return true;
    const double h = p[2][0];
    if (!(h > 0.0)) return false;  // as the residual: sqrt(2 h)
    const double s = std::sqrt(2.0 * h);
    const Eigen::Map<const Eigen::VectorXd> x(p[0], nx), u(p[1], nu), wx(w, nx), wu(w + nx, nu);
    Eigen::VectorXd mixed(nx + nu);
    mixed << r_.sqrt_Q().transpose() * wx, r_.sqrt_R().transpose() * wu;  // A' w
    mixed /= s;
    hessian->block(0, n - 1, nx + nu, 1) = mixed;
    hessian->block(n - 1, 0, 1, nx + nu) = mixed.transpose();
    const double wv =
        wx.dot(r_.sqrt_Q() * (x - r_.x_ref())) + wu.dot(r_.sqrt_R() * (u - r_.u_ref()));
    (*hessian)(n - 1, n - 1) = -wv / (s * s * s);
    return true;
  }

 private:
  const RunningCostResidual r_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_RUNNING_COST_HESSIAN_H_
