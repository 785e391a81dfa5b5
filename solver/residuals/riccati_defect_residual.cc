#include "solver/residuals/riccati_defect_residual.h"

#include "solver/residuals/analytic_jacobian.h"
#include "solver/dynamics/closed_loop_derivatives.h"

namespace dirtrel {

RiccatiDefectCostFunction::RiccatiDefectCostFunction(
    std::shared_ptr<const LinearizationCache> cache, int knot, Eigen::MatrixXd Q,
    Eigen::MatrixXd R)
    : RiccatiDefectResidual(std::move(cache), knot, std::move(Q), std::move(R)) {
  *mutable_parameter_block_sizes() = ParameterBlockSizes();
  set_num_residuals(NumResiduals());
}

bool RiccatiDefectCostFunction::Evaluate(double const* const* p, double* residual,
                                         double** jac) const {
  const int nx = cache_->nx(), nu = cache_->nu(), ny = cache_->ny(), np = PackedSize(nx);
  const bool want_y = WantsYJacobian(jac);
  const ClosedLoopDerivatives& cl = BlockClosedLoop(*cache_, knot_, p, R_, want_y);
  if (!cl.valid) return false;
  const Eigen::MatrixXd predicted =
      Q_ + cl.K.transpose() * R_ * cl.K + cl.Acl.transpose() * cl.P * cl.Acl;
  const Eigen::MatrixXd sym = 0.5 * (predicted + predicted.transpose());
  PackSymmetric(sym, residual);
  for (int k = 0; k < np; ++k) residual[k] = p[4][k] - residual[k];
  if (!jac) return true;
  const auto packed = PackedIndices(nx);
  if (want_y) {
    const Eigen::MatrixXd PAcl = cl.P * cl.Acl;
    Eigen::VectorXd column(np);
    for (int m = 0; m < ny; ++m) {
      const YDirection d = YDirectionOf(m, nx, nu);
      if (!jac[d.block]) continue;
      const Eigen::MatrixXd Y = (cl.dA[m] - cl.dB[m] * cl.K).transpose() * PAcl;
      const Eigen::MatrixXd dpred = Y + Y.transpose();
      for (int k = 0; k < np; ++k) column[k] = -dpred(packed[k].first, packed[k].second);
      SetColumn(jac[d.block], np, d.block == 0 ? nx : (d.block == 1 ? nu : 1), d.column, column);
    }
  }
  if (jac[3]) {
    // d pred(r, c) / d P(a, b) = Acl(a, r) Acl(b, c) [+ Acl(b, r) Acl(a, c) for a != b].
    for (int q = 0; q < np; ++q) {
      const int a = packed[q].first, b = packed[q].second;
      for (int k = 0; k < np; ++k) {
        const int r = packed[k].first, c = packed[k].second;
        double v = cl.Acl(a, r) * cl.Acl(b, c);
        if (a != b) v += cl.Acl(b, r) * cl.Acl(a, c);
        jac[3][k * np + q] = -v;
      }
    }
  }
  if (jac[4]) {
    for (int k = 0; k < np * np; ++k) jac[4][k] = 0.0;
    for (int k = 0; k < np; ++k) jac[4][k * np + k] = 1.0;
  }
  return true;
}

}  // namespace dirtrel
