// The square-root funnel identity of docs/design.md: funnel: with M_i = L_i L_i', L = [S; T],
// T = [0, D^1/2], Algorithm 1's M_{i+1} = F_i M_i F_i' is S_{i+1} = Acl_i S_i + G_i T and
//   E_i = S_i S_i',
//   l_W = sum_i |Q^l^1/2 S_i|_F^2 + |R^l^1/2 K_i S_i|_F^2 + |Q_N^l^1/2 S_N|_F^2.
// Checked on a seeded random time-varying linear system (nx = 5, nu = 2, nw = 2, N = 30) with
// K_i from SolveTvlqr, against RobustCostAlgorithm1 (the E/H recursion), for E_1 of rank 3
// (S_0 = [F, 0], F = InitialFunnelFactor(E_1)) and for E_1 = 0 (S has nw columns only).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "solver/dynamics/linearization.h"
#include "solver/lqr/robust_cost.h"
#include "solver/lqr/tvlqr.h"
#include "solver/transcription/dirtrel_transcription.h"
#include "tests/support/lifted_fixture.h"

namespace dirtrel {
namespace {

using Matrix = Eigen::MatrixXd;

constexpr int kNx = 5, kNu = 2, kNw = 2, kN = 30;

struct System {
  std::vector<Linearization> lin;  // kN - 1 intervals
  Matrix Q, R, QN, Ql, Rl, QNl, D;
};

System RandomSystem(unsigned seed) {
  std::mt19937 rng(seed);
  System s;
  for (int i = 0; i + 1 < kN; ++i) {
    Linearization l;
    l.A = Matrix::Identity(kNx, kNx) + 0.15 * testing::RandomMatrix(kNx, kNx, &rng);
    l.B = testing::RandomMatrix(kNx, kNu, &rng);
    l.G = 0.5 * testing::RandomMatrix(kNx, kNw, &rng);
    l.f = Eigen::VectorXd::Zero(kNx);
    s.lin.push_back(l);
  }
  s.Q = testing::RandomSpd(kNx, &rng);
  s.R = 0.5 * testing::RandomSpd(kNu, &rng);
  s.QN = 3.0 * testing::RandomSpd(kNx, &rng);
  // Robust-cost weights distinct from the LQR weights; Q^l only positive semi-definite.
  const Matrix Cl = testing::RandomMatrix(kNx, 3, &rng);
  s.Ql = Cl * Cl.transpose();
  s.Rl = testing::RandomSpd(kNu, &rng);
  s.QNl = 2.0 * testing::RandomSpd(kNx, &rng);
  s.D = 0.2 * testing::RandomSpd(kNw, &rng);
  return s;
}

struct SquareRootFunnel {
  std::vector<Matrix> S;
  double cost = 0.0;
};

// The square-root recursion and its sum of squares, written here with Eigen.
SquareRootFunnel Propagate(const System& sys, const std::vector<Matrix>& K, const Matrix& F) {
  const int r = int(F.cols()), c = r + kNw;
  const Matrix sqrt_D = testing::SqrtPsd(sys.D);
  const Matrix sqrt_Ql = testing::SqrtPsd(sys.Ql), sqrt_Rl = testing::SqrtPsd(sys.Rl);
  const Matrix sqrt_QNl = testing::SqrtPsd(sys.QNl);
  Matrix T = Matrix::Zero(kNw, c);
  T.rightCols(kNw) = sqrt_D;
  SquareRootFunnel out;
  Matrix S = Matrix::Zero(kNx, c);
  S.leftCols(r) = F;
  for (int i = 0; i + 1 < kN; ++i) {
    out.S.push_back(S);
    out.cost += (sqrt_Ql * S).squaredNorm() + (sqrt_Rl * K[i] * S).squaredNorm();
    S = (sys.lin[i].A - sys.lin[i].B * K[i]) * S + sys.lin[i].G * T;
  }
  out.S.push_back(S);
  out.cost += (sqrt_QNl * S).squaredNorm();
  return out;
}

double MaxAbs(const Matrix& m) { return m.cwiseAbs().maxCoeff(); }

void CheckIdentity(const System& sys, const Matrix& E1, int expected_rank) {
  const TvlqrResult lqr = SolveTvlqr(sys.lin, sys.Q, sys.R, sys.QN);
  ASSERT_EQ(lqr.K.size(), size_t(kN - 1));
  const Matrix F = InitialFunnelFactor(E1);
  ASSERT_EQ(F.rows(), kNx);
  ASSERT_EQ(F.cols(), expected_rank);
  if (expected_rank > 0) {
    // F F' = E_1 (eigen-decomposition of O(1) entries: 1e-13).
    EXPECT_LE(MaxAbs(F * F.transpose() - E1), 1e-13);
  }
  const SquareRootFunnel sq = Propagate(sys, lqr.K, F);
  const RobustCostResult alg1 = RobustCostAlgorithm1(sys.lin, lqr.K, sys.D, E1, sys.Ql, sys.Rl,
                                                     sys.QNl);
  ASSERT_EQ(alg1.E.size(), size_t(kN));
  ASSERT_EQ(sq.S.size(), size_t(kN));
  for (int i = 0; i < kN; ++i) {
    EXPECT_EQ(sq.S[i].cols(), expected_rank + kNw);
    const Matrix E = sq.S[i] * sq.S[i].transpose();
    // Two exact recursions of 29 steps in different arithmetic: rounding grows by a few ulps
    // per step, far below 1e-12 relative to the size of E_i.
    const double scale = std::max(MaxAbs(alg1.E[i]), 1e-300);
    EXPECT_LE(MaxAbs(E - alg1.E[i]), 1e-12 * scale) << "knot " << i;
  }
  // The funnel must grow to something sizeable, else the comparison is vacuous.
  EXPECT_GT(MaxAbs(alg1.E[kN - 1]), 1e-2);
  // Sums of ~60 positive O(1..100) terms: 1e-12 relative.
  EXPECT_GT(alg1.cost, 1.0);
  EXPECT_NEAR(sq.cost, alg1.cost, 1e-12 * alg1.cost);

  // The cross terms H matter: dropping them (a Kalman-style E_{i+1} = Acl E Acl' + G D G',
  // independent disturbances per step) gives a clearly different funnel, so the agreement
  // above is the constant-w recursion of the paper and not an accident.
  Matrix E = E1;
  for (int i = 0; i + 1 < kN; ++i) {
    const Matrix Acl = sys.lin[i].A - sys.lin[i].B * lqr.K[i];
    E = Acl * E * Acl.transpose() + sys.lin[i].G * sys.D * sys.lin[i].G.transpose();
  }
  EXPECT_GT(MaxAbs(E - alg1.E[kN - 1]), 1e-3 * MaxAbs(alg1.E[kN - 1]));
}

TEST(SquareRootFunnelTest, MatchesAlgorithm1WithRankThreeInitialFunnel) {
  const System sys = RandomSystem(2024);
  std::mt19937 rng(7);
  const Matrix C = testing::RandomMatrix(kNx, 3, &rng);
  const Matrix E1 = C * C.transpose();  // PSD, rank 3
  CheckIdentity(sys, E1, 3);
}

TEST(SquareRootFunnelTest, MatchesAlgorithm1WithZeroInitialFunnel) {
  const System sys = RandomSystem(2025);
  CheckIdentity(sys, Matrix::Zero(kNx, kNx), 0);
}

TEST(SquareRootFunnelTest, MatchesAlgorithm1WithFullRankInitialFunnel) {
  const System sys = RandomSystem(2026);
  std::mt19937 rng(9);
  CheckIdentity(sys, 0.3 * testing::RandomSpd(kNx, &rng), kNx);
}

}  // namespace
}  // namespace dirtrel
