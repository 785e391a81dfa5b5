// dirtrel_benchmark --mode=sweep: the reduced formulation's sweeps (reduced/reduced_funnel.h)
// against N and nx, on random linear systems (nu = max(1, nx / 3), nw = 3, E_1 = 0).
//
// For each (nx, N) it times, as the median of `repeats` calls:
//   blocks     ReducedFunnel::Evaluate with Jacobians: the recursions and every lifted
//              block's residual and Jacobian;
//   gradient   one adjoint sweep, J' w (the gradient of any weighted sum of the outputs);
//   tangent    one tangent sweep, J v;
// and prints the log-log slopes of each against N (at nx = 4) and against nx (at N = 101).
#ifndef DIRTREL_SOLVER_TOOLS_SWEEP_BENCHMARK_H_
#define DIRTREL_SOLVER_TOOLS_SWEEP_BENCHMARK_H_

#include <vector>

namespace dirtrel {

int SweepMode(const std::vector<int>& knots, const std::vector<int>& states, int repeats);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_TOOLS_SWEEP_BENCHMARK_H_
