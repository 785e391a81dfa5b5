// A task-space output kept out of an obstacle at knot i, as an inequality g >= 0:
//
//   g = g_o(h(x_i))      with g_o of the sphere, box or half-space (output_obstacle_geometry.h)
//
// Parameter block: x_i (nx).
#ifndef DIRTREL_SOLVER_RESIDUALS_OUTPUT_OBSTACLE_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_OUTPUT_OBSTACLE_RESIDUAL_H_

#include <ceres/cost_function.h>

#include <memory>
#include <utility>
#include <vector>

#include "solver/dynamics/output_bridge.h"
#include "solver/output_terms.h"
#include "solver/residuals/autodiff.h"
#include "solver/residuals/output_obstacle_geometry.h"

namespace dirtrel {

class OutputObstacleResidual {
 public:
  OutputObstacleResidual(OutputFunction output, OutputObstacle obstacle)
      : h_(std::move(output)), o_(std::move(obstacle)) {}

  static std::unique_ptr<ceres::CostFunction> Create(OutputFunction output,
                                                     OutputObstacle obstacle) {
    return MakeAutoDiffCostFunction(OutputObstacleResidual(std::move(output), std::move(obstacle)));
  }

  std::vector<int> ParameterBlockSizes() const { return {h_.nx}; }
  int NumResiduals() const { return 1; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    std::vector<T> y(h_.size);
    if (!EvaluateOutput(h_, p[0], y.data())) return false;
    residual[0] = ObstacleValue(o_, y.data());
    return true;
  }

 private:
  const OutputFunction h_;
  const OutputObstacle o_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_OUTPUT_OBSTACLE_RESIDUAL_H_
