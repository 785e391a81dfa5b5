// Bounds on the duration T = (N - 1) h, as inequalities g >= 0 in seconds:
//
//   g = [(N - 1) h - T_min,  T_max - (N - 1) h]
//
// Parameter block: h (1). The same constraint as T_min / (N - 1) <= h <= T_max / (N - 1), but
// in the duration's units: written on h, its residual (and so its PHR penalty) is N - 1 times
// smaller, (N - 1)^2 times weaker, than that of the minimum-time cost it bounds. With no
// finite input bound, nothing else stops the cost from pulling h far below h_min at the first
// penalty, where the inner solves then crawl with rho.
#ifndef DIRTREL_SOLVER_RESIDUALS_DURATION_BOUND_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_DURATION_BOUND_RESIDUAL_H_

#include <vector>

#include "dirtrel/constant.h"

namespace dirtrel {

class DurationBoundResidual {
 public:
  DurationBoundResidual(double min_duration, double max_duration, int num_intervals)
      : min_duration_(min_duration), max_duration_(max_duration), num_intervals_(num_intervals) {}

  std::vector<int> ParameterBlockSizes() const { return {1}; }
  int NumResiduals() const { return 2; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    using sdk::Constant;
    const T duration = Constant<T>(num_intervals_) * p[0][0];
    residual[0] = duration - Constant<T>(min_duration_);
    residual[1] = Constant<T>(max_duration_) - duration;
    return true;
  }

 private:
  const double min_duration_, max_duration_;
  const int num_intervals_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_DURATION_BOUND_RESIDUAL_H_
