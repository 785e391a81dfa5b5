// The KKT residual (solver/constraints/kkt_residual.h) on the double integrator's minimum-time
// problem, whose optimum is known (T = 2 sqrt(d / a) = 2 s, bang-bang).
#include "solver/constraints/kkt_residual.h"

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "solver/constraints/augmented_lagrangian.h"
#include "solver/prepare_problem.h"
#include "solver/solve.h"
#include "solver/transcription/initial_guess.h"
#include "solver/transcription/transcription.h"

namespace dirtrel {
namespace {

struct Solved {
  PreparedProblem p;
  TrajectoryVariables vars;
  std::unique_ptr<PenalizedProblem> pp;
};

// DIRTRAN on the double integrator, solved in place; the problem keeps its multipliers.
std::unique_ptr<Solved> SolveDoubleIntegrator() {
  auto s = std::make_unique<Solved>();
  s->p =
      PrepareProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/double_integrator.yaml");
  s->vars = LinearInitialGuess(s->p.problem, *s->p.robot);
  s->pp = std::make_unique<PenalizedProblem>();
  AddDirtranTerms(s->p.problem, s->p.robot, &s->vars, s->pp.get());
  const AugmentedLagrangianResult r =
      SolveAugmentedLagrangian(s->pp.get(), OuterLoopOptions(s->p.problem), nullptr);
  EXPECT_TRUE(r.converged) << r.StatusText();
  return s;
}

// The solve stops with the violation below 1e-6; its stationarity there measured 7.5e-6 and
// its complementarity 3e-10, so 1e-4 is the bound with a factor of 13 to spare. Away from the
// optimum the residual is 1e2 and more.
constexpr double kTolerance = 1e-4;

TEST(KktResidual, SmallAtTheKnownOptimum) {
  auto s = SolveDoubleIntegrator();
  EXPECT_NEAR(s->vars.h() * (s->vars.N() - 1), 2.0, 1e-3);
  const KktResidual k = MeasureKktResidual(s->pp.get());
  ASSERT_TRUE(k.measured);
  EXPECT_LE(k.stationarity, kTolerance);
  EXPECT_LE(k.complementarity, kTolerance);
  EXPECT_LE(k.feasibility, 1e-6);
  EXPECT_LE(k.max(), kTolerance);
}

// h up by 1%, states and inputs kept: the defects open (1e-2) and pull back.
TEST(KktResidual, LargeAtAPerturbedPoint) {
  auto s = SolveDoubleIntegrator();
  s->vars.set_h(s->vars.h() * 1.01);
  const KktResidual k = MeasureKktResidual(s->pp.get());
  ASSERT_TRUE(k.measured);
  EXPECT_GT(k.stationarity, 100 * kTolerance);
}

// Feasible is not optimal: at the same point with the multipliers reset to 0, the gradient of
// T (dT/dh = N - 1 = 50) is left unbalanced, although the violation is unchanged.
TEST(KktResidual, FeasibilityAloneIsNotStationarity) {
  auto s = SolveDoubleIntegrator();
  const double feasibility = MeasureKktResidual(s->pp.get()).feasibility;
  s->pp->ResetMultipliers();
  const KktResidual k = MeasureKktResidual(s->pp.get());
  EXPECT_EQ(k.feasibility, feasibility);
  EXPECT_GT(k.stationarity, 1.0);
}

}  // namespace
}  // namespace dirtrel
