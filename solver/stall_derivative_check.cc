// CheckDerivativesAtKnots: the plugin check at a few knots of an iterate, the worst knot kept
// (stall_derivative_check.h).
#include "solver/stall_derivative_check.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dirtrel/plugin_check.h"

namespace dirtrel {

DerivativeCheckRecord CheckDerivativesAtKnots(const RobotModel& robot, const Eigen::MatrixXd& x,
                                              const Eigen::MatrixXd& u, int count) {
  DerivativeCheckRecord out;
  const int intervals = static_cast<int>(u.rows());  // N - 1: the knots that have an input
  const int nw = robot.NumDisturbances();
  if (intervals < 1 || x.rows() < intervals || count < 1) return out;
  const int m = std::min(count, intervals);
  for (int j = 0; j < m; ++j) {
    const int k = m == 1 ? 0 : static_cast<int>(std::lround(j * (intervals - 1) / double(m - 1)));
    out.knots.push_back(k);
  }
  out.ran = true;
  for (const int k : out.knots) {
    std::vector<double> z;  // [x_k; u_k; 0]
    z.reserve(static_cast<size_t>(x.cols() + u.cols() + nw));
    for (Eigen::Index i = 0; i < x.cols(); ++i) z.push_back(x(k, i));
    for (Eigen::Index i = 0; i < u.cols(); ++i) z.push_back(u(k, i));
    z.resize(z.size() + static_cast<size_t>(nw), 0.0);
    const PluginCheckReport report = CheckPluginDerivativesAt(robot, {z});
    const bool agree = report.jacobian_ok() && report.hessian_ok() && report.symmetry_ok() &&
                       report.consistency_ok();
    out.agree = out.agree && agree;
    if (report.worst_ratio > out.worst_ratio) {
      out.worst_ratio = report.worst_ratio;
      out.worst = report.worst;
      out.worst_knot = k;
    }
  }
  return out;
}

}  // namespace dirtrel
