// EqualityPenaltyResidual: r = sqrt(rho) c + lambda / sqrt(rho), so that
// 1/2 |r|^2 = lambda'c + rho/2 |c|^2 + |lambda|^2 / (2 rho). Wrapping BoundaryStateResidual
// (c = x - target) with lambda and rho in its ConstraintBlock: the
// components against the hand formula, the constant offset from the augmented-Lagrangian term
// at several points, that later changes of rho and lambda are seen, the Jet Jacobian against
// sqrt(rho) I and central differences (also around a nonlinear constraint)
// (its wrong Jacobians: tests/wrong_jacobian_test.cc).
#include "solver/constraints/equality_penalty_residual.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "solver/constraints/constraint_block.h"
#include "solver/problem.h"
#include "solver/residuals/autodiff.h"
#include "solver/residuals/boundary_state_residual.h"
#include "solver/residuals/circle_obstacle_residual.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

constexpr double kRho = 7.3;
const std::vector<double> kTarget = {0.5, -1.0, 2.25};
const std::vector<double> kLambda = {0.7, -1.9, 0.25};
const std::vector<std::vector<double>> kParams = {{0.8, -1.45, 2.0}};

struct Fixture {
  std::shared_ptr<ConstraintBlock> block = std::make_shared<ConstraintBlock>();
  std::unique_ptr<ceres::CostFunction> cost;

  Fixture() {
    block->kind = ConstraintKind::kEquality;
    block->size = 3;
    block->lambda = kLambda;
    block->rho = kRho;
    cost = std::make_unique<EqualityPenaltyResidual>(
        MakeAutoDiffCostFunction(
            BoundaryStateResidual(Eigen::Vector3d(kTarget[0], kTarget[1], kTarget[2]))),
        block);
  }
};

TEST(EqualityPenaltyResidual, ComponentsMatchHandFormula) {
  Fixture f;
  ASSERT_EQ(f.cost->num_residuals(), 3);
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, kParams, &r));
  for (int i = 0; i < 3; ++i) {
    const double c = kParams[0][i] - kTarget[i];
    // sqrt(rho) c + lambda / sqrt(rho): a few roundings on numbers of order 1.
    EXPECT_NEAR(r[i], std::sqrt(kRho) * c + kLambda[i] / std::sqrt(kRho), 1e-14) << i;
  }
}

TEST(EqualityPenaltyResidual, HalfSquaredNormIsAugmentedLagrangianTermPlusConstant) {
  Fixture f;
  double lambda_sq = 0;
  for (double l : kLambda) lambda_sq += l * l;
  const double constant = lambda_sq / (2 * kRho);  // |lambda|^2 / (2 rho) = 0.2958...
  for (const std::vector<double>& x :
       {kParams[0], std::vector<double>{-3.0, 4.5, 0.125}, std::vector<double>{0.5, -1.0, 2.25}}) {
    std::vector<double> r;
    ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, {x}, &r));
    double half_sq = 0, lambda_c = 0, c_sq = 0;
    for (int i = 0; i < 3; ++i) {
      const double c = x[i] - kTarget[i];
      half_sq += 0.5 * r[i] * r[i];
      lambda_c += kLambda[i] * c;
      c_sq += c * c;
    }
    // The difference cancels terms up to ~100 in size: 1e-13 relative to the largest of them.
    EXPECT_NEAR(half_sq - (lambda_c + 0.5 * kRho * c_sq), constant, 1e-13 * std::max(1.0, half_sq))
        << "at x = (" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  }
}

TEST(EqualityPenaltyResidual, ReadsCurrentRhoAndLambda) {
  Fixture f;
  f.block->rho = 100.0;
  f.block->lambda = {-2.0, 0.0, 5.0};
  std::vector<double> r;
  ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, kParams, &r));
  // 10 c + lambda / 10 with c = (0.3, -0.45, -0.25); rounding only.
  EXPECT_NEAR(r[0], 10 * 0.3 - 0.2, 1e-14);
  EXPECT_NEAR(r[1], 10 * -0.45, 1e-14);
  EXPECT_NEAR(r[2], 10 * -0.25 + 0.5, 1e-14);
}

TEST(EqualityPenaltyResidual, JetJacobianIsSqrtRhoTimesConstraintJacobian) {
  Fixture f;
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*f.cost, kParams, &r, &jac));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      // sqrt(rho) times an exact identity: one rounding.
      EXPECT_NEAR(jac[0][3 * i + j], i == j ? std::sqrt(kRho) : 0.0, 1e-15) << i << ", " << j;
    }
  }
}

TEST(EqualityPenaltyResidual, JacobianMatchesCentralDifferences) {
  Fixture f;
  // kJacobianTolerance: see tests/support/jacobian_check.h.
  const auto check = testing::CheckJacobians(*f.cost, kParams);
  EXPECT_TRUE(check.ok()) << check.max_error << " at " << check.worst;

  // Around a nonlinear constraint, c = (x0 - 0.2)^2 + (x1 + 0.1)^2 - 0.36, lambda = -0.8.
  CircleObstacle o;
  o.cx = 0.2;
  o.cy = -0.1;
  o.radius = 0.6;
  auto block = std::make_shared<ConstraintBlock>();
  block->size = 1;
  block->lambda = {-0.8};
  block->rho = kRho;
  auto circle = std::make_unique<EqualityPenaltyResidual>(
      MakeAutoDiffCostFunction(CircleObstacleResidual(o, 2)), block);
  const std::vector<std::vector<double>> x = {{0.9, 0.35}};
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  ASSERT_TRUE(testing::EvaluateResiduals(*circle, x, &r, &jac));
  // sqrt(rho) dc/dx = sqrt(rho) (2 * 0.7, 2 * 0.45); rounding only.
  EXPECT_NEAR(jac[0][0], std::sqrt(kRho) * 1.4, 1e-14);
  EXPECT_NEAR(jac[0][1], std::sqrt(kRho) * 0.9, 1e-14);
  const auto check_circle = testing::CheckJacobians(*circle, x);  // kJacobianTolerance, as above
  EXPECT_TRUE(check_circle.ok()) << check_circle.max_error << " at " << check_circle.worst;
}

}  // namespace
}  // namespace dirtrel
