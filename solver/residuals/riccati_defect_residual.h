// Riccati defect of interval i (docs/design.md: lifting; paper eq. 13 with P lifted):
//
//   c_i = pack(P_i) - pack(Q + K_i' R K_i + Acl_i' P_{i+1} Acl_i)          (nx (nx+1)/2)
//   K_i = (R + B_i' P_{i+1} B_i)^-1 B_i' P_{i+1} A_i,   Acl_i = A_i - B_i K_i
//
// Parameter blocks: x_i (nx), u_i (nu), h (1), P_{i+1} (packed), P_i (packed). A_i, B_i come
// from the linearisation cache through the first-order bridge, so this block touches one knot
// pair and the Jacobian stays block-banded. An equality constraint.
#ifndef DIRTREL_SOLVER_RESIDUALS_RICCATI_DEFECT_RESIDUAL_H_
#define DIRTREL_SOLVER_RESIDUALS_RICCATI_DEFECT_RESIDUAL_H_

#include <memory>
#include <vector>

#include <ceres/cost_function.h>

#include "solver/residuals/closed_loop.h"

namespace dirtrel {

class RiccatiDefectResidual {
 public:
  RiccatiDefectResidual(std::shared_ptr<const LinearizationCache> cache, int knot,
                        Eigen::MatrixXd Q, Eigen::MatrixXd R)
      : cache_(std::move(cache)), knot_(knot), Q_(std::move(Q)), R_(std::move(R)) {}

  std::vector<int> ParameterBlockSizes() const {
    const int nx = cache_->nx(), np = PackedSize(nx);
    return {nx, cache_->nu(), 1, np, np};
  }
  int NumResiduals() const { return PackedSize(cache_->nx()); }

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    ClosedLoop<T> cl;
    if (!EvaluateClosedLoop<T>(*cache_, knot_, R_, p, &cl)) return false;
    const DynMatrix<T> Acl = cl.A - cl.B * cl.K;
    const DynMatrix<T> predicted = Q_.template cast<T>() +
                                   cl.K.transpose() * R_.template cast<T>() * cl.K +
                                   Acl.transpose() * cl.P_next * Acl;
    const DynMatrix<T> sym = (predicted + predicted.transpose()) * sdk::Constant<T>(0.5);
    PackSymmetric(sym, residual);
    for (int k = 0; k < NumResiduals(); ++k) residual[k] = p[4][k] - residual[k];
    return true;
  }

 protected:  // shared with RiccatiDefectCostFunction below, which derives from this functor
  const std::shared_ptr<const LinearizationCache> cache_;
  const int knot_;
  const Eigen::MatrixXd Q_, R_;
};

// The same block with analytic Jacobians (closed_loop_derivatives.h), for speed. K minimises
// Q + K'RK + (A - BK)' P (A - BK), so by the envelope theorem its derivative drops out:
//   d pred = dAcl0' P Acl + Acl' P dAcl0 + Acl' dP Acl,   dAcl0 = dA - dB K.
// Agrees with the autodiffed functor above to rounding (tests/riccati_defect_residual_test.cc).
class RiccatiDefectCostFunction final : public ceres::CostFunction, private RiccatiDefectResidual {
 public:
  RiccatiDefectCostFunction(std::shared_ptr<const LinearizationCache> cache, int knot,
                            Eigen::MatrixXd Q, Eigen::MatrixXd R);
  bool Evaluate(double const* const* p, double* residual, double** jacobians) const override;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_RICCATI_DEFECT_RESIDUAL_H_
