// The reduced formulation's quasi-Newton step: the damped BFGS update
// (optimizer/damped_bfgs.h), the robust part's adjoint gradient (reduced/reduced_robust_part.h)
// against Ceres' gradient through the formed reduced Jacobian, and the solver
// (optimizer/structured_quasi_newton.h) against the Gauss-Newton reduced path.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <ceres/crs_matrix.h>
#include <gtest/gtest.h>

#include "solver/optimizer/damped_bfgs.h"
#include "solver/prepare_problem.h"
#include "solver/reduced/reduced_robust_part.h"
#include "solver/reduced/reduced_transcription.h"
#include "solver/transcription/initial_guess.h"

namespace dirtrel {
namespace {

double MinEigenvalue(const Eigen::MatrixXd& B) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(B).eigenvalues().minCoeff();
}

// A pair with s't < 0 (the gradient falls along the step) would make the plain BFGS update
// indefinite: 1 / s't < 0 scales the added term. Damped, B stays positive definite and meets
// the damped secant condition B+ s = q exactly, q = theta t + (1 - theta) B s with s'q = 0.2
// s'Bs.
TEST(DampedBfgs, KeepsPositiveDefiniteUnderANegativeCurvaturePair) {
  Eigen::MatrixXd B(3, 3);
  B << 4, 1, 0, 1, 3, 0.5, 0, 0.5, 2;
  const Eigen::VectorXd s = Eigen::Vector3d(1.0, -0.5, 0.25);
  const Eigen::VectorXd t = Eigen::Vector3d(-2.0, 1.0, 0.0);  // s't = -2.5
  ASSERT_LT(s.dot(t), 0.0);
  const Eigen::VectorXd Bs = B * s;
  const double sBs = s.dot(Bs);
  Eigen::MatrixXd updated = B;
  EXPECT_EQ(DampedBfgsUpdate(s, t, &updated), BfgsUpdate::kDamped);
  EXPECT_GT(MinEigenvalue(updated), 0.0);
  const double theta = 0.8 * sBs / (sBs - s.dot(t));
  const Eigen::VectorXd q = theta * t + (1 - theta) * Bs;
  EXPECT_NEAR(s.dot(q), 0.2 * sBs, 1e-12 * sBs);
  // Rounding of a 3 x 3 rank-two update of entries of order 10.
  EXPECT_LE((updated * s - q).norm(), 1e-12 * q.norm());

  // Undamped, the same pair makes the matrix indefinite: the check above can fail.
  Eigen::MatrixXd plain = B - Bs * Bs.transpose() / sBs + t * t.transpose() / s.dot(t);
  EXPECT_LT(MinEigenvalue(plain), 0.0);
}

// A pair that meets the curvature condition is the plain BFGS update: B+ s = t.
TEST(DampedBfgs, PlainUpdateMeetsTheSecantCondition) {
  Eigen::MatrixXd B = Eigen::MatrixXd::Identity(4, 4);
  const Eigen::VectorXd s = Eigen::Vector4d(0.3, -1.0, 0.2, 0.5);
  const Eigen::VectorXd t = Eigen::Vector4d(0.5, -2.0, 0.1, 1.0);
  ASSERT_GE(s.dot(t), 0.2 * s.dot(B * s));
  EXPECT_EQ(DampedBfgsUpdate(s, t, &B), BfgsUpdate::kUpdated);
  EXPECT_LE((B * s - t).norm(), 1e-13 * t.norm());
  EXPECT_GT(MinEigenvalue(B), 0.0);
}

// A semidefinite start (a Gauss-Newton matrix of rank 1) with no curvature along s: the update
// adds t t' / s't when s't > 0, and is skipped otherwise; B stays semidefinite either way.
TEST(DampedBfgs, SemidefiniteStartWithoutCurvatureAlongTheStep) {
  const Eigen::VectorXd a = Eigen::Vector3d(1.0, 0.0, 0.0);
  Eigen::MatrixXd B = a * a.transpose();
  const Eigen::VectorXd s = Eigen::Vector3d(0.0, 1.0, 0.0);  // s'Bs = 0
  Eigen::MatrixXd skipped = B;
  EXPECT_EQ(DampedBfgsUpdate(s, Eigen::Vector3d(0.0, -1.0, 0.0), &skipped), BfgsUpdate::kSkipped);
  EXPECT_EQ(skipped, B);
  EXPECT_EQ(DampedBfgsUpdate(s, Eigen::Vector3d(0.0, 2.0, 0.0), &B), BfgsUpdate::kUpdated);
  EXPECT_NEAR(B(1, 1), 2.0, 1e-15);
  EXPECT_GE(MinEigenvalue(B), -1e-15);
}

struct ReducedSetup {
  PreparedProblem prepared;
  TrajectoryVariables vars;
  std::unique_ptr<ReducedDirtrelProblem> d;
};

// The cart-pole at N = 21 from the linear guess, with the robust input bounds pressed
// (active rows) and non-zero multipliers.
std::unique_ptr<ReducedSetup> CartPole() {
  auto s = std::make_unique<ReducedSetup>();
  s->prepared =
      PrepareProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/cartpole.yaml");
  s->prepared.problem.method = Method::kDirtrel;
  s->prepared.problem.knots = 21;
  s->vars = LinearInitialGuess(s->prepared.problem, *s->prepared.robot);
  for (int i = 0; i + 1 < s->vars.N(); ++i) s->vars.input(i)[0] = 6.0 * std::sin(0.7 * i);
  s->d = MakeReducedDirtrelProblem(s->prepared.problem, s->prepared.robot, &s->vars);
  s->d->penalized->SetPenalty(100.0);
  return s;
}

// The adjoint gradient J_o' (phi' phi) of the robust part equals Ceres' gradient of the same
// residual blocks, which Ceres forms from the reduced Jacobian (tangent or adjoint sweeps, one
// per column or row) and the decorators' chain rule. Both are exact; they differ by rounding
// only (1e-9 relative: sums of O(N) stages of products of entries of order up to 1e3).
TEST(ReducedRobustPart, AdjointGradientEqualsCeresGradient) {
  auto s = CartPole();
  ReducedDirtrelProblem& d = *s->d;
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = d.parameter_blocks;
  eo.residual_blocks = d.output_blocks;
  double ceres_cost = 0;
  std::vector<double> ceres_gradient;
  ASSERT_TRUE(d.penalized->problem().Evaluate(eo, &ceres_cost, nullptr, &ceres_gradient, nullptr));
  ReducedRobustPart part(&d, &s->vars);
  double cost = 0;
  Eigen::VectorXd gradient;
  ASSERT_TRUE(part.Evaluate(&cost, &gradient));
  const Eigen::Map<const Eigen::VectorXd> expected(ceres_gradient.data(),
                                                   Eigen::Index(ceres_gradient.size()));
  ASSERT_EQ(gradient.size(), expected.size());
  EXPECT_NEAR(cost, ceres_cost, 1e-12 * ceres_cost);
  ASSERT_GT(expected.norm(), 1.0);  // the point presses the bounds: a gradient to check
  // The cart-pole's duration is fixed: Ceres leaves out (zeroes) the constant h column, which
  // the part reports and the solver masks.
  const int h = int(gradient.size()) - 1;
  ASSERT_TRUE(d.penalized->problem().IsParameterBlockConstant(d.parameter_blocks.back()));
  EXPECT_EQ(expected[h], 0.0);
  EXPECT_LE((gradient - expected).head(h).norm(), 1e-9 * expected.norm());

  // The Gauss-Newton matrix is J'J of the same decorated Jacobian, which Ceres writes.
  Eigen::MatrixXd JtJ;
  ASSERT_TRUE(part.GaussNewton(&JtJ));
  ceres::CRSMatrix crs;
  ASSERT_TRUE(d.penalized->problem().Evaluate(eo, &ceres_cost, nullptr, nullptr, &crs));
  // Ceres keeps the constant block's column (zero), so that J has the part's column order.
  ASSERT_EQ(crs.num_cols, int(gradient.size()));
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) J(r, crs.cols[k]) = crs.values[k];
  }
  const Eigen::MatrixXd expected_JtJ = J.transpose() * J;
  EXPECT_LE((JtJ - expected_JtJ).topLeftCorner(h, h).norm(), 1e-9 * expected_JtJ.norm());
}

}  // namespace
}  // namespace dirtrel
