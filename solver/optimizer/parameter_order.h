// The parameter blocks of a ceres::Problem in an order that depends on the problem alone: the
// order in which its residual blocks (in the order they were added) first use them.
//
// ceres::Problem::GetParameterBlocks lists the blocks sorted by address. A solver that lays
// out its matrix columns in that order gets an elimination order, and so the last bits of
// every step, that follow the process's heap layout: the projected LM took 798 or 852 inner
// iterations on the cart-pole at N = 51 depending on whether --out already existed.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_PARAMETER_ORDER_H_
#define DIRTREL_SOLVER_CONSTRAINTS_PARAMETER_ORDER_H_

#include <vector>

#include <ceres/problem.h>

namespace dirtrel {

// Every parameter block that a residual block uses, constant ones left out, each once.
std::vector<double*> VariableBlocksInResidualOrder(const ceres::Problem& problem);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_PARAMETER_ORDER_H_
