// Terminal robust cost (docs/design.md: funnel):
//
//   Tr(Q_N^l E_N) = |Q_N^l^1/2 S_N|_F^2,   r = sqrt(2 w) Q_N^l^1/2 S_N      (nx c residuals)
//
// Parameter block: S_N (nx c, row-major).
#ifndef DIRTREL_SOLVER_RESIDUALS_TERMINAL_FUNNEL_COST_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_TERMINAL_FUNNEL_COST_RESIDUAL_H_

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "dirtrel/constant.h"

namespace dirtrel {

class TerminalFunnelCostResidual {
 public:
  TerminalFunnelCostResidual(Eigen::MatrixXd sqrt_QNl, int columns, double weight)
      : sqrt_QNl_(std::move(sqrt_QNl)), columns_(columns), scale_(std::sqrt(2.0 * weight)) {}

  std::vector<int> ParameterBlockSizes() const { return {int(sqrt_QNl_.rows()) * columns_}; }
  int NumResiduals() const { return int(sqrt_QNl_.rows()) * columns_; }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    using sdk::Constant;
    const int nx = int(sqrt_QNl_.rows());
    for (int row = 0; row < nx; ++row) {
      for (int c = 0; c < columns_; ++c) {
        T s = Constant<T>(0.0);
        for (int k = 0; k < nx; ++k) s += Constant<T>(sqrt_QNl_(row, k)) * p[0][k * columns_ + c];
        residual[row * columns_ + c] = Constant<T>(scale_) * s;
      }
    }
    return true;
  }

 private:
  const Eigen::MatrixXd sqrt_QNl_;
  const int columns_;
  const double scale_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_TERMINAL_FUNNEL_COST_RESIDUAL_H_
