#include "solver/optimizer/damped_bfgs.h"

#include <cmath>
#include <limits>

namespace dirtrel {

BfgsUpdate DampedBfgsUpdate(const Eigen::VectorXd& s, const Eigen::VectorXd& t,
                            Eigen::MatrixXd* B) {
  const double ss = s.squaredNorm();
  if (!(ss > 0.0) || !t.allFinite()) return BfgsUpdate::kSkipped;
  const Eigen::VectorXd Bs = (*B) * s;
  const double sBs = s.dot(Bs);
  const double st = s.dot(t);
  // s'Bs at or below rounding of |B| |s|^2: B has no curvature along s.
  const double floor = 64 * std::numeric_limits<double>::epsilon() * B->norm() * ss;
  if (!(sBs > floor)) {
    if (!(st > 0.0)) return BfgsUpdate::kSkipped;
    B->noalias() += t * t.transpose() / st;
    return BfgsUpdate::kUpdated;
  }
  BfgsUpdate kind = BfgsUpdate::kUpdated;
  Eigen::VectorXd q = t;
  double sq = st;
  if (st < 0.2 * sBs) {
    const double theta = 0.8 * sBs / (sBs - st);
    q = theta * t + (1.0 - theta) * Bs;
    sq = s.dot(q);
    kind = BfgsUpdate::kDamped;
  }
  B->noalias() -= Bs * Bs.transpose() / sBs;
  B->noalias() += q * q.transpose() / sq;
  // Symmetric to rounding, as the formula is (in place: no n x n temporary).
  for (Eigen::Index j = 0; j < B->cols(); ++j) {
    for (Eigen::Index i = j + 1; i < B->rows(); ++i) {
      const double v = 0.5 * ((*B)(i, j) + (*B)(j, i));
      (*B)(i, j) = v;
      (*B)(j, i) = v;
    }
  }
  return kind;
}

}  // namespace dirtrel
