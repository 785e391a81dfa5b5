// RunningCostResidual: r = sqrt(2 c) [Q^1/2 (x - x_ref); R^1/2 (u - u_ref)], c = h or 1. The
// cost 1/2 |r|^2 against c [(x - x_ref)' Q (x - x_ref) + (u - u_ref)' R (u - u_ref)] computed
// from Q and R directly, the components against a hand-written product with non-symmetric
// square roots (so a transposed weight would show), the Jet Jacobian against central
// differences (its wrong Jacobians: tests/wrong_jacobian_test.cc), and its exact Hessian
// (running_cost_hessian.h) against differences of that Jacobian.
#include "solver/residuals/running_cost_residual.h"

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "solver/linalg/symmetric_sqrt.h"
#include "solver/residuals/running_cost_hessian.h"
#include "solver/residuals/autodiff.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

// Non-symmetric, non-diagonal factors: Q = M'M, R = N'N.
Eigen::MatrixXd M() {
  Eigen::MatrixXd m(3, 3);
  m << 1.2, -0.4, 0.3,  //
      0.5, 0.9, -0.7,   //
      0.1, 0.6, 1.1;
  return m;
}
Eigen::MatrixXd N() {
  Eigen::MatrixXd n(2, 2);
  n << 0.8, 0.3,  //
      -0.5, 1.4;
  return n;
}
Eigen::MatrixXd Q() { return M().transpose() * M(); }
Eigen::MatrixXd R() { return N().transpose() * N(); }
Eigen::VectorXd XRef() { return Eigen::Vector3d(0.1, 0.4, -0.6); }
Eigen::VectorXd URef() { return Eigen::Vector2d(0.5, 0.2); }

constexpr double kH = 0.37;  // h != 1 so that the sqrt(2 h) factor matters
const std::vector<std::vector<double>> kParams = {{0.7, -1.3, 2.05}, {2.1, -0.35}, {kH}};

// c [e'Qe + f'Rf], written as explicit double sums over the entries of Q and R.
double HandCost(const std::vector<std::vector<double>>& p, bool time_weighted) {
  const Eigen::MatrixXd q = Q(), r = R();
  const Eigen::VectorXd xr = XRef(), ur = URef();
  double sx = 0, su = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) sx += (p[0][i] - xr[i]) * q(i, j) * (p[0][j] - xr[j]);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) su += (p[1][i] - ur[i]) * r(i, j) * (p[1][j] - ur[j]);
  return (time_weighted ? p[2][0] : 1.0) * (sx + su);
}

double HalfSquaredNorm(const std::vector<double>& r) {
  double s = 0;
  for (double v : r) s += 0.5 * v * v;
  return s;
}

class RunningCostTest : public ::testing::TestWithParam<bool> {};

TEST_P(RunningCostTest, HalfSquaredNormEqualsQuadraticCost) {
  const bool tw = GetParam();
  auto cost = MakeAutoDiffCostFunction(
      RunningCostResidual(SymmetricSqrt(Q()), SymmetricSqrt(R()), XRef(), URef(), tw));
  ASSERT_EQ(cost->num_residuals(), 5);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, kParams, &r));
  const double expected = HandCost(kParams, tw);
  // The eigendecomposition root reproduces Q to ~1e-15 |Q| (cond(Q) ~ 10 here); 1e-12 relative
  // leaves a wide margin while a missing factor sqrt(2), h or sqrt(h) is off by >= 26 %.
  EXPECT_NEAR(HalfSquaredNorm(r), expected, 1e-12 * expected);
}

TEST_P(RunningCostTest, ComponentsMatchHandProductWithNonSymmetricRoots) {
  const bool tw = GetParam();
  auto cost = MakeAutoDiffCostFunction(RunningCostResidual(M(), N(), XRef(), URef(), tw));
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*cost, kParams, &r));
  const Eigen::MatrixXd m = M(), n = N();
  const Eigen::VectorXd xr = XRef(), ur = URef();
  const double scale = tw ? std::sqrt(2 * kH) : std::sqrt(2.0);
  for (int i = 0; i < 3; ++i) {
    double s = 0;
    for (int j = 0; j < 3; ++j) s += m(i, j) * (kParams[0][j] - xr[j]);
    // Same products, possibly summed in another order: rounding only (|r| ~ 1..5).
    EXPECT_NEAR(r[i], scale * s, 1e-13) << "state component " << i;
  }
  for (int i = 0; i < 2; ++i) {
    double s = 0;
    for (int j = 0; j < 2; ++j) s += n(i, j) * (kParams[1][j] - ur[j]);
    EXPECT_NEAR(r[3 + i], scale * s, 1e-13) << "input component " << i;  // as above
  }
  // Any square root S with S'S = Q gives the same cost (here S = M, not symmetric); the
  // tolerance is rounding of the two different sums, relative to the cost.
  const double expected = HandCost(kParams, tw);
  EXPECT_NEAR(HalfSquaredNorm(r), expected, 1e-12 * expected);
}

TEST_P(RunningCostTest, JacobianMatchesCentralDifferences) {
  auto cost = MakeAutoDiffCostFunction(RunningCostResidual(M(), N(), XRef(), URef(), GetParam()));
  // kJacobianTolerance: see tests/support/jacobian_check.h.
  const auto check = testing::CheckJacobians(*cost, kParams);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;
}

// RunningCostHessian against central differences of w' J from the autodiff Jacobian, over all
// coordinates (x, u, h), with a weight vector of mixed signs. Steps 1e-5: truncation about
// 1e-10 times the third derivatives (those of s(h), of order 10 here), rounding about
// 1e-16 |J| / 1e-5; so 1e-7 relative to the largest entry.
TEST_P(RunningCostTest, ExactHessianMatchesDifferencesOfTheJacobian) {
  const bool weighted = GetParam();
  auto cost = MakeAutoDiffCostFunction(RunningCostResidual(M(), N(), XRef(), URef(), weighted));
  const RunningCostHessian exact(RunningCostResidual(M(), N(), XRef(), URef(), weighted));
  const Eigen::VectorXd w = (Eigen::VectorXd(5) << 0.9, -1.7, 0.4, 2.2, -0.6).finished();
  std::vector<const double*> ptrs;
  for (const auto& b : kParams) ptrs.push_back(b.data());
  Eigen::MatrixXd h;
  ASSERT_TRUE(exact.Evaluate(ptrs.data(), w.data(), &h));
  ASSERT_EQ(h.rows(), 6);
  // w' J as a 6-vector at `p`.
  auto weighted_gradient = [&](const std::vector<std::vector<double>>& p) {
    std::vector<double> r;
    std::vector<std::vector<double>> j;
    EXPECT_TRUE(testing::EvaluateResiduals(*cost, p, &r, &j));
    Eigen::VectorXd g(6);
    int k = 0;
    for (size_t b = 0; b < p.size(); ++b) {
      for (size_t c = 0; c < p[b].size(); ++c, ++k) {
        g[k] = 0.0;
        for (int i = 0; i < 5; ++i) g[k] += w[i] * j[b][size_t(i) * p[b].size() + c];
      }
    }
    return g;
  };
  Eigen::MatrixXd differenced(6, 6);
  int k = 0;
  for (size_t b = 0; b < kParams.size(); ++b) {
    for (size_t c = 0; c < kParams[b].size(); ++c, ++k) {
      auto plus = kParams, minus = kParams;
      plus[b][c] += 1e-5;
      minus[b][c] -= 1e-5;
      differenced.col(k) = (weighted_gradient(plus) - weighted_gradient(minus)) / 2e-5;
    }
  }
  const double scale = std::max(1.0, differenced.lpNorm<Eigen::Infinity>());
  EXPECT_LE((h - differenced).lpNorm<Eigen::Infinity>(), 1e-7 * scale)
      << "exact\n" << h << "\ndifferenced\n" << differenced;
  // Not time-weighted, the residual is linear: no curvature at all. Time-weighted, the (x, u)
  // block is still zero and the h column is not.
  EXPECT_EQ(h.topLeftCorner(5, 5).lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_EQ(h.col(5).lpNorm<Eigen::Infinity>() > 0.1, weighted);
}

INSTANTIATE_TEST_SUITE_P(TimeWeighting, RunningCostTest, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? std::string("TimeWeighted")
                                             : std::string("NotTimeWeighted");
                         });

TEST(RunningCostResidual, TimeWeightingScalesBySqrtHAndOtherwiseIgnoresH) {
  auto weighted = MakeAutoDiffCostFunction(RunningCostResidual(M(), N(), XRef(), URef(), true));
  auto plain = MakeAutoDiffCostFunction(RunningCostResidual(M(), N(), XRef(), URef(), false));
  auto other_h = kParams;
  other_h[2][0] = 2.5;
  std::vector<double> rw, rp, rp2;
  ASSERT_TRUE(testing::EvaluateResiduals(*weighted, kParams, &rw));
  ASSERT_TRUE(testing::EvaluateResiduals(*plain, kParams, &rp));
  ASSERT_TRUE(testing::EvaluateResiduals(*plain, other_h, &rp2));
  for (int i = 0; i < 5; ++i) {
    // sqrt(2h) s vs sqrt(h) sqrt(2) s: a few roundings on |r| <= 5.
    EXPECT_NEAR(rw[i], std::sqrt(kH) * rp[i], 1e-13) << "component " << i;
    EXPECT_EQ(rp[i], rp2[i]) << "unweighted residual depends on h, component " << i;
  }
}

}  // namespace
}  // namespace dirtrel
