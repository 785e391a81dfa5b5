#include "solver/constraints/parameter_snapshot.h"

#include <algorithm>

namespace dirtrel {

std::vector<double> Snapshot(const ceres::Problem& problem) {
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  std::vector<double> values;
  for (double* b : blocks) {
    const int n = problem.ParameterBlockSize(b);
    values.insert(values.end(), b, b + n);
  }
  return values;
}

void Restore(const ceres::Problem& problem, const std::vector<double>& values) {
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  size_t k = 0;
  for (double* b : blocks) {
    const size_t n = size_t(problem.ParameterBlockSize(b));
    std::copy(values.begin() + long(k), values.begin() + long(k + n), b);
    k += n;
  }
}

}  // namespace dirtrel
