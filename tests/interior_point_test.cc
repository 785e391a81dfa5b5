// The interior-point method (solver/optimizer/interior_point.h), its blocks
// (solver/optimizer/nlp_blocks.h) and its matrix assembly
// (solver/optimizer/symmetric_block_assembly.h), on problems whose answers are known by hand.
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include "plugins/loader.h"
#include "solver/constraints/kkt_residual.h"
#include "solver/io/problem_file.h"
#include "solver/optimizer/interior_point.h"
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
    pp.AddCost(std::make_unique<ceres::AutoDiffCostFunction<Distance, 2, 2>>(new Distance), {x},
               "distance");
    pp.AddEquality(std::make_unique<ceres::AutoDiffCostFunction<Parabola, 1, 2>>(new Parabola), {x},
                   "parabola");
    pp.AddInequality(
        std::make_unique<ceres::AutoDiffCostFunction<UpperBound, 1, 2>>(new UpperBound), {x},
        "upper bound");
  }
};

// Converged means |c|, the stationarity and s y all at or below 1e-9 here, so x and the
// multipliers are within a small multiple of that (the problem is well conditioned: its
// reduced Hessian on the active set is 2).
constexpr double kSolved = 1e-7;

// DIRTRAN's terms of a shipped problem at N = `knots` (0: the file's), from its linear initial
// guess. N is set before PrepareProblem, which resolves knot ranges against it.
struct Transcribed {
  PreparedProblem p;
  TrajectoryVariables vars;
  PenalizedProblem pp;
  explicit Transcribed(const std::string& name, int knots = 0) {
    ProblemFile file = LoadProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + name);
    if (knots > 0) file.problem.knots = knots;
    p = PrepareProblem(std::move(file), RobotSearchPath(""));
    vars = LinearInitialGuess(p.problem, *p.robot);
    AddDirtranTerms(p.problem, p.robot, &vars, &pp);
  }
  double T() const { return vars.h() * (vars.N() - 1); }
};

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
  // The augmented Lagrangian's own measure reads the multipliers the solver wrote back; with
  // every multiplier far from 0 its estimate max(0, y - rho g) is y to within rho 1e-9.
  EXPECT_LE(MeasureKktResidual(&nlp.pp).stationarity, 1e-6);
  ASSERT_TRUE(r.kkt.measured);
  EXPECT_LE(r.kkt.stationarity, 1e-9);
}

// The same NLP with its equality written in other units, c = 1e6 (x0^2 + x1 - 1): the same x,
// lambda = 0.5e-6. Its row of J_c' J_c is 1e12 times larger, so a fixed regularisation 1e-9
// would put entries of 1e21 next to the Hessian's 2 in the eliminated matrix, and the
// Cholesky factor's rounding (1e21 eps = 1e5) would swamp the curvature on the constraint's
// null space. The row-relative regularisation keeps that ratio at 1e9 whatever the units.
struct ScaledParabola {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = 1e6 * (x[0] * x[0] + x[1] - T(1.0));
    return true;
  }
};
TEST(InteriorPoint, SolvesTheSmallNlpWithItsEqualityInOtherUnits) {
  double x[2] = {-1.0, 3.0};
  PenalizedProblem pp;
  pp.AddCost(std::make_unique<ceres::AutoDiffCostFunction<Distance, 2, 2>>(new Distance), {x},
             "distance");
  pp.AddEquality(
      std::make_unique<ceres::AutoDiffCostFunction<ScaledParabola, 1, 2>>(new ScaledParabola),
      {x}, "parabola");
  pp.AddInequality(std::make_unique<ceres::AutoDiffCostFunction<UpperBound, 1, 2>>(new UpperBound),
                   {x}, "upper bound");
  InteriorPointOptions options;
  options.tolerance = 1e-9;
  options.optimality_tolerance = 1e-9;
  const AugmentedLagrangianResult r = SolveInteriorPoint(&pp, options, nullptr);
  ASSERT_TRUE(r.converged) << r.StatusText();
  EXPECT_NEAR(x[0], 0.5, kSolved);
  EXPECT_NEAR(x[1], 0.75, kSolved);
  EXPECT_NEAR(pp.constraint_block(0).lambda[0], 0.5e-6, 1e-6 * kSolved);
  EXPECT_LE(r.outer_iterations, 30);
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
  Transcribed t("pendulum.yaml");
  PenalizedProblem& pp = t.pp;
  const AugmentedLagrangianResult r = SolveInteriorPoint(&pp, InteriorPointOptions(), nullptr);
  ASSERT_TRUE(r.converged) << r.StatusText();
  // Both solvers stop at violation 1e-6; T differs between them by 1e-5 there.
  EXPECT_NEAR(t.T(), 1.6046, 1e-4);
  EXPECT_LE(r.violation.max(), 1e-6);
  EXPECT_LE(r.outer_iterations, 100);
  // The multipliers written back make the Lagrangian's gradient vanish.
  NlpBlocks blocks(&pp);
  ASSERT_TRUE(blocks.Evaluate(true, nullptr));
  Eigen::VectorXd lambda(blocks.num_equalities()), y(blocks.num_inequalities());
  for (const NlpBlocks::Block& b : blocks.blocks()) {
    if (b.kind == NlpBlocks::Kind::kCost) continue;
    for (int i = 0; i < b.rows; ++i) {
      (b.kind == NlpBlocks::Kind::kEquality ? lambda : y)[b.first_row + i] =
          pp.constraint_block(b.constraint).lambda[size_t(i)];
    }
  }
  const Eigen::VectorXd grad = blocks.Gradient() + blocks.EqualityTransposeTimes(lambda) -
                               blocks.InequalityTransposeTimes(y);
  // The solver's own criterion: 1e-6 scaled by s_d (>= 1).
  ASSERT_TRUE(r.kkt.measured);
  EXPECT_LE(r.kkt.stationarity, 1e-6);
  EXPECT_LE(grad.lpNorm<Eigen::Infinity>(), 1e-6 * r.kkt.multiplier_scale);
}

// The Hessian of w' r_b that the method assembles (central differences of the exact Jacobian),
// against second differences of the values alone: an independent path through the same block.
// Over every DIRTRAN residual type of the shipped problems (dynamics defects of every robot
// plugin, boundary states, input, state and duration bounds, obstacles, running and
// minimum-time costs), at the linear initial guess, with a random w.
class LagrangianHessian : public ::testing::TestWithParam<std::string> {};

TEST_P(LagrangianHessian, MatchesSecondDifferencesOfTheValues) {
  Transcribed t(GetParam());
  NlpBlocks blocks(&t.pp);
  ASSERT_TRUE(blocks.Evaluate(true, nullptr));
  std::srand(7);
  std::map<std::string, int> checked;  // one block of each kind of label
  for (size_t k = 0; k < blocks.blocks().size(); ++k) {
    const NlpBlocks::Block& b = blocks.blocks()[k];
    const std::string kind = b.label.substr(0, b.label.find(','));
    if (checked.count(kind) || b.columns.empty()) continue;
    checked[kind] = int(k);
    const Eigen::VectorXd w = Eigen::VectorXd::Random(b.rows);
    Eigen::MatrixXd h;
    ASSERT_TRUE(blocks.BlockHessian(int(k), w, &h)) << b.label;
    Eigen::VectorXd r(b.rows);
    auto phi = [&] {
      EXPECT_TRUE(b.raw.function->Evaluate(b.raw.parameters.data(), r.data(), nullptr));
      return w.dot(r);
    };
    const Eigen::Index n = h.rows();
    Eigen::MatrixXd second(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        double* a = b.Coordinate(size_t(i));
        double* c = b.Coordinate(size_t(j));
        const double a0 = *a, c0 = *c;
        const double ea = 1e-4 * (1.0 + std::abs(a0)), ec = 1e-4 * (1.0 + std::abs(c0));
        double sum = 0.0;
        for (int sa : {1, -1}) {
          for (int sc : {1, -1}) {
            *a = a0 + sa * ea;
            *c = (a == c ? *a : c0) + sc * ec;
            sum += sa * sc * phi();
            *a = a0;
            *c = c0;
          }
        }
        second(i, j) = sum / (4.0 * ea * ec);
      }
    }
    // Second differences with steps 1e-4: truncation about 1e-8 times the fourth derivatives,
    // rounding about 1e-16 |w' r| / 1e-8; the blocks here have |w' r| up to about 1e3.
    const double scale = std::max(1.0, h.lpNorm<Eigen::Infinity>());
    EXPECT_LE((h - second).lpNorm<Eigen::Infinity>(), 1e-4 * scale)
        << GetParam() << ": " << b.label << "\nassembled\n"
        << h << "\nsecond differences\n"
        << second;
  }
  EXPECT_GE(checked.size(), 3u) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(ShippedProblems, LagrangianHessian,
                         ::testing::Values("pendulum.yaml", "cartpole.yaml", "obstacle.yaml",
                                           "double_integrator.yaml", "quadrotor_forest.yaml",
                                           "two_link_swing.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });

// The target: the pendulum at N = 401 reaches IPOPT's optimum, T = 1.6040 s (also the
// N = 101 value), within 1e-3 relative, from the problem file's initial guess.
TEST(InteriorPoint, PendulumAtN401ReachesTheOptimum) {
  Transcribed t("pendulum.yaml", 401);
  const AugmentedLagrangianResult r = SolveInteriorPoint(&t.pp, InteriorPointOptions(), nullptr);
  ASSERT_TRUE(r.converged) << r.StatusText();
  EXPECT_NEAR(t.T(), 1.6040, 1.6040e-3);
}

// At N = 801 the defects' rows (derivative form, 1/h = 499) are 16 times the scale of N = 51's:
// with the row-relative regularisation the method still converges to T = 1.6041 s, in no more
// iterations than IPOPT takes on the same NLP (142, docs/benchmarks.md).
TEST(InteriorPoint, PendulumAtN801ConvergesInAboutAsManyIterationsAsAtN51) {
  Transcribed t("pendulum.yaml", 801);
  const AugmentedLagrangianResult r = SolveInteriorPoint(&t.pp, InteriorPointOptions(), nullptr);
  ASSERT_TRUE(r.converged) << r.StatusText();
  EXPECT_NEAR(t.T(), 1.6041, 1.6041e-3);
  EXPECT_LE(r.outer_iterations, 142);
}

// The cart-pole swing-up saturates its force limit over long arcs. With the monotone barrier
// the gradient's scale (the time step h) sets when mu falls: at N = 801 it falls to 1.5e-4
// within 8 iterations, far from the optimum, and the fraction to the boundary then cuts each
// step short while the arcs' ends move about one knot per iteration (224 iterations). The
// default switches to the adaptive barrier after five such steps in a row, which keeps the
// iteration count flat: the aim is at most twice N = 51's.
// Both reach IPOPT's optimum at N = 801, 19.4076 (docs/benchmarks.md; 1e-4 relative, the
// aim's tolerance).
TEST(InteriorPoint, CartPoleAtN801TakesAtMostTwiceTheIterationsOfN51) {
  Transcribed coarse("cartpole.yaml", 51);
  const AugmentedLagrangianResult r51 =
      SolveInteriorPoint(&coarse.pp, InteriorPointOptions(), nullptr);
  ASSERT_TRUE(r51.converged) << r51.StatusText();
  Transcribed fine("cartpole.yaml", 801);
  const AugmentedLagrangianResult r801 =
      SolveInteriorPoint(&fine.pp, InteriorPointOptions(), nullptr);
  ASSERT_TRUE(r801.converged) << r801.StatusText();
  EXPECT_NEAR(fine.pp.Objective(), 19.4076, 19.4076e-4);
  EXPECT_LE(r801.outer_iterations, 2 * r51.outer_iterations);

  InteriorPointOptions monotone;
  monotone.adaptive_barrier = false;
  Transcribed again("cartpole.yaml", 801);
  const AugmentedLagrangianResult m801 = SolveInteriorPoint(&again.pp, monotone, nullptr);
  ASSERT_TRUE(m801.converged) << m801.StatusText();
  EXPECT_NEAR(again.pp.Objective(), 19.4076, 19.4076e-4);
  EXPECT_GT(m801.outer_iterations, 2 * r51.outer_iterations);
}

// The quadrotor through the forest at N = 121 from the straight line through the trees: the
// line search finds no acceptable step at violation 9.7, the restoration phase reaches a
// feasible point, and the method converges from there.
TEST(InteriorPoint, RestorationGetsTheQuadrotorOutOfTheTrees) {
  Transcribed t("quadrotor_forest.yaml", 121);
  const AugmentedLagrangianResult r = SolveInteriorPoint(&t.pp, InteriorPointOptions(), nullptr);
  ASSERT_TRUE(r.converged) << r.StatusText();
  int restorations = 0;
  for (const OuterIterationRecord& rec : r.history) {
    restorations += rec.phase == "interior_point:restoration";
  }
  EXPECT_GE(restorations, 1);
  // Two local optima are known here: the augmented Lagrangian's 33.1564 and IPOPT's 33.1314
  // (docs/benchmarks.md); this method has reached either, depending on the last bits of its
  // start. Anything else, worse or infeasible, fails.
  EXPECT_LE(r.violation.max(), 1e-6);
  EXPECT_GE(r.objective, 33.1314 - 1e-3);
  EXPECT_LE(r.objective, 33.1564 + 1e-3);
}

}  // namespace
}  // namespace dirtrel
