// How far the funnel reaches, for the robust constraints (paper eq. 30, 31; docs/design.md:
// constraints).
//
// A deviation ellipsoid {F z : |z| <= 1} (F = S_i for states, F = K_i S_i for inputs, so the
// ellipsoid matrix is F F') is probed by one of two rules:
//   paper:    the 2n points  +- col_j(sqrtm_eps(F F')),  j = 1..n    (regularized_sqrtm.h)
//   support:  the exact support function of a linear functional a'dv over the ellipsoid,
//             max a'dv = |F' a|, smoothed as snorm(F' a) = sqrt(|F' a|^2 + eps^2) - eps
// (snorm is smooth where F' a = 0, e.g. at knot 0 when E_1 = 0, and underestimates |F'a| by
// at most eps.)
#ifndef DIRTREL_SOLVER_RESIDUALS_FUNNEL_SPREAD_H_
#define DIRTREL_SOLVER_RESIDUALS_FUNNEL_SPREAD_H_

#include <cmath>

#include <Eigen/Core>

#include "dirtrel/constant.h"
#include "solver/linalg/regularized_sqrtm.h"
#include "solver/residuals/tvlqr_gain.h"

namespace dirtrel {

// The regularisation of both rules (state or input units).
constexpr double kFunnelSpreadEpsilon = 1e-4;

// sqrt(|z|^2 + eps^2) - eps for a row or column of T values.
template <typename T, typename Derived>
T SmoothNorm(const Eigen::MatrixBase<Derived>& z, double eps) {
  using sdk::Constant;
  T sq = Constant<T>(eps * eps);
  for (int k = 0; k < z.size(); ++k) sq += z(k) * z(k);
  return sqrt(sq) - Constant<T>(eps);
}

// The paper's sample directions: the columns of sqrtm_eps(F F') (n x n).
template <typename T>
DynMatrix<T> PaperSampleDirections(const DynMatrix<T>& F, double eps) {
  const DynMatrix<T> M = F * F.transpose();
  return RegularizedSqrtm<T>(M, eps);
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_FUNNEL_SPREAD_H_
