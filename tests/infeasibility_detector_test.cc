// InfeasibilityDetector (solver/constraints/infeasibility_detector.h) on hand-made sequences,
// and the outer loop's "infeasible" exit on the inconsistent equalities x = 0 and x = 4, whose
// best violation is 2 whatever rho is.
#include "solver/constraints/infeasibility_detector.h"

#include <memory>
#include <string>

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include "solver/constraints/augmented_lagrangian.h"
#include "solver/constraints/penalized_problem.h"
#include "tests/support/offset_cost.h"

namespace dirtrel {
namespace {

constexpr double kTolerance = 1e-6, kMaxRho = 1e9;

TEST(InfeasibilityDetector, FlatViolationWhileRhoGrowsIsInfeasible) {
  InfeasibilityDetector d(kTolerance, kMaxRho);
  // rho 10 -> 1e3 (100x) over four converged solves, violation 0.2 -> 0.19 (5% < 10%).
  const double rho[] = {10, 100, 100, 1000}, violation[] = {0.2, 0.2, 0.195, 0.19};
  for (int k = 0; k < 4; ++k) {
    EXPECT_FALSE(d.Infeasible()) << k;
    d.Observe(1, violation[k], rho[k], true);
  }
  EXPECT_TRUE(d.Infeasible());
  EXPECT_EQ(d.WindowStartRho(), 10);
  EXPECT_EQ(d.WindowEndRho(), 1000);
}

TEST(InfeasibilityDetector, FallingViolationOrSlowRhoIsNot) {
  {
    // The violation falls by 50%: the penalty works.
    InfeasibilityDetector d(kTolerance, kMaxRho);
    const double violation[] = {0.2, 0.15, 0.12, 0.1};
    for (int k = 0; k < 4; ++k) d.Observe(1, violation[k], 10.0 * (k + 1) * (k + 1), true);
    EXPECT_FALSE(d.Infeasible());
  }
  {
    // rho grew only 10x (multiplier updates in between): not enough evidence.
    InfeasibilityDetector d(kTolerance, kMaxRho);
    const double rho[] = {10, 10, 100, 100};
    for (int k = 0; k < 4; ++k) d.Observe(1, 0.2, rho[k], true);
    EXPECT_FALSE(d.Infeasible());
  }
}

TEST(InfeasibilityDetector, UnconvergedInnerSolvesAndPhaseChangesRestartTheWindow) {
  const double rho[] = {10, 100, 1000, 1e4, 1e5};
  {
    // The third inner solve hit its cap: the LM may be slow, not the problem infeasible.
    InfeasibilityDetector d(kTolerance, kMaxRho);
    for (int k = 0; k < 5; ++k) d.Observe(1, 0.2, rho[k], k != 2);
    EXPECT_FALSE(d.Infeasible());
  }
  {
    InfeasibilityDetector d(kTolerance, kMaxRho);
    for (int k = 0; k < 5; ++k) d.Observe(k < 2 ? 0 : 1, 0.2, rho[k], true);
    EXPECT_FALSE(d.Infeasible());
  }
  {
    // At max_rho the penalty cannot grow: four flat converged solves there are enough.
    InfeasibilityDetector d(kTolerance, kMaxRho);
    for (int k = 0; k < 4; ++k) d.Observe(1, 0.2, kMaxRho, true);
    EXPECT_TRUE(d.Infeasible());
  }
  {
    // Feasible (violation at the tolerance) is never infeasible.
    InfeasibilityDetector d(kTolerance, kMaxRho);
    for (int k = 0; k < 4; ++k) d.Observe(1, kTolerance, rho[k], true);
    EXPECT_FALSE(d.Infeasible());
  }
}

using testing_support::OffsetCost;

TEST(InfeasibilityDetector, OuterLoopStopsAndListsBothEqualities) {
  double x = 0.3;
  PenalizedProblem p;
  for (double target : {0.0, 4.0}) {
    p.AddEquality(OffsetCost(target),
                  {&x}, "x = " + std::to_string(int(target)));
  }
  AugmentedLagrangianOptions o;
  o.feasibility_phase = false;
  o.estimate_multipliers = false;
  o.threads = 1;
  const AugmentedLagrangianResult r = SolveAugmentedLagrangian(&p, o, nullptr);
  // rho = 10, 100, 1e3, 1e4 over the first four solves (violation 2 > eta each time): 1000x
  // growth with a flat violation, so the fourth is the last.
  EXPECT_EQ(r.status, OuterLoopStatus::kInfeasible);
  EXPECT_EQ(r.outer_iterations, 4);
  EXPECT_FALSE(r.converged);
  ASSERT_EQ(r.unmet.size(), 2u);
  // x ends near the compromise 2 (multipliers move it); each equality misses by about 2.
  for (const UnmetConstraint& c : r.unmet) EXPECT_NEAR(c.violation, 2.0, 1e-2) << c.label;
  EXPECT_GE(r.unmet[0].violation, r.unmet[1].violation);
}

}  // namespace
}  // namespace dirtrel
