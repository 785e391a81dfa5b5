// Funnel defect of interval i (docs/design.md: funnel, lifting): the square-root funnel S_i
// (nx x c, E_i = S_i S_i') propagates as one deterministic deviation trajectory per column,
//
//   c_i = S_{i+1} - Acl_i S_i - G_i T,     T = [0_{nw x r}, D^1/2]            (nx c residuals)
//
// with Acl_i = A_i - B_i K_i and K_i from P_{i+1} (closed_loop.h); c = r + nw, r = rank E_1.
// This is exactly Algorithm 1's M_{i+1} = F_i M_i F_i' for M = L L', L = [S; T].
// Parameter blocks: x_i, u_i, h, P_{i+1} (packed), S_i (nx c, row-major), S_{i+1}. An equality
// constraint.
#ifndef DIRTREL_SOLVER_RESIDUALS_FUNNEL_DEFECT_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_FUNNEL_DEFECT_RESIDUAL_H_

#include <memory>
#include <vector>

#include <ceres/cost_function.h>

#include "solver/residuals/closed_loop.h"

namespace dirtrel {

class FunnelDefectResidual {
 public:
  // sqrt_D = D^1/2 (nw x nw); columns = r + nw.
  FunnelDefectResidual(std::shared_ptr<const LinearizationCache> cache, int knot,
                       Eigen::MatrixXd R, Eigen::MatrixXd sqrt_D, int columns)
      : cache_(std::move(cache)),
        knot_(knot),
        R_(std::move(R)),
        sqrt_D_(std::move(sqrt_D)),
        columns_(columns) {}

  std::vector<int> ParameterBlockSizes() const {
    const int nx = cache_->nx();
    return {nx, cache_->nu(), 1, PackedSize(nx), nx * columns_, nx * columns_};
  }
  int NumResiduals() const { return cache_->nx() * columns_; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    ClosedLoop<T> cl;
    if (!EvaluateClosedLoop<T>(*cache_, knot_, R_, p, &cl)) return false;
    const int nx = cache_->nx(), nw = cache_->nw(), r = columns_ - nw;
    const DynMatrix<T> S = BlockMatrix(p[4], nx, columns_);
    DynMatrix<T> next = (cl.A - cl.B * cl.K) * S;
    next.rightCols(nw) += cl.G * sqrt_D_.template cast<T>();
    (void)r;
    for (int row = 0; row < nx; ++row) {
      for (int c = 0; c < columns_; ++c) {
        residual[row * columns_ + c] = p[5][row * columns_ + c] - next(row, c);
      }
    }
    return true;
  }

 protected:  // shared with FunnelDefectCostFunction below, which derives from this functor
  const std::shared_ptr<const LinearizationCache> cache_;
  const int knot_;
  const Eigen::MatrixXd R_, sqrt_D_;
  const int columns_;
};

// The same block with analytic Jacobians (closed_loop_derivatives.h), for speed:
//   d c / d S_{i+1} = I,  d c / d S_i = -Acl (x) I_c,
//   y direction m:       d c = -dAcl_m S - [0, dG_m D^1/2]
//   P direction (a, b):  d c = B dK S = (BW)_a (Acl S)_b + (BW)_b (Acl S)_a
// Agrees with the autodiffed functor above to rounding (tests/funnel_defect_residual_test.cc).
class FunnelDefectCostFunction final : public ceres::CostFunction, private FunnelDefectResidual {
 public:
  FunnelDefectCostFunction(std::shared_ptr<const LinearizationCache> cache, int knot,
                           Eigen::MatrixXd R, Eigen::MatrixXd sqrt_D, int columns);
  bool Evaluate(double const* const* p, double* residual, double** jacobians) const override;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_FUNNEL_DEFECT_RESIDUAL_H_
