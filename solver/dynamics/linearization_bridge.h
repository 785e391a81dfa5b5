// The first-order bridge from the linearisation cache to a residual functor's scalar type:
//
//   double           A, B, G = the cached values at (x_i, u_i, h)
//   Jet<double, N>   value as above, lanes dZ/dy * (lanes of y),  y = (x_i, u_i, h)
//
// so the Riccati, funnel and robust blocks do plain matrix algebra on T with no nested Jets
// and no plugin calls (docs/design.md: plugins).
#ifndef DIRTREL_SOLVER_DYNAMICS_LINEARIZATION_BRIDGE_H_
#define DIRTREL_SOLVER_DYNAMICS_LINEARIZATION_BRIDGE_H_

#include <Eigen/Core>
#include <ceres/jet.h>

#include "solver/dynamics/linearization_cache.h"
#include "solver/linalg/row_major.h"

namespace dirtrel {

template <typename T>
using MatrixT = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

namespace linearization_detail {

template <typename T>
struct Fill;

template <>
struct Fill<double> {
  static bool Run(const LinearizationCache& cache, int knot, const double* x, const double* u,
                  const double& h, MatrixT<double>* Z) {
    const KnotLinearization& e = cache.Lookup(knot, x, u, h, false);
    if (!e.valid) return false;
    *Z = Eigen::Map<const RowMajorMatrix>(
        e.Z.data(), cache.nx(), cache.nz());
    return true;
  }
};

template <int N>
struct Fill<ceres::Jet<double, N>> {
  using J = ceres::Jet<double, N>;
  static bool Run(const LinearizationCache& cache, int knot, const J* x, const J* u, const J& h,
                  MatrixT<J>* Z) {
    const int nx = cache.nx(), nu = cache.nu(), nz = cache.nz(), ny = cache.ny();
    thread_local std::vector<double> xv, uv;
    xv.resize(nx);
    uv.resize(nu);
    Eigen::Matrix<double, Eigen::Dynamic, N> lanes(ny, N);
    for (int j = 0; j < nx; ++j) {
      xv[j] = x[j].a;
      lanes.row(j) = x[j].v.transpose();
    }
    for (int j = 0; j < nu; ++j) {
      uv[j] = u[j].a;
      lanes.row(nx + j) = u[j].v.transpose();
    }
    lanes.row(ny - 1) = h.v.transpose();
    const KnotLinearization& e = cache.Lookup(knot, xv.data(), uv.data(), h.a, true);
    if (!e.valid) return false;
    const Eigen::Map<const RowMajorMatrix> dZ(e.dZ.data(), nx * nz, ny);
    const Eigen::Matrix<double, Eigen::Dynamic, N> d = dZ * lanes;  // (nx*nz) x N
    Z->resize(nx, nz);
    for (int i = 0; i < nx; ++i) {
      for (int k = 0; k < nz; ++k) {
        J& z = (*Z)(i, k);
        z.a = e.Z[size_t(i) * nz + k];
        z.v = d.row(i * nz + k).transpose();
      }
    }
    return true;
  }
};

}  // namespace linearization_detail

// A_i, B_i, G_i of interval `knot` at (x, u, h), as T. Returns false if the dynamics failed.
template <typename T>
bool CachedLinearization(const LinearizationCache& cache, int knot, const T* x, const T* u,
                         const T& h, MatrixT<T>* A, MatrixT<T>* B, MatrixT<T>* G) {
  MatrixT<T> Z;
  if (!linearization_detail::Fill<T>::Run(cache, knot, x, u, h, &Z)) return false;
  const int nx = cache.nx(), nu = cache.nu(), nw = cache.nw();
  *A = Z.leftCols(nx);
  *B = Z.middleCols(nx, nu);
  *G = Z.rightCols(nw);
  return true;
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_DYNAMICS_LINEARIZATION_BRIDGE_H_
