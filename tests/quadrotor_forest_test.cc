// End to end: the quadrotor through the forest (paper section 6.3) with DIRTRAN and DIRTREL-2,
// on the shipped problem files at N = 21 (the files' N = 61 takes minutes with DIRTREL; the
// tree constraints and the funnel are the same at any N). Both must converge; the nominal
// paths must clear every tree at the knots; DIRTREL-2's robust tree constraints (the support
// rule of its file) must hold on the funnel that Solve reports, recomputed here from its
// E_i = S_i S_i' and not from the solver's residuals; and the funnel must push the plan off the
// trees, which DIRTRAN's plan touches.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "plugins/loader.h"
#include "solver/io/problem_file.h"
#include "solver/prepare_problem.h"
#include "solver/solve.h"

namespace dirtrel {
namespace {

constexpr int kKnots = 21;

// N is set before PrepareProblem, which resolves the trees' knot ranges against it.
Solution SolveForest(const std::string& name, PreparedProblem* prepared) {
  ProblemFile file = LoadProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + name);
  file.problem.knots = kKnots;
  *prepared = PrepareProblem(std::move(file), RobotSearchPath(""));
  return Solve(prepared->problem, prepared->robot, SolveOptions(), nullptr);
}

// min over the trees and the knots of their range of |p_i - c| - r (m).
double KnotClearance(const Problem& p, const Solution& s) {
  double worst = INFINITY;
  for (const CircleObstacle& o : p.obstacles) {
    const int last = ResolveKnotIndex(o.last_knot, s.N);
    for (int i = o.first_knot; i <= last; ++i) {
      worst = std::min(worst, std::hypot(s.x(i, o.ix) - o.cx, s.x(i, o.iy) - o.cy) - o.radius);
    }
  }
  return worst;
}

// min over the trees and knots of the support rule g(x_i) - sqrt(grad g' E_i grad g), with
// g = |p - c|^2 - r^2 (m^2): >= 0 when the funnel's first-order ellipsoid clears the tree.
double RobustMargin(const Problem& p, const Solution& s) {
  double worst = INFINITY;
  for (const CircleObstacle& o : p.obstacles) {
    const int last = ResolveKnotIndex(o.last_knot, s.N);
    for (int i = o.first_knot; i <= last; ++i) {
      const double dx = s.x(i, o.ix) - o.cx, dy = s.x(i, o.iy) - o.cy;
      const Eigen::MatrixXd& E = s.E[size_t(i)];
      const double a = 2 * dx, b = 2 * dy;
      const double spread =
          a * a * E(o.ix, o.ix) + 2 * a * b * E(o.ix, o.iy) + b * b * E(o.iy, o.iy);
      worst = std::min(worst, dx * dx + dy * dy - o.radius * o.radius - std::sqrt(spread));
    }
  }
  return worst;
}

TEST(QuadrotorForest, DirtranAndDirtrel2ConvergeAndDirtrel2KeepsItsFunnelOffTheTrees) {
  PreparedProblem dirtran_problem, dirtrel_problem;
  const Solution dirtran = SolveForest("quadrotor_forest.yaml", &dirtran_problem);
  const Solution dirtrel = SolveForest("quadrotor_forest_dirtrel2.yaml", &dirtrel_problem);
  ASSERT_TRUE(dirtran.converged) << dirtran.status;
  ASSERT_TRUE(dirtrel.converged) << dirtrel.status;
  ASSERT_EQ(dirtrel_problem.problem.robust.rule, RobustRule::kSupport);
  ASSERT_EQ(dirtrel.E.size(), size_t(kKnots));
  ASSERT_EQ(dirtran.E.size(), size_t(kKnots));

  // The solver's constraint tolerance is 1e-6 in g (m^2); at |p - c| ~ 1 m that is 1e-6 m.
  const double dirtran_clearance = KnotClearance(dirtran_problem.problem, dirtran);
  const double dirtrel_clearance = KnotClearance(dirtrel_problem.problem, dirtrel);
  EXPECT_GE(dirtran_clearance, -1e-6);
  EXPECT_GE(dirtrel_clearance, -1e-6);
  // DIRTRAN's plan rests on a tree (its constraint is active: within 1 mm).
  EXPECT_LE(dirtran_clearance, 1e-3);

  // The support rule smooths |S' grad g| to sqrt(|.|^2 + eps^2) - eps, which is smaller by at
  // most eps = 1e-4 (funnel_spread.h); with the 1e-6 constraint tolerance, -1.01e-4.
  EXPECT_GE(RobustMargin(dirtrel_problem.problem, dirtrel), -1.01e-4);
  // Around DIRTRAN's plan even DIRTREL-1's smaller funnel (the set its file reports l_W for)
  // overlaps a tree (measured: -0.27 m^2), so the robust constraints must move the plan ...
  EXPECT_LT(RobustMargin(dirtran_problem.problem, dirtran), -0.05);
  // ... and DIRTREL-2 keeps off the trees where DIRTRAN touches them (measured: 0.142 m).
  EXPECT_GE(dirtrel_clearance, 0.05);
}

}  // namespace
}  // namespace dirtrel
