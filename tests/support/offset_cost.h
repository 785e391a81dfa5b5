// Test support: the one-variable constraint c = x - target (an equality, or g = x - target >= 0
// as an inequality), for the outer loop's tests on problems whose answer is known by hand.
#ifndef DIRTREL_TESTS_SUPPORT_OFFSET_COST_H_
#define DIRTREL_TESTS_SUPPORT_OFFSET_COST_H_

#include <memory>

#include <ceres/autodiff_cost_function.h>

namespace dirtrel {
namespace testing_support {

struct Offset {
  double target;
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] - T(target);
    return true;
  }
};

inline std::unique_ptr<ceres::CostFunction> OffsetCost(double target) {
  return std::make_unique<ceres::AutoDiffCostFunction<Offset, 1, 1>>(new Offset{target});
}

}  // namespace testing_support
}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_OFFSET_COST_H_
