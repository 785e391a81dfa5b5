// 3-vectors and 3x3 matrices of any scalar T (double, ceres::Jet, nested Jets).
//
// The rigid-body algorithms (rigid_body_dynamics.h) run on these rather than on Eigen types: a
// nested Jet cannot be built from a double implicitly, which Eigen's Zero(), Identity() and
// cast<>() need, and the chain algorithms only ever need 3-vectors. Constants enter through
// Lift<T>(), which converts a double Eigen vector or matrix with sdk::Constant<T>().
#ifndef DIRTREL_ROBOTS_URDF_VEC3_H_
#define DIRTREL_ROBOTS_URDF_VEC3_H_

#include <Eigen/Core>

#include "dirtrel/constant.h"

namespace dirtrel {
namespace urdf {

template <typename T>
struct Vec3 {
  T v[3];
  T& operator[](int i) { return v[i]; }
  const T& operator[](int i) const { return v[i]; }
  static Vec3 Zero() {
    const T z = sdk::Constant<T>(0.0);
    return {{z, z, z}};
  }
};

template <typename T>
struct Mat3 {
  T m[3][3];  // row-major
  static Mat3 Identity() {
    const T o = sdk::Constant<T>(1.0), z = sdk::Constant<T>(0.0);
    return {{{o, z, z}, {z, o, z}, {z, z, o}}};
  }
  Mat3 Transpose() const {
    Mat3 t;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) t.m[i][j] = m[j][i];
    }
    return t;
  }
};

template <typename T>
Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}};
}
template <typename T>
Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
}
template <typename T>
Vec3<T> operator*(const T& s, const Vec3<T>& a) {
  return {{s * a[0], s * a[1], s * a[2]}};
}
template <typename T>
T Dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <typename T>
Vec3<T> Cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
template <typename T>
Vec3<T> operator*(const Mat3<T>& A, const Vec3<T>& x) {
  Vec3<T> y;
  for (int i = 0; i < 3; ++i) y[i] = A.m[i][0] * x[0] + A.m[i][1] * x[1] + A.m[i][2] * x[2];
  return y;
}
template <typename T>
Mat3<T> operator*(const Mat3<T>& A, const Mat3<T>& B) {
  Mat3<T> C;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      C.m[i][j] = A.m[i][0] * B.m[0][j] + A.m[i][1] * B.m[1][j] + A.m[i][2] * B.m[2][j];
    }
  }
  return C;
}
template <typename T>
Mat3<T> operator+(const Mat3<T>& A, const Mat3<T>& B) {
  Mat3<T> C;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) C.m[i][j] = A.m[i][j] + B.m[i][j];
  }
  return C;
}
template <typename T>
Mat3<T> operator*(const T& s, const Mat3<T>& A) {
  Mat3<T> C;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) C.m[i][j] = s * A.m[i][j];
  }
  return C;
}

template <typename T>
Vec3<T> Lift(const Eigen::Vector3d& a) {
  return {{sdk::Constant<T>(a[0]), sdk::Constant<T>(a[1]), sdk::Constant<T>(a[2])}};
}
template <typename T>
Mat3<T> Lift(const Eigen::Matrix3d& A) {
  Mat3<T> B;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) B.m[i][j] = sdk::Constant<T>(A(i, j));
  }
  return B;
}

// Rotation by `angle` about the unit `axis` (Rodrigues): R = 1 + sin(a) K + (1 - cos(a)) K^2,
// K the cross-product matrix of the axis.
template <typename T>
Mat3<T> AxisAngle(const Eigen::Vector3d& axis, const T& angle) {
  using std::cos;
  using std::sin;
  const T s = sin(angle), c1 = sdk::Constant<T>(1.0) - cos(angle);
  Eigen::Matrix3d K;
  K << 0.0, -axis[2], axis[1], axis[2], 0.0, -axis[0], -axis[1], axis[0], 0.0;
  const Eigen::Matrix3d K2 = K * K;
  Mat3<T> R = Mat3<T>::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      R.m[i][j] = R.m[i][j] + sdk::Constant<T>(K(i, j)) * s + sdk::Constant<T>(K2(i, j)) * c1;
    }
  }
  return R;
}

}  // namespace urdf
}  // namespace dirtrel

#endif  // DIRTREL_ROBOTS_URDF_VEC3_H_
