// Robust task-space obstacle at knot i (paper eq. 30 for the nonlinear state constraint
// c(x) = g_o(h(x)) >= 0; output_obstacle_geometry.h for g_o, dynamics/output_bridge.h for h):
//
//   paper:    g_o(h(x_i + sigma col_k(V))) >= 0   for k = 1..nx, sigma = +-1,
//             V = sqrtm_eps(S_i S_i')             (2 nx residuals, ordered (k, +), (k, -), ...)
//   support:  g_o(h(x_i)) - snorm(S_i' J_h(x_i)' grad g_o(h(x_i))) >= 0
//             (the first-order support function of c over the funnel ellipsoid
//             {x_i + S_i z : |z| <= 1}, through the output Jacobian J_h = dh/dx; its derivative
//             uses the output's second derivatives)
//
// Parameter blocks: x_i (nx), S_i (nx c, row-major). funnel_spread.h has the two rules.
#ifndef DIRTREL_SOLVER_RESIDUALS_ROBUST_OUTPUT_OBSTACLE_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_ROBUST_OUTPUT_OBSTACLE_RESIDUAL_H_

#include <ceres/cost_function.h>

#include <memory>
#include <utility>
#include <vector>

#include "solver/dynamics/output_bridge.h"
#include "solver/output_terms.h"
#include "solver/problem.h"
#include "solver/residuals/autodiff.h"
#include "solver/residuals/closed_loop.h"
#include "solver/residuals/funnel_spread.h"
#include "solver/residuals/output_obstacle_geometry.h"

namespace dirtrel {

class RobustOutputObstacleResidual {
 public:
  RobustOutputObstacleResidual(OutputFunction output, OutputObstacle obstacle, RobustRule rule,
                               int columns, double eps = kFunnelSpreadEpsilon)
      : h_(std::move(output)), o_(std::move(obstacle)), rule_(rule), columns_(columns), eps_(eps) {}

  static std::unique_ptr<ceres::CostFunction> Create(OutputFunction output, OutputObstacle obstacle,
                                                     RobustRule rule, int columns,
                                                     double eps = kFunnelSpreadEpsilon) {
    return MakeAutoDiffCostFunction(
        RobustOutputObstacleResidual(std::move(output), std::move(obstacle), rule, columns, eps));
  }

  std::vector<int> ParameterBlockSizes() const { return {h_.nx, h_.nx * columns_}; }
  int NumResiduals() const { return rule_ == RobustRule::kPaper ? 2 * h_.nx : 1; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    using sdk::Constant;
    const int nx = h_.nx, m = h_.size;
    const DynMatrix<T> S = BlockMatrix(p[1], nx, columns_);
    std::vector<T> y(m);
    if (rule_ == RobustRule::kPaper) {
      const DynMatrix<T> V = PaperSampleDirections<T>(S, eps_);
      std::vector<T> point(nx);
      int k = 0;
      for (int col = 0; col < nx; ++col) {
        for (double sigma : {1.0, -1.0}) {
          for (int j = 0; j < nx; ++j) point[j] = p[0][j] + Constant<T>(sigma) * V(j, col);
          if (!EvaluateOutput(h_, point.data(), y.data())) return false;
          residual[k++] = ObstacleValue(o_, y.data());
        }
      }
      return true;
    }
    std::vector<T> jacobian(static_cast<size_t>(m) * nx), grad(m);
    if (!EvaluateOutputJacobian(h_, p[0], y.data(), jacobian.data())) return false;
    ObstacleGradient(o_, y.data(), grad.data());
    // a = J_h' grad g_o (nx), then S' a (c).
    std::vector<T> a(nx, Constant<T>(0.0));
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < nx; ++j) a[j] += jacobian[static_cast<size_t>(i) * nx + j] * grad[i];
    }
    Eigen::Matrix<T, Eigen::Dynamic, 1> projection(columns_);
    for (int c = 0; c < columns_; ++c) {
      T s = Constant<T>(0.0);
      for (int j = 0; j < nx; ++j) s += S(j, c) * a[j];
      projection[c] = s;
    }
    residual[0] = ObstacleValue(o_, y.data()) - SmoothNorm<T>(projection, eps_);
    return true;
  }

 private:
  const OutputFunction h_;
  const OutputObstacle o_;
  const RobustRule rule_;
  const int columns_;
  const double eps_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_ROBUST_OUTPUT_OBSTACLE_RESIDUAL_H_
