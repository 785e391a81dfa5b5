// SolveProjectedLm on a small problem with the structure of DIRTREL's lifted variables: free
// y = (y1, y2), dependent p1, p2 defined by a triangular recursion (p2 depends on p1, as P_i
// depends on P_{i+1}):
//   c1 = p1 - (y1^2 + y2) = 0,    c2 = p2 - (p1 y2 + sin y1) = 0,
// and the cost residuals r = [p1 - 2; p2 - 1; 0.3 (y1 - 1); 0.3 (y2 - 0.5)].
// The reference is the reduced problem (p substituted), solved by ceres::Solve: an independent
// route to the same minimiser.
#include "solver/optimizer/projected_levenberg_marquardt.h"

#include <cmath>
#include <memory>

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "solver/constraints/constraint_block.h"
#include "solver/constraints/inequality_residual.h"
#include "solver/constraints/penalty_state.h"

namespace dirtrel {
namespace {

struct Recursion1 {  // c1 = p1 - (y1^2 + y2)
  template <typename T>
  bool operator()(const T* y, const T* p1, T* c) const {
    c[0] = p1[0] - (y[0] * y[0] + y[1]);
    return true;
  }
};
struct Recursion2 {  // c2 = p2 - (p1 y2 + sin y1)
  template <typename T>
  bool operator()(const T* y, const T* p1, const T* p2, T* c) const {
    using std::sin;
    c[0] = p2[0] - (p1[0] * y[1] + sin(y[0]));
    return true;
  }
};
struct DependentCost {  // [p1 - 2; p2 - 1]
  template <typename T>
  bool operator()(const T* p1, const T* p2, T* r) const {
    r[0] = p1[0] - 2.0;
    r[1] = p2[0] - 1.0;
    return true;
  }
};
struct FreeCost {  // 0.3 (y - [1, 0.5])
  template <typename T>
  bool operator()(const T* y, T* r) const {
    r[0] = 0.3 * (y[0] - 1.0);
    r[1] = 0.3 * (y[1] - 0.5);
    return true;
  }
};
struct ReducedCost {  // every cost residual with p = p(y)
  template <typename T>
  bool operator()(const T* y, T* r) const {
    using std::sin;
    const T p1 = y[0] * y[0] + y[1];
    const T p2 = p1 * y[1] + sin(y[0]);
    r[0] = p1 - 2.0;
    r[1] = p2 - 1.0;
    r[2] = 0.3 * (y[0] - 1.0);
    r[3] = 0.3 * (y[1] - 0.5);
    return true;
  }
};

// g(y) = R^2 - |y|^2 >= 0: a disc that excludes the unconstrained minimiser.
struct Disc {
  double radius;
  template <typename T>
  bool operator()(const T* y, T* g) const {
    g[0] = T(radius * radius) - y[0] * y[0] - y[1] * y[1];
    return true;
  }
};
constexpr double kDiscRadius = 0.6;
constexpr double kDiscRho = 1e6;  // DIRTREL's penalties reach 1e6-1e9

class ProjectedLmTest : public ::testing::Test {
 protected:
  void SetUp() override {
    c1_ = problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Recursion1, 1, 2, 1>(new Recursion1), nullptr, y_, &p1_);
    c2_ = problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Recursion2, 1, 2, 1, 1>(new Recursion2), nullptr, y_,
        &p1_, &p2_);
    problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<DependentCost, 2, 1, 1>(new DependentCost), nullptr,
        &p1_, &p2_);
    problem_.AddResidualBlock(new ceres::AutoDiffCostFunction<FreeCost, 2, 2>(new FreeCost),
                              nullptr, y_);
    options_.projected_blocks = {&p1_, &p2_};
    options_.projected_residuals = {c1_, c2_};
    options_.function_tolerance = 1e-15;
    options_.parameter_tolerance = 1e-14;
  }
  // The disc as a PHR penalty residual (lambda = 0, rho = kDiscRho) on y.
  ceres::ResidualBlockId AddDisc(ceres::Problem* problem, double* y) {
    auto block = std::make_shared<ConstraintBlock>();
    block->kind = ConstraintKind::kInequality;
    block->size = 1;
    block->lambda = {0.0};
    block->delta = {1.0};
    block->rho = kDiscRho;
    return problem->AddResidualBlock(
        new InequalityResidual(
            std::make_shared<ceres::AutoDiffCostFunction<Disc, 1, 2>>(new Disc{kDiscRadius}),
            block, state_),
        nullptr, y);
  }
  // The exact recursion, as DIRTREL's ProjectLiftedVariables.
  bool Project() {
    p1_ = y_[0] * y_[0] + y_[1];
    p2_ = p1_ * y_[1] + std::sin(y_[0]);
    return true;
  }
  // With `disc`, the reduced problem includes the disc's penalty.
  void Reference(double* y, bool disc = false) {
    y[0] = 0.0;
    y[1] = 0.0;
    ceres::Problem reduced;
    reduced.AddResidualBlock(new ceres::AutoDiffCostFunction<ReducedCost, 4, 2>(new ReducedCost),
                             nullptr, y);
    if (disc) AddDisc(&reduced, y);
    ceres::Solver::Options o;
    o.function_tolerance = o.parameter_tolerance = o.gradient_tolerance = 1e-16;
    o.max_num_iterations = 1000;  // Ceres' LM crawls onto the disc's boundary too
    ceres::Solver::Summary s;
    ceres::Solve(o, &reduced, &s);
    ASSERT_EQ(s.termination_type, ceres::CONVERGENCE) << s.BriefReport();
  }
  std::shared_ptr<PenaltyState> state_ = std::make_shared<PenaltyState>();

  ceres::Problem problem_;
  double y_[2] = {0.0, 0.0};
  double p1_ = 5.0, p2_ = -3.0;  // not consistent with y: the first projection fixes them
  ceres::ResidualBlockId c1_ = nullptr, c2_ = nullptr;
  ProjectedLmOptions options_;
};

TEST_F(ProjectedLmTest, ReachesTheReducedProblemsMinimiserWithExactConstraints) {
  const ProjectedLmSummary s = SolveProjectedLm(&problem_, [this] { return Project(); }, options_);
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_FALSE(s.failed);
  EXPECT_LT(s.final_cost, s.initial_cost);
  double y[2];
  Reference(y);
  // Both solvers stop at |step| ~ 1e-14 relative on a well-conditioned 2-variable minimum
  // (Gauss-Newton converges linearly here, residual nonzero): 1e-7 leaves room for that rate.
  EXPECT_NEAR(y_[0], y[0], 1e-7);
  EXPECT_NEAR(y_[1], y[1], 1e-7);
  // The minimiser is not the unconstrained one of any single residual (a solver that ignored
  // the coupling through p would stop at y = (1, 0.5)).
  EXPECT_GT(std::abs(y_[0] - 1.0) + std::abs(y_[1] - 0.5), 1e-2);
  // The returned point is a projected one: the recursion holds to rounding.
  EXPECT_NEAR(p1_, y_[0] * y_[0] + y_[1], 1e-14);
  EXPECT_NEAR(p2_, p1_ * y_[1] + std::sin(y_[0]), 1e-14);
}

TEST_F(ProjectedLmTest, PiecewiseModelOfAPenalisedInequalityAvoidsRejectedSteps) {
  // The disc cuts off the minimiser above, and the start y = 0 lies inside it: the solve must
  // cross onto the disc's boundary, where the penalty (rho = 1e6) is inactive at the start
  // and zero in the Gauss-Newton model. The same solve runs twice from the same start:
  // with the penalty rows as Ceres evaluates them, and with the piecewise model (step 4).
  double unconstrained[2];
  Reference(unconstrained);
  ASSERT_GT(std::hypot(unconstrained[0], unconstrained[1]), 1.2 * kDiscRadius);
  double reference[2];
  Reference(reference, /*disc=*/true);
  const ceres::ResidualBlockId disc = AddDisc(&problem_, y_);

  const ProjectedLmSummary plain =
      SolveProjectedLm(&problem_, [this] { return Project(); }, options_);
  ASSERT_TRUE(plain.converged) << plain.message;
  // The penalised minimiser's Hessian has condition ~rho: both solvers end about 1e-9 from
  // Ceres' (measured: 1.4e-9 without the model, 0.8e-9 with it); 1e-7 leaves two orders.
  EXPECT_NEAR(y_[0], reference[0], 1e-7);
  EXPECT_NEAR(y_[1], reference[1], 1e-7);
  EXPECT_EQ(plain.working_set_rows, 0);

  y_[0] = y_[1] = 0.0;
  options_.inequality_residuals = {disc};
  state_->inactive_slopes = true;
  const ProjectedLmSummary piecewise =
      SolveProjectedLm(&problem_, [this] { return Project(); }, options_);
  state_->inactive_slopes = false;
  ASSERT_TRUE(piecewise.converged) << piecewise.message;
  EXPECT_NEAR(y_[0], reference[0], 1e-7);
  EXPECT_NEAR(y_[1], reference[1], 1e-7);
  // The disc's row entered the model where the step crossed it.
  EXPECT_GE(piecewise.working_set_rows, 1);
  // Without the piecewise model LM first steps through the boundary and is rejected (F rises
  // by up to rho (R^2 - |y|^2)^2 / 2), then shrinks its trust region until it lands near it.
  // Measured: 42 successful / 6 rejected steps with the model, 73 / 31 without; with the
  // piecewise prediction but no working-set re-solves (a mutation), 74 / 29. The bounds sit
  // between the two.
  EXPECT_LE(2 * piecewise.unsuccessful_steps, plain.unsuccessful_steps)
      << piecewise.unsuccessful_steps << " against " << plain.unsuccessful_steps;
  EXPECT_LT(4 * piecewise.iterations(), 3 * plain.iterations())
      << piecewise.iterations() << " against " << plain.iterations();
  // Both stop at the same F: the returned cost takes max(0, .) (the row is active there: a
  // penalty solution sits just outside the disc).
  EXPECT_LT(kDiscRadius * kDiscRadius - y_[0] * y_[0] - y_[1] * y_[1], 0.0);
  EXPECT_NEAR(piecewise.final_cost, plain.final_cost, 1e-12 * plain.final_cost);
}

TEST_F(ProjectedLmTest, WithoutTheProjectionTheConstraintsDrift) {
  // The same solve with a projection that does nothing (beyond making the start consistent):
  // the linearised steps leave a second-order defect that nothing removes. This is what the
  // test above would see if SolveProjectedLm skipped `project`.
  Project();
  const ProjectedLmSummary s = SolveProjectedLm(&problem_, [] { return true; }, options_);
  EXPECT_GT(s.iterations(), 0);
  const double defect = std::abs(p1_ - (y_[0] * y_[0] + y_[1]));
  EXPECT_GT(defect, 1e-6);
}

TEST_F(ProjectedLmTest, AFailedProjectionRejectsTheStep) {
  // A projection that fails where y1 > 0.5 (as the dynamics returning NaN would): no accepted
  // iterate goes there, and the solve still improves F from the start.
  const ProjectedLmSummary s = SolveProjectedLm(
      &problem_, [this] { return y_[0] <= 0.5 && Project(); }, options_);
  EXPECT_FALSE(s.failed) << s.message;
  EXPECT_LE(y_[0], 0.5);
  EXPECT_LT(s.final_cost, s.initial_cost);
  EXPECT_GT(s.unsuccessful_steps, 0);
}

TEST_F(ProjectedLmTest, MismatchedProjectedBlocksAreReported) {
  options_.projected_blocks = {&p1_};  // two defect rows, one dependent value
  const ProjectedLmSummary s = SolveProjectedLm(&problem_, [this] { return Project(); }, options_);
  EXPECT_TRUE(s.failed);
  EXPECT_NE(s.message.find("do not match"), std::string::npos) << s.message;
  EXPECT_EQ(s.iterations(), 0);
}

TEST_F(ProjectedLmTest, StopRequestKeepsTheStart) {
  options_.stop_requested = [] { return true; };
  const ProjectedLmSummary s = SolveProjectedLm(&problem_, [this] { return Project(); }, options_);
  EXPECT_EQ(s.message, "interrupted");
  EXPECT_EQ(y_[0], 0.0);
  EXPECT_EQ(y_[1], 0.0);
}

}  // namespace
}  // namespace dirtrel
