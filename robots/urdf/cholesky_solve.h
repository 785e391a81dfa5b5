// Solves A x = b for a symmetric positive definite n x n matrix A (row-major), any scalar T.
//
//   A = L L^T (Cholesky), then L y = b (forward), L^T x = y (back).
//
// Written out rather than Eigen::LLT so that it runs on nested ceres::Jets (see vec3.h) and so
// that a matrix that is not positive definite is reported instead of giving NaN: returns false
// when a pivot A_jj - sum_k L_jk^2 is not positive (a mass matrix that is not a rigid body's).
#ifndef DIRTREL_ROBOTS_URDF_CHOLESKY_SOLVE_H_
#define DIRTREL_ROBOTS_URDF_CHOLESKY_SOLVE_H_

#include <cmath>
#include <vector>

#include "dirtrel/constant.h"

namespace dirtrel {
namespace urdf {

// x may alias b. Only the lower triangle of A is read.
template <typename T>
bool CholeskySolve(int n, const std::vector<T>& A, const T* b, T* x) {
  using std::sqrt;
  std::vector<T> L(A.size(), sdk::Constant<T>(0.0));
  for (int j = 0; j < n; ++j) {
    T pivot = A[j * n + j];
    for (int k = 0; k < j; ++k) pivot = pivot - L[j * n + k] * L[j * n + k];
    if (!(sdk::ValueOf(pivot) > 0.0)) return false;
    const T ljj = sqrt(pivot);
    L[j * n + j] = ljj;
    for (int i = j + 1; i < n; ++i) {
      T s = A[i * n + j];
      for (int k = 0; k < j; ++k) s = s - L[i * n + k] * L[j * n + k];
      L[i * n + j] = s / ljj;
    }
  }
  std::vector<T> y(b, b + n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < i; ++k) y[i] = y[i] - L[i * n + k] * y[k];
    y[i] = y[i] / L[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {
    for (int k = i + 1; k < n; ++k) y[i] = y[i] - L[k * n + i] * y[k];
    y[i] = y[i] / L[i * n + i];
  }
  for (int i = 0; i < n; ++i) x[i] = y[i];
  return true;
}

}  // namespace urdf
}  // namespace dirtrel

#endif  // DIRTREL_ROBOTS_URDF_CHOLESKY_SOLVE_H_
