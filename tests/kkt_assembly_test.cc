// KktAssembly against the eliminated quasi-definite KKT matrix formed the straightforward way,
// with dense products: J'J + (1 + 1/delta) C'C (lower triangle), g = J'r and diag(J'J).
#include "solver/optimizer/kkt_assembly.h"

#include <random>

#include <gtest/gtest.h>

#include "tests/support/random_block_jacobian.h"

namespace dirtrel {
namespace {

TEST(KktAssemblyTest, MatchesTheSparseProductsOnABlockStructuredJacobian) {
  // 7 columns; blocks overlap in columns (like knots sharing x_i) but not in rows. The first
  // three blocks are J (5 rows), the last two C (3 rows).
  const int n = 7, free_rows = 5, m = 3;
  std::vector<KktAssembly::Block> blocks = {
      {0, 2, {0, 1, 2}}, {2, 1, {2, 3}}, {3, 2, {6, 4, 5}}, {5, 2, {1, 3, 4}}, {7, 1, {5, 6}}};
  std::mt19937 rng(7);
  const RandomBlockJacobian jac = MakeRandomBlockJacobian(free_rows + m, n, blocks, &rng);
  const ceres::CRSMatrix& crs = jac.crs;
  const Eigen::MatrixXd& dense = jac.dense;
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::VectorXd r(free_rows + m);
  for (int i = 0; i < r.size(); ++i) r[i] = u(rng);
  const double delta = 1e-3;

  KktAssembly assembly(n, free_rows, m, blocks, delta);
  Eigen::VectorXd g, jtj_diagonal;
  // Twice: the second fill must not accumulate onto the first.
  assembly.Fill(crs, r.data(), &g, &jtj_diagonal);
  assembly.Fill(crs, r.data(), &g, &jtj_diagonal);

  const Eigen::MatrixXd J = dense.topRows(free_rows), C = dense.bottomRows(m);
  const Eigen::MatrixXd expected =
      J.transpose() * J + (1.0 + 1.0 / delta) * C.transpose() * C;
  const Eigen::MatrixXd lower = expected.triangularView<Eigen::Lower>();
  const Eigen::MatrixXd got = Eigen::MatrixXd(assembly.matrix());
  // Sums of a few products of numbers below 2 in magnitude, the C'C ones times 1001: rounding
  // is below 1e-13 relative to the largest entry.
  EXPECT_LT((got - lower).cwiseAbs().maxCoeff(), 1e-13 * lower.cwiseAbs().maxCoeff())
      << "got\n" << got << "\nexpected\n" << lower;
  EXPECT_LT((g - J.transpose() * r.head(free_rows)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((jtj_diagonal - (J.transpose() * J).diagonal()).cwiseAbs().maxCoeff(), 1e-13);
  // Each column's first stored entry is its diagonal (the solver writes the damping there).
  const auto& kkt = assembly.matrix();
  for (int j = 0; j < n; ++j) {
    EXPECT_EQ(kkt.innerIndexPtr()[kkt.outerIndexPtr()[j]], j) << "column " << j;
  }
}

// Blocks over every column (the reduced formulation's robust terms) that follow each other
// are merged into one Gram matrix, formed by a symmetric rank update; the columns in a
// non-monotone order, a local block between them and a spanning constraint block after them.
TEST(KktAssemblyTest, MergedBlocksOverEveryColumnMatchTheDenseProducts) {
  const int n = 5, free_rows = 8, m = 2;
  const std::vector<int> all = {3, 0, 4, 2, 1};
  std::vector<KktAssembly::Block> blocks = {
      {0, 2, all}, {2, 3, all}, {5, 1, {1, 2}}, {6, 2, all}, {8, 2, all}};
  std::mt19937 rng(11);
  const RandomBlockJacobian jac = MakeRandomBlockJacobian(free_rows + m, n, blocks, &rng);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::VectorXd r(free_rows + m);
  for (int i = 0; i < r.size(); ++i) r[i] = u(rng);
  const double delta = 1e-3;
  KktAssembly assembly(n, free_rows, m, blocks, delta);
  Eigen::VectorXd g, jtj_diagonal;
  assembly.Fill(jac.crs, r.data(), &g, &jtj_diagonal);
  const Eigen::MatrixXd J = jac.dense.topRows(free_rows), C = jac.dense.bottomRows(m);
  const Eigen::MatrixXd lower =
      (J.transpose() * J + (1.0 + 1.0 / delta) * C.transpose() * C).triangularView<Eigen::Lower>();
  // As above: sums of a few products of numbers below 2, the C'C ones times 1001.
  EXPECT_LT((Eigen::MatrixXd(assembly.matrix()) - lower).cwiseAbs().maxCoeff(),
            1e-13 * lower.cwiseAbs().maxCoeff());
  EXPECT_LT((g - J.transpose() * r.head(free_rows)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((jtj_diagonal - (J.transpose() * J).diagonal()).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(KktAssemblyTest, AnEntryOutsideItsBlockIsAnError) {
  std::vector<KktAssembly::Block> blocks = {{0, 1, {0}}};
  KktAssembly assembly(2, 1, 0, blocks, 1e-3);
  ceres::CRSMatrix crs;
  crs.num_rows = 1;
  crs.num_cols = 2;
  crs.rows = {0, 1};
  crs.cols = {1};  // column 1 is not block 0's
  crs.values = {1.0};
  const double r = 0.0;
  Eigen::VectorXd g, d;
  EXPECT_THROW(assembly.Fill(crs, &r, &g, &d), std::logic_error);
}

}  // namespace
}  // namespace dirtrel
