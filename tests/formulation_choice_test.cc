// ChooseFormulation's cost model (solver/reduced/formulation_choice.h) against the flop counts
// written out by hand, and `auto` running what it picks.
#include "solver/reduced/formulation_choice.h"

#include <string>

#include <gtest/gtest.h>

#include "solver/prepare_problem.h"
#include "solver/solve.h"

namespace dirtrel {
namespace {

PreparedProblem Prepared(const std::string& file) {
  return PrepareProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + file);
}

// The pendulum at N = 51 (nx 2, nu 1, nw 1, E_1 = 0, paper rule, |u| <= 3): a lifted stage has
// ny + np + nx c = 4 + 3 + 2 = 9 variables, so 51 * 9^3 / 3 flops; the reduced step has
// n = 51 * 2 + 50 + 1 = 153 variables and m = 50 * ((2 + 1) * 1 + 2 * 2) + 2 * 1 = 352 rows,
// so m n^2 + n^3 / 3 flops. Exact arithmetic on small integers: 1e-12 relative.
TEST(FormulationChoice, PendulumCostsByHand) {
  PreparedProblem p = Prepared("pendulum.yaml");
  const FormulationCost cost = EstimateFormulationCost(p.problem, *p.robot);
  EXPECT_NEAR(cost.lifted_flops, 51.0 * 729.0 / 3.0, 1e-12 * cost.lifted_flops);
  EXPECT_NEAR(cost.reduced_flops, 352.0 * 153.0 * 153.0 + 153.0 * 153.0 * 153.0 / 3.0,
              1e-12 * cost.reduced_flops);
  EXPECT_EQ(ChooseFormulation(p.problem, *p.robot), Formulation::kLifted);
}

// Few knots and a wide funnel (nx = 12, E_1 of full rank, N = 6): a lifted stage has
// 17 + 78 + 12 * 15 = 275 variables (6 * 275^3 / 3 = 4.2e7 flops), the whole reduced problem
// 6 * 12 + 5 * 4 + 1 = 93 with 1700 robust rows (1.5e7 flops), so the reduced step is
// cheaper; an explicit choice is kept.
TEST(FormulationChoice, FewKnotsAndAWideFunnelPickTheReducedFormulation) {
  PreparedProblem p = Prepared("linear12.yaml");
  p.problem.knots = 6;
  p.problem.robust.E1 = 1e-4 * Eigen::MatrixXd::Identity(12, 12);
  EXPECT_EQ(ChooseFormulation(p.problem, *p.robot), Formulation::kReduced);
  p.problem.solver.formulation = Formulation::kLifted;
  EXPECT_EQ(ChooseFormulation(p.problem, *p.robot), Formulation::kLifted);
}

// `auto` runs the formulation ChooseFormulation picks and says so in the solution: the reduced
// one on the case above, which a solve that ignored the choice would run lifted.
TEST(FormulationChoice, AutoRunsThePickAndReportsIt) {
  PreparedProblem p = Prepared("linear12.yaml");
  p.problem.method = Method::kDirtrel;
  p.problem.knots = 6;
  p.problem.robust.E1 = 1e-4 * Eigen::MatrixXd::Identity(12, 12);
  ASSERT_EQ(p.problem.solver.formulation, Formulation::kAuto);
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  EXPECT_EQ(s.formulation_requested, "auto");
  EXPECT_EQ(s.formulation, "reduced");
  EXPECT_TRUE(s.converged) << s.status;
}

}  // namespace
}  // namespace dirtrel
