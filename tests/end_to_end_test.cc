// End-to-end solves of the shipped problem files through the library (the same path as the
// solver binary: PrepareProblemFile, Solve). Each test checks what the constraints do not
// already enforce: the defects recomputed by a separate code path (the plugin's double
// Dynamics and a hand-written midpoint step, not the solver's Jet residuals), the reported
// cost against the cost of the returned trajectory, and properties of the optimum (bang-bang
// inputs, the known minimum time and its trajectory, an obstacle that changes the answer).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/prepare_problem.h"
#include "solver/problem_names.h"
#include "solver/solve.h"

namespace dirtrel {
namespace {

std::string ProblemPath(const std::string& name) {
  return std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + name;
}

struct Solved {
  PreparedProblem prepared;
  Solution s;
};

Solved SolveFile(const std::string& name, Integrator integrator = Integrator::kMidpoint,
                 bool override_integrator = false) {
  Solved out{PrepareProblemFile(ProblemPath(name)), {}};
  if (override_integrator) out.prepared.problem.integrator = integrator;
  out.s = Solve(out.prepared.problem, out.prepared.robot, SolveOptions(), nullptr);
  return out;
}

// max_i |x_{i+1} - (x_i + h f(x_i + h/2 f(x_i, u_i, 0), u_i, 0))|_inf with the plugin's own
// double Dynamics: the explicit midpoint defect, written out here.
double RecomputedMidpointDefect(const Solution& s, const RobotModel& robot) {
  const int nx = robot.NumStates();
  const std::vector<double> w(robot.NumDisturbances(), 0.0);
  std::vector<double> x(nx), u(robot.NumInputs()), k1(nx), mid(nx), k2(nx);
  double worst = 0.0;
  for (int i = 0; i + 1 < s.N; ++i) {
    for (int j = 0; j < nx; ++j) x[j] = s.x(i, j);
    for (int j = 0; j < int(u.size()); ++j) u[j] = s.u(i, j);
    if (!robot.Dynamics(x.data(), u.data(), w.data(), k1.data())) return INFINITY;
    for (int j = 0; j < nx; ++j) mid[j] = x[j] + 0.5 * s.h * k1[j];
    if (!robot.Dynamics(mid.data(), u.data(), w.data(), k2.data())) return INFINITY;
    for (int j = 0; j < nx; ++j) {
      worst = std::max(worst, std::abs(s.x(i + 1, j) - (x[j] + s.h * k2[j])));
    }
  }
  return worst;
}

// Paper section 6.1 with DIRTRAN: a bang-bang swing-up at the torque limit.
TEST(EndToEnd, PendulumDirtranIsBangBang) {
  const Solved r = SolveFile("pendulum.yaml");
  const Solution& s = r.s;
  ASSERT_TRUE(s.converged) << s.status;
  // The defect constraint is (x_{i+1} - f_h) / h <= 1e-6, so |x_{i+1} - f_h| <= h 1e-6.
  EXPECT_LE(RecomputedMidpointDefect(s, *r.prepared.robot), 1e-6 * s.h);
  int at_limit = 0;
  for (int i = 0; i < s.u.rows(); ++i) at_limit += std::abs(std::abs(s.u(i, 0)) - 3.0) <= 0.03;
  EXPECT_GE(at_limit, 0.8 * s.u.rows()) << at_limit << " of " << s.u.rows() << " at +-3";
  // Minimum time is set by the torque limit, not by the time bounds [1, 4] s: T stays clear of
  // both (a mis-scaled minimum-time term runs to a bound).
  const double T = s.h * (s.N - 1);
  EXPECT_GT(T, 1.1);
  EXPECT_LT(T, 3.9);
}

// With Euler, the prototype (docs/design.md: convergence) found T = 1.48 s and l_W = 3.79 for
// the same problem; a different code path (this one) must land on the same optimum.
TEST(EndToEnd, PendulumDirtranEulerMatchesThePrototype) {
  const Solution s = SolveFile("pendulum.yaml", Integrator::kEuler, true).s;
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_NEAR(s.h * (s.N - 1), 1.48, 0.005);  // the prototype's two digits
  EXPECT_NEAR(s.cost_robust, 3.79, 0.005);
}

// Paper section 6.2 with DIRTRAN: the defects recomputed, and the reported cost is the
// running cost sum_i h [(x_i - x_ref)' Q (x_i - x_ref) + u_i' R u_i] of the returned
// trajectory (cartpole.yaml: Q = 0.5 I, R = 0.05, x_ref = [0, pi, 0, 0], time-weighted).
TEST(EndToEnd, CartPoleDirtranConverges) {
  const Solved r = SolveFile("cartpole.yaml");
  const Solution& s = r.s;
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_LE(RecomputedMidpointDefect(s, *r.prepared.robot), 1e-6 * s.h);
  const Eigen::Vector4d x_ref(0.0, M_PI, 0.0, 0.0);
  double cost = 0.0;
  for (int i = 0; i + 1 < s.N; ++i) {
    const Eigen::Vector4d e = s.x.row(i).transpose() - x_ref;
    cost += s.h * (0.5 * e.squaredNorm() + 0.05 * s.u(i, 0) * s.u(i, 0));
  }
  EXPECT_NEAR(s.cost_nominal, cost, 1e-9 * cost);
  EXPECT_GT(cost, 1.0);  // the swing-up costs something: the comparison means something
}

// Known answer: rest-to-rest minimum time over d = 1 with |u| <= a = 1. The continuous
// optimum is bang-bang, T = 2 sqrt(d / a) = 2, u = +a up to T / 2 and -a after, with
// position d / 2 and speed a T / 2 = 1 at the switch. With N - 1 = 50 intervals the switch
// falls on knot 25, and midpoint and RK4 integrate piecewise-constant inputs on a double
// integrator exactly, so the discrete optimum has no discretisation error: T is 2 up to the
// constraint tolerance (1e-6 on the bounds and defects moves T by O(1e-6)); we allow 1e-4,
// and the same for the trajectory, except the two inputs beside the switch: the interior
// point stops with each bound's slack near mu / y (complementarity 1e-6), and the bound's
// multiplier y, the switching function, falls to zero there, so they sit up to 1.3e-4 inside
// the bound; we allow 1e-3.
TEST(EndToEnd, DoubleIntegratorMinimumTimeMatchesTheContinuousOptimum) {
  for (Integrator integrator : {Integrator::kMidpoint, Integrator::kRk4}) {
    SCOPED_TRACE(ToString(integrator));
    const Solution s = SolveFile("double_integrator.yaml", integrator, true).s;
    ASSERT_TRUE(s.converged) << s.status;
    EXPECT_NEAR(s.h * (s.N - 1), 2.0, 1e-4);
    ASSERT_EQ(s.N, 51);
    for (int i = 0; i < 50; ++i) {
      EXPECT_NEAR(s.u(i, 0), i < 25 ? 1.0 : -1.0, i == 24 || i == 25 ? 1e-3 : 1e-4) << i;
    }
    EXPECT_NEAR(s.x(25, 0), 0.5, 1e-4);
    EXPECT_NEAR(s.x(25, 1), 1.0, 1e-4);
  }
}

double MinObstacleClearance(const Solution& s) {
  // obstacle.yaml: centre (1, 0.05), radius 0.4, in states 0 and 1.
  double g = 1e300;
  for (int i = 0; i < s.N; ++i) {
    const double dx = s.x(i, 0) - 1.0, dy = s.x(i, 1) - 0.05;
    g = std::min(g, dx * dx + dy * dy - 0.16);
  }
  return g;
}

// General inequality g(x) >= 0 on obstacle.yaml (minimum effort from (0, 0) to (2, 0) in
// T = 4 s). Without the obstacle the optimum is the straight line through the circle, with
// cost sum h |u|^2 ~ 12 d^2 / T^3 = 0.75 (the continuous minimum); with it, the solution must
// bend around the circle, touch it (the constraint is active at the optimum) and cost more.
TEST(EndToEnd, ObstacleIsAvoidedWithPenalties) {
  PreparedProblem free = PrepareProblemFile(ProblemPath("obstacle.yaml"));
  free.problem.obstacles.clear();
  const Solution straight = Solve(free.problem, free.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(straight.converged) << straight.status;
  EXPECT_LT(MinObstacleClearance(straight), -0.1);  // the obstacle is in the way
  EXPECT_NEAR(straight.cost_nominal, 0.75, 0.01);

  const Solution s = SolveFile("obstacle.yaml").s;
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_LE(MinObstacleClearance(s), 1e-2);  // active: the optimum touches the obstacle
  EXPECT_GT(s.cost_nominal, straight.cost_nominal + 0.01);  // and the detour costs effort
}

// The same with log barriers once strictly feasible: every knot strictly outside, which the
// penalty method (feasible only to the tolerance) does not promise.
TEST(EndToEnd, ObstacleIsAvoidedStrictlyWithBarriers) {
  PreparedProblem p = PrepareProblemFile(ProblemPath("obstacle.yaml"));
  p.problem.solver.nlp_solver = NlpSolver::kAugmentedLagrangian;  // the barrier phase is its
  p.problem.solver.inequality_method = InequalityMethod::kBarrier;
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  bool used_barrier = false;
  for (const auto& r : s.history) used_barrier = used_barrier || r.phase == "barrier";
  EXPECT_TRUE(used_barrier);
  const double g = MinObstacleClearance(s);
  EXPECT_GT(g, 0.0);
  EXPECT_LE(g, 2e-2);  // the barrier (mu -> 1e-7) keeps it close to the penalty optimum
}

}  // namespace
}  // namespace dirtrel
