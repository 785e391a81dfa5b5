// The fraction-to-the-boundary rule of interior-point methods: the largest step length
//
//   alpha in (0, 1]   with   v + alpha dv >= (1 - tau) v,
//
// for a positive vector v (slacks or their multipliers) and a step dv.
#ifndef DIRTREL_SOLVER_OPTIMIZER_FRACTION_TO_BOUNDARY_H_
#define DIRTREL_SOLVER_OPTIMIZER_FRACTION_TO_BOUNDARY_H_

#include <algorithm>

#include <Eigen/Core>

namespace dirtrel {

inline double FractionToBoundary(const Eigen::VectorXd& v, const Eigen::VectorXd& dv, double tau) {
  double alpha = 1.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (dv[i] < 0.0) alpha = std::min(alpha, -tau * v[i] / dv[i]);
  }
  return alpha;
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OPTIMIZER_FRACTION_TO_BOUNDARY_H_
