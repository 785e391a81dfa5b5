// A part 1/2 |r(y)|^2 of a least-squares objective whose Jacobian J is dense and costly to form,
// but whose gradient J'r is cheap (one adjoint sweep): the reduced formulation's robust terms
// (reduced_robust_part.h). StructuredQuasiNewton models its curvature by BFGS updates.
#ifndef DIRTREL_SOLVER_OPTIMIZER_DENSE_RESIDUAL_PART_H_
#define DIRTREL_SOLVER_OPTIMIZER_DENSE_RESIDUAL_PART_H_

#include <Eigen/Core>

namespace dirtrel {

class DenseResidualPart {
 public:
  virtual ~DenseResidualPart() = default;
  // At the problem's current parameter values: 1/2 |r|^2, and J'r (the solver's column order)
  // if `gradient` is not null. False if r cannot be evaluated there.
  virtual bool Evaluate(double* cost, Eigen::VectorXd* gradient) = 0;
  // J'J at the current parameter values: the Gauss-Newton curvature that starts the model.
  virtual bool GaussNewton(Eigen::MatrixXd* JtJ) = 0;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OPTIMIZER_DENSE_RESIDUAL_PART_H_
