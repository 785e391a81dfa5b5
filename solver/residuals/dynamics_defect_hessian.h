// The exact Hessian of a dynamics defect's weighted sum lambda' c_i (dynamics_defect_residual.h)
// over (x_i, u_i, h, x_{i+1}), by nested forward mode (nested_jet_hessian.h) through the
// plugin's second derivatives (RobotModel::Hessian).
#ifndef DIRTREL_SOLVER_RESIDUALS_DYNAMICS_DEFECT_HESSIAN_H_
#define DIRTREL_SOLVER_RESIDUALS_DYNAMICS_DEFECT_HESSIAN_H_

#include <memory>

#include "solver/residuals/dynamics_defect_residual.h"
#include "solver/residuals/weighted_hessian.h"

namespace dirtrel {

std::shared_ptr<const WeightedHessian> MakeDynamicsDefectHessian(DynamicsDefectResidual defect);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_RESIDUALS_DYNAMICS_DEFECT_HESSIAN_H_
