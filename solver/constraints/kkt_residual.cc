#include "solver/constraints/kkt_residual.h"

#include <cmath>
#include <limits>
#include <vector>

#include <ceres/problem.h>

namespace dirtrel {

KktResidual MeasureKktResidual(PenalizedProblem* pp, const ViolationReport& v) {
  KktResidual k;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  k.stationarity = k.complementarity = nan;
  k.feasibility = v.max();
  if (v.evaluation_failed) return k;
  const PenaltyState& state = pp->state();
  const bool barrier = state.inequality_mode == InequalityMode::kBarrier;
  double largest = 0.0, complementarity = 0.0;
  std::vector<double> values;
  for (int b = 0; b < pp->NumConstraintBlocks(); ++b) {
    const ConstraintBlock& block = pp->constraint_block(b);
    if (block.projected) return k;
    values.resize(size_t(block.size));
    if (!block.evaluate(values.data())) return k;
    for (int i = 0; i < block.size; ++i) {
      const double g = values[size_t(i)];
      double lhat;
      if (block.kind == ConstraintKind::kEquality) {
        lhat = block.lambda[size_t(i)] + block.rho * g;
      } else {
        const double delta = block.delta.empty() ? 1.0 : block.delta[size_t(i)];
        if (barrier) {
          lhat = g < delta ? state.mu * (delta / g - 1.0) / delta : 0.0;
        } else {
          lhat = std::max(
              0.0, block.lambda[size_t(i)] - block.rho * (g - state.inequality_shift * delta));
        }
        complementarity = std::max(complementarity, std::abs(lhat * g));
      }
      largest = std::max(largest, std::abs(lhat));
    }
  }
  ceres::Problem& problem = pp->problem();
  ceres::Problem::EvaluateOptions options;
  std::vector<double*> all;
  problem.GetParameterBlocks(&all);
  for (double* block : all) {
    if (!problem.IsParameterBlockConstant(block)) options.parameter_blocks.push_back(block);
  }
  double cost = 0.0;
  std::vector<double> gradient;
  if (!problem.Evaluate(options, &cost, nullptr, &gradient, nullptr)) return k;
  double stationarity = 0.0;
  size_t at = 0;
  for (double* block : options.parameter_blocks) {
    const int size = problem.ParameterBlockSize(block);
    for (int j = 0; j < size; ++j, ++at) {
      const double lower = problem.GetParameterLowerBound(block, j);
      const double upper = problem.GetParameterUpperBound(block, j);
      double d = gradient[at];
      // A descent step -d that leaves through an active bound is not available.
      if (d > 0.0 && block[j] <= lower + 1e-8 * (1.0 + std::abs(lower))) d = 0.0;
      if (d < 0.0 && block[j] >= upper - 1e-8 * (1.0 + std::abs(upper))) d = 0.0;
      stationarity = std::max(stationarity, std::abs(d));
    }
  }
  k.multiplier_scale = std::max(1.0, largest / 100.0);
  k.stationarity = stationarity / k.multiplier_scale;
  k.complementarity = complementarity;
  k.measured = std::isfinite(k.stationarity);
  return k;
}

}  // namespace dirtrel
