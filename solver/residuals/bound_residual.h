// Box bounds on one vector (a knot's state or an interval's input), as inequalities g >= 0:
//
//   g = [v_j - lower_j  (if lower_j is finite),  upper_j - v_j  (if upper_j is finite)]
//       for j = 0..n-1, interleaved per component, lower before upper (bound_terms.h)
//
// Parameter block: v (n). Components with no finite bound contribute no residual. The
// augmented Lagrangian (PHR) or the log barrier wraps it (constraints/inequality_residual.h).
// Input bounds are not Ceres parameter bounds: with hard bounds LM stalls in infeasible local
// minima with the inputs pinned at the limits (docs/design.md: convergence).
#ifndef DIRTREL_SOLVER_RESIDUALS_BOUND_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_BOUND_RESIDUAL_H_

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "dirtrel/constant.h"
#include "solver/residuals/bound_terms.h"

namespace dirtrel {

class BoundResidual {
 public:
  BoundResidual(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
      : n_(int(lower.size())), terms_(FiniteBoundTerms(lower, upper)) {}

  std::vector<int> ParameterBlockSizes() const { return {n_}; }
  int NumResiduals() const { return int(terms_.size()); }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    using sdk::Constant;
    for (size_t k = 0; k < terms_.size(); ++k) {
      const BoundTerm& t = terms_[k];
      residual[k] = Constant<T>(t.sign) * (p[0][t.index] - Constant<T>(t.bound));
    }
    return true;
  }

 private:
  const int n_;
  const std::vector<BoundTerm> terms_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_BOUND_RESIDUAL_H_
