// The lifted variables of DIRTREL (docs/design.md: lifting): the Riccati matrices P_0..P_{N-1}
// (packed symmetric) and the square-root funnel S_0..S_{N-1} (nx x c each, row-major), with
// c = r + nw, r = rank E_1. P_{N-1} = Q_N and S_0 = [E_1^1/2, 0] are held constant.
#ifndef DIRTREL_SOLVER_TRANSCRIPTION_FUNNEL_VARIABLES_H_
#define DIRTREL_SOLVER_TRANSCRIPTION_FUNNEL_VARIABLES_H_

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "solver/linalg/packed_symmetric.h"
#include "solver/linalg/row_major.h"

namespace dirtrel {

class FunnelVariables {
 public:
  FunnelVariables() = default;
  FunnelVariables(int N, int nx, int columns)
      : N_(N),
        nx_(nx),
        columns_(columns),
        np_(PackedSize(nx)),
        P_(size_t(N) * np_, 0.0),
        S_(size_t(N) * nx * columns, 0.0) {}

  int N() const { return N_; }
  int nx() const { return nx_; }
  int columns() const { return columns_; }
  int packed_size() const { return np_; }

  double* P(int i) { return P_.data() + size_t(i) * np_; }
  const double* P(int i) const { return P_.data() + size_t(i) * np_; }
  double* S(int i) { return S_.data() + size_t(i) * nx_ * columns_; }
  const double* S(int i) const { return S_.data() + size_t(i) * nx_ * columns_; }

  Eigen::MatrixXd PMatrix(int i) const { return UnpackSymmetric<double>(P(i), nx_); }
  Eigen::MatrixXd SMatrix(int i) const {
    return Eigen::Map<const RowMajorMatrix>(
        S(i), nx_, columns_);
  }
  void SetS(int i, const Eigen::MatrixXd& s) {
    Eigen::Map<RowMajorMatrix>(
        S(i), nx_, columns_) = s;
  }

  bool AllFinite() const {
    const auto finite = [](const std::vector<double>& v) {
      return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    return finite(P_) && finite(S_);
  }
  // Copies the values of `other` (same dimensions) into this object's storage, which stays
  // where it is: P(i) and S(i) are Ceres parameter blocks.
  void CopyValuesFrom(const FunnelVariables& other) {
    std::copy(other.P_.begin(), other.P_.end(), P_.begin());
    std::copy(other.S_.begin(), other.S_.end(), S_.begin());
  }

 private:
  int N_ = 0, nx_ = 0, columns_ = 0, np_ = 0;
  std::vector<double> P_, S_;
};

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_TRANSCRIPTION_FUNNEL_VARIABLES_H_
