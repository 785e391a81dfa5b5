// The obstacles of task-space outputs (output_terms.h) as functions g(y) >= 0 that hold outside
// the obstacle, with their gradients (for the robust support rule):
//
//   sphere      g = |y - c|^2 - r^2                                 grad g = 2 (y - c)
//   box         g = max_k d_k,  d = (lower - y, y - upper)           grad g = -e_j or +e_j, the
//               (2m faces; g is the distance beyond the face that    face of the largest d_k
//               is furthest out, negative inside)
//   half-space  g = (n'y - b) / |n|   (the signed distance)          grad g = n / |n|
//
// The box's g is continuous and piecewise linear; where two faces tie, the first one (in the
// order lower_0, upper_0, lower_1, ...) gives the derivative. The squared sphere distance is
// smooth everywhere (|y - c| - r is not at the centre), as for the state obstacles.
#ifndef DIRTREL_SOLVER_RESIDUALS_OUTPUT_OBSTACLE_GEOMETRY_H_
#define DIRTREL_SOLVER_RESIDUALS_OUTPUT_OBSTACLE_GEOMETRY_H_

#include <algorithm>
#include <cmath>

#include "dirtrel/constant.h"
#include "solver/output_terms.h"

namespace dirtrel {

// g(y) for an m-vector y.
template <typename T>
T ObstacleValue(const OutputObstacle& o, const T* y) {
  using sdk::Constant;
  const int m = static_cast<int>(o.shape == ObstacleShape::kSphere ? o.center.size()
                                 : o.shape == ObstacleShape::kBox  ? o.lower.size()
                                                                   : o.normal.size());
  switch (o.shape) {
    case ObstacleShape::kSphere: {
      T g = Constant<T>(-o.radius * o.radius);
      for (int i = 0; i < m; ++i) {
        const T d = y[i] - Constant<T>(o.center[i]);
        g += d * d;
      }
      return g;
    }
    case ObstacleShape::kBox: {
      T g = Constant<T>(o.lower[0]) - y[0];
      for (int i = 0; i < m; ++i) {
        for (const T& d : {Constant<T>(o.lower[i]) - y[i], y[i] - Constant<T>(o.upper[i])}) {
          if (sdk::ValueOf(d) > sdk::ValueOf(g)) g = d;
        }
      }
      return g;
    }
    case ObstacleShape::kHalfSpace: {
      const double norm = o.normal.norm();
      T g = Constant<T>(-o.offset / norm);
      for (int i = 0; i < m; ++i) g += Constant<T>(o.normal[i] / norm) * y[i];
      return g;
    }
  }
  return Constant<T>(0.0);
}

// grad g(y) (m entries), as in the table above.
template <typename T>
void ObstacleGradient(const OutputObstacle& o, const T* y, T* grad) {
  using sdk::Constant;
  switch (o.shape) {
    case ObstacleShape::kSphere:
      for (int i = 0; i < o.center.size(); ++i) {
        grad[i] = Constant<T>(2.0) * (y[i] - Constant<T>(o.center[i]));
      }
      return;
    case ObstacleShape::kBox: {
      const int m = static_cast<int>(o.lower.size());
      int face = 0;
      double best = o.lower[0] - sdk::ValueOf(y[0]);
      for (int k = 1; k < 2 * m; ++k) {
        const int i = k / 2;
        const double d =
            k % 2 == 0 ? o.lower[i] - sdk::ValueOf(y[i]) : sdk::ValueOf(y[i]) - o.upper[i];
        if (d > best) {
          best = d;
          face = k;
        }
      }
      for (int i = 0; i < m; ++i) grad[i] = Constant<T>(0.0);
      grad[face / 2] = Constant<T>(face % 2 == 0 ? -1.0 : 1.0);
      return;
    }
    case ObstacleShape::kHalfSpace: {
      const double norm = o.normal.norm();
      for (int i = 0; i < o.normal.size(); ++i) grad[i] = Constant<T>(o.normal[i] / norm);
      return;
    }
  }
}

// The obstacle's natural scale of g, for the barrier's delta (transcription.cc): r^2 for a
// sphere (as for the state obstacles), half the box's thinnest side, 1 m for a half-space.
inline double ObstacleScale(const OutputObstacle& o) {
  switch (o.shape) {
    case ObstacleShape::kSphere:
      return o.radius * o.radius;
    case ObstacleShape::kBox:
      return 0.5 * (o.upper - o.lower).minCoeff();
    case ObstacleShape::kHalfSpace:
      return 1.0;
  }
  return 1.0;
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_OUTPUT_OBSTACLE_GEOMETRY_H_
