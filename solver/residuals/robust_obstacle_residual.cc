#include "solver/residuals/robust_obstacle_residual.h"

#include <cmath>

#include "solver/linalg/regularized_sqrtm.h"
#include "solver/linalg/row_major.h"

namespace dirtrel {

RobustObstacleCostFunction::RobustObstacleCostFunction(const CircleObstacle& obstacle,
                                                       RobustRule rule, int nx, int columns,
                                                       double eps)
    : RobustObstacleResidual(obstacle, rule, nx, columns, eps) {
  *mutable_parameter_block_sizes() = ParameterBlockSizes();
  set_num_residuals(NumResiduals());
}

bool RobustObstacleCostFunction::Evaluate(double const* const* p, double* residual,
                                          double** jac) const {
  const int nx = nx_, c = columns_;
  const double* x = p[0];
  const Eigen::Map<const RowMajorMatrix> S(p[1], nx, c);
  const double r2 = o_.radius * o_.radius;
  double* jx = jac ? jac[0] : nullptr;
  double* jS = jac ? jac[1] : nullptr;
  if (jx) Eigen::Map<RowMajorMatrix>(jx, NumResiduals(), nx).setZero();
  if (jS) Eigen::Map<RowMajorMatrix>(jS, NumResiduals(), nx * c).setZero();

  if (rule_ == RobustRule::kSupport) {
    const double dx = x[o_.ix] - o_.cx, dy = x[o_.iy] - o_.cy;
    const Eigen::VectorXd q = 2.0 * (S.row(o_.ix) * dx + S.row(o_.iy) * dy).transpose();
    const double n = std::sqrt(q.squaredNorm() + eps_ * eps_);
    residual[0] = dx * dx + dy * dy - r2 - (n - eps_);
    if (jx) {
      jx[o_.ix] = 2.0 * dx - 2.0 * S.row(o_.ix).dot(q) / n;
      jx[o_.iy] = 2.0 * dy - 2.0 * S.row(o_.iy).dot(q) / n;
    }
    if (jS) {
      for (int col = 0; col < c; ++col) {
        jS[o_.ix * c + col] = -2.0 * dx * q[col] / n;
        jS[o_.iy * c + col] = -2.0 * dy * q[col] / n;
      }
    }
    return std::isfinite(residual[0]);
  }

  // V = sqrtm_eps(S S') = U diag(s - eps) U', s = sqrt(max(l, 0) + eps^2) (regularized_sqrtm.h).
  const sqrtm_detail::Decomposition d = sqrtm_detail::Decompose(S * S.transpose(), eps_);
  const Eigen::MatrixXd& U = d.U;
  const Eigen::VectorXd& s = d.s;
  const Eigen::MatrixXd V = sqrtm_detail::Value(d, eps_);
  Eigen::MatrixXd G(nx, nx);
  for (int j = 0; j < nx; ++j) {
    for (int k = 0; k < nx; ++k) G(j, k) = 1.0 / (s[j] + s[k]);
  }
  const Eigen::MatrixXd UtS = jS ? Eigen::MatrixXd(U.transpose() * S) : Eigen::MatrixXd();
  int row = 0;
  for (int col = 0; col < nx; ++col) {
    for (double sigma : {1.0, -1.0}) {
      const double ax = x[o_.ix] + sigma * V(o_.ix, col) - o_.cx;
      const double ay = x[o_.iy] + sigma * V(o_.iy, col) - o_.cy;
      residual[row] = ax * ax + ay * ay - r2;
      if (jx) {
        jx[row * nx + o_.ix] = 2.0 * ax;
        jx[row * nx + o_.iy] = 2.0 * ay;
      }
      if (jS) {
        // U' w and U' e_col; sym(U' w e_col' U) = (uw v' + v uw') / 2.
        const Eigen::VectorXd uw = U.row(o_.ix).transpose() * ax + U.row(o_.iy).transpose() * ay;
        const Eigen::VectorXd v = U.row(col).transpose();
        const Eigen::MatrixXd Y = (0.5 * (uw * v.transpose() + v * uw.transpose())).cwiseProduct(G);
        Eigen::Map<RowMajorMatrix>(jS + size_t(row) * nx * c, nx, c) =
            (4.0 * sigma) * (U * (Y * UtS));
      }
      ++row;
    }
  }
  return Eigen::Map<const Eigen::VectorXd>(residual, row).allFinite();
}

}  // namespace dirtrel
