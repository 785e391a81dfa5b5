// The wrong-Jacobian test (tests/support/wrong_jacobian_test.h) over the residual blocks that
// are built from plain values: the residuals/ functors and the penalty decorators. Each lifted
// DIRTREL block (Riccati and funnel defects, funnel costs, robust constraints) and each output
// block needs the fixture of its own test file (a linearisation cache, a probe robot), and runs
// the same test from there.
#include "tests/support/wrong_jacobian_test.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "dirtrel/constant.h"
#include "plugins/loader.h"
#include "solver/constraints/constraint_block.h"
#include "solver/constraints/cost_term_residual.h"
#include "solver/constraints/equality_penalty_residual.h"
#include "solver/constraints/inequality_residual.h"
#include "solver/constraints/penalty_state.h"
#include "solver/problem.h"
#include "solver/residuals/autodiff.h"
#include "solver/residuals/bound_residual.h"
#include "solver/residuals/boundary_state_residual.h"
#include "solver/residuals/circle_obstacle_residual.h"
#include "solver/residuals/duration_bound_residual.h"
#include "solver/residuals/dynamics_defect_residual.h"
#include "solver/residuals/minimum_time_residual.h"
#include "solver/residuals/running_cost_residual.h"
#include "solver/residuals/terminal_cost_residual.h"
#include "tests/support/coupled_constraint.h"
#include "tests/support/jacobian_check.h"

namespace dirtrel {
namespace {

using Params = std::vector<std::vector<double>>;
using testing::ResidualCase;
using testing::WrongJacobianTest;
constexpr double kInf = std::numeric_limits<double>::infinity();

using testing_support::CoupledConstraint;

// Non-symmetric, non-diagonal square roots of the weights.
Eigen::MatrixXd SqrtQ() {
  Eigen::MatrixXd m(3, 3);
  m << 1.2, -0.4, 0.3,  //
      0.5, 0.9, -0.7,   //
      0.1, 0.6, 1.1;
  return m;
}
Eigen::MatrixXd SqrtR() {
  Eigen::MatrixXd n(2, 2);
  n << 0.8, 0.3,  //
      -0.5, 1.4;
  return n;
}

std::unique_ptr<ceres::CostFunction> Running(bool time_weighted) {
  return MakeAutoDiffCostFunction(RunningCostResidual(
      SqrtQ(), SqrtR(), Eigen::Vector3d(0.1, 0.4, -0.6), Eigen::Vector2d(0.5, 0.2), time_weighted));
}
const Params kRunningPoint = {{0.7, -1.3, 2.05}, {2.1, -0.35}, {0.37}};

std::unique_ptr<ceres::CostFunction> Defect(Integrator integrator) {
  return MakeAutoDiffCostFunction(DynamicsDefectResidual(
      LoadRobotFromFile(std::string(DIRTREL_PLUGIN_DIR) + "/dirtrel_robot_pendulum.so"),
      integrator));
}
const Params kDefectPoint = {{0.7, -1.3}, {2.1}, {0.04}, {0.66, -1.1}};

std::unique_ptr<ceres::CostFunction> CostTerm(double cost_scale) {
  auto state = std::make_shared<PenaltyState>();
  state->cost_scale = cost_scale;
  return std::make_unique<CostTermResidual>(Running(true), state);
}

std::unique_ptr<ceres::CostFunction> Inequality(InequalityMode mode) {
  auto block = std::make_shared<ConstraintBlock>();
  block->kind = ConstraintKind::kInequality;
  block->size = 3;
  block->lambda = {1.2, 0.4, 3.0};  // lambda / rho = (0.3, 0.1, 0.75)
  block->delta = {0.8, 2.0, 0.5};
  block->rho = 4.0;
  auto state = std::make_shared<PenaltyState>();
  state->mu = 0.02;
  state->inequality_mode = mode;
  return std::make_unique<InequalityResidual>(MakeAutoDiffCostFunction(CoupledConstraint()), block,
                                              state);
}

std::vector<ResidualCase> Cases() {
  std::vector<ResidualCase> cases;
  cases.push_back({"Bound",
                   [] {
                     Eigen::VectorXd lower(5), upper(5);
                     lower << -1.0, -kInf, 0.5, -kInf, -2.0;
                     upper << 2.0, 3.0, kInf, kInf, 1.5;
                     return MakeAutoDiffCostFunction(BoundResidual(lower, upper));
                   },
                   {{0.25, 2.1, 0.3, 100.0, 1.0}}});
  cases.push_back({"BoundaryState",
                   [] {
                     return MakeAutoDiffCostFunction(
                         BoundaryStateResidual(Eigen::Vector4d(3.14159, -0.25, 0.0, 7.5)));
                   },
                   {{2.9, 0.6, -1.05, 7.5}}});
  cases.push_back({"CircleObstacle",
                   [] {
                     CircleObstacle o;
                     o.ix = 2;
                     o.iy = 0;
                     o.cx = 0.4;
                     o.cy = -1.2;
                     o.radius = 0.7;
                     return MakeAutoDiffCostFunction(CircleObstacleResidual(o, 4));
                   },
                   {{-0.3, 5.0, 1.1, -2.0}}});
  cases.push_back({"DurationBound",
                   [] { return MakeAutoDiffCostFunction(DurationBoundResidual(1.0, 4.0, 50)); },
                   {{0.03}}});
  cases.push_back({"MinimumTime",
                   [] { return MakeAutoDiffCostFunction(MinimumTimeResidual(0.8, 20)); },
                   {{0.037}}});
  cases.push_back({"TerminalCost",
                   [] {
                     Eigen::MatrixXd s(3, 3);
                     s << 1.1, 0.3, -0.2,  //
                         -0.4, 0.9, 0.6,   //
                         0.2, -0.7, 1.3;
                     return MakeAutoDiffCostFunction(
                         TerminalCostResidual(s, Eigen::Vector3d(3.14159, 0.0, -0.5)));
                   },
                   {{2.6, -0.45, 0.8}}});
  cases.push_back({"RunningCostTimeWeighted", [] { return Running(true); }, kRunningPoint});
  cases.push_back({"RunningCostNotTimeWeighted", [] { return Running(false); }, kRunningPoint});
  cases.push_back({"DynamicsDefectEuler", [] { return Defect(Integrator::kEuler); }, kDefectPoint});
  cases.push_back(
      {"DynamicsDefectMidpoint", [] { return Defect(Integrator::kMidpoint); }, kDefectPoint});
  cases.push_back({"DynamicsDefectRk4", [] { return Defect(Integrator::kRk4); }, kDefectPoint});
  cases.push_back(
      {"EqualityPenalty",
       [] {
         auto block = std::make_shared<ConstraintBlock>();
         block->kind = ConstraintKind::kEquality;
         block->size = 3;
         block->lambda = {0.7, -1.9, 0.25};
         block->rho = 7.3;
         return std::make_unique<EqualityPenaltyResidual>(
             MakeAutoDiffCostFunction(BoundaryStateResidual(Eigen::Vector3d(0.5, -1.0, 2.25))),
             block);
       },
       {{0.8, -1.45, 2.0}}});
  cases.push_back({"CostTermFullScale", [] { return CostTerm(1.0); }, kRunningPoint});
  cases.push_back({"CostTermQuarterScale", [] { return CostTerm(0.25); }, kRunningPoint});
  cases.push_back({"CostTermZeroScale", [] { return CostTerm(0.0); }, kRunningPoint});
  // PHR point: g = (-0.2, 0.87, 0.384), rows 0 and 2 active, row 1 inactive.
  cases.push_back({"InequalityPenalty",
                   [] { return Inequality(InequalityMode::kPenalty); },
                   {{0.6, 0.5, 0.9}}});
  // Barrier point: g / delta = (0.725, 0.24, 2.244): two barrier terms, one beyond delta.
  cases.push_back({"InequalityBarrier",
                   [] { return Inequality(InequalityMode::kBarrier); },
                   {{0.9, 1.2, 0.7}}});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Residuals, WrongJacobianTest, ::testing::ValuesIn(Cases()),
                         testing::CaseName);

}  // namespace
}  // namespace dirtrel
