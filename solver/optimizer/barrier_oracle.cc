#include "solver/optimizer/barrier_oracle.h"

#include <algorithm>
#include <cmath>

#include "solver/optimizer/fraction_to_boundary.h"

namespace dirtrel {
namespace {

constexpr double kSigmaTolerance = 1e-2;
constexpr int kSections = 8;

}  // namespace

double BarrierQuality(const BarrierOracleInput& in, double sigma) {
  const Eigen::VectorXd ds = in.ds_aff + sigma * in.ds_cen;
  const Eigen::VectorXd dy = in.dy_aff + sigma * in.dy_cen;
  const double alpha_p = FractionToBoundary(in.s, ds, in.tau);
  const double alpha_d = FractionToBoundary(in.y, dy, in.tau);
  double q = (1.0 - alpha_d) * (1.0 - alpha_d) * in.dual_squared / std::max(1, in.num_variables);
  if (in.num_constraints > 0) {
    q += (1.0 - alpha_p) * (1.0 - alpha_p) * in.primal_squared / in.num_constraints;
  }
  if (in.s.size() > 0) {
    q +=
        (in.s + alpha_p * ds).cwiseProduct(in.y + alpha_d * dy).squaredNorm() / double(in.s.size());
  }
  return q;
}

double ChooseCentring(const BarrierOracleInput& in, double sigma_min, double sigma_max) {
  const double at_one = BarrierQuality(in, 1.0);
  double best_sigma = 1.0, best_q = at_one;
  auto q = [&](double sigma) {
    const double v = BarrierQuality(in, sigma);
    if (v < best_q) {
      best_q = v;
      best_sigma = sigma;
    }
    return v;
  };
  // q's slope at 1 picks the side.
  const double below = 1.0 - kSigmaTolerance;
  const bool larger = q(below) > at_one;
  double lo = larger ? 1.0 : sigma_min;
  double up = larger ? sigma_max : std::min(std::max(sigma_min, below), sigma_max);
  if (lo >= up) return std::clamp(larger ? up : lo, sigma_min, sigma_max);
  const double g = (3.0 - std::sqrt(5.0)) / 2.0;
  double m1 = lo + g * (up - lo), m2 = lo + (1.0 - g) * (up - lo);
  double q1 = q(m1), q2 = q(m2);
  for (int k = 0; k < kSections && up - lo >= kSigmaTolerance * up; ++k) {
    if (q1 > q2) {
      lo = m1;
      m1 = m2;
      q1 = q2;
      m2 = lo + (1.0 - g) * (up - lo);
      q2 = q(m2);
    } else {
      up = m2;
      m2 = m1;
      q2 = q1;
      m1 = lo + g * (up - lo);
      q1 = q(m1);
    }
  }
  q(lo);
  q(up);
  return std::clamp(best_sigma, sigma_min, sigma_max);
}

}  // namespace dirtrel
