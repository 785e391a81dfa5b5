// LinearizationCache: Compute's Z = [A B G] against Linearize() on the pendulum and the
// cart-pole for every integrator, dZ/d(x, u, h) against central differences of Z, the linear
// plugin's midpoint step against its closed form, the prefilled-versus-recomputed behaviour of
// Lookup, and LookupClosedLoop's gain against SolveTvlqr.
#include "solver/dynamics/linearization_cache.h"

#include <cmath>
#include <new>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/dynamics/closed_loop_derivatives.h"
#include "solver/dynamics/linearization.h"
#include "solver/linalg/row_major.h"
#include "solver/lqr/tvlqr.h"
#include "solver/problem_names.h"
#include "tests/support/lifted_fixture.h"

namespace dirtrel {
namespace {

using testing::LoadPlugin;

struct Case {
  std::string robot;
  Integrator integrator;
};

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  return info.param.robot + "_" + ToString(info.param.integrator);
}

// A point away from the singular or trivial points of each robot (sin, cos, velocities all
// non-zero), and a time step like the solver's.
void PointFor(const std::string& robot, Eigen::VectorXd* x, Eigen::VectorXd* u) {
  if (robot == "pendulum") {
    *x = Eigen::Vector2d(0.7, -1.3);
    *u = Eigen::VectorXd::Constant(1, 0.4);
  } else {
    *x = Eigen::Vector4d(0.3, 0.9, -0.4, 1.1);
    *u = Eigen::VectorXd::Constant(1, 1.5);
  }
}
constexpr double kH = 0.05;

Eigen::MatrixXd ZOf(const KnotLinearization& e, int nx, int nz) {
  return Eigen::Map<const RowMajorMatrix>(e.Z.data(), nx, nz);
}

class CacheComputeTest : public ::testing::TestWithParam<Case> {};

TEST_P(CacheComputeTest, ZEqualsLinearize) {
  auto robot = LoadPlugin(GetParam().robot);
  const int nx = robot->NumStates(), nu = robot->NumInputs(), nw = robot->NumDisturbances();
  const int nz = nx + nu + nw;
  Eigen::VectorXd x, u;
  PointFor(GetParam().robot, &x, &u);
  Linearization lin;
  ASSERT_TRUE(Linearize(GetParam().integrator, *robot, x, u, kH, &lin));
  Eigen::MatrixXd reference(nx, nz);
  reference << lin.A, lin.B, lin.G;
  // Linearize's own Z must not be trivially zero (the comparison would then prove nothing).
  ASSERT_GT(reference.cwiseAbs().maxCoeff(), 0.5);
  for (bool derivatives : {false, true}) {
    KnotLinearization e;
    ASSERT_TRUE(LinearizationCache::Compute(*robot, GetParam().integrator, x.data(), u.data(), kH,
                                            derivatives, &e));
    EXPECT_TRUE(e.valid);
    EXPECT_EQ(e.has_derivatives, derivatives);
    ASSERT_EQ(e.Z.size(), size_t(nx * nz));
    EXPECT_EQ(e.dZ.size(), derivatives ? size_t(nx * nz * (nx + nu + 1)) : size_t(0));
    // The y the entry records is (x, u, h) exactly.
    ASSERT_EQ(e.y.size(), size_t(nx + nu + 1));
    for (int j = 0; j < nx; ++j) EXPECT_EQ(e.y[j], x[j]);
    for (int j = 0; j < nu; ++j) EXPECT_EQ(e.y[nx + j], u[j]);
    EXPECT_EQ(e.y[nx + nu], kH);
    // The same arithmetic through the same IntegratorStep (the nested Jet's value part is the
    // first-order computation): equal to rounding, 1e-13 relative to max(1, |Z|).
    const double err = (ZOf(e, nx, nz) - reference).cwiseAbs().maxCoeff();
    EXPECT_LE(err, 1e-13 * std::max(1.0, reference.cwiseAbs().maxCoeff()))
        << "derivatives = " << derivatives;
  }
}

TEST_P(CacheComputeTest, DerivativeOfZMatchesCentralDifferences) {
  auto robot = LoadPlugin(GetParam().robot);
  const int nx = robot->NumStates(), nu = robot->NumInputs(), nw = robot->NumDisturbances();
  const int nz = nx + nu + nw, ny = nx + nu + 1;
  Eigen::VectorXd x, u;
  PointFor(GetParam().robot, &x, &u);
  KnotLinearization e;
  ASSERT_TRUE(LinearizationCache::Compute(*robot, GetParam().integrator, x.data(), u.data(), kH,
                                          true, &e));
  const Eigen::Map<const RowMajorMatrix> dZ(e.dZ.data(), nx * nz, ny);
  // The pendulum's and the cart-pole's A depend on x (sin, cos): dZ/dx is not zero, so the
  // check below is not passed by an all-zero dZ.
  ASSERT_GT(dZ.leftCols(nx).cwiseAbs().maxCoeff(), 1e-3);
  double worst = 0.0;
  std::string where;
  for (int m = 0; m < ny; ++m) {
    Eigen::VectorXd y(ny);
    y << x, u, kH;
    const double step = 1e-6 * std::max(1.0, std::abs(y[m]));
    Eigen::VectorXd yp = y, ym = y;
    yp[m] += step;
    ym[m] -= step;
    KnotLinearization ep, em;
    ASSERT_TRUE(LinearizationCache::Compute(*robot, GetParam().integrator, yp.data(),
                                            yp.data() + nx, yp[ny - 1], false, &ep));
    ASSERT_TRUE(LinearizationCache::Compute(*robot, GetParam().integrator, ym.data(),
                                            ym.data() + nx, ym[ny - 1], false, &em));
    for (int q = 0; q < nx * nz; ++q) {
      const double numeric = (ep.Z[q] - em.Z[q]) / (2 * step);
      const double err = std::abs(dZ(q, m) - numeric) / std::max(1.0, std::abs(numeric));
      if (!(err <= worst)) {
        worst = err;
        where = "Z entry " + std::to_string(q) + ", y direction " + std::to_string(m) +
                ": analytic " + std::to_string(dZ(q, m)) + " vs numeric " +
                std::to_string(numeric);
      }
    }
  }
  // Central differences with step 1e-6: truncation ~1e-12, rounding ~1e-10 relative; 1e-6
  // relative (to max(1, |dZ|)) as in jacobian_check.h.
  EXPECT_LE(worst, 1e-6) << where;
}

INSTANTIATE_TEST_SUITE_P(
    RobotsAndIntegrators, CacheComputeTest,
    ::testing::Values(Case{"pendulum", Integrator::kEuler}, Case{"pendulum", Integrator::kMidpoint},
                      Case{"pendulum", Integrator::kRk4}, Case{"cartpole", Integrator::kEuler},
                      Case{"cartpole", Integrator::kMidpoint}, Case{"cartpole", Integrator::kRk4}),
    CaseName);

TEST(LinearizationCacheLinearTest, MidpointEqualsClosedFormAndItsDerivative) {
  // The fixture's linear system: every matrix dense and non-trivial.
  const testing::LiftedCase sys = testing::LinearLiftedCase(1);
  const auto& robot = sys.robot;
  const int nx = 3, nu = 2, nw = 2, nz = nx + nu + nw, ny = nx + nu + 1;
  const double h = 0.05;
  const Eigen::Vector3d x(0.4, -1.2, 0.8);
  const Eigen::Vector2d u(0.3, -0.6);
  KnotLinearization e;
  ASSERT_TRUE(LinearizationCache::Compute(*robot, Integrator::kMidpoint, x.data(), u.data(), h,
                                          true, &e));
  const testing::MidpointLinear cf = testing::ClosedFormMidpoint(sys.A_c, sys.B_c, sys.G_c, h);
  const Eigen::MatrixXd Z = ZOf(e, nx, nz);
  // Entries O(1), a handful of floating-point operations each: 1e-14 absolute.
  EXPECT_LE((Z.leftCols(nx) - cf.A).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((Z.middleCols(nx, nu) - cf.B).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((Z.rightCols(nw) - cf.G).cwiseAbs().maxCoeff(), 1e-14);
  const Eigen::Map<const RowMajorMatrix> dZ(e.dZ.data(), nx * nz, ny);
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < nz; ++k) {
      const double expected_dh =
          k < nx ? cf.dA_dh(i, k)
                 : (k < nx + nu ? cf.dB_dh(i, k - nx) : cf.dG_dh(i, k - nx - nu));
      // Same O(1) scale: 1e-14 absolute.
      EXPECT_NEAR(dZ(i * nz + k, ny - 1), expected_dh, 1e-14) << "entry (" << i << "," << k << ")";
      // f_h is linear in (x, u, w): Z does not depend on x or u at all (exactly zero).
      for (int m = 0; m + 1 < ny; ++m) EXPECT_EQ(dZ(i * nz + k, m), 0.0);
    }
  }
}

// A small pendulum trajectory for the cache's prefilled path.
struct Knots {
  std::vector<Eigen::VectorXd> x, u;
  double h = 0.05;
};
Knots PendulumKnots(int intervals) {
  Knots k;
  for (int i = 0; i <= intervals; ++i) {
    k.x.push_back(Eigen::Vector2d(0.3 + 0.4 * i, -1.0 + 0.5 * i));
    if (i < intervals) k.u.push_back(Eigen::VectorXd::Constant(1, 0.8 - 0.3 * i));
  }
  return k;
}

TEST(LinearizationCacheLookupTest, ReturnsThePrefilledEntryAndRecomputesElsewhere) {
  auto robot = LoadPlugin("pendulum");
  Knots k = PendulumKnots(3);
  std::vector<LinearizationCache::KnotPointers> ptrs;
  for (int i = 0; i < 3; ++i) ptrs.push_back({k.x[i].data(), k.u[i].data(), &k.h});
  LinearizationCache cache(robot, Integrator::kMidpoint, ptrs);
  ASSERT_EQ(cache.num_knots(), 3);
  cache.PrepareForEvaluation(/*evaluate_jacobians=*/true, /*new_evaluation_point=*/true);
  EXPECT_EQ(cache.prepared_entries(), 3);

  std::vector<const KnotLinearization*> prefilled;
  for (int i = 0; i < 3; ++i) {
    const KnotLinearization& e = cache.Lookup(i, k.x[i].data(), k.u[i].data(), k.h, true);
    prefilled.push_back(&e);
    ASSERT_TRUE(e.valid);
    ASSERT_TRUE(e.has_derivatives);
    KnotLinearization fresh;
    ASSERT_TRUE(LinearizationCache::Compute(*robot, Integrator::kMidpoint, k.x[i].data(),
                                            k.u[i].data(), k.h, true, &fresh));
    // The callback ran the same Compute on the same point: identical numbers.
    EXPECT_EQ(e.Z, fresh.Z);
    EXPECT_EQ(e.dZ, fresh.dZ);
    // Asking again for the same point gives the very same object (no recomputation).
    EXPECT_EQ(&cache.Lookup(i, k.x[i].data(), k.u[i].data(), k.h, true), &e);
    EXPECT_EQ(&cache.Lookup(i, k.x[i].data(), k.u[i].data(), k.h, false), &e);
  }
  EXPECT_NE(prefilled[0], prefilled[1]);
  EXPECT_NE(prefilled[1], prefilled[2]);

  // A different point for knot 1: recomputed on the spot, into storage that is not knot 1's.
  const Eigen::Vector2d other(-0.9, 2.2);
  const KnotLinearization& moved = cache.Lookup(1, other.data(), k.u[1].data(), k.h, true);
  EXPECT_NE(&moved, prefilled[1]);
  ASSERT_TRUE(moved.valid);
  EXPECT_EQ(moved.y[0], other[0]);
  EXPECT_EQ(moved.y[1], other[1]);
  KnotLinearization expected;
  ASSERT_TRUE(LinearizationCache::Compute(*robot, Integrator::kMidpoint, other.data(),
                                          k.u[1].data(), k.h, true, &expected));
  EXPECT_EQ(moved.Z, expected.Z);
  EXPECT_EQ(moved.dZ, expected.dZ);
  // ... and the prefilled entry of knot 1 is untouched.
  EXPECT_EQ(prefilled[1]->y[0], k.x[1][0]);
  // A different h alone also misses.
  EXPECT_NE(&cache.Lookup(1, k.x[1].data(), k.u[1].data(), k.h * 1.01, false), prefilled[1]);
  // A knot index the cache has no entry for computes on the spot too.
  const KnotLinearization& outside = cache.Lookup(7, k.x[1].data(), k.u[1].data(), k.h, false);
  EXPECT_NE(&outside, prefilled[1]);
  EXPECT_EQ(outside.Z, prefilled[1]->Z);

  // Moving the trajectory the cache points at: a new PrepareForEvaluation refreshes the entry.
  k.x[2][0] += 0.25;
  const KnotLinearization& stale = cache.Lookup(2, k.x[2].data(), k.u[2].data(), k.h, false);
  EXPECT_NE(&stale, prefilled[2]) << "an entry for the old point was returned for a new one";
  cache.PrepareForEvaluation(false, true);
  const KnotLinearization& refreshed = cache.Lookup(2, k.x[2].data(), k.u[2].data(), k.h, false);
  EXPECT_EQ(&refreshed, prefilled[2]);
  EXPECT_EQ(refreshed.y[0], k.x[2][0]);
  // Values only were prepared this time for knot 2: a request for derivatives recomputes.
  const KnotLinearization& with_derivs = cache.Lookup(2, k.x[2].data(), k.u[2].data(), k.h, true);
  EXPECT_TRUE(with_derivs.has_derivatives);
  EXPECT_NE(&with_derivs, prefilled[2]);
}

TEST(LinearizationCacheLookupTest, EmptyCacheComputesOnTheSpot) {
  auto robot = LoadPlugin("cartpole");
  LinearizationCache cache(robot, Integrator::kRk4, {});
  EXPECT_EQ(cache.num_knots(), 0);
  const Eigen::Vector4d x(0.3, 0.9, -0.4, 1.1);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 1.5);
  const KnotLinearization& e = cache.Lookup(0, x.data(), u.data(), 0.05, true);
  ASSERT_TRUE(e.valid);
  KnotLinearization expected;
  ASSERT_TRUE(LinearizationCache::Compute(*robot, Integrator::kRk4, x.data(), u.data(), 0.05,
                                          true, &expected));
  EXPECT_EQ(e.Z, expected.Z);
  EXPECT_EQ(e.dZ, expected.dZ);
}

// LookupClosedLoop against SolveTvlqr on a pendulum trajectory: the same P_{i+1} must give
// the same K_i, both computed on the spot and prefilled by the callback.
TEST(LinearizationCacheClosedLoopTest, GainEqualsSolveTvlqr) {
  auto robot = LoadPlugin("pendulum");
  const int intervals = 4;
  Knots k = PendulumKnots(intervals);
  std::vector<Linearization> lin(intervals);
  for (int i = 0; i < intervals; ++i) {
    ASSERT_TRUE(Linearize(Integrator::kRk4, *robot, k.x[i], k.u[i], k.h, &lin[i]));
  }
  Eigen::MatrixXd Q(2, 2), R(1, 1), QN(2, 2);
  Q << 10.0, 1.0, 1.0, 2.0;
  R << 0.3;
  QN << 50.0, -3.0, -3.0, 8.0;
  const TvlqrResult lqr = SolveTvlqr(lin, Q, R, QN);
  std::vector<std::vector<double>> packed(intervals + 1);
  for (int i = 0; i <= intervals; ++i) packed[i] = testing::Packed(lqr.P[i]);

  LinearizationCache on_the_spot(robot, Integrator::kRk4, {});
  std::vector<LinearizationCache::KnotPointers> ptrs;
  for (int i = 0; i < intervals; ++i) {
    ptrs.push_back({k.x[i].data(), k.u[i].data(), &k.h, packed[i + 1].data()});
  }
  LinearizationCache prefilled(robot, Integrator::kRk4, ptrs);
  prefilled.EnableClosedLoop(R);
  prefilled.PrepareForEvaluation(true, true);

  for (int i = 0; i < intervals; ++i) {
    for (const LinearizationCache* cache : {&on_the_spot, &prefilled}) {
      for (bool derivatives : {false, true}) {
        const ClosedLoopDerivatives& c = cache->LookupClosedLoop(
            i, k.x[i].data(), k.u[i].data(), k.h, packed[i + 1].data(), R, derivatives);
        ASSERT_TRUE(c.valid);
        ASSERT_EQ(c.K.rows(), 1);
        ASSERT_EQ(c.K.cols(), 2);
        // Cholesky here, LLT there, on a 1x1 system: 1e-12 relative to max(1, |K|).
        const double scale = std::max(1.0, lqr.K[i].cwiseAbs().maxCoeff());
        EXPECT_LE((c.K - lqr.K[i]).cwiseAbs().maxCoeff(), 1e-12 * scale)
            << "knot " << i << (cache == &prefilled ? " prefilled" : " on the spot");
        // Acl = A - B K, to the same rounding.
        EXPECT_LE((c.Acl - (lin[i].A - lin[i].B * lqr.K[i])).cwiseAbs().maxCoeff(), 1e-12 * scale);
        EXPECT_EQ(c.has_derivatives, derivatives || cache == &prefilled);
      }
    }
    // With the layer enabled, the prefilled entry is returned for the same point and P.
    const ClosedLoopDerivatives& a = prefilled.LookupClosedLoop(
        i, k.x[i].data(), k.u[i].data(), k.h, packed[i + 1].data(), R, true);
    const ClosedLoopDerivatives& b = prefilled.LookupClosedLoop(
        i, k.x[i].data(), k.u[i].data(), k.h, packed[i + 1].data(), R, true);
    EXPECT_EQ(&a, &b);
    // A different P recomputes: the gain of P_{i+2} differs from that of P_{i+1}.
    const ClosedLoopDerivatives& other = prefilled.LookupClosedLoop(
        i, k.x[i].data(), k.u[i].data(), k.h, packed[std::min(i + 2, intervals)].data(), R, false);
    if (i + 2 <= intervals) {
      EXPECT_NE(&other, &a);
      EXPECT_GT((other.K - lqr.K[i]).cwiseAbs().maxCoeff(), 1e-6);
      EXPECT_LE((other.K - testing::LqrGain(lin[i].A, lin[i].B, lqr.P[i + 2], R))
                    .cwiseAbs()
                    .maxCoeff(),
                1e-12 * std::max(1.0, other.K.cwiseAbs().maxCoeff()));
    }
  }
}

// The on-the-spot closed-loop entry must depend on every input: the same point and P with a
// different R is a different gain.
TEST(LinearizationCacheClosedLoopTest, OnTheSpotGainUsesTheGivenR) {
  auto robot = LoadPlugin("pendulum");
  LinearizationCache cache(robot, Integrator::kMidpoint, {});
  const Eigen::Vector2d x(0.7, -1.3);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.4);
  const double h = 0.05;
  Eigen::Matrix2d P;
  P << 2.0, 0.3, 0.3, 1.0;
  const std::vector<double> packed = testing::Packed(P);
  Linearization lin;
  ASSERT_TRUE(Linearize(Integrator::kMidpoint, *robot, x, u, h, &lin));
  for (double r : {0.3, 3.0, 0.03}) {
    const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, r);
    const Eigen::MatrixXd K =
        cache.LookupClosedLoop(0, x.data(), u.data(), h, packed.data(), R, false).K;
    const Eigen::MatrixXd expected = testing::LqrGain(lin.A, lin.B, P, R);
    // 1x1 solve, O(1) entries: 1e-12 relative.
    EXPECT_LE((K - expected).cwiseAbs().maxCoeff(),
              1e-12 * std::max(1.0, expected.cwiseAbs().maxCoeff()))
        << "R = " << r << ": K = " << K << ", expected " << expected;
  }
}

// An on-the-spot entry belongs to the cache (robot, integrator) that computed it: a new cache
// that happens to live at the address of a destroyed one (placement new makes that certain
// here; in a process that solves several problems it is what the allocator does) must not
// see the old robot's linearisation.
TEST(LinearizationCacheLookupTest, OnTheSpotEntryIsNotInheritedByANewCache) {
  const Eigen::Vector2d x(0.4, -0.9);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.2);
  const double h = 0.05;
  Eigen::MatrixXd A1(2, 2), A2(2, 2), B(2, 1), G(2, 1);
  A1 << 0.0, 1.0, -2.0, -0.1;
  A2 << 0.0, 1.0, -8.0, -0.5;
  B << 0.0, 1.0;
  G << 0.0, 1.0;
  auto robot1 = testing::LinearPlugin(A1, B, G);
  auto robot2 = testing::LinearPlugin(A2, B, G);
  alignas(LinearizationCache) unsigned char storage[sizeof(LinearizationCache)];
  auto* first = new (storage) LinearizationCache(robot1, Integrator::kMidpoint, {});
  const std::vector<double> Z1 = first->Lookup(0, x.data(), u.data(), h, false).Z;
  first->~LinearizationCache();
  auto* second = new (storage) LinearizationCache(robot2, Integrator::kMidpoint, {});
  const std::vector<double> Z2 = second->Lookup(0, x.data(), u.data(), h, false).Z;
  second->~LinearizationCache();
  const testing::MidpointLinear cf1 = testing::ClosedFormMidpoint(A1, B, G, h);
  const testing::MidpointLinear cf2 = testing::ClosedFormMidpoint(A2, B, G, h);
  // Z = [A_d B_d G_d], row-major, nz = 4. O(1) entries: 1e-14 absolute.
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(Z1[i * 4 + k], cf1.A(i, k), 1e-14);
      EXPECT_NEAR(Z2[i * 4 + k], cf2.A(i, k), 1e-14) << "A_d(" << i << "," << k
                                                     << ") of the second robot";
    }
  }
}

// The closed-loop derivatives dK/dy and dK/dP (for the analytic lifted Jacobians) against
// central differences of K.
TEST(LinearizationCacheClosedLoopTest, GainDerivativesMatchCentralDifferences) {
  auto robot = LoadPlugin("pendulum");
  LinearizationCache cache(robot, Integrator::kMidpoint, {});
  std::mt19937 rng(42);
  const Eigen::MatrixXd P = testing::RandomSpd(2, &rng);
  std::vector<double> packed = testing::Packed(P);
  Eigen::MatrixXd R(1, 1);
  R << 0.2;
  Eigen::VectorXd y(4);
  y << 0.7, -1.3, 0.4, 0.05;
  ClosedLoopDerivatives c = cache.LookupClosedLoop(0, y.data(), y.data() + 2, y[3],
                                                   packed.data(), R, true);
  ASSERT_TRUE(c.valid && c.has_derivatives);
  ASSERT_EQ(c.dK.size(), size_t(4));
  auto gain_at = [&](const Eigen::VectorXd& yy, const std::vector<double>& pp) {
    return cache.LookupClosedLoop(0, yy.data(), yy.data() + 2, yy[3], pp.data(), R, false).K;
  };
  // dK/dx must be non-zero (A depends on theta) for the check to mean something.
  ASSERT_GT(c.dK[0].cwiseAbs().maxCoeff(), 1e-3);
  // Central differences, step 1e-6: 1e-6 relative to max(1, |dK|) as in jacobian_check.h.
  for (int m = 0; m < 4; ++m) {
    const double s = 1e-6 * std::max(1.0, std::abs(y[m]));
    Eigen::VectorXd yp = y, ym = y;
    yp[m] += s;
    ym[m] -= s;
    const Eigen::MatrixXd numeric = (gain_at(yp, packed) - gain_at(ym, packed)) / (2 * s);
    EXPECT_LE((c.dK[m] - numeric).cwiseAbs().maxCoeff(),
              1e-6 * std::max(1.0, numeric.cwiseAbs().maxCoeff()))
        << "y direction " << m;
    // Copies: both lookups return the same thread-local entry.
    const Eigen::MatrixXd acl_p =
        cache.LookupClosedLoop(0, yp.data(), yp.data() + 2, yp[3], packed.data(), R, false).Acl;
    const Eigen::MatrixXd acl_m =
        cache.LookupClosedLoop(0, ym.data(), ym.data() + 2, ym[3], packed.data(), R, false).Acl;
    const Eigen::MatrixXd numeric_acl = (acl_p - acl_m) / (2 * s);
    EXPECT_LE((c.dAcl[m] - numeric_acl).cwiseAbs().maxCoeff(),
              1e-6 * std::max(1.0, numeric_acl.cwiseAbs().maxCoeff()))
        << "y direction " << m;
  }
  const auto indices = PackedIndices(2);
  for (size_t q = 0; q < packed.size(); ++q) {
    const double s = 1e-6 * std::max(1.0, std::abs(packed[q]));
    auto pp = packed, pm = packed;
    pp[q] += s;
    pm[q] -= s;
    const Eigen::MatrixXd numeric = (gain_at(y, pp) - gain_at(y, pm)) / (2 * s);
    const Eigen::MatrixXd analytic = c.PackedDirectionGain(indices[q].first, indices[q].second);
    EXPECT_LE((analytic - numeric).cwiseAbs().maxCoeff(),
              1e-6 * std::max(1.0, numeric.cwiseAbs().maxCoeff()))
        << "packed P entry " << q;
  }
}

}  // namespace
}  // namespace dirtrel
