#include "solver/optimizer/parameter_order.h"

#include <unordered_set>

namespace dirtrel {

std::vector<double*> VariableBlocksInResidualOrder(const ceres::Problem& problem) {
  std::vector<ceres::ResidualBlockId> residuals;
  problem.GetResidualBlocks(&residuals);
  std::unordered_set<const double*> seen;
  std::vector<double*> order, blocks;
  for (ceres::ResidualBlockId id : residuals) {
    problem.GetParameterBlocksForResidualBlock(id, &blocks);
    for (double* b : blocks) {
      if (seen.insert(b).second && !problem.IsParameterBlockConstant(b)) order.push_back(b);
    }
  }
  return order;
}

}  // namespace dirtrel
