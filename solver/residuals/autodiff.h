// Wraps a residual functor in ceres::DynamicAutoDiffCostFunction.
//
// A functor has the DynamicAutoDiffCostFunction signature
//   template <typename T> bool operator()(T const* const* parameters, T* residuals) const;
// plus ParameterBlockSizes() and NumResiduals(). Dimensions are known only at run time, so
// every block is dynamic; kAutodiffStride is the number of derivative lanes per pass (the
// functor runs ceil(num_parameters / stride) times per Jacobian evaluation). It was chosen by
// measurement (`dirtrel_benchmark --mode=stride`, docs/benchmarks.md): against stride 8,
// stride 16 took 0.81x on the dynamics defect (10 parameters, one pass), 0.95x on the robust
// state bounds (48) and 0.83-0.87x on the autodiffed lifted blocks (167-173); stride 4 was
// faster still on the large blocks (0.71-0.75x) but slower on the small ones (1.06-1.11x),
// which are the ones every solve evaluates, and stride 32 was slower everywhere.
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
