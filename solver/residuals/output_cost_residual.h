// Quadratic cost on a task-space output y = h(x) (output_terms.h), terminal or running:
//
//   g = c 1/2 (h(x) - ref)' W (h(x) - ref),   r = sqrt(c) W^1/2 (h(x) - ref),  1/2 |r|^2 = g,
//   c = h (the time step) when time weighted (a running cost), else 1.
//
// Parameter blocks: x (nx), and h (1) when time weighted. h(x) and its derivatives come from
// the robot through the output bridge (dynamics/output_bridge.h).
#ifndef DIRTREL_SOLVER_RESIDUALS_OUTPUT_COST_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_OUTPUT_COST_RESIDUAL_H_

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

#include "dirtrel/constant.h"
#include "solver/dynamics/output_bridge.h"
#include "solver/residuals/autodiff.h"

namespace dirtrel {

class OutputCostResidual {
 public:
  // sqrt_W = W^1/2 (m x m), ref (m).
  OutputCostResidual(OutputFunction output, Eigen::MatrixXd sqrt_W, Eigen::VectorXd ref,
                     bool time_weighted)
      : h_(std::move(output)),
        sqrt_W_(std::move(sqrt_W)),
        ref_(std::move(ref)),
        time_weighted_(time_weighted) {}

  static std::unique_ptr<ceres::CostFunction> Create(OutputFunction output, Eigen::MatrixXd sqrt_W,
                                                     Eigen::VectorXd ref, bool time_weighted) {
    return MakeAutoDiffCostFunction(
        OutputCostResidual(std::move(output), std::move(sqrt_W), std::move(ref), time_weighted));
  }

  std::vector<int> ParameterBlockSizes() const {
    return time_weighted_ ? std::vector<int>{h_.nx, 1} : std::vector<int>{h_.nx};
  }
  int NumResiduals() const { return h_.size; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    using sdk::Constant;
    const int m = h_.size;
    if (time_weighted_ && !(sdk::ValueOf(p[1][0]) > 0.0)) return false;  // sqrt(h)
    std::vector<T> y(m);
    if (!EvaluateOutput(h_, p[0], y.data())) return false;
    const T scale = time_weighted_ ? sqrt(p[1][0]) : Constant<T>(1.0);
    for (int i = 0; i < m; ++i) {
      T s = Constant<T>(0.0);
      for (int j = 0; j < m; ++j) s += Constant<T>(sqrt_W_(i, j)) * (y[j] - Constant<T>(ref_[j]));
      residual[i] = scale * s;
    }
    return true;
  }

 private:
  const OutputFunction h_;
  const Eigen::MatrixXd sqrt_W_;
  const Eigen::VectorXd ref_;
  const bool time_weighted_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_OUTPUT_COST_RESIDUAL_H_
