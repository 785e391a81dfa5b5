#include "solver/residuals/funnel_cost_residual.h"

#include <cmath>

#include "solver/residuals/analytic_jacobian.h"
#include "solver/dynamics/closed_loop_derivatives.h"

namespace dirtrel {

FunnelCostCostFunction::FunnelCostCostFunction(std::shared_ptr<const LinearizationCache> cache,
                                               int knot, Eigen::MatrixXd R,
                                               Eigen::MatrixXd sqrt_Ql, Eigen::MatrixXd sqrt_Rl,
                                               int columns, double weight)
    : FunnelCostResidual(std::move(cache), knot, std::move(R), std::move(sqrt_Ql),
                         std::move(sqrt_Rl), columns, weight) {
  *mutable_parameter_block_sizes() = ParameterBlockSizes();
  set_num_residuals(NumResiduals());
}

bool FunnelCostCostFunction::Evaluate(double const* const* p, double* residual,
                                      double** jac) const {
  const int nx = cache_->nx(), nu = cache_->nu(), ny = cache_->ny();
  const int c = columns_, rows = (nx + nu) * c, np = PackedSize(nx);
  const bool want_y = WantsYJacobian(jac);
  const ClosedLoopDerivatives& cl = BlockClosedLoop(*cache_, knot_, p, R_, want_y);
  if (!cl.valid) return false;
  const Eigen::Map<const RowMajorMatrix> S(p[4], nx, c);
  RowMajorMatrix r(nx + nu, c);
  r.topRows(nx) = scale_ * sqrt_Ql_ * S;
  r.bottomRows(nu) = scale_ * sqrt_Rl_ * cl.K * S;
  Eigen::Map<RowMajorMatrix>(residual, nx + nu, c) = r;
  if (!jac) return true;
  RowMajorMatrix d = RowMajorMatrix::Zero(nx + nu, c);
  if (want_y) {
    for (int m = 0; m < ny; ++m) {
      const YDirection dir = YDirectionOf(m, nx, nu);
      if (!jac[dir.block]) continue;
      d.bottomRows(nu) = scale_ * sqrt_Rl_ * cl.dK[m] * S;
      SetColumn(jac[dir.block], rows, dir.block == 0 ? nx : (dir.block == 1 ? nu : 1),
                dir.column, d.data());
    }
  }
  if (jac[3]) {
    const auto packed = PackedIndices(nx);
    const Eigen::MatrixXd RW = scale_ * sqrt_Rl_ * cl.W;  // nu x nx
    const Eigen::MatrixXd V = cl.Acl * S;                  // nx x c
    for (int q = 0; q < np; ++q) {
      const int a = packed[q].first, b = packed[q].second;
      d.bottomRows(nu) = RW.col(a) * V.row(b);
      if (a != b) d.bottomRows(nu) += RW.col(b) * V.row(a);
      SetColumn(jac[3], rows, np, q, d.data());
    }
  }
  if (jac[4]) {
    const int n = nx * c;
    const Eigen::MatrixXd RK = scale_ * sqrt_Rl_ * cl.K;  // nu x nx
    for (int k = 0; k < rows * n; ++k) jac[4][k] = 0.0;
    for (int col = 0; col < c; ++col) {
      for (int k = 0; k < nx; ++k) {
        for (int row = 0; row < nx; ++row) {
          jac[4][(row * c + col) * n + k * c + col] = scale_ * sqrt_Ql_(row, k);
        }
        for (int row = 0; row < nu; ++row) {
          jac[4][((nx + row) * c + col) * n + k * c + col] = RK(row, k);
        }
      }
    }
  }
  return true;
}

}  // namespace dirtrel
