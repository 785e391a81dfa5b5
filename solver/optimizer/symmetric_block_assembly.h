// A sparse symmetric n x n matrix summed from dense blocks, each on its own set of columns:
//     M = sum_k E_k' B_k E_k + diag(d),
// where E_k picks the columns of set k. The lower triangle's pattern (every pair of columns
// that share a set, and the diagonal) is built once; each Add scatters a dense block into it
// through precomputed value indices.
#ifndef DIRTREL_SOLVER_OPTIMIZER_SYMMETRIC_BLOCK_ASSEMBLY_H_
#define DIRTREL_SOLVER_OPTIMIZER_SYMMETRIC_BLOCK_ASSEMBLY_H_

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace dirtrel {

class SymmetricBlockAssembly {
 public:
  // `column_sets[k]`: the columns of set k (each in [0, n), no repeats).
  SymmetricBlockAssembly(int n, const std::vector<std::vector<int>>& column_sets);

  void SetZero();
  // M += E_k' B E_k; `block` is columns.size() square and symmetric (its lower triangle is
  // read).
  void Add(int set, const Eigen::MatrixXd& block);
  void AddDiagonal(const Eigen::VectorXd& d);
  void AddDiagonal(double d);

  // Column-major lower triangle of M.
  const Eigen::SparseMatrix<double>& matrix() const { return matrix_; }

 private:
  std::vector<std::vector<int>> sets_;
  std::vector<std::vector<int>> index_;  // set k: local (i, j), i >= j, at i * size + j
  std::vector<int> diagonal_;            // value index of (j, j)
  Eigen::SparseMatrix<double> matrix_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_OPTIMIZER_SYMMETRIC_BLOCK_ASSEMBLY_H_
