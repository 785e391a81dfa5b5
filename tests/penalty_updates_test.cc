// The outer loop's multiplier and penalty updates (PenalizedProblem, solver/constraints/
// penalized_problem.h), on blocks whose constraint values are set by hand:
//   equality    lambda <- lambda + rho c
//   inequality  lambda <- max(0, lambda - rho g)          (none in barrier mode)
//   GrowPenalty rho <- min(max_rho, factor rho) on the blocks violated by more than the
//               threshold (every block for a negative threshold)
// Projected blocks (SetProjected) are left alone by all of them.
#include <memory>
#include <vector>

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include "solver/constraints/penalized_problem.h"
#include "tests/support/offset_cost.h"

namespace dirtrel {
namespace {

using testing_support::OffsetCost;

// Four blocks on one variable x = 1: equality c = x - 0.5 = 0.5, equality c = x - 1 = 0,
// inequality g = x - 3 = -2 (violated by 2), inequality g = x - 0 = 1 (inactive).
struct Blocks {
  double x = 1.0;
  PenalizedProblem p;
  Blocks() {
    p.AddEquality(OffsetCost(0.5), {&x}, "c = 0.5");
    p.AddEquality(OffsetCost(1.0), {&x}, "c = 0");
    p.AddInequality(OffsetCost(3.0), {&x}, "g = -2");
    p.AddInequality(OffsetCost(0.0), {&x}, "g = 1");
  }
  const ConstraintBlock& block(int k) const { return p.constraint_block(k); }
};

TEST(PenaltyUpdatesTest, MultipliersFollowTheFirstOrderRule) {
  Blocks f;
  f.p.SetPenalty(4.0);
  f.p.UpdateMultipliers();
  EXPECT_EQ(f.block(0).lambda[0], 4.0 * 0.5);  // lambda + rho c
  EXPECT_EQ(f.block(1).lambda[0], 0.0);        // c = 0: unchanged
  EXPECT_EQ(f.block(2).lambda[0], 4.0 * 2.0);  // max(0, 0 - 4 (-2))
  EXPECT_EQ(f.block(3).lambda[0], 0.0);        // max(0, 0 - 4 (1)): inactive stays at 0

  // A second update adds to the first; an inequality multiplier shrinks towards 0 once its
  // constraint holds, and stops at 0.
  f.x = 3.5;  // c = 3, c = 2.5, g = 0.5, g = 3.5
  f.p.UpdateMultipliers();
  EXPECT_EQ(f.block(0).lambda[0], 2.0 + 4.0 * 3.0);
  EXPECT_EQ(f.block(1).lambda[0], 4.0 * 2.5);
  EXPECT_EQ(f.block(2).lambda[0], 8.0 - 4.0 * 0.5);
  EXPECT_EQ(f.block(3).lambda[0], 0.0);
  f.x = 10.0;  // g = 7: 6 - 28 < 0
  f.p.UpdateMultipliers();
  EXPECT_EQ(f.block(2).lambda[0], 0.0);

  f.p.ResetMultipliers();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(f.block(k).lambda[0], 0.0) << k;
}

TEST(PenaltyUpdatesTest, BarrierModeLeavesInequalityMultipliersAlone) {
  Blocks f;
  f.p.SetPenalty(4.0);
  f.p.state().inequality_mode = InequalityMode::kBarrier;
  f.p.UpdateMultipliers();
  EXPECT_EQ(f.block(0).lambda[0], 2.0);  // equalities as before
  EXPECT_EQ(f.block(2).lambda[0], 0.0);  // the violated inequality is the barrier's business
}

TEST(PenaltyUpdatesTest, PenaltyGrowsOnlyWhereTheViolationIsAboveTheThreshold) {
  Blocks f;
  f.p.SetPenalty(10.0);
  EXPECT_EQ(f.p.MaxPenalty(), 10.0);
  // Violations 0.5, 0, 2, 0: threshold 1 grows only the violated inequality.
  f.p.GrowPenalty(10.0, 1.0, 1e9);
  EXPECT_EQ(f.block(0).rho, 10.0);
  EXPECT_EQ(f.block(1).rho, 10.0);
  EXPECT_EQ(f.block(2).rho, 100.0);
  EXPECT_EQ(f.block(3).rho, 10.0);
  EXPECT_EQ(f.p.MaxPenalty(), 100.0);
  // Threshold 0.1 also grows the first equality; max_rho caps the growth.
  f.p.GrowPenalty(10.0, 0.1, 500.0);
  EXPECT_EQ(f.block(0).rho, 100.0);
  EXPECT_EQ(f.block(1).rho, 10.0);
  EXPECT_EQ(f.block(2).rho, 500.0);
  EXPECT_EQ(f.block(3).rho, 10.0);
  // A negative threshold grows every block (global growth).
  f.p.GrowPenalty(2.0, -1.0, 1e9);
  EXPECT_EQ(f.block(0).rho, 200.0);
  EXPECT_EQ(f.block(1).rho, 20.0);
  EXPECT_EQ(f.block(2).rho, 1000.0);
  EXPECT_EQ(f.block(3).rho, 20.0);
  // The multiplier update uses each block's own rho.
  f.p.UpdateMultipliers();
  EXPECT_EQ(f.block(0).lambda[0], 200.0 * 0.5);
  EXPECT_EQ(f.block(2).lambda[0], 1000.0 * 2.0);
}

TEST(PenaltyUpdatesTest, ProjectedBlocksKeepRhoOneAndNoMultiplier) {
  Blocks f;
  f.p.SetProjected({0});
  f.p.SetPenalty(7.0);
  f.p.GrowPenalty(10.0, -1.0, 1e9);
  f.p.UpdateMultipliers();
  EXPECT_TRUE(f.block(0).projected);
  EXPECT_EQ(f.block(0).rho, 1.0);
  EXPECT_EQ(f.block(0).lambda[0], 0.0);
  EXPECT_EQ(f.block(1).rho, 70.0);  // the others as usual
  EXPECT_EQ(f.block(2).lambda[0], 70.0 * 2.0);
  EXPECT_EQ(f.p.MaxPenalty(), 70.0);
}

}  // namespace
}  // namespace dirtrel
