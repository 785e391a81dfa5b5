// The row-major dynamic matrix: the layout Ceres uses for parameter blocks and Jacobian blocks,
// so a block can be viewed with Eigen::Map<RowMajorMatrix> without copying.
#ifndef DIRTREL_SOLVER_LINALG_ROW_MAJOR_H_
#define DIRTREL_SOLVER_LINALG_ROW_MAJOR_H_

#include <Eigen/Core>

namespace dirtrel {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_LINALG_ROW_MAJOR_H_
