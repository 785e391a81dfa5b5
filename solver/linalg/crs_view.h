// A ceres::CRSMatrix (what ceres::Problem::Evaluate returns as the Jacobian; its column
// indices are sorted within each row) viewed as an Eigen row-major sparse matrix, without
// copying. `values` replaces the matrix's own values (same length, same pattern).
#ifndef DIRTREL_SOLVER_LINALG_CRS_VIEW_H_
#define DIRTREL_SOLVER_LINALG_CRS_VIEW_H_

#include <vector>

#include <Eigen/SparseCore>
#include <ceres/crs_matrix.h>

namespace dirtrel {

using CrsMap = Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor, int>>;

inline CrsMap CrsView(const ceres::CRSMatrix& m, const std::vector<double>& values) {
  return {m.num_rows, m.num_cols, Eigen::Index(values.size()), m.rows.data(), m.cols.data(),
          values.data()};
}

inline CrsMap CrsView(const ceres::CRSMatrix& m) { return CrsView(m, m.values); }

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_LINALG_CRS_VIEW_H_
