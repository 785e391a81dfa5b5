// Exact first and second derivatives of f: R^nz -> R^nf for an nz known only at run time, by
// forward-mode ceres::Jets of a fixed lane count K, in chunks.
//
//   Jacobian: for each chunk c of K inputs, seed z_j = z0_j + e_{j - cK} (j in c) and read
//             df_i/dz_j from lane j - cK: ceil(nz / K) evaluations with Jet<double, K>.
//   Hessian:  for each pair of chunks a <= b, seed the outer lanes with chunk a and the inner
//             lanes with chunk b, z_j = (z0_j + e_j [j in b]) + e_j [j in a]; the (p, r)
//             coefficient of f is d^2 f / dz_{aK+p} dz_{bK+r}, mirrored for b > a:
//             C(C + 1) / 2 evaluations with Jet<Jet<double, K>, K>, C = ceil(nz / K).
//
// A robot whose dimensions come from a file (the URDF robot) cannot name Jet<double, nz> at
// compile time, which the SDK's JetRobot needs; chunks compile once for every nz. The functor
// is generic: template <typename T> bool operator()(const T* z, T* out) const.
//
// Layouts as in robot_model.h: jacobian[i * nz + j], hessian[(i * nz + j) * nz + k].
#ifndef DIRTREL_ROBOTS_URDF_CHUNKED_DERIVATIVES_H_
#define DIRTREL_ROBOTS_URDF_CHUNKED_DERIVATIVES_H_

#include <ceres/jet.h>

#include <algorithm>
#include <vector>

namespace dirtrel {
namespace urdf {

// Scalar: the Jets' scalar, double or long double (values and derivatives are returned as
// double either way).
template <int K, typename Scalar = double, class Function>
bool ChunkedJacobian(const Function& f, int nz, int nf, const double* z0, double* value,
                     double* jacobian) {
  using Jet = ceres::Jet<Scalar, K>;
  std::vector<Jet> z(nz), out(nf);
  for (int begin = 0; begin < nz; begin += K) {
    const int end = std::min(nz, begin + K);
    for (int j = 0; j < nz; ++j) {
      z[j] = Jet(Scalar(z0[j]));
      if (j >= begin && j < end) z[j].v[j - begin] = Scalar(1);
    }
    if (!f(z.data(), out.data())) return false;
    for (int i = 0; i < nf; ++i) {
      value[i] = static_cast<double>(out[i].a);
      for (int j = begin; j < end; ++j) {
        jacobian[i * nz + j] = static_cast<double>(out[i].v[j - begin]);
      }
    }
  }
  return true;
}

template <int K, class Function>
bool ChunkedHessian(const Function& f, int nz, int nf, const double* z0, double* value,
                    double* jacobian, double* hessian) {
  using Inner = ceres::Jet<double, K>;
  using Outer = ceres::Jet<Inner, K>;
  std::vector<Outer> z(nz), out(nf);
  for (int a = 0; a < nz; a += K) {
    const int a_end = std::min(nz, a + K);
    for (int b = a; b < nz; b += K) {
      const int b_end = std::min(nz, b + K);
      for (int j = 0; j < nz; ++j) {
        Inner inner(z0[j]);
        if (j >= b && j < b_end) inner.v[j - b] = 1.0;
        z[j] = Outer(inner);
        if (j >= a && j < a_end) z[j].v[j - a] = Inner(1.0);
      }
      if (!f(z.data(), out.data())) return false;
      for (int i = 0; i < nf; ++i) {
        value[i] = out[i].a.a;
        for (int p = a; p < a_end; ++p) jacobian[i * nz + p] = out[i].v[p - a].a;
        for (int r = b; r < b_end; ++r) jacobian[i * nz + r] = out[i].a.v[r - b];
        for (int p = a; p < a_end; ++p) {
          for (int r = b; r < b_end; ++r) {
            const double h = out[i].v[p - a].v[r - b];
            hessian[(i * nz + p) * nz + r] = h;
            hessian[(i * nz + r) * nz + p] = h;
          }
        }
      }
    }
  }
  return true;
}

}  // namespace urdf
}  // namespace dirtrel

#endif  // DIRTREL_ROBOTS_URDF_CHUNKED_DERIVATIVES_H_
