// Robust circular obstacle at knot i (paper eq. 30 for a nonlinear state constraint), with
// g(x) = (x[ix] - cx)^2 + (x[iy] - cy)^2 - r^2 >= 0 (circle_obstacle_residual.h):
//
//   paper:    g(x_i + sigma col_k(V)) >= 0   for k = 1..nx, sigma = +-1,  V = sqrtm_eps(S_i S_i')
//   support:  g(x_i) - snorm(S_i' grad g(x_i)) >= 0     (the first-order support function;
//             grad g = 2 (x[ix] - cx, x[iy] - cy) in the two coordinates, 0 elsewhere)
//
// Parameter blocks: x_i (nx), S_i (nx c, row-major).
#ifndef DIRTREL_SOLVER_RESIDUALS_ROBUST_OBSTACLE_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_ROBUST_OBSTACLE_RESIDUAL_H_

#include <vector>

#include <ceres/cost_function.h>

#include "solver/problem.h"
#include "solver/residuals/closed_loop.h"
#include "solver/residuals/funnel_spread.h"

namespace dirtrel {

class RobustObstacleResidual {
 public:
  RobustObstacleResidual(const CircleObstacle& obstacle, RobustRule rule, int nx, int columns,
                         double eps = kFunnelSpreadEpsilon)
      : o_(obstacle), rule_(rule), nx_(nx), columns_(columns), eps_(eps) {}

  std::vector<int> ParameterBlockSizes() const { return {nx_, nx_ * columns_}; }
  int NumResiduals() const { return rule_ == RobustRule::kPaper ? 2 * nx_ : 1; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    using sdk::Constant;
    const DynMatrix<T> S = BlockMatrix(p[1], nx_, columns_);
    const T* x = p[0];
    const T r2 = Constant<T>(o_.radius * o_.radius);
    if (rule_ == RobustRule::kPaper) {
      const DynMatrix<T> V = PaperSampleDirections<T>(S, eps_);
      int k = 0;
      for (int col = 0; col < nx_; ++col) {
        for (double sigma : {1.0, -1.0}) {
          const T dx = x[o_.ix] + Constant<T>(sigma) * V(o_.ix, col) - Constant<T>(o_.cx);
          const T dy = x[o_.iy] + Constant<T>(sigma) * V(o_.iy, col) - Constant<T>(o_.cy);
          residual[k++] = dx * dx + dy * dy - r2;
        }
      }
      return true;
    }
    const T dx = x[o_.ix] - Constant<T>(o_.cx);
    const T dy = x[o_.iy] - Constant<T>(o_.cy);
    // S' grad g: a c-vector.
    Eigen::Matrix<T, Eigen::Dynamic, 1> proj(columns_);
    for (int c = 0; c < columns_; ++c) {
      proj[c] = Constant<T>(2.0) * (S(o_.ix, c) * dx + S(o_.iy, c) * dy);
    }
    residual[0] = dx * dx + dy * dy - r2 - SmoothNorm<T>(proj, eps_);
    return true;
  }

 protected:  // shared with RobustObstacleCostFunction below, which derives from this functor
  const CircleObstacle o_;
  const RobustRule rule_;
  const int nx_, columns_;
  const double eps_;
};

// The same block with analytic Jacobians, for speed. With a = (p + sigma V(:, k) - c) at
// (ix, iy), the paper point (k, sigma) has  d g = 2 a' (dp + sigma dV(:, k)), and by the
// Daleckii-Krein derivative of V = sqrtm_eps(M), M = S S' = U diag(s^2 - eps^2) U',
//
//   d g / d S = 4 sigma C S,    C = U [G o sym(U' w e_k' U)] U',   G_jk = 1 / (s_j + s_k),
//
// w = a at (ix, iy) and 0 elsewhere (one adjoint of the square root per row, O(nx^2 c)).
// The support rule: with q = S' grad g, n = sqrt(|q|^2 + eps^2),
//
//   d g / d x = grad g - 2 S q / n at (ix, iy),   d g / d S(ix|iy, :) = -2 (dx|dy) q' / n.
//
// Agrees with the autodiffed functor above to rounding (tests/robust_obstacle_residual_test.cc).
class RobustObstacleCostFunction final : public ceres::CostFunction,
                                         private RobustObstacleResidual {
 public:
  RobustObstacleCostFunction(const CircleObstacle& obstacle, RobustRule rule, int nx, int columns,
                             double eps = kFunnelSpreadEpsilon);
  bool Evaluate(double const* const* p, double* residual, double** jacobians) const override;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_ROBUST_OBSTACLE_RESIDUAL_H_
