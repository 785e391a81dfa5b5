// The outer loop's stall exit (AugmentedLagrangianOptions::stall_outer_iterations), on two
// small problems whose outer-iteration counts follow from the update rules by hand:
//   - at max_rho: the inconsistent equalities x = 0 and x = 4 (violation 2 at best, above
//     every threshold eta <= 1, so rho grows until it is capped);
//   - feasible crawl: an unconstrained Rosenbrock valley with one LM step per inner solve,
//     so every inner solve stops unconverged while the violation is 0.
// And that stall_outer_iterations = 0 never stops early.
#include <memory>

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include "solver/constraints/augmented_lagrangian.h"
#include "solver/constraints/penalized_problem.h"
#include "tests/support/offset_cost.h"

namespace dirtrel {
namespace {

using testing_support::OffsetCost;

// r = (1 - x, 10 (y - x^2)): Rosenbrock's valley, 1/2 |r|^2 minimal at (1, 1).
struct Rosenbrock {
  template <typename T>
  bool operator()(const T* z, T* r) const {
    r[0] = T(1.0) - z[0];
    r[1] = T(10.0) * (z[1] - z[0] * z[0]);
    return true;
  }
};

AugmentedLagrangianOptions Quiet() {
  AugmentedLagrangianOptions o;
  o.feasibility_phase = false;
  o.estimate_multipliers = false;
  o.threads = 1;
  // The inconsistent case below is what the infeasibility exit catches first
  // (tests/infeasibility_detector_test.cc); these tests are about the stall exit.
  o.detect_infeasibility = false;
  return o;
}

struct Inconsistent {
  double x = 0.3;
  PenalizedProblem p;
  Inconsistent() {
    for (double target : {0.0, 4.0}) {
      p.AddEquality(OffsetCost(target),
                    {&x}, "x = " + std::to_string(target));
    }
  }
};

TEST(AugmentedLagrangianStall, StopsAfterThreeOuterIterationsAtMaxRho) {
  Inconsistent f;
  AugmentedLagrangianOptions o = Quiet();
  o.initial_rho = 10;
  o.rho_growth = 10;
  o.max_rho = 1e3;
  o.stall_outer_iterations = 3;
  const AugmentedLagrangianResult r = SolveAugmentedLagrangian(&f.p, o, nullptr);
  // rho = 10, 100 in the first two solves (violation 2 > eta: rho grows); 1e3 from the
  // third on, which is the first stalled iteration; the third stalled one is the fifth.
  EXPECT_EQ(r.status, OuterLoopStatus::kStalled);
  EXPECT_EQ(r.outer_iterations, 5);
  EXPECT_FALSE(r.converged);
  EXPECT_NEAR(r.violation.max(), 2.0, 1e-2);  // the compromise x = 2; multipliers move it
}

TEST(AugmentedLagrangianStall, WithoutTheExitRunsTheWholeBudget) {
  Inconsistent f;
  AugmentedLagrangianOptions o = Quiet();
  o.max_rho = 1e3;
  o.max_outer_iterations = 8;
  const AugmentedLagrangianResult r = SolveAugmentedLagrangian(&f.p, o, nullptr);
  EXPECT_EQ(r.status, OuterLoopStatus::kMaxIterations);
  EXPECT_EQ(r.outer_iterations, 8);
}

TEST(AugmentedLagrangianStall, FeasibleButUnconvergedInnerSolvesCountAsStalled) {
  double z[2] = {-1.2, 1.0};
  PenalizedProblem p;
  p.AddCost(std::make_unique<ceres::AutoDiffCostFunction<Rosenbrock, 2, 2>>(new Rosenbrock),
            {z}, "rosenbrock");
  AugmentedLagrangianOptions o = Quiet();
  o.max_inner_iterations = 1;
  o.inexact_inner_iterations = 1;
  o.stall_outer_iterations = 2;
  const AugmentedLagrangianResult r = SolveAugmentedLagrangian(&p, o, nullptr);
  // No constraint: the violation is 0 after every solve, and one LM step from (-1.2, 1) does
  // not reach a Ceres convergence test, so the first two outer iterations both stall.
  EXPECT_EQ(r.status, OuterLoopStatus::kStalled);
  EXPECT_EQ(r.outer_iterations, 2);
}

}  // namespace
}  // namespace dirtrel
