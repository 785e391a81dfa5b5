// Small helpers for the analytic lifted blocks, all laid out (x_i, u_i, h, P_{i+1}, ...):
// their closed loop from the cache, writing one column of a row-major Jacobian block, and the
// y = (x_i, u_i, h) directions that span the first three parameter blocks.
#ifndef DIRTREL_SOLVER_RESIDUALS_ANALYTIC_JACOBIAN_H_
#define DIRTREL_SOLVER_RESIDUALS_ANALYTIC_JACOBIAN_H_

#include <vector>

#include <Eigen/Core>

#include "solver/dynamics/linearization_cache.h"
#include "solver/linalg/row_major.h"

namespace dirtrel {

// Whether Ceres asks for the Jacobian of any y block (x_i, u_i or h).
inline bool WantsYJacobian(double** jac) { return jac && (jac[0] || jac[1] || jac[2]); }

// K_i, Acl_i, G_i of the block's interval at (x_i, u_i, h, P_{i+1}) = p[0..3], with their
// y-derivatives when `want_y`.
inline const ClosedLoopDerivatives& BlockClosedLoop(const LinearizationCache& cache, int knot,
                                                    double const* const* p,
                                                    const Eigen::MatrixXd& R, bool want_y) {
  return cache.LookupClosedLoop(knot, p[0], p[1], p[2][0], p[3], R, want_y);
}

// Parameter block and column of y direction m, for blocks laid out (x_i, u_i, h, ...).
struct YDirection {
  int block;
  int column;
};
inline YDirection YDirectionOf(int m, int nx, int nu) {
  if (m < nx) return {0, m};
  if (m < nx + nu) return {1, m - nx};
  return {2, 0};
}

// Sets column `col` of the row-major `rows` x `cols` block `jac` to `values` (rows entries).
template <typename Vector>
void SetColumn(double* jac, int rows, int cols, int col, const Vector& values) {
  for (int r = 0; r < rows; ++r) jac[r * cols + col] = values[r];
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_ANALYTIC_JACOBIAN_H_
