// The log-barrier residual of an inequality g >= 0 (docs/design.md: constraints):
//
//   r = sqrt(2 mu phi(t)),  t = g / delta,  phi(t) = t - 1 - ln t  for 0 < t < 1,  0 for t >= 1
//
// phi >= 0 is C1 at t = 1 and infinite as g -> 0+, so 1/2 r^2 = mu phi(t) is a barrier that
// vanishes where the constraint is slack by more than delta. With d = t - 1,
// 2 phi = d^2 q(d), q(d) = 2 (d - ln t) / d^2, so r = sqrt(mu) (-d) sqrt(q(d)); q is smooth
// (q(0) = 1), and a series for small |d| avoids the cancellation in d - ln t. (ln t, not
// log1p(d): t - 1 rounds for small t, and is exactly -1 below t ~ 1e-16.)
// LogBarrierResidual returns false at g <= 0, so Ceres rejects any step that leaves the
// feasible set.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_LOG_BARRIER_H_
#define DIRTREL_SOLVER_CONSTRAINTS_LOG_BARRIER_H_

#include <cmath>

#include "dirtrel/constant.h"

namespace dirtrel {

// sqrt(2 phi(t)) for t > 0; false for t <= 0.
template <typename T>
bool LogBarrierResidual(const T& t, T* r) {
  using sdk::Constant;
  const double tv = sdk::ValueOf(t);
  if (!(tv > 0.0)) return false;
  if (tv >= 1.0) {
    *r = Constant<T>(0.0);
    return true;
  }
  const T d = t - Constant<T>(1.0);
  T q;
  if (std::abs(sdk::ValueOf(d)) < 1e-3) {
    // 2 sum_{k>=2} (-1)^k d^(k-2) / k, truncated after d^4 (error < 1e-15 for |d| < 1e-3).
    q = Constant<T>(1.0) +
        d * (Constant<T>(-2.0 / 3.0) +
             d * (Constant<T>(0.5) + d * (Constant<T>(-0.4) + d * Constant<T>(1.0 / 3.0))));
  } else {
    q = Constant<T>(2.0) * (d - log(t)) / (d * d);
  }
  *r = -d * sqrt(q);
  return true;
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_LOG_BARRIER_H_
