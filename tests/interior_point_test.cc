// The interior-point method (solver/optimizer/interior_point.h), its blocks
// (solver/optimizer/nlp_blocks.h) and its matrix assembly
// (solver/optimizer/symmetric_block_assembly.h), on problems whose answers are known by hand.
#include "solver/optimizer/interior_point.h"

#include <cmath>
#include <memory>
#include <string>

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include "solver/constraints/kkt_residual.h"
#include "solver/optimizer/nlp_blocks.h"
#include "solver/optimizer/symmetric_block_assembly.h"
#include "solver/prepare_problem.h"
#include "solver/solve.h"
#include "solver/transcription/initial_guess.h"
#include "solver/transcription/transcription.h"

namespace dirtrel {
namespace {

// r = sqrt(2) (x - (2, 1)): the cost (x0 - 2)^2 + (x1 - 1)^2.
struct Distance {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = std::sqrt(2.0) * (x[0] - T(2.0));
    r[1] = std::sqrt(2.0) * (x[1] - T(1.0));
    return true;
  }
};
// c = x0^2 + x1 - 1 (a parabola: the constraint has curvature).
struct Parabola {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] + x[1] - T(1.0);
    return true;
  }
};
// g = 0.5 - x0 >= 0.
struct UpperBound {
  template <typename T>
  bool operator()(const T* x, T* g) const {
    g[0] = T(0.5) - x[0];
    return true;
  }
};

// min (x0 - 2)^2 + (x1 - 1)^2  s.t.  x0^2 + x1 = 1,  x0 <= 0.5.
// On the parabola the cost is (x0 - 2)^2 + x0^4, decreasing up to x0 = 1.0 > 0.5, so the bound
// is active: x = (0.5, 0.75). Stationarity grad f + lambda grad c - y grad g = 0 with
// grad f = (-3, -0.5), grad c = (1, 1), grad g = (-1, 0): lambda = 0.5, y = 2.5.
struct SmallNlp {
  double x[2] = {-1.0, 3.0};
  PenalizedProblem pp;
  SmallNlp() {
    pp.AddCost(std::make_unique<ceres::AutoDiffCostFunction<Distance, 2, 2>>(new Distance),
               {x}, "distance");
    pp.AddEquality(std::make_unique<ceres::AutoDiffCostFunction<Parabola, 1, 2>>(new Parabola),
                   {x}, "parabola");
    pp.AddInequality(
        std::make_unique<ceres::AutoDiffCostFunction<UpperBound, 1, 2>>(new UpperBound), {x},
        "upper bound");
  }
};

// Converged means |c|, the stationarity and s y all at or below 1e-9 here, so x and the
// multipliers are within a small multiple of that (the problem is well conditioned: its
// reduced Hessian on the active set is 2).
constexpr double kSolved = 1e-7;

TEST(InteriorPoint, SolvesASmallNlpWithCurvedEqualityAndActiveBound) {
  SmallNlp nlp;
  InteriorPointOptions options;
  options.tolerance = 1e-9;
  options.optimality_tolerance = 1e-9;
  const AugmentedLagrangianResult r = SolveInteriorPoint(&nlp.pp, options, nullptr);
  ASSERT_TRUE(r.converged) << r.StatusText();
  EXPECT_NEAR(nlp.x[0], 0.5, kSolved);
  EXPECT_NEAR(nlp.x[1], 0.75, kSolved);
  EXPECT_NEAR(nlp.pp.constraint_block(0).lambda[0], 0.5, kSolved);
  EXPECT_NEAR(nlp.pp.constraint_block(1).lambda[0], 2.5, kSolved);
  EXPECT_NEAR(r.objective, 2.25 + 0.0625, kSolved);
  // Newton with the exact Hessian: a handful of iterations, not hundreds.
  EXPECT_LE(r.outer_iterations, 30);
  // The independent measure reads the multipliers the solver wrote back.
  ASSERT_TRUE(r.kkt.measured);
  EXPECT_LE(r.kkt.stationarity, 1e-6);
}

TEST(InteriorPoint, StopsAtTheIterationBudgetWithTheBestIterate) {
  SmallNlp nlp;
  InteriorPointOptions options;
  options.max_iterations = 2;
  const AugmentedLagrangianResult r = SolveInteriorPoint(&nlp.pp, options, nullptr);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, OuterLoopStatus::kMaxIterations);
  EXPECT_EQ(r.outer_iterations, 2);
  EXPECT_EQ(int(r.history.size()), 2);
}

TEST(NlpBlocks, BlockHessianMatchesTheConstraintsCurvature) {
  SmallNlp nlp;
  NlpBlocks blocks(&nlp.pp);
  ASSERT_EQ(blocks.num_variables(), 2);
  ASSERT_EQ(blocks.num_equalities(), 1);
  ASSERT_EQ(blocks.num_inequalities(), 1);
  ASSERT_TRUE(blocks.Evaluate(true, nullptr));
  // grad^2 (w c) = w [2 0; 0 0] for the parabola (block 1: after the cost).
  Eigen::MatrixXd h;
  ASSERT_TRUE(blocks.BlockHessian(1, Eigen::VectorXd::Constant(1, 3.0), &h));
  // Central differences of an exactly linear gradient: only rounding, about eps / step.
  EXPECT_NEAR(h(0, 0), 6.0, 1e-8);
  EXPECT_NEAR(h(0, 1), 0.0, 1e-8);
  EXPECT_NEAR(h(1, 1), 0.0, 1e-8);
  // The parameters are restored.
  EXPECT_EQ(nlp.x[0], -1.0);
  EXPECT_EQ(nlp.x[1], 3.0);
  // f = (x0 - 2)^2 + (x1 - 1)^2 = 9 + 4 at (-1, 3); grad f = (-6, 4).
  EXPECT_NEAR(blocks.Objective(), 13.0, 1e-12);
  EXPECT_NEAR(blocks.Gradient()[0], -6.0, 1e-12);
  EXPECT_NEAR(blocks.Gradient()[1], 4.0, 1e-12);
  EXPECT_NEAR(blocks.Equalities()[0], 1.0 + 3.0 - 1.0, 1e-12);
  EXPECT_NEAR(blocks.Inequalities()[0], 1.5, 1e-12);
}

TEST(SymmetricBlockAssembly, SumsOverlappingBlocksIntoTheLowerTriangle) {
  SymmetricBlockAssembly a(3, {{0, 2}, {2, 1}});
  Eigen::MatrixXd b1(2, 2), b2(2, 2);
  b1 << 1, 2, 2, 3;  // columns 0, 2
  b2 << 4, 5, 5, 6;  // columns 2, 1
  a.SetZero();
  a.Add(0, b1);
  a.Add(1, b2);
  a.AddDiagonal(10.0);
  const Eigen::MatrixXd m = Eigen::MatrixXd(a.matrix());
  Eigen::MatrixXd expected(3, 3);
  expected << 11, 0, 0,  //
      0, 16, 0,          //
      2, 5, 17;
  EXPECT_EQ(m, expected);
}

// The paper's pendulum (minimum time, N = 51): the interior-point method reaches the optimum
// the augmented-Lagrangian loop reaches, T = 1.6046 s (docs/benchmarks.md), in far fewer
// iterations.
TEST(InteriorPoint, PendulumMinimumTime) {
  PreparedProblem p =
      PrepareProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/pendulum.yaml");
  TrajectoryVariables vars = LinearInitialGuess(p.problem, *p.robot);
  PenalizedProblem pp;
  AddDirtranTerms(p.problem, p.robot, &vars, &pp);
  const AugmentedLagrangianResult r = SolveInteriorPoint(&pp, InteriorPointOptions(), nullptr);
  ASSERT_TRUE(r.converged) << r.StatusText();
  // Both solvers stop at violation 1e-6; T differs between them by 1e-5 there.
  EXPECT_NEAR(vars.h() * (vars.N() - 1), 1.6046, 1e-4);
  EXPECT_LE(r.violation.max(), 1e-6);
  EXPECT_LE(r.outer_iterations, 100);
}

}  // namespace
}  // namespace dirtrel
