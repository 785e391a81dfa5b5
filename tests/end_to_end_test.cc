// End-to-end solves of the shipped problem files through the library (the same path as the
// solver binary: PrepareProblemFile, Solve).
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "solver/prepare_problem.h"
#include "solver/problem_names.h"
#include "solver/solve.h"

namespace dirtrel {
namespace {

std::string ProblemPath(const std::string& name) {
  return std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + name;
}

Solution SolveFile(const std::string& name, Integrator integrator = Integrator::kMidpoint,
                   bool override_integrator = false) {
  PreparedProblem p = PrepareProblemFile(ProblemPath(name));
  if (override_integrator) p.problem.integrator = integrator;
  return Solve(p.problem, p.robot, SolveOptions(), nullptr);
}

// Paper section 6.1 with DIRTRAN: a bang-bang swing-up at the torque limit.
TEST(EndToEnd, PendulumDirtranIsBangBang) {
  const Solution s = SolveFile("pendulum.yaml");
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_LE(s.max_defect, 1e-6);
  int at_limit = 0;
  for (int i = 0; i < s.u.rows(); ++i) at_limit += std::abs(std::abs(s.u(i, 0)) - 3.0) <= 0.03;
  EXPECT_GE(at_limit, 0.8 * s.u.rows()) << at_limit << " of " << s.u.rows() << " at +-3";
  const double T = s.h * (s.N - 1);
  // Minimum time lies inside the bounds [1, 4] s (measured 1.6046 s with midpoint).
  EXPECT_GT(T, 1.0);
  EXPECT_LT(T, 4.0);
  // x_0 = x0 and x_N = goal hold to the constraint tolerance.
  EXPECT_NEAR(s.x(0, 0), 0.0, 1e-6);
  EXPECT_NEAR(s.x(s.N - 1, 0), M_PI, 1e-6);
  EXPECT_NEAR(s.x(s.N - 1, 1), 0.0, 1e-6);
}

// With Euler, the prototype (docs/design.md: convergence) found T = 1.48 s and l_W = 3.79 for
// the same problem; a different code path (this one) must land on the same optimum.
TEST(EndToEnd, PendulumDirtranEulerMatchesThePrototype) {
  const Solution s = SolveFile("pendulum.yaml", Integrator::kEuler, true);
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_NEAR(s.h * (s.N - 1), 1.48, 0.005);   // the prototype's two digits
  EXPECT_NEAR(s.cost_robust, 3.79, 0.005);
}

// Paper section 6.2 with DIRTRAN.
TEST(EndToEnd, CartPoleDirtranConverges) {
  const Solution s = SolveFile("cartpole.yaml");
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_LE(s.max_defect, 1e-6);
  EXPECT_NEAR(s.x(s.N - 1, 1), M_PI, 1e-6);
  EXPECT_LE(s.u.cwiseAbs().maxCoeff(), 10.0 + 1e-5);  // bound, to the constraint tolerance
}

// Known answer: rest-to-rest minimum time over d = 1 with |u| <= a = 1. The continuous
// optimum is bang-bang, T = 2 sqrt(d / a) = 2. With N - 1 = 50 intervals the switch falls on
// a knot, and midpoint and RK4 integrate piecewise-constant inputs on a double integrator
// exactly, so the discrete optimum has no discretisation error: T is 2 up to the constraint
// tolerance (1e-6 on the bounds and defects moves T by O(1e-6)); we allow 1e-4.
TEST(EndToEnd, DoubleIntegratorMinimumTimeMatchesTheContinuousOptimum) {
  for (Integrator integrator : {Integrator::kMidpoint, Integrator::kRk4}) {
    SCOPED_TRACE(ToString(integrator));
    const Solution s = SolveFile("double_integrator.yaml", integrator, true);
    ASSERT_TRUE(s.converged) << s.status;
    EXPECT_NEAR(s.h * (s.N - 1), 2.0, 1e-4);
    EXPECT_LE(s.max_defect, 1e-6);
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

// General inequality g(x) >= 0: the straight line from (0,0) to (2,0) crosses the circle, so
// the solution must bend around it and touch it (the constraint is active at the optimum).
TEST(EndToEnd, ObstacleIsAvoidedWithPenalties) {
  const Solution s = SolveFile("obstacle.yaml");
  ASSERT_TRUE(s.converged) << s.status;
  const double g = MinObstacleClearance(s);
  EXPECT_GE(g, -1e-6);  // feasible to the constraint tolerance
  EXPECT_LE(g, 1e-2);   // and active: the optimum touches the obstacle
}

// The same with log barriers once strictly feasible: every knot strictly outside.
TEST(EndToEnd, ObstacleIsAvoidedStrictlyWithBarriers) {
  PreparedProblem p = PrepareProblemFile(ProblemPath("obstacle.yaml"));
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
