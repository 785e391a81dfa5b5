// Robust cost of interval i (docs/design.md: funnel): l_W as a sum of squares,
//
//   Tr((Q^l + K_i' R^l K_i) E_i) = |Q^l^1/2 S_i|_F^2 + |R^l^1/2 K_i S_i|_F^2,
//   r_i = sqrt(2 w) [Q^l^1/2 S_i ; R^l^1/2 K_i S_i]        ((nx + nu) c residuals)
//
// so 1/2 |r_i|^2 = w Tr((Q^l + K_i'R^l K_i) E_i), w the robust weight. K_i from P_{i+1}
// (closed_loop.h; the LQR weight R, not R^l). Parameter blocks: x_i, u_i, h, P_{i+1}, S_i.
#ifndef DIRTREL_SOLVER_RESIDUALS_FUNNEL_COST_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_FUNNEL_COST_RESIDUAL_H_

#include <cmath>
#include <memory>
#include <vector>

#include <ceres/cost_function.h>

#include "solver/residuals/closed_loop.h"

namespace dirtrel {

class FunnelCostResidual {
 public:
  FunnelCostResidual(std::shared_ptr<const LinearizationCache> cache, int knot,
                     Eigen::MatrixXd R, Eigen::MatrixXd sqrt_Ql, Eigen::MatrixXd sqrt_Rl,
                     int columns, double weight)
      : cache_(std::move(cache)),
        knot_(knot),
        R_(std::move(R)),
        sqrt_Ql_(std::move(sqrt_Ql)),
        sqrt_Rl_(std::move(sqrt_Rl)),
        columns_(columns),
        scale_(std::sqrt(2.0 * weight)) {}

  std::vector<int> ParameterBlockSizes() const {
    const int nx = cache_->nx();
    return {nx, cache_->nu(), 1, PackedSize(nx), nx * columns_};
  }
  int NumResiduals() const { return (cache_->nx() + cache_->nu()) * columns_; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    ClosedLoop<T> cl;
    if (!EvaluateClosedLoop<T>(*cache_, knot_, R_, p, &cl)) return false;
    const int nx = cache_->nx(), nu = cache_->nu();
    const DynMatrix<T> S = BlockMatrix(p[4], nx, columns_);
    const T s = sdk::Constant<T>(scale_);
    const DynMatrix<T> top = sqrt_Ql_.template cast<T>() * S;
    const DynMatrix<T> bottom = sqrt_Rl_.template cast<T>() * (cl.K * S);
    for (int row = 0; row < nx; ++row) {
      for (int c = 0; c < columns_; ++c) residual[row * columns_ + c] = s * top(row, c);
    }
    for (int row = 0; row < nu; ++row) {
      for (int c = 0; c < columns_; ++c) {
        residual[(nx + row) * columns_ + c] = s * bottom(row, c);
      }
    }
    return true;
  }

 protected:  // shared with FunnelCostCostFunction below, which derives from this functor
  const std::shared_ptr<const LinearizationCache> cache_;
  const int knot_;
  const Eigen::MatrixXd R_, sqrt_Ql_, sqrt_Rl_;
  const int columns_;
  const double scale_;
};

// The same block with analytic Jacobians (closed_loop_derivatives.h), for speed:
//   d r / d S_i = s [Q^l^1/2 (x) I_c ; (R^l^1/2 K) (x) I_c]
//   y or P direction:  d r = s [0 ; R^l^1/2 dK S]
// Agrees with the autodiffed functor above to rounding (tests/funnel_cost_residual_test.cc).
class FunnelCostCostFunction final : public ceres::CostFunction, private FunnelCostResidual {
 public:
  FunnelCostCostFunction(std::shared_ptr<const LinearizationCache> cache, int knot,
                         Eigen::MatrixXd R, Eigen::MatrixXd sqrt_Ql, Eigen::MatrixXd sqrt_Rl,
                         int columns, double weight);
  bool Evaluate(double const* const* p, double* residual, double** jacobians) const override;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_FUNNEL_COST_RESIDUAL_H_
