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

#include <Eigen/Core>

#include "solver/residuals/weighted_hessian.h"

namespace dirtrel {

class RunningCostHessian final : public WeightedHessian {
 public:
  // The same factors and references as the residual's.
  RunningCostHessian(Eigen::MatrixXd sqrt_Q, Eigen::MatrixXd sqrt_R, Eigen::VectorXd x_ref,
                     Eigen::VectorXd u_ref, bool time_weighted)
      : sqrt_Q_(std::move(sqrt_Q)),
        sqrt_R_(std::move(sqrt_R)),
        x_ref_(std::move(x_ref)),
        u_ref_(std::move(u_ref)),
        time_weighted_(time_weighted) {}

  bool Evaluate(double const* const* p, const double* w, Eigen::MatrixXd* hessian) const override {
    const Eigen::Index nx = x_ref_.size(), nu = u_ref_.size(), n = nx + nu + 1;
    hessian->setZero(n, n);
    if (!time_weighted_) return true;
    const double h = p[2][0];
    if (!(h > 0.0)) return false;  // as the residual: sqrt(2 h)
    const double s = std::sqrt(2.0 * h);
    const Eigen::Map<const Eigen::VectorXd> x(p[0], nx), u(p[1], nu), wx(w, nx), wu(w + nx, nu);
    Eigen::VectorXd mixed(nx + nu);
    mixed << sqrt_Q_.transpose() * wx, sqrt_R_.transpose() * wu;  // A' w
    mixed /= s;
    hessian->block(0, n - 1, nx + nu, 1) = mixed;
    hessian->block(n - 1, 0, 1, nx + nu) = mixed.transpose();
    const double wv = wx.dot(sqrt_Q_ * (x - x_ref_)) + wu.dot(sqrt_R_ * (u - u_ref_));
    (*hessian)(n - 1, n - 1) = -wv / (s * s * s);
    return true;
  }

 private:
  const Eigen::MatrixXd sqrt_Q_, sqrt_R_;
  const Eigen::VectorXd x_ref_, u_ref_;
  const bool time_weighted_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_RUNNING_COST_HESSIAN_H_
