// DIRTREL in the reduced formulation end to end, against the lifted formulation on the same
// problems (solver.formulation: reduced | lifted).
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "solver/dynamics/linearization.h"
#include "solver/lqr/robust_cost.h"
#include "solver/lqr/tvlqr.h"
#include "solver/prepare_problem.h"
#include "solver/solve.h"

namespace dirtrel {
namespace {

Solution SolveWith(const std::string& file, Formulation formulation, int knots = 0) {
  PreparedProblem p =
      PrepareProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + file);
  p.problem.method = Method::kDirtrel;
  p.problem.solver.formulation = formulation;
  if (knots > 0) p.problem.knots = knots;
  return Solve(p.problem, p.robot, SolveOptions(), nullptr);
}

double PeakInputAfterTheFirst(const Solution& s) {
  double peak = 0;
  for (int i = 1; i < s.u.rows(); ++i) peak = std::max(peak, s.u.row(i).cwiseAbs().maxCoeff());
  return peak;
}

// The paper's pendulum (N = 51, midpoint): both formulations reach the same optimum,
// T = 2.1495 s and l_W = 1.877 (docs/results.md), to 1e-4 relative: the two paths stop at different
// points within the constraint tolerance 1e-6, which moves T and l_W by about 1e-6 relative;
// another local optimum would differ in the third digit.
TEST(ReducedEndToEnd, PendulumReachesTheLiftedOptimum) {
  const Solution reduced = SolveWith("pendulum.yaml", Formulation::kReduced);
  const Solution lifted = SolveWith("pendulum.yaml", Formulation::kLifted);
  for (const Solution* s : {&reduced, &lifted}) {
    ASSERT_TRUE(s->converged) << s->formulation << ": " << s->status;
    EXPECT_NEAR(s->h * (s->N - 1), 2.1495, 1e-4 * 2.1495) << s->formulation;
    EXPECT_NEAR(s->cost_robust_algorithm1, 1.877, 1e-4 * 1.877) << s->formulation;
    EXPECT_LE(PeakInputAfterTheFirst(*s), 2.9) << s->formulation;
    EXPECT_LE(s->max_violation, 1e-6) << s->formulation;
  }
  EXPECT_EQ(reduced.formulation, "reduced");
  EXPECT_EQ(reduced.formulation_requested, "reduced");
  EXPECT_EQ(lifted.formulation, "lifted");
  // Reported K, E, l_W come from the recursions: equal to Algorithm 1 to rounding.
  EXPECT_NEAR(reduced.cost_robust, reduced.cost_robust_algorithm1,
              1e-12 * reduced.cost_robust_algorithm1);
}

// The cart-pole (paper section 6.2) at N = 51: converged, clear of the force limit by at
// least 1% of it (DIRTRAN's plan saturates at 10 N).
TEST(ReducedEndToEnd, CartPoleConvergesClearOfTheForceLimit) {
  const Solution s = SolveWith("cartpole.yaml", Formulation::kReduced, 51);
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_EQ(s.formulation, "reduced");
  EXPECT_LE(s.max_defect, 1e-6);
  EXPECT_LE(s.max_violation, 1e-6);
  EXPECT_LE(s.u.cwiseAbs().maxCoeff(), 9.9);
}

}  // namespace
}  // namespace dirtrel
