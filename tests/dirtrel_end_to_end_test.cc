// DIRTREL end to end (paper section 6.1 and 6.2 settings) through the library, and the check
// that the lifted funnel equals the straight recursions on the solved nominal trajectory.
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
#include "solver/residuals/funnel_spread.h"
#include "solver/solve.h"

namespace dirtrel {
namespace {

PreparedProblem Prepared(const std::string& name, Method method) {
  PreparedProblem p =
      PrepareProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + name);
  p.problem.method = method;
  return p;
}

double RelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(1e-300, b.lpNorm<Eigen::Infinity>());
}

// K, E and l_W reported from the lifted P and S against TVLQR and Algorithm 1 recomputed from
// the nominal trajectory alone (no lifted variable enters the reference).
void ExpectLiftedEqualsReduced(const PreparedProblem& p, const Solution& s, double tolerance) {
  const auto lin = LinearizeTrajectory(p.problem.integrator, *p.robot, s.x, s.u, s.h);
  const TvlqrResult lqr = SolveTvlqr(lin, p.problem.lqr.Q, p.problem.lqr.R, p.problem.lqr.QN);
  const RobustCostResult alg1 = RobustCostAlgorithm1(lin, lqr.K, p.problem.robust.D,
                                                     p.problem.robust.E1, p.problem.robust.Ql,
                                                     p.problem.robust.Rl, p.problem.robust.QNl);
  double worst_K = 0, worst_E = 0;
  for (size_t i = 0; i < lqr.K.size(); ++i) worst_K = std::max(worst_K, RelativeDifference(s.K[i], lqr.K[i]));
  for (size_t i = 1; i < alg1.E.size(); ++i) worst_E = std::max(worst_E, RelativeDifference(s.E[i], alg1.E[i]));
  EXPECT_LE(worst_K, tolerance);
  EXPECT_LE(worst_E, tolerance);
  EXPECT_NEAR(s.cost_robust, alg1.cost, tolerance * alg1.cost);
  EXPECT_NEAR(s.cost_robust_algorithm1, alg1.cost, 1e-12 * alg1.cost);  // the same computation
}

TEST(DirtrelEndToEnd, PendulumStaysClearOfTheTorqueLimit) {
  PreparedProblem dirtran = Prepared("pendulum.yaml", Method::kDirtran);
  const Solution a = Solve(dirtran.problem, dirtran.robot, SolveOptions(), nullptr);
  PreparedProblem dirtrel = Prepared("pendulum.yaml", Method::kDirtrel);
  const Solution b = Solve(dirtrel.problem, dirtrel.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(a.converged) << a.status;
  ASSERT_TRUE(b.converged) << b.status;
  EXPECT_LE(b.max_defect, 1e-6);
  EXPECT_LE(b.max_violation, 1e-6);  // every defect: dynamics, Riccati, funnel, bounds
  // The first input has no spread when E_1 = 0, so it may sit at the limit (paper's u_1).
  double peak = 0;
  for (int i = 1; i < b.u.rows(); ++i) peak = std::max(peak, std::abs(b.u(i, 0)));
  EXPECT_LE(peak, 2.9);
  // Both robust costs by Algorithm 1 with the same weights.
  EXPECT_LT(b.cost_robust_algorithm1, a.cost_robust_algorithm1);
  EXPECT_GT(b.h * (b.N - 1), a.h * (a.N - 1));
}

// With Euler, the prototype (docs/design.md: convergence) found T = 1.99 s, l_W = 1.22 and
// max |u_i| = 2.63 for i >= 2; this code path must land on the same optimum. Tolerances: half
// a unit of the prototype's printed digit for T and l_W; one unit for the peak input, the
// quantity most sensitive to where a solve stops (measured 2.62498).
TEST(DirtrelEndToEnd, PendulumEulerMatchesThePrototype) {
  PreparedProblem p = Prepared("pendulum.yaml", Method::kDirtrel);
  p.problem.integrator = Integrator::kEuler;
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_NEAR(s.h * (s.N - 1), 1.99, 0.005);
  EXPECT_NEAR(s.cost_robust_algorithm1, 1.22, 0.005);
  double peak = 0;
  for (int i = 1; i < s.u.rows(); ++i) peak = std::max(peak, std::abs(s.u(i, 0)));
  EXPECT_NEAR(peak, 2.63, 0.01);
}

// On a converged solve the lifted variables define K, E and l_W as the recursions do. The
// lifted defects are met to the constraint tolerance in absolute terms (S is O(1e-2) here), so
// the run uses a tolerance of 1e-9 for the relative agreement of 1e-6 to be meaningful.
TEST(DirtrelEndToEnd, LiftedFunnelEqualsTheRecursionsOnThePendulum) {
  PreparedProblem p = Prepared("pendulum.yaml", Method::kDirtrel);
  p.problem.solver.tolerance = 1e-9;
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  ExpectLiftedEqualsReduced(p, s, 1e-6);
}

// Scale: the linear test system at quadrotor size (nx = 12, nu = 4, nw = 3).
TEST(DirtrelEndToEnd, LinearSystemWithTwelveStatesSolvesAndMatchesTheRecursions) {
  PreparedProblem p = Prepared("linear12.yaml", Method::kDirtrel);
  p.problem.solver.tolerance = 1e-9;
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_EQ(s.nx, 12);
  EXPECT_EQ(s.nw, 3);
  ExpectLiftedEqualsReduced(p, s, 1e-6);
}

// The projected inner solver (solver.dirtrel_inner_solver: projected) on the paper's pendulum:
// the same end-to-end requirements, and the lifted funnel against the recursions. It lands on
// the optimum that Ceres' LM finds (T = 2.1495 s, l_W = 1.877, docs/results.md) by a different path,
// so T and l_W are checked to half a unit of the 4th digit printed there.
TEST(DirtrelEndToEnd, ProjectedInnerSolverOnThePendulum) {
  PreparedProblem dirtran = Prepared("pendulum.yaml", Method::kDirtran);
  const Solution a = Solve(dirtran.problem, dirtran.robot, SolveOptions(), nullptr);
  PreparedProblem p = Prepared("pendulum.yaml", Method::kDirtrel);
  p.problem.solver.dirtrel_inner_solver = InnerSolver::kProjected;
  p.problem.solver.tolerance = 1e-9;
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(a.converged) << a.status;
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_LE(s.max_violation, 1e-9);  // every defect, Riccati and funnel included
  double peak = 0;
  for (int i = 1; i < s.u.rows(); ++i) peak = std::max(peak, std::abs(s.u(i, 0)));
  EXPECT_LE(peak, 2.9);
  EXPECT_LT(s.cost_robust_algorithm1, a.cost_robust_algorithm1);
  EXPECT_GT(s.h * (s.N - 1), a.h * (a.N - 1));
  EXPECT_NEAR(s.h * (s.N - 1), 2.1495, 5e-5);
  EXPECT_NEAR(s.cost_robust_algorithm1, 1.877, 5e-4);
  ExpectLiftedEqualsReduced(p, s, 1e-6);
}

// The interior point on the lifted NLP (solver.dirtrel_inner_solver: interior_point) on the
// paper's pendulum ends at a first-order point: scaled stationarity at most 1e-6 with its own
// multipliers (the augmented-Lagrangian loop's stop at T = 2.1495 s, l_W = 1.877 has 2.3e-2;
// docs/benchmarks.md). That point is another local optimum, of lower total cost: T = 2.5621 s,
// l_W = 1.149, total 3.711 against 4.026. T and l_W to half a unit of the 4th digit; the
// inputs after the first stay clear of the limit 3 as in the other pendulum tests.
TEST(DirtrelEndToEnd, InteriorPointOnTheLiftedPendulumEndsAtAFirstOrderPoint) {
  PreparedProblem p = Prepared("pendulum.yaml", Method::kDirtrel);
  p.problem.solver.dirtrel_inner_solver = InnerSolver::kInteriorPoint;
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_EQ(s.formulation, "lifted");
  EXPECT_EQ(s.inner_solver_stages, std::vector<std::string>{"interior_point"});
  EXPECT_LE(s.max_violation, 1e-6);
  EXPECT_LE(s.kkt_stationarity, 1e-6);
  EXPECT_NEAR(s.h * (s.N - 1), 2.5621, 5e-5);
  EXPECT_NEAR(s.cost_robust_algorithm1, 1.149, 5e-4);
  EXPECT_LT(s.cost_total, 3.72);
  double peak = 0;
  for (int i = 1; i < s.u.rows(); ++i) peak = std::max(peak, std::abs(s.u(i, 0)));
  EXPECT_LE(peak, 2.9);
}

// The interior point solves the lifted NLP only: with the reduced formulation asked for, the
// solve stops before it starts and says what to change.
TEST(DirtrelEndToEnd, InteriorPointWithTheReducedFormulationIsAnInputError) {
  PreparedProblem p = Prepared("pendulum.yaml", Method::kDirtrel);
  p.problem.solver.dirtrel_inner_solver = InnerSolver::kInteriorPoint;
  p.problem.solver.formulation = Formulation::kReduced;
  try {
    Solve(p.problem, p.robot, SolveOptions(), nullptr);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("interior_point needs the lifted formulation"),
              std::string::npos)
        << e.what();
  }
}

// Where Ceres' LM stalls (the cart-pole at N = 51: 40 outer iterations, not converged;
// docs/benchmarks.md), the projected inner solver converges with every defect met.
// DIRTREL on the cart-pole with the projected inner solver at `knots` (0: the file's N): it
// converges with every defect met, and the lifted P, S equal the recursions (they come from
// the recursions after each step). max_violation covers the robust input bounds.
void ExpectProjectedConvergesOnTheCartPole(int knots, int threads) {
  PreparedProblem p = Prepared("cartpole.yaml", Method::kDirtrel);
  if (knots > 0) p.problem.knots = knots;
  p.problem.solver.dirtrel_inner_solver = InnerSolver::kProjected;
  p.problem.solver.threads = threads;
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_LE(s.max_violation, 1e-6);
  EXPECT_LE(s.max_defect, 1e-6);
  ExpectLiftedEqualsReduced(p, s, 1e-6);
}

TEST(DirtrelEndToEnd, ProjectedInnerSolverConvergesTheCartPoleAtFiftyOneKnots) {
  ExpectProjectedConvergesOnTheCartPole(51, 2);
}

// The paper's cart-pole (N = 101) with the projected inner solver. With a fixed two steps of
// iterative refinement its KKT steps at rho >= 1e6 predicted an increase of the merit
// function; every step was rejected and the solve froze at an initial-state violation of
// 4.9e-6 for 28 outer iterations. Refining further while the model predicts no decrease
// (kMaxExtraRefinementSteps) lets it converge (to another local optimum than Ceres' LM,
// docs/results.md). One thread: its path is sensitive to the last bits (docs/results.md).
TEST(DirtrelEndToEnd, ProjectedInnerSolverConvergesThePapersCartPole) {
  ExpectProjectedConvergesOnTheCartPole(0, 1);
}

// `auto` on the same case: Ceres' LM stalls feasible (the inner solves hit their cap at
// rho = 1e9 from outer iteration 15), the loop stops three iterations later, and the
// projected solver converges from that iterate to the optimum the projected run finds alone
// (l_W 392.66; docs/benchmarks.md), well below the stalled iterate's 434.9.
TEST(DirtrelEndToEnd, AutoInnerSolverSwitchesWhereCeresStalls) {
  PreparedProblem p = Prepared("cartpole.yaml", Method::kDirtrel);
  p.problem.knots = 51;
  p.problem.solver.dirtrel_inner_solver = InnerSolver::kAuto;
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_EQ(s.inner_solver, "auto");
  ASSERT_EQ(s.inner_solver_stages, (std::vector<std::string>{"ceres", "projected"}));
  EXPECT_LE(s.max_violation, 1e-6);
  EXPECT_LE(s.max_defect, 1e-6);
  // The same local optimum as the projected run: 1e-3 relative is far below the 10% gap to
  // the stalled Ceres iterate, and above the spread between converged runs (1e-5).
  EXPECT_NEAR(s.cost_robust_algorithm1, 392.66, 0.4);
  // The outer iterations and the history count on over both runs.
  ASSERT_EQ(int(s.history.size()), s.warm_start_outer_iterations + s.outer_iterations);
  EXPECT_EQ(s.history.back().iteration, s.outer_iterations);
  EXPECT_EQ(s.history.back().phase.rfind("projected:", 0), 0u) << s.history.back().phase;
  ExpectLiftedEqualsReduced(p, s, 1e-6);
}

// The paper's cart-pole with the defaults: DIRTREL converges to a plan whose funnel is smaller
// than DIRTRAN's (l_W by Algorithm 1, the same weights), and whose robust input bound holds: at
// every knot after the first (E_1 = 0), the nominal input plus the funnel's half-width in
// input, sqrt(K E K'), stays within the 10 N limit. Both are recomputed here from the
// solution's u, K and E, not read from the solver's own constraint values.
TEST(DirtrelEndToEnd, CartPoleShrinksTheFunnelWithinTheForceLimit) {
  PreparedProblem dirtran = Prepared("cartpole.yaml", Method::kDirtran);
  const Solution a = Solve(dirtran.problem, dirtran.robot, SolveOptions(), nullptr);
  PreparedProblem p = Prepared("cartpole.yaml", Method::kDirtrel);
  const Solution s = Solve(p.problem, p.robot, SolveOptions(), nullptr);
  ASSERT_TRUE(a.converged) << a.status;
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_LE(s.max_defect, 1e-6);
  EXPECT_LE(s.max_violation, 1e-6);
  EXPECT_LT(s.cost_robust_algorithm1, a.cost_robust_algorithm1);
  ASSERT_EQ(s.E.size(), size_t(s.N));
  ASSERT_EQ(s.K.size(), size_t(s.N - 1));
  for (int i = 1; i + 1 < s.N; ++i) {
    const Eigen::MatrixXd spread = s.K[size_t(i)] * s.E[size_t(i)] * s.K[size_t(i)].transpose();
    // The constraint's half-width sqrtm_eps underestimates sqrt(K E K') by at most
    // kFunnelSpreadEpsilon (1e-4 N, regularized_sqrtm.h); 1e-6 N is the solver's tolerance.
    EXPECT_LE(std::abs(s.u(i, 0)) + std::sqrt(std::max(0.0, spread(0, 0))),
              10.0 + kFunnelSpreadEpsilon + 1e-6)
        << "knot " << i;
  }
}

}  // namespace
}  // namespace dirtrel
