// Equality constraint on a task-space output y = h(x) (output_terms.h), e.g. the end effector
// at a target or at rest:
//
//   c = h(x) - value                                   (m residuals)
//
// Parameter block: x (nx). The augmented Lagrangian wraps it like the boundary states.
#ifndef DIRTREL_SOLVER_RESIDUALS_OUTPUT_EQUALITY_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_OUTPUT_EQUALITY_RESIDUAL_H_

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

#include "dirtrel/constant.h"
#include "solver/dynamics/output_bridge.h"
#include "solver/residuals/autodiff.h"

namespace dirtrel {

class OutputEqualityResidual {
 public:
  OutputEqualityResidual(OutputFunction output, Eigen::VectorXd value)
      : h_(std::move(output)), value_(std::move(value)) {}

  static std::unique_ptr<ceres::CostFunction> Create(OutputFunction output, Eigen::VectorXd value) {
    return MakeAutoDiffCostFunction(OutputEqualityResidual(std::move(output), std::move(value)));
  }

  std::vector<int> ParameterBlockSizes() const { return {h_.nx}; }
  int NumResiduals() const { return h_.size; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    if (!EvaluateOutput(h_, p[0], residual)) return false;
    for (int i = 0; i < h_.size; ++i) residual[i] -= sdk::Constant<T>(value_[i]);
    return true;
  }

 private:
  const OutputFunction h_;
  const Eigen::VectorXd value_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_OUTPUT_EQUALITY_RESIDUAL_H_
