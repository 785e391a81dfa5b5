// DIRTREL in the reduced formulation end to end, against the lifted formulation on the same
// problems (solver.formulation: reduced | lifted).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/dynamics/linearization.h"
#include "solver/error.h"
#include "solver/lqr/robust_cost.h"
#include "solver/lqr/tvlqr.h"
#include "solver/prepare_problem.h"
#include "solver/solve.h"

namespace dirtrel {
namespace {

Solution SolveWith(const std::string& file, Formulation formulation, int knots = 0,
                   InnerSolver inner = InnerSolver::kAuto) {
  PreparedProblem p =
      PrepareProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + file);
  p.problem.method = Method::kDirtrel;
  p.problem.solver.formulation = formulation;
  p.problem.solver.dirtrel_inner_solver = inner;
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
  const Solution quasi_newton =
      SolveWith("pendulum.yaml", Formulation::kAuto, 0, InnerSolver::kQuasiNewton);
  for (const Solution* s : {&reduced, &lifted, &quasi_newton}) {
    ASSERT_TRUE(s->converged) << s->formulation << ": " << s->status;
    EXPECT_NEAR(s->h * (s->N - 1), 2.1495, 1e-4 * 2.1495) << s->formulation;
    EXPECT_NEAR(s->cost_robust_algorithm1, 1.877, 1e-4 * 1.877) << s->formulation;
    EXPECT_LE(PeakInputAfterTheFirst(*s), 2.9) << s->formulation;
    EXPECT_LE(s->max_violation, 1e-6) << s->formulation;
  }
  EXPECT_EQ(reduced.formulation, "reduced");
  EXPECT_EQ(reduced.formulation_requested, "reduced");
  EXPECT_EQ(lifted.formulation, "lifted");
  // The quasi-Newton step needs the reduced formulation, which auto then selects.
  EXPECT_EQ(quasi_newton.formulation, "reduced");
  EXPECT_EQ(quasi_newton.inner_solver_stages, std::vector<std::string>{"quasi_newton"});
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

// The quasi-Newton step on the cart-pole at N = 51: converged, clear of the force limit as the
// Gauss-Newton step's solution is, at the same l_W to 1e-3 relative (two local solvers that stop
// within the constraint tolerance 1e-6 of one optimum; l_W ~ 393 moves by far less).
TEST(ReducedEndToEnd, CartPoleQuasiNewtonReachesTheGaussNewtonOptimum) {
  const Solution gn = SolveWith("cartpole.yaml", Formulation::kReduced, 51);
  const Solution qn =
      SolveWith("cartpole.yaml", Formulation::kReduced, 51, InnerSolver::kQuasiNewton);
  ASSERT_TRUE(gn.converged) << gn.status;
  ASSERT_TRUE(qn.converged) << qn.status;
  EXPECT_LE(qn.max_defect, 1e-6);
  EXPECT_LE(qn.max_violation, 1e-6);
  EXPECT_LE(qn.u.cwiseAbs().maxCoeff(), 9.9);
  EXPECT_NEAR(qn.cost_robust_algorithm1, gn.cost_robust_algorithm1,
              1e-3 * gn.cost_robust_algorithm1);
}

// With the lifted formulation the quasi-Newton step has no meaning: a clear error.
TEST(ReducedEndToEnd, QuasiNewtonWithTheLiftedFormulationIsAnInputError) {
  EXPECT_THROW(SolveWith("pendulum.yaml", Formulation::kLifted, 0, InnerSolver::kQuasiNewton),
               InputError);
}

}  // namespace
}  // namespace dirtrel
