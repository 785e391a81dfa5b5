#include "solver/residuals/dynamics_defect_hessian.h"

#include <utility>

#include "solver/residuals/nested_jet_hessian.h"

namespace dirtrel {

std::shared_ptr<const WeightedHessian> MakeDynamicsDefectHessian(DynamicsDefectResidual defect) {
  return std::make_shared<NestedJetHessian<DynamicsDefectResidual>>(std::move(defect));
}

}  // namespace dirtrel
