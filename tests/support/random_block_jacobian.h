// A random block-structured Jacobian for the KKT tests: uniform values in [-2, 2] on each
// block's rows and columns, drawn block by block, row by row, column by column from `rng`;
// as ceres::CRSMatrix (what KktAssembly reads) and dense (for the straightforward products).
#ifndef DIRTREL_TESTS_SUPPORT_RANDOM_BLOCK_JACOBIAN_H_
#define DIRTREL_TESTS_SUPPORT_RANDOM_BLOCK_JACOBIAN_H_

#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <ceres/crs_matrix.h>

#include "solver/optimizer/kkt_assembly.h"

namespace dirtrel {

struct RandomBlockJacobian {
  ceres::CRSMatrix crs;
  Eigen::MatrixXd dense;
  Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor, int>> Map() const {
    return {crs.num_rows, crs.num_cols, Eigen::Index(crs.values.size()), crs.rows.data(),
            crs.cols.data(), crs.values.data()};
  }
};

inline RandomBlockJacobian MakeRandomBlockJacobian(
    int rows, int columns, const std::vector<KktAssembly::Block>& blocks, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  RandomBlockJacobian j;
  j.crs.num_rows = rows;
  j.crs.num_cols = columns;
  j.crs.rows.push_back(0);
  j.dense = Eigen::MatrixXd::Zero(rows, columns);
  for (const auto& b : blocks) {
    for (int i = 0; i < b.rows; ++i) {
      for (int c : b.columns) {
        const double v = u(*rng);
        j.dense(b.first_row + i, c) = v;
        j.crs.cols.push_back(c);
        j.crs.values.push_back(v);
      }
      j.crs.rows.push_back(int(j.crs.cols.size()));
    }
  }
  return j;
}

}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_RANDOM_BLOCK_JACOBIAN_H_
