#include "solver/residuals/funnel_defect_residual.h"

#include "solver/residuals/analytic_jacobian.h"
#include "solver/dynamics/closed_loop_derivatives.h"

namespace dirtrel {

FunnelDefectCostFunction::FunnelDefectCostFunction(
    std::shared_ptr<const LinearizationCache> cache, int knot, Eigen::MatrixXd R,
    Eigen::MatrixXd sqrt_D, int columns)
    : FunnelDefectResidual(std::move(cache), knot, std::move(R), std::move(sqrt_D), columns) {
  *mutable_parameter_block_sizes() = ParameterBlockSizes();
  set_num_residuals(NumResiduals());
}

bool FunnelDefectCostFunction::Evaluate(double const* const* p, double* residual,
                                        double** jac) const {
  const int nx = cache_->nx(), nu = cache_->nu(), nw = cache_->nw(), ny = cache_->ny();
  const int c = columns_, n = nx * c, np = PackedSize(nx);
  const bool want_y = WantsYJacobian(jac);
  const ClosedLoopDerivatives& cl = BlockClosedLoop(*cache_, knot_, p, R_, want_y);
  if (!cl.valid) return false;
  const Eigen::Map<const RowMajorMatrix> S(p[4], nx, c);
  const Eigen::Map<const RowMajorMatrix> S_next(p[5], nx, c);
  const Eigen::MatrixXd V = cl.Acl * S;  // nx x c
  RowMajorMatrix r = S_next - V;
  r.rightCols(nw) -= cl.G * sqrt_D_;
  Eigen::Map<RowMajorMatrix>(residual, nx, c) = r;
  if (!jac) return true;
  if (want_y) {
    RowMajorMatrix d(nx, c);
    for (int m = 0; m < ny; ++m) {
      const YDirection dir = YDirectionOf(m, nx, nu);
      if (!jac[dir.block]) continue;
      d = -cl.dAcl[m] * S;
      d.rightCols(nw) -= cl.dG[m] * sqrt_D_;
      SetColumn(jac[dir.block], n, dir.block == 0 ? nx : (dir.block == 1 ? nu : 1), dir.column,
                d.data());
    }
  }
  if (jac[3]) {
    const Eigen::MatrixXd BW = cl.B * cl.W;  // nx x nx
    const auto packed = PackedIndices(nx);
    RowMajorMatrix d(nx, c);
    for (int q = 0; q < np; ++q) {
      const int a = packed[q].first, b = packed[q].second;
      d = BW.col(a) * V.row(b);
      if (a != b) d += BW.col(b) * V.row(a);
      SetColumn(jac[3], n, np, q, d.data());
    }
  }
  if (jac[4]) {
    // c(row, col) depends on S(k, col) through -Acl(row, k).
    for (int k = 0; k < n * n; ++k) jac[4][k] = 0.0;
    for (int row = 0; row < nx; ++row) {
      for (int col = 0; col < c; ++col) {
        for (int k = 0; k < nx; ++k) jac[4][(row * c + col) * n + k * c + col] = -cl.Acl(row, k);
      }
    }
  }
  if (jac[5]) {
    for (int k = 0; k < n * n; ++k) jac[5][k] = 0.0;
    for (int k = 0; k < n; ++k) jac[5][k * n + k] = 1.0;
  }
  return true;
}

}  // namespace dirtrel
