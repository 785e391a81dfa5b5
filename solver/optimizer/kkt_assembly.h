// The projected LM's linear system (projected_levenberg_marquardt.h), assembled block by block
// on a sparsity pattern that is built once.
//
// For a Jacobian [J; C] (J: the free rows, C: the constraint rows) the quasi-definite KKT system
//     [ J'J + C'C   C'        ] [ x ]   [ a ]
//     [ C           -delta I  ] [ v ] = [ b ]
// is solved by eliminating v = (C x - b) / delta, which leaves
//     (J'J + (1 + 1/delta) C'C) x = a + C'b / delta.
// This class assembles that n x n matrix's lower triangle. It is positive definite when C has
// full row rank on columns where J'J is singular (in DIRTREL: C_p is invertible), so
// CHOLMOD's Cholesky factors it (kkt_solver.h), which is cheaper than an LDL' of the whole
// (n + m) x (n + m) system.
// Every residual block contributes a dense Gram matrix J_b' J_b on its own columns, scattered
// into the fixed pattern, so that no sparse product, triplet list or pattern analysis is
// rebuilt after an accepted step.
#ifndef DIRTREL_SOLVER_CONSTRAINTS_KKT_ASSEMBLY_H_
#define DIRTREL_SOLVER_CONSTRAINTS_KKT_ASSEMBLY_H_

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <ceres/crs_matrix.h>

namespace dirtrel {

class KktAssembly {
 public:
  // One residual block: its rows [first_row, first_row + rows) of [J; C] and the columns its
  // Jacobian may fill. Blocks must not share rows.
  struct Block {
    int first_row = 0;
    int rows = 0;
    std::vector<int> columns;
  };

  // `free_rows` rows of J, then `constraint_rows` rows of C; `num_columns` variables.
  KktAssembly(int num_columns, int free_rows, int constraint_rows, std::vector<Block> blocks,
              double delta);

  // The values from `jacobian` ([J; C], every nonzero inside its block's columns); also
  // g = J' r for the first free_rows entries of `residuals`, and diag(J'J) (free rows only).
  void Fill(const ceres::CRSMatrix& jacobian, const double* residuals, Eigen::VectorXd* g,
            Eigen::VectorXd* jtj_diagonal);

  // J'J + (1 + 1/delta) C'C: column-major lower triangle, n x n; its pattern never changes,
  // and each column's first stored entry is its diagonal.
  Eigen::SparseMatrix<double>& matrix() { return matrix_; }
  // The quasi-definite regularisation the matrix was assembled with (for KktSolver).
  double delta() const { return delta_; }

 private:
  struct Layout {
    Block block;
    bool constraint = false;
    std::vector<int> gram_index;  // columns x columns of the Gram matrix -> value index, or -1
  };
  int n_, free_rows_;
  double delta_, constraint_weight_;  // constraint_weight_ = 1 + 1/delta
  std::vector<Layout> layout_;
  Eigen::SparseMatrix<double> matrix_;
  std::vector<int> local_;  // column -> position in the current block, else -1
  Eigen::MatrixXd dense_, gram_;  // scratch, reused by every block
  Eigen::VectorXd jr_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_CONSTRAINTS_KKT_ASSEMBLY_H_
