// Wraps a residual functor in ceres::DynamicAutoDiffCostFunction.
//
// A functor has the DynamicAutoDiffCostFunction signature
//   template <typename T> bool operator()(T const* const* parameters, T* residuals) const;
// plus ParameterBlockSizes() and NumResiduals(). Dimensions are known only at run time, so
// every block is dynamic; kAutodiffStride is the number of derivative lanes per pass (the
// functor runs ceil(num_parameters / stride) times per Jacobian evaluation). Small strides
// waste passes on large blocks, large ones waste lanes on small blocks; the stride is the
// one that is fastest on the small blocks that every solve evaluates (the dynamics defects,
// the bounds), chosen by `dirtrel_benchmark --mode=stride` (docs/benchmarks.md has the table).
#ifndef DIRTREL_SOLVER_RESIDUALS_AUTODIFF_H_
#define DIRTREL_SOLVER_RESIDUALS_AUTODIFF_H_

#include <memory>
#include <utility>

#include <ceres/dynamic_autodiff_cost_function.h>

namespace dirtrel {

constexpr int kAutodiffStride = 16;

// With an explicit stride (the benchmark compares several).
template <int Stride, class Functor>
std::unique_ptr<ceres::CostFunction> MakeAutoDiffCostFunctionWithStride(Functor functor) {
  auto owned = std::make_unique<Functor>(std::move(functor));
  const Functor& f = *owned;
  auto cost = std::make_unique<ceres::DynamicAutoDiffCostFunction<Functor, Stride>>(
      owned.release());  // Ceres takes ownership of the functor.
  for (int size : f.ParameterBlockSizes()) cost->AddParameterBlock(size);
  cost->SetNumResiduals(f.NumResiduals());
  return cost;
}

template <class Functor>
std::unique_ptr<ceres::CostFunction> MakeAutoDiffCostFunction(Functor functor) {
  return MakeAutoDiffCostFunctionWithStride<kAutodiffStride>(std::move(functor));
}

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_AUTODIFF_H_
