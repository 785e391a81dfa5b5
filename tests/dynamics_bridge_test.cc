// The Jet bridge (solver/dynamics/dynamics_bridge.h) on the pendulum and cart-pole plugins:
//
//   Jet<double, 4>             f.v = J dz, against the plugin's Jacobian times the seed lanes
//   Jet<Jet<double, 3>, 3>     f.a = f + J d t,  f.v[k] = J b_k + (J c_k + H[b_k, d]) t,
//                              against loops over the plugin's Jacobian and Hessian arrays
//   IntegratorStep             second derivatives of f_h (nested Jets) against central
//                              differences of its first derivatives (first-order Jets)
//
// and a robot that returns NaN (or false) makes EvaluateDynamics return false at every order.
#include "solver/dynamics/dynamics_bridge.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "plugins/loader.h"
#include "solver/dynamics/integrator.h"
#include "solver/problem_names.h"

namespace dirtrel {
namespace {

using J4 = ceres::Jet<double, 4>;
using J3 = ceres::Jet<double, 3>;
using JJ3 = ceres::Jet<J3, 3>;

// The bridge and the reference below compute the same short dot products (at most
// nz^2 = 36 terms of magnitude below ~100) in different orders: they agree to rounding,
// ~1e-14; 1e-12 relative to max(1, |expected|) leaves margin and catches any wrong term.
constexpr double kRoundingTolerance = 1e-12;

double RelativeError(double actual, double expected) {
  return std::abs(actual - expected) / std::max(1.0, std::abs(expected));
}

std::shared_ptr<RobotModel> LoadShipped(const std::string& name) {
  return LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_" + name + ".so");
}

// The plugin's own arrays at z = [x; u; w].
struct Derivatives {
  std::vector<double> f, jacobian, hessian;
};
Derivatives PluginDerivatives(const RobotModel& robot, const std::vector<double>& z) {
  const int nx = robot.NumStates(), nu = robot.NumInputs();
  const int nz = static_cast<int>(z.size());
  Derivatives d;
  d.f.resize(nx);
  d.jacobian.resize(static_cast<size_t>(nx) * nz);
  d.hessian.resize(static_cast<size_t>(nx) * nz * nz);
  std::vector<double> f2(nx), j2(d.jacobian.size());
  EXPECT_TRUE(robot.Dynamics(z.data(), z.data() + nx, z.data() + nx + nu, d.f.data()));
  EXPECT_TRUE(robot.Hessian(z.data(), z.data() + nx, z.data() + nx + nu, f2.data(), j2.data(),
                            d.hessian.data()));
  std::vector<double> f3(nx);
  EXPECT_TRUE(
      robot.Jacobian(z.data(), z.data() + nx, z.data() + nx + nu, f3.data(), d.jacobian.data()));
  return d;
}

class DynamicsBridgeTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    robot_ = LoadShipped(GetParam());
    nx_ = robot_->NumStates();
    nu_ = robot_->NumInputs();
    nw_ = robot_->NumDisturbances();
    nz_ = nx_ + nu_ + nw_;
  }
  // A point with entries in [-1.5, 1.5] and seed lanes in [-1, 1].
  std::vector<double> RandomVector(int n, double range) {
    std::uniform_real_distribution<double> dist(-range, range);
    std::vector<double> v(n);
    for (double& e : v) e = dist(rng_);
    return v;
  }

  std::shared_ptr<RobotModel> robot_;
  int nx_ = 0, nu_ = 0, nw_ = 0, nz_ = 0;
  std::mt19937 rng_{12345};
};

TEST_P(DynamicsBridgeTest, DoubleIsThePluginsDynamics) {
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<double> z = RandomVector(nz_, 1.5);
    std::vector<double> xdot(nx_), expected(nx_);
    ASSERT_TRUE(
        EvaluateDynamics(*robot_, z.data(), z.data() + nx_, z.data() + nx_ + nu_, xdot.data()));
    ASSERT_TRUE(robot_->Dynamics(z.data(), z.data() + nx_, z.data() + nx_ + nu_, expected.data()));
    for (int i = 0; i < nx_; ++i) EXPECT_EQ(xdot[i], expected[i]) << "f_" << i;
  }
}

TEST_P(DynamicsBridgeTest, FirstOrderLanesAreJacobianTimesSeeds) {
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const std::vector<double> z0 = RandomVector(nz_, 1.5);
    // seeds[j][l]: lane l of input j.
    std::vector<std::vector<double>> seeds(nz_);
    std::vector<J4> z(nz_);
    for (int j = 0; j < nz_; ++j) {
      seeds[j] = RandomVector(4, 1.0);
      z[j].a = z0[j];
      for (int l = 0; l < 4; ++l) z[j].v[l] = seeds[j][l];
    }
    std::vector<J4> xdot(nx_);
    ASSERT_TRUE(
        EvaluateDynamics(*robot_, z.data(), z.data() + nx_, z.data() + nx_ + nu_, xdot.data()));
    const Derivatives d = PluginDerivatives(*robot_, z0);
    for (int i = 0; i < nx_; ++i) {
      EXPECT_LE(RelativeError(xdot[i].a, d.f[i]), kRoundingTolerance) << "f_" << i;
      for (int l = 0; l < 4; ++l) {
        double expected = 0.0;
        for (int j = 0; j < nz_; ++j) expected += d.jacobian[i * nz_ + j] * seeds[j][l];
        EXPECT_LE(RelativeError(xdot[i].v[l], expected), kRoundingTolerance)
            << "lane " << l << " of f_" << i << ": " << xdot[i].v[l] << " vs " << expected;
      }
    }
  }
}

TEST_P(DynamicsBridgeTest, NestedJetGivesValueFirstAndSecondOrderTerms) {
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    // z(s, t) = z0 + d t + sum_k (b_k + c_k t) s_k, all parts random.
    const std::vector<double> z0 = RandomVector(nz_, 1.5);
    std::vector<std::vector<double>> dd(nz_), b(nz_);
    std::vector<std::vector<std::vector<double>>> c(nz_);
    std::vector<JJ3> z(nz_);
    for (int j = 0; j < nz_; ++j) {
      dd[j] = RandomVector(3, 1.0);
      b[j] = RandomVector(3, 1.0);
      z[j].a.a = z0[j];
      for (int m = 0; m < 3; ++m) z[j].a.v[m] = dd[j][m];
      c[j].resize(3);
      for (int k = 0; k < 3; ++k) {
        c[j][k] = RandomVector(3, 1.0);
        z[j].v[k].a = b[j][k];
        for (int m = 0; m < 3; ++m) z[j].v[k].v[m] = c[j][k][m];
      }
    }
    std::vector<JJ3> xdot(nx_);
    ASSERT_TRUE(
        EvaluateDynamics(*robot_, z.data(), z.data() + nx_, z.data() + nx_ + nu_, xdot.data()));
    const Derivatives d = PluginDerivatives(*robot_, z0);
    auto J = [&](int i, int j) { return d.jacobian[i * nz_ + j]; };
    auto H = [&](int i, int j, int l) { return d.hessian[(i * nz_ + j) * nz_ + l]; };
    for (int i = 0; i < nx_; ++i) {
      EXPECT_LE(RelativeError(xdot[i].a.a, d.f[i]), kRoundingTolerance) << "value of f_" << i;
      for (int m = 0; m < 3; ++m) {
        double jd = 0.0;
        for (int j = 0; j < nz_; ++j) jd += J(i, j) * dd[j][m];
        EXPECT_LE(RelativeError(xdot[i].a.v[m], jd), kRoundingTolerance)
            << "(J d)_" << m << " of f_" << i;
      }
      for (int k = 0; k < 3; ++k) {
        double jb = 0.0;
        for (int j = 0; j < nz_; ++j) jb += J(i, j) * b[j][k];
        EXPECT_LE(RelativeError(xdot[i].v[k].a, jb), kRoundingTolerance)
            << "J b_" << k << " of f_" << i;
        for (int m = 0; m < 3; ++m) {
          double expected = 0.0;
          for (int j = 0; j < nz_; ++j) {
            expected += J(i, j) * c[j][k][m];
            for (int l = 0; l < nz_; ++l) expected += H(i, j, l) * b[j][k] * dd[l][m];
          }
          EXPECT_LE(RelativeError(xdot[i].v[k].v[m], expected), kRoundingTolerance)
              << "(J c_" << k << " + H[b_" << k << ", d])_" << m << " of f_" << i << ": "
              << xdot[i].v[k].v[m] << " vs " << expected;
        }
      }
    }
  }
}

// p = [x; u; w; h], at most 8 entries (cart-pole: 7).
constexpr int kLanes = 8;
using JP = ceres::Jet<double, kLanes>;
using JJP = ceres::Jet<JP, kLanes>;

template <typename T>
bool Step(Integrator integrator, const RobotModel& robot, const std::vector<T>& p,
          std::vector<T>* next) {
  const int nx = robot.NumStates(), nu = robot.NumInputs();
  next->resize(nx);
  return IntegratorStep(integrator, robot, p.data(), p.data() + nx, p.data() + nx + nu, p.back(),
                        next->data());
}

// d x_next / d p with first-order Jets: jac[i][k].
bool FirstDerivatives(Integrator integrator, const RobotModel& robot, const std::vector<double>& p0,
                      std::vector<std::vector<double>>* jac) {
  std::vector<JP> p(p0.size());
  for (size_t j = 0; j < p0.size(); ++j) p[j] = JP(p0[j], static_cast<int>(j));
  std::vector<JP> next;
  if (!Step(integrator, robot, p, &next)) return false;
  jac->assign(next.size(), std::vector<double>(p0.size()));
  for (size_t i = 0; i < next.size(); ++i) {
    for (size_t k = 0; k < p0.size(); ++k) (*jac)[i][k] = next[i].v[k];
  }
  return true;
}

class IntegratorSecondOrderTest
    : public ::testing::TestWithParam<std::tuple<std::string, Integrator>> {};

TEST_P(IntegratorSecondOrderTest, NestedJetsMatchDifferencesOfFirstOrderJets) {
  const auto robot = LoadShipped(std::get<0>(GetParam()));
  const Integrator integrator = std::get<1>(GetParam());
  const int nx = robot->NumStates();
  std::vector<double> p0;  // [x; u; w; h]
  if (robot->Name() == "pendulum") {
    p0 = {0.7, -1.3, 2.1, 0.15, 0.05};
  } else {
    p0 = {0.3, 2.5, -0.4, 1.1, 3.0, -0.5, 0.04};
  }
  const int np = static_cast<int>(p0.size());
  ASSERT_EQ(np, nx + robot->NumInputs() + robot->NumDisturbances() + 1);
  ASSERT_LE(np, kLanes);

  // Second derivatives: inner lane m and outer lane k both seed p_k (d = e_m, b_k = e_k,
  // c_k = 0), so next[i].v[k].v[m] = d^2 x_next_i / d p_k d p_m.
  std::vector<JJP> p(np);
  for (int j = 0; j < np; ++j) p[j] = JJP(JP(p0[j], j), j);
  std::vector<JJP> next;
  ASSERT_TRUE(Step(integrator, *robot, p, &next));

  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(FirstDerivatives(integrator, *robot, p0, &jac));
  std::vector<double> value(nx);
  std::vector<double> pd = p0;
  ASSERT_TRUE(Step(integrator, *robot, pd, &value));

  // Central differences of an exact (to rounding) Jacobian, step 1e-6 max(1, |p_m|):
  // truncation ~1e-12, rounding ~eps |J| / step ~ 1e-9 for |J| up to ~10; 1e-6 relative to
  // max(1, |H|) (the tolerance asked for) catches any wrong second-order term above that.
  for (int m = 0; m < np; ++m) {
    const double step = 1e-6 * std::max(1.0, std::abs(p0[m]));
    std::vector<double> plus = p0, minus = p0;
    plus[m] += step;
    minus[m] -= step;
    std::vector<std::vector<double>> jp, jm;
    ASSERT_TRUE(FirstDerivatives(integrator, *robot, plus, &jp));
    ASSERT_TRUE(FirstDerivatives(integrator, *robot, minus, &jm));
    for (int i = 0; i < nx; ++i) {
      for (int k = 0; k < np; ++k) {
        const double numeric = (jp[i][k] - jm[i][k]) / (2 * step);
        EXPECT_LE(RelativeError(next[i].v[k].v[m], numeric), 1e-6)
            << "d^2 x_next_" << i << " / d p_" << k << " d p_" << m << ": nested "
            << next[i].v[k].v[m] << " vs numeric " << numeric;
      }
    }
  }
  // The lower-order parts of the nested Jet are the value and the first-order Jacobian.
  for (int i = 0; i < nx; ++i) {
    EXPECT_LE(RelativeError(next[i].a.a, value[i]), kRoundingTolerance) << "x_next_" << i;
    for (int k = 0; k < np; ++k) {
      EXPECT_LE(RelativeError(next[i].v[k].a, jac[i][k]), kRoundingTolerance)
          << "outer lane " << k << " of x_next_" << i;
      EXPECT_LE(RelativeError(next[i].a.v[k], jac[i][k]), kRoundingTolerance)
          << "inner lane " << k << " of x_next_" << i;
    }
  }
}

// The first-order Jets of the step against central differences of its double evaluation, so
// the reference of the test above is itself checked. Step 1e-6 max(1, |p|): truncation ~1e-12,
// rounding ~eps |x_next| / step ~ 1e-10; 1e-6 relative to max(1, |J|) leaves a margin.
TEST_P(IntegratorSecondOrderTest, FirstOrderJetsMatchDifferencesOfValues) {
  const auto robot = LoadShipped(std::get<0>(GetParam()));
  const Integrator integrator = std::get<1>(GetParam());
  const int nx = robot->NumStates();
  const int np = nx + robot->NumInputs() + robot->NumDisturbances() + 1;
  std::vector<double> p0(np);
  for (int j = 0; j < np; ++j) p0[j] = 0.4 * std::sin(1.7 * j + 0.3);
  p0.back() = 0.05;  // h
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(FirstDerivatives(integrator, *robot, p0, &jac));
  for (int k = 0; k < np; ++k) {
    const double step = 1e-6 * std::max(1.0, std::abs(p0[k]));
    std::vector<double> plus = p0, minus = p0, fp, fm;
    plus[k] += step;
    minus[k] -= step;
    ASSERT_TRUE(Step(integrator, *robot, plus, &fp));
    ASSERT_TRUE(Step(integrator, *robot, minus, &fm));
    for (int i = 0; i < nx; ++i) {
      const double numeric = (fp[i] - fm[i]) / (2 * step);
      EXPECT_LE(RelativeError(jac[i][k], numeric), 1e-6)
          << "d x_next_" << i << " / d p_" << k << ": jet " << jac[i][k] << " vs numeric "
          << numeric;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, DynamicsBridgeTest,
                         ::testing::Values("pendulum", "cartpole"));

INSTANTIATE_TEST_SUITE_P(
    ShippedRobots, IntegratorSecondOrderTest,
    ::testing::Combine(::testing::Values("pendulum", "cartpole"),
                       ::testing::Values(Integrator::kMidpoint, Integrator::kEuler,
                                         Integrator::kRk4)),
    [](const ::testing::TestParamInfo<std::tuple<std::string, Integrator>>& info) {
      return std::get<0>(info.param) + "_" + ToString(std::get<1>(info.param));
    });

// A robot (nx = 2, nu = 1, nw = 1, xdot = 0) with one defect, for the failure paths.
class BrokenRobot : public RobotModel {
 public:
  enum Defect { kNone, kNanValue, kNanJacobian, kNanHessian, kReturnsFalse };
  explicit BrokenRobot(Defect defect) : defect_(defect) {}

  std::string Name() const override { return "broken"; }
  int NumStates() const override { return 2; }
  int NumInputs() const override { return 1; }
  int NumDisturbances() const override { return 1; }
  int NumConfigurations() const override { return 1; }
  std::vector<std::string> StateNames() const override { return {"q", "qdot"}; }
  std::vector<std::string> InputNames() const override { return {"u"}; }
  std::vector<std::string> DisturbanceNames() const override { return {"w"}; }
  std::vector<ParameterInfo> Parameters() const override { return {}; }
  bool SetParameter(const std::string&, double, std::string*) override { return false; }

  bool Dynamics(const double*, const double*, const double*, double* xdot) const override {
    xdot[0] = 0.0;
    xdot[1] = defect_ == kNanValue ? kNan : 0.0;
    return defect_ != kReturnsFalse;
  }
  bool Jacobian(const double* x, const double* u, const double* w, double* xdot,
                double* jacobian) const override {
    const bool ok = Dynamics(x, u, w, xdot);
    std::fill(jacobian, jacobian + 2 * 4, 0.0);
    if (defect_ == kNanJacobian) jacobian[1 * 4 + 2] = kNan;
    return ok;
  }
  bool Hessian(const double* x, const double* u, const double* w, double* xdot, double* jacobian,
               double* hessian) const override {
    const bool ok = Jacobian(x, u, w, xdot, jacobian);
    std::fill(hessian, hessian + 2 * 4 * 4, 0.0);
    if (defect_ == kNanHessian) hessian[(1 * 4 + 0) * 4 + 3] = kNan;
    return ok;
  }

 private:
  static constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  const Defect defect_;
};

template <typename T>
bool EvaluateBroken(BrokenRobot::Defect defect) {
  const BrokenRobot robot(defect);
  std::vector<T> z(4, sdk::Constant<T>(0.5)), xdot(2);
  return EvaluateDynamics(robot, z.data(), z.data() + 2, z.data() + 3, xdot.data());
}

TEST(DynamicsBridgeFailureTest, FiniteRobotEvaluates) {
  // The control case: without a defect every order succeeds.
  EXPECT_TRUE(EvaluateBroken<double>(BrokenRobot::kNone));
  EXPECT_TRUE(EvaluateBroken<J4>(BrokenRobot::kNone));
  EXPECT_TRUE(EvaluateBroken<JJ3>(BrokenRobot::kNone));
}

TEST(DynamicsBridgeFailureTest, NanValueFailsAtEveryOrder) {
  EXPECT_FALSE(EvaluateBroken<double>(BrokenRobot::kNanValue));
  EXPECT_FALSE(EvaluateBroken<J4>(BrokenRobot::kNanValue));
  EXPECT_FALSE(EvaluateBroken<JJ3>(BrokenRobot::kNanValue));
}

TEST(DynamicsBridgeFailureTest, NanJacobianFailsTheFirstOrderBridge) {
  // The value is finite, d f_1 / d u is NaN: the lanes J dz are NaN (NaN * 0 is NaN), so the
  // Jet is not finite and the bridge must say so (dynamics_bridge.h: "returns false when the
  // plugin ... returns a non-finite value"). Note that ceres::isfinite(Jet) of Ceres 2.1
  // looks at the scalar part only.
  EXPECT_FALSE(EvaluateBroken<J4>(BrokenRobot::kNanJacobian))
      << "EvaluateDynamics<Jet<double, 4>> accepted a NaN Jacobian";
}

TEST(DynamicsBridgeFailureTest, NanDerivativeFailsTheSecondOrderBridge) {
  EXPECT_FALSE(EvaluateBroken<JJ3>(BrokenRobot::kNanJacobian));
  EXPECT_FALSE(EvaluateBroken<JJ3>(BrokenRobot::kNanHessian));
}

TEST(DynamicsBridgeFailureTest, UnusedNanDerivativesDoNotMatter) {
  // The double path never asks for derivatives, the first-order path not for the Hessian.
  EXPECT_TRUE(EvaluateBroken<double>(BrokenRobot::kNanJacobian));
  EXPECT_TRUE(EvaluateBroken<J4>(BrokenRobot::kNanHessian));
}

TEST(DynamicsBridgeFailureTest, PluginFailureFailsAtEveryOrder) {
  EXPECT_FALSE(EvaluateBroken<double>(BrokenRobot::kReturnsFalse));
  EXPECT_FALSE(EvaluateBroken<J4>(BrokenRobot::kReturnsFalse));
  EXPECT_FALSE(EvaluateBroken<JJ3>(BrokenRobot::kReturnsFalse));
}

TEST(DynamicsBridgeFailureTest, NanMakesTheIntegratorStepFail) {
  const BrokenRobot robot(BrokenRobot::kNanValue);
  std::vector<double> z(4, 0.5), next(2);
  EXPECT_FALSE(IntegratorStep(Integrator::kMidpoint, robot, z.data(), z.data() + 2, z.data() + 3,
                              0.1, next.data()));
}

}  // namespace
}  // namespace dirtrel
