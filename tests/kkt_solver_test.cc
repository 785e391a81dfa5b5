// KktSolver against a dense solve of the exact KKT system
//     K = [ J'J + mu diag(d) + C'C   C' ]
//         [ C                        0  ]
// on a block-structured Jacobian assembled by KktAssembly, as the projected LM uses them.
#include "solver/optimizer/kkt_solver.h"

#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "solver/optimizer/kkt_assembly.h"
#include "tests/support/random_block_jacobian.h"

namespace dirtrel {
namespace {

TEST(KktSolverTest, RefinedSolveMatchesTheExactKktSystem) {
  // 8 columns: free 0..3, dependent 4..7, held by 4 constraint rows whose dependent part is
  // block bidiagonal (like the Riccati defects' P_i, P_(i+1)), so C_p is invertible.
  const int n = 8, free_rows = 5, m = 4;
  const std::vector<KktAssembly::Block> blocks = {
      {0, 2, {0, 1, 4}}, {2, 2, {2, 3, 5, 6}}, {4, 1, {7, 1}},   // J
      {5, 2, {0, 4, 5}}, {7, 2, {2, 6, 7}}};                      // C
  std::mt19937 rng(11);
  const RandomBlockJacobian jac = MakeRandomBlockJacobian(free_rows + m, n, blocks, &rng);
  const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(free_rows + m, -1.0, 1.5);
  const double delta = 1e-10, mu = 0.3;
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  d.head(4) << 1.0, 2.0, 0.5, 1.5;  // damping on the free columns only, as in the LM

  KktAssembly assembly(n, free_rows, m, blocks, delta);
  Eigen::VectorXd g, jtj_diagonal;
  assembly.Fill(jac.crs, r.data(), &g, &jtj_diagonal);
  Eigen::SparseMatrix<double>& matrix = assembly.matrix();
  for (int k = 0; k < n; ++k) matrix.valuePtr()[matrix.outerIndexPtr()[k]] += mu * d[k];

  KktSolver solver(assembly.delta());
  ASSERT_TRUE(solver.Factor(matrix));
  Eigen::VectorXd rhs(n + m);
  rhs.head(n) = -g;
  rhs.tail(m) = Eigen::VectorXd::LinSpaced(m, 0.5, -0.25);  // a nonzero b exercises v's sign
  Eigen::VectorXd xv = solver.Solve(jac.Map(), m, rhs);
  for (int step = 0; step < 2; ++step) {
    xv += solver.Solve(jac.Map(), m, rhs - KktSolver::ExactProduct(jac.Map(), m, mu, d, xv));
  }

  const Eigen::MatrixXd J = jac.dense.topRows(free_rows), C = jac.dense.bottomRows(m);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = J.transpose() * J + C.transpose() * C;
  K.topLeftCorner(n, n).diagonal() += mu * d;
  K.topRightCorner(n, m) = C.transpose();
  K.bottomLeftCorner(m, n) = C;
  const Eigen::VectorXd expected = K.fullPivLu().solve(rhs);
  // The exact product is the dense one.
  EXPECT_LT((KktSolver::ExactProduct(jac.Map(), m, mu, d, expected) - K * expected)
                .cwiseAbs()
                .maxCoeff(),
            1e-12 * K.cwiseAbs().maxCoeff() * expected.cwiseAbs().maxCoeff());
  // One solve is off by O(delta |K^-1|) and loses digits to the 1/delta scaling; each
  // refinement step shrinks the error by about that factor again, so two leave rounding.
  // 1e-9 relative is far above that rounding (about 1e-12 here) and far below an error in
  // either part (a wrong sign of v makes the refinement diverge).
  const double scale = expected.cwiseAbs().maxCoeff();
  EXPECT_LT((xv.head(n) - expected.head(n)).cwiseAbs().maxCoeff(), 1e-9 * scale)
      << "x " << xv.head(n).transpose() << "\nexpected " << expected.head(n).transpose();
  EXPECT_LT((xv.tail(m) - expected.tail(m)).cwiseAbs().maxCoeff(), 1e-9 * scale)
      << "v " << xv.tail(m).transpose() << "\nexpected " << expected.tail(m).transpose();
}

TEST(KktSolverTest, ASingularMatrixIsReportedNotFactored) {
  // A column that no residual touches and no damping reaches: a zero pivot.
  Eigen::SparseMatrix<double> singular(2, 2);
  singular.insert(0, 0) = 1.0;
  singular.insert(1, 1) = 0.0;
  singular.makeCompressed();
  KktSolver solver(1e-10);
  EXPECT_FALSE(solver.Factor(singular));
}

}  // namespace
}  // namespace dirtrel
