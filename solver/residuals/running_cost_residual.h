// Quadratic running cost of one interval:
//
//   g_i = c [(x_i - x_ref)' Q (x_i - x_ref) + (u_i - u_ref)' R (u_i - u_ref)],
//   c = h (time_weighted) or 1,
//   r_i = sqrt(2 c) [Q^1/2 (x_i - x_ref); R^1/2 (u_i - u_ref)]      so  1/2 |r_i|^2 = g_i.
//
// Parameter blocks: x_i (nx), u_i (nu), h (1). (Ceres minimises 1/2 sum |r|^2; every cost
// residual in dirtrel carries the sqrt(2) so that this sum is exactly the objective.)
#ifndef DIRTREL_SOLVER_RESIDUALS_RUNNING_COST_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_RUNNING_COST_RESIDUAL_H_

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "dirtrel/constant.h"

namespace dirtrel {

class RunningCostResidual {
 public:
  // sqrt_Q = Q^1/2 (nx x nx), sqrt_R = R^1/2 (nu x nu).
  RunningCostResidual(Eigen::MatrixXd sqrt_Q, Eigen::MatrixXd sqrt_R, Eigen::VectorXd x_ref,
                      Eigen::VectorXd u_ref, bool time_weighted)
      : sqrt_Q_(std::move(sqrt_Q)),
        sqrt_R_(std::move(sqrt_R)),
        x_ref_(std::move(x_ref)),
        u_ref_(std::move(u_ref)),
        time_weighted_(time_weighted) {}

  std::vector<int> ParameterBlockSizes() const {
    return {int(x_ref_.size()), int(u_ref_.size()), 1};
  }
  int NumResiduals() const { return int(x_ref_.size() + u_ref_.size()); }

  const Eigen::MatrixXd& sqrt_Q() const { return sqrt_Q_; }
  const Eigen::MatrixXd& sqrt_R() const { return sqrt_R_; }
  const Eigen::VectorXd& x_ref() const { return x_ref_; }
  const Eigen::VectorXd& u_ref() const { return u_ref_; }
  bool time_weighted() const { return time_weighted_; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    using sdk::Constant;
    const int nx = int(x_ref_.size()), nu = int(u_ref_.size());
    if (time_weighted_ && !(sdk::ValueOf(p[2][0]) > 0.0)) return false;  // sqrt(2 h)
    const T scale = time_weighted_ ? sqrt(Constant<T>(2.0) * p[2][0]) : Constant<T>(std::sqrt(2.0));
    for (int i = 0; i < nx; ++i) {
      T s = Constant<T>(0.0);
      for (int j = 0; j < nx; ++j) s += Constant<T>(sqrt_Q_(i, j)) * (p[0][j] - Constant<T>(x_ref_[j]));
      residual[i] = scale * s;
    }
    for (int i = 0; i < nu; ++i) {
      T s = Constant<T>(0.0);
      for (int j = 0; j < nu; ++j) s += Constant<T>(sqrt_R_(i, j)) * (p[1][j] - Constant<T>(u_ref_[j]));
      residual[nx + i] = scale * s;
    }
    return true;
  }

 private:
  const Eigen::MatrixXd sqrt_Q_, sqrt_R_;
  const Eigen::VectorXd x_ref_, u_ref_;
  const bool time_weighted_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_RUNNING_COST_RESIDUAL_H_
