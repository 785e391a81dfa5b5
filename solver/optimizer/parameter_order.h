// The parameter blocks of a ceres::Problem in an order that depends on the problem alone: the
// order in which its residual blocks (in the order they were added) first use them.
//
// ceres::Problem::GetParameterBlocks lists the blocks sorted by address. A solver that lays
// out its matrix columns in that order gets an elimination order, and so the last bits of
// every step, that follow the process's heap layout: the same run could take a different
// path, and a different number of iterations, from one process to the next
// (docs/benchmarks.md, "DIRTRAN against DIRTREL: the lifted formulation").
#ifndef DIRTREL_SOLVER_CONSTRAINTS_PARAMETER_ORDER_H_
#define DIRTREL_SOLVER_CONSTRAINTS_PARAMETER_ORDER_H_

#include <vector>

#include <ceres/problem.h>

namespace dirtrel {

// Every parameter block that a residual block uses, constant ones left out, each once.
std::vector<double*> VariableBlocksInResidualOrder(const ceres::Problem& problem);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_PARAMETER_ORDER_H_
