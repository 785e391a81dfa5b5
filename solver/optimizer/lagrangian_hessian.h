// The Hessian of the Lagrangian of an NlpBlocks program (nlp_blocks.h),
//     L = sigma f + lambda_c' c + lambda_g' g,
// at the blocks' last evaluation, summed block by block into a SymmetricBlockAssembly whose
// column sets are the blocks' columns, in block order:
//     cost block b        sigma (J_b' J_b + sum_i r_i grad^2 r_i)
//     constraint block b  lambda_b' grad^2 (c_b or g_b)
// The second-order parts come from NlpBlocks::BlockHessian and are skipped where the weights
// are all 0. `extra`, if given, adds to each block's matrix before it is scattered (the
// interior-point method's J_c' J_c / delta_c and J_g' Sigma J_g).
#ifndef DIRTREL_SOLVER_OPTIMIZER_LAGRANGIAN_HESSIAN_H_
#define DIRTREL_SOLVER_OPTIMIZER_LAGRANGIAN_HESSIAN_H_

#include <functional>

#include <Eigen/Core>

#include "solver/optimizer/nlp_blocks.h"
#include "solver/optimizer/symmetric_block_assembly.h"

namespace dirtrel {

using BlockMatrixTerm = std::function<void(const NlpBlocks::Block&, Eigen::MatrixXd*)>;

// Sets `assembly` to the Hessian. False if a block's Hessian cannot be evaluated.
bool AssembleLagrangianHessian(const NlpBlocks& nlp, double sigma, const Eigen::VectorXd& lambda_c,
                               const Eigen::VectorXd& lambda_g, const BlockMatrixTerm& extra,
                               SymmetricBlockAssembly* assembly);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OPTIMIZER_LAGRANGIAN_HESSIAN_H_
