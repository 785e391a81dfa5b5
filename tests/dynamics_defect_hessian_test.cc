// The exact Hessian of a dynamics defect (solver/residuals/dynamics_defect_hessian.h, nested
// forward mode through the plugin's RobotModel::Hessian) and the plugin memo that it and the
// multi-pass Jacobians use (solver/dynamics/dynamics_memo.h):
//
//   sum_i w_i d^2 c_i / dy^2   against central differences of the exact gradient J' w (first-
//                              order Jets), on the pendulum, cart-pole and quadrotor plugins
//                              (blocks of 5, 11 and 29 coordinates: one, two and four lane
//                              chunks) with the Euler, midpoint and RK4 rules;
//   the memo                   one plugin call per point and order inside a scope, none kept
//                              after it, and results identical to the unmemoized ones.
#include "solver/residuals/dynamics_defect_hessian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "plugins/loader.h"
#include "solver/dynamics/dynamics_memo.h"
#include "solver/problem_names.h"
#include "solver/residuals/autodiff.h"
#include "solver/residuals/memoized_dynamics.h"
#include "tests/support/forwarding_robot.h"

namespace dirtrel {
namespace {

std::shared_ptr<RobotModel> LoadShipped(const std::string& name) {
  return LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_" + name + ".so");
}

// The block's coordinates y = (x_i, u_i, h, x_{i+1}) at a random, non-trivial point.
struct Point {
  std::vector<std::vector<double>> blocks;
  std::vector<double*> pointers;
};
Point RandomPoint(const RobotModel& robot, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int nx = robot.NumStates(), nu = robot.NumInputs();
  Point p;
  p.blocks = {std::vector<double>(nx), std::vector<double>(nu), {0.05}, std::vector<double>(nx)};
  for (auto* b : {&p.blocks[0], &p.blocks[1], &p.blocks[3]}) {
    for (double& v : *b) v = unit(gen);
  }
  for (auto& b : p.blocks) p.pointers.push_back(b.data());
  return p;
}

// sum_i w_i d^2 c_i / dy^2 by central differences of the gradient J' w from the first-order
// Jets, with steps eps^(1/3) (1 + |y_k|).
Eigen::MatrixXd DifferencedHessian(const ceres::CostFunction& f, Point* p,
                                   const Eigen::VectorXd& w) {
  const std::vector<int32_t>& sizes = f.parameter_block_sizes();
  const int n = std::accumulate(sizes.begin(), sizes.end(), 0), m = f.num_residuals();
  auto gradient = [&] {
    std::vector<std::vector<double>> jac(sizes.size());
    std::vector<double*> jp;
    for (size_t b = 0; b < sizes.size(); ++b) {
      jac[b].resize(size_t(m) * size_t(sizes[b]));
      jp.push_back(jac[b].data());
    }
    std::vector<double> r(static_cast<size_t>(m));
    EXPECT_TRUE(f.Evaluate(p->pointers.data(), r.data(), jp.data()));
    Eigen::VectorXd g(n);
    for (size_t b = 0, at = 0; b < sizes.size(); at += size_t(sizes[b]), ++b) {
      for (int e = 0; e < sizes[b]; ++e) {
        double s = 0.0;
        for (int i = 0; i < m; ++i) s += w[i] * jac[b][size_t(i) * size_t(sizes[b]) + size_t(e)];
        g[Eigen::Index(at) + e] = s;
      }
    }
    return g;
  };
  Eigen::MatrixXd h(n, n);
  const double step = std::cbrt(std::numeric_limits<double>::epsilon());
  for (size_t b = 0, at = 0; b < sizes.size(); at += size_t(sizes[b]), ++b) {
    for (int e = 0; e < sizes[b]; ++e) {
      double& y = p->blocks[b][size_t(e)];
      const double y0 = y, dy = step * (1.0 + std::abs(y0));
      y = y0 + dy;
      const Eigen::VectorXd plus = gradient();
      y = y0 - dy;
      const Eigen::VectorXd minus = gradient();
      y = y0;
      h.col(Eigen::Index(at) + e) = (plus - minus) / (2.0 * dy);
    }
  }
  return h;
}

struct Case {
  std::string robot;
  Integrator integrator;
};

class DefectHessian : public ::testing::TestWithParam<Case> {};

TEST_P(DefectHessian, MatchesDifferencesOfTheExactGradient) {
  const std::shared_ptr<RobotModel> robot = LoadShipped(GetParam().robot);
  ASSERT_TRUE(robot);
  const DynamicsDefectResidual defect(robot, GetParam().integrator);
  const auto function = MakeAutoDiffCostFunction(defect);
  const auto exact = MakeDynamicsDefectHessian(defect);
  for (unsigned seed : {1u, 2u, 3u}) {
    Point p = RandomPoint(*robot, seed);
    std::mt19937 gen(seed + 100);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Eigen::VectorXd w(robot->NumStates());
    for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = unit(gen);
    Eigen::MatrixXd h;
    ASSERT_TRUE(exact->Evaluate(p.pointers.data(), w.data(), &h));
    const Eigen::MatrixXd reference = DifferencedHessian(*function, &p, w);
    ASSERT_EQ(h.rows(), reference.rows());
    EXPECT_EQ((h - h.transpose()).lpNorm<Eigen::Infinity>(), 0.0);
    // Central differences with steps eps^(1/3) ~ 6e-6: truncation ~4e-11 times the third
    // derivatives, rounding ~eps / 6e-6 ~ 4e-11 times the gradient; with the derivatives of
    // these models (and the 1/h = 20 of the defect) below ~1e3, 1e-6 of max(1, |H|) is a
    // margin of ~10x, and a wrong entry is off by O(|H|).
    const double scale = std::max(1.0, reference.lpNorm<Eigen::Infinity>());
    EXPECT_LE((h - reference).lpNorm<Eigen::Infinity>(), 1e-6 * scale)
        << GetParam().robot << " seed " << seed << "\nexact\n"
        << h << "\ndifferenced\n"
        << reference;
    // Not a vacuous comparison: the defect is curved in these coordinates.
    EXPECT_GT(reference.lpNorm<Eigen::Infinity>(), 1e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Plugins, DefectHessian,
    ::testing::Values(Case{"pendulum", Integrator::kEuler}, Case{"pendulum", Integrator::kMidpoint},
                      Case{"pendulum", Integrator::kRk4}, Case{"cartpole", Integrator::kMidpoint},
                      Case{"cartpole", Integrator::kRk4}, Case{"quadrotor", Integrator::kMidpoint},
                      Case{"quadrotor", Integrator::kRk4}),
    [](const ::testing::TestParamInfo<Case>& info) {
      return info.param.robot + "_" + ToString(info.param.integrator);
    });

// A robot that counts its Jacobian and Hessian calls and forwards them to a shipped plugin.
class CountingRobot : public testing::ForwardingRobot {
 public:
  using ForwardingRobot::ForwardingRobot;
  bool Jacobian(const double* x, const double* u, const double* w, double* xdot,
                double* jacobian) const override {
    ++jacobians;
    return ForwardingRobot::Jacobian(x, u, w, xdot, jacobian);
  }
  bool Hessian(const double* x, const double* u, const double* w, double* xdot, double* jacobian,
               double* hessian) const override {
    ++hessians;
    return ForwardingRobot::Hessian(x, u, w, xdot, jacobian, hessian);
  }
  mutable int jacobians = 0, hessians = 0;
};

// The quadrotor's defect has 29 coordinates: two passes of 16 Jet lanes per Jacobian, four
// lane chunks (ten runs) per Hessian; the midpoint rule calls the plugin at two points.
TEST(DynamicsMemo, CallsThePluginOncePerPointInsideAScope) {
  auto robot = std::make_shared<CountingRobot>(LoadShipped("quadrotor"));
  const DynamicsDefectResidual defect(robot, Integrator::kMidpoint);
  const auto plain = MakeAutoDiffCostFunction(defect);
  const MemoizedDynamicsCostFunction memoized(MakeAutoDiffCostFunction(defect));
  Point p = RandomPoint(*robot, 5);
  const int nx = robot->NumStates(), nu = robot->NumInputs();
  std::vector<double> r1(nx), r2(nx);
  std::vector<std::vector<double>> j1, j2;
  std::vector<double*> jp1, jp2;
  for (int size : {nx, nu, 1, nx}) {
    j1.emplace_back(size_t(nx) * size_t(size));
    j2.emplace_back(size_t(nx) * size_t(size));
  }
  for (size_t b = 0; b < j1.size(); ++b) {
    jp1.push_back(j1[b].data());
    jp2.push_back(j2[b].data());
  }
  ASSERT_TRUE(plain->Evaluate(p.pointers.data(), r1.data(), jp1.data()));
  EXPECT_EQ(robot->jacobians, 4);  // two passes, two points
  robot->jacobians = 0;
  ASSERT_TRUE(memoized.Evaluate(p.pointers.data(), r2.data(), jp2.data()));
  EXPECT_EQ(robot->jacobians, 2);  // two points
  EXPECT_EQ(r1, r2);
  EXPECT_EQ(j1, j2);

  // Nothing is kept after the scope: the same evaluation calls the plugin again.
  robot->jacobians = 0;
  ASSERT_TRUE(memoized.Evaluate(p.pointers.data(), r2.data(), jp2.data()));
  EXPECT_EQ(robot->jacobians, 2);

  // The Hessian's ten runs: one plugin Hessian per point.
  const auto exact = MakeDynamicsDefectHessian(defect);
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(nx);
  Eigen::MatrixXd h;
  robot->hessians = 0;
  ASSERT_TRUE(exact->Evaluate(p.pointers.data(), w.data(), &h));
  EXPECT_EQ(robot->hessians, 2);
}

// A parameter set between two scopes is seen by the second: the memo does not outlive its
// scope.
TEST(DynamicsMemo, SeesAParameterChangeBetweenScopes) {
  auto robot = std::make_shared<CountingRobot>(LoadShipped("pendulum"));
  const DynamicsDefectResidual defect(robot, Integrator::kMidpoint);
  const MemoizedDynamicsCostFunction memoized(MakeAutoDiffCostFunction(defect));
  Point p = RandomPoint(*robot, 9);
  std::vector<double> before(2), after(2);
  std::vector<double> jac_x(4), jac_u(2), jac_h(2), jac_next(4);
  double* jacobians[4] = {jac_x.data(), jac_u.data(), jac_h.data(), jac_next.data()};
  ASSERT_TRUE(memoized.Evaluate(p.pointers.data(), before.data(), jacobians));
  const std::vector<ParameterInfo> params = robot->Parameters();
  ASSERT_FALSE(params.empty());
  std::string error;
  ASSERT_TRUE(robot->SetParameter(params[0].name, 2.0 * params[0].value + 1.0, &error)) << error;
  ASSERT_TRUE(memoized.Evaluate(p.pointers.data(), after.data(), jacobians));
  EXPECT_NE(before, after);
}

}  // namespace
}  // namespace dirtrel
