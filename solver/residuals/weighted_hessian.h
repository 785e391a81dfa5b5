// The exact second derivative of a residual block's weighted sum,
//
//   H(y) = sum_i w_i d^2 r_i / dy^2,
//
// over all the block's coordinates y (its parameter blocks' entries, stacked in the order of
// the blocks; constant ones included). A block that has one gives it to the Newton solvers
// (nlp_blocks.h), which otherwise difference its Jacobian.
#ifndef DIRTREL_SOLVER_RESIDUALS_WEIGHTED_HESSIAN_H_
#define DIRTREL_SOLVER_RESIDUALS_WEIGHTED_HESSIAN_H_

#include <Eigen/Core>

namespace dirtrel {

class WeightedHessian {
 public:
  virtual ~WeightedHessian() = default;
  // H at the parameter blocks' values, with w one weight per residual; false if the block
  // cannot be evaluated there.
  virtual bool Evaluate(double const* const* parameters, const double* w,
                        Eigen::MatrixXd* hessian) const = 0;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_WEIGHTED_HESSIAN_H_
