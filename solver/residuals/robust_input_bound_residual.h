// Robust input bounds of interval i (paper eq. 31), as inequalities g >= 0, for every finite
// side (index j, sign s, bound b; bound_terms.h) of lower <= u <= upper. The closed-loop input
// deviation is du = -K_i dx with dx in E_i, i.e. the ellipsoid F F' with F = K_i S_i:
//
//   paper:    g = s (u_j + sigma V_jk - b)  for k = 1..nu, sigma = +-1,
//             V = sqrtm_eps(K_i E_i K_i')   (2 nu points per side, (k, +), (k, -), ...)
//   support:  g = s (u_j - b) - snorm(row_j(K_i S_i))
//
// Parameter blocks: x_i, u_i, h, P_{i+1} (packed), S_i. K_i from P_{i+1} (closed_loop.h).
#ifndef DIRTREL_SOLVER_RESIDUALS_ROBUST_INPUT_BOUND_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_ROBUST_INPUT_BOUND_RESIDUAL_H_

#include <memory>
#include <vector>

#include <ceres/cost_function.h>

#include "solver/problem.h"
#include "solver/residuals/bound_terms.h"
#include "solver/residuals/closed_loop.h"
#include "solver/residuals/funnel_spread.h"

namespace dirtrel {

class RobustInputBoundResidual {
 public:
  RobustInputBoundResidual(std::shared_ptr<const LinearizationCache> cache, int knot,
                           Eigen::MatrixXd R, const Bounds& bounds, RobustRule rule, int columns,
                           double eps = kFunnelSpreadEpsilon)
      : cache_(std::move(cache)),
        knot_(knot),
        R_(std::move(R)),
        terms_(FiniteBoundTerms(bounds.lower, bounds.upper)),
        rule_(rule),
        columns_(columns),
        eps_(eps) {}

  std::vector<int> ParameterBlockSizes() const {
    const int nx = cache_->nx();
    return {nx, cache_->nu(), 1, PackedSize(nx), nx * columns_};
  }
  int NumResiduals() const {
    return int(terms_.size()) * (rule_ == RobustRule::kPaper ? 2 * cache_->nu() : 1);
  }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    using sdk::Constant;
    ClosedLoop<T> cl;
    if (!EvaluateClosedLoop<T>(*cache_, knot_, R_, p, &cl)) return false;
    const int nx = cache_->nx(), nu = cache_->nu();
    const DynMatrix<T> F = cl.K * BlockMatrix(p[4], nx, columns_);  // nu x c
    const T* u = p[1];
    int k = 0;
    if (rule_ == RobustRule::kPaper) {
      const DynMatrix<T> V = PaperSampleDirections<T>(F, eps_);
      for (const BoundTerm& t : terms_) {
        for (int col = 0; col < nu; ++col) {
          for (double sigma : {1.0, -1.0}) {
            residual[k++] = Constant<T>(t.sign) * (u[t.index] + Constant<T>(sigma) * V(t.index, col) -
                                                   Constant<T>(t.bound));
          }
        }
      }
    } else {
      for (const BoundTerm& t : terms_) {
        residual[k++] = Constant<T>(t.sign) * (u[t.index] - Constant<T>(t.bound)) -
                        SmoothNorm<T>(F.row(t.index), eps_);
      }
    }
    return true;
  }

 protected:  // shared with RobustInputBoundCostFunction below, which derives from this functor
  const std::shared_ptr<const LinearizationCache> cache_;
  const int knot_;
  const Eigen::MatrixXd R_;
  const std::vector<BoundTerm> terms_;
  const RobustRule rule_;
  const int columns_;
  const double eps_;
};

// The same block with analytic Jacobians, for speed. Every direction (y, packed P, S, u)
// perturbs F = K S by dF (dK S from closed_loop_derivatives.h, or K dS); then
//   paper:    d sqrtm_eps(F F') = U [(U' (dF F' + F dF') U)_jk / (s_j + s_k)] U'
//             (Daleckii-Krein, regularized_sqrtm.h)
//   support:  d snorm(F_j) = F_j . dF_j / sqrt(|F_j|^2 + eps^2)
// Agrees with the autodiffed functor above to rounding (tests/robust_input_bound_residual_test.cc).
class RobustInputBoundCostFunction final : public ceres::CostFunction,
                                           private RobustInputBoundResidual {
 public:
  RobustInputBoundCostFunction(std::shared_ptr<const LinearizationCache> cache, int knot,
                               Eigen::MatrixXd R, const Bounds& bounds, RobustRule rule,
                               int columns, double eps = kFunnelSpreadEpsilon);
  bool Evaluate(double const* const* p, double* residual, double** jacobians) const override;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_ROBUST_INPUT_BOUND_RESIDUAL_H_
