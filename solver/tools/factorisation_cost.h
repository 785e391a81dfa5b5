// The cost of one Gauss-Newton linear solve on a problem's sparsity: the normal matrix
// J'J + I formed from its Jacobian, analysed by CHOLMOD with AMD (the ordering Ceres 2.1's
// SPARSE_NORMAL_CHOLESKY asks for) and factored numerically. The flop counts are CHOLMOD's
// own (cholmod_common::fl after the analysis) and the count of multiply-adds in J'J, so the
// time that a normal-equations Cholesky solve of this sparsity and ordering needs, however it
// is written, is bounded below by flops / the BLAS's dense rate (DenseFactorisationRate).
#ifndef DIRTREL_SOLVER_TOOLS_FACTORISATION_COST_H_
#define DIRTREL_SOLVER_TOOLS_FACTORISATION_COST_H_

#include <ceres/problem.h>

namespace dirtrel {

struct FactorisationCost {
  int unknowns = 0, rows = 0;
  long long jacobian_nonzeros = 0;
  double normal_flops = 0;  // 2 sum_r nnz_r (nnz_r + 1) / 2: the lower triangle of J'J
  double factor_flops = 0;  // CHOLMOD's count for the numeric factorisation
  double factor_nonzeros = 0;  // nnz(L)
  double factor_seconds = 0;   // fastest of `repeats` numeric factorisations
};

// At the problem's current parameter values. Throws std::runtime_error if the evaluation or
// the factorisation fails.
FactorisationCost MeasureFactorisation(ceres::Problem& problem, int repeats);

// Flops per second of CHOLMOD's factorisation of a dense n x n SPD matrix (the same supernodal
// path and BLAS as above), fastest of `repeats`.
double DenseFactorisationRate(int n, int repeats);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_TOOLS_FACTORISATION_COST_H_
