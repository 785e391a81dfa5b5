// The reduced formulation's sweeps (solver/reduced/reduced_funnel.h) against central
// differences of the straight recursions.
//
// ReducedFunnel::Evaluate computes P and S by the exact recursions and the robust outputs r
// from them, so central differences of r(y) (and of Algorithm 1's l_W, computed by separate
// code from the E/H recursion) are an independent reference for the sweeps, which use only the
// lifted blocks' Jacobians. Cases: the pendulum, the cart-pole at a random trajectory (A_i,
// B_i, G_i vary from knot to knot), the 12-state linear system, and a random linear system,
// each with E_1 of rank 0, partial and full rank, with input and state bounds and an obstacle.
//
// Tolerance: relative error 1e-6 (inf-norm). Central differences with step 1e-5 (|y_k| + 1)
// have truncation error O(1e-10) and rounding error O(1e-16 |r| / 1e-5); the robust rows are up
// to 1e4 times their derivatives here (the paper rule's matrix square roots), so rounding is
// the larger part: steps of 1e-6 and 1e-7 gave up to 1.7e-6 and 2e-5 on the cart-pole. A wrong
// stage (tested below) gives errors of 1e-2 and more.
#include "solver/reduced/reduced_funnel.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/dynamics/linearization.h"
#include "solver/lqr/robust_cost.h"
#include "solver/lqr/tvlqr.h"
#include "solver/prepare_problem.h"
#include "tests/support/lifted_fixture.h"

namespace dirtrel {
namespace {

constexpr double kTolerance = 1e-6;

struct Case {
  std::string name;
  bool nonlinear = true;  // the linearisation varies with (x, u)
  Problem problem;
  std::shared_ptr<RobotModel> robot;
  std::vector<double> y;  // ReducedFunnel's column order
};

// A problem file's problem at N knots, with E_1 = scale * F F' of the given rank (F random),
// state bounds, and an obstacle on the first two states at knots 2..N-2, and a random y near
// the linear guess (states 0.3, inputs 0.5 standard deviation, h = T / (N - 1)).
Case MakeCase(const std::string& file, int N, int rank, unsigned seed) {
  PreparedProblem p =
      PrepareProblemFile(std::string(DIRTREL_SOURCE_DIR) + "/data/problems/" + file);
  Case c;
  c.name = file + ", rank E_1 = " + std::to_string(rank);
  c.nonlinear = p.problem.robot != "linear";
  c.problem = p.problem;
  c.robot = p.robot;
  c.problem.knots = N;
  const int nx = c.robot->NumStates(), nu = c.robot->NumInputs();
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd F(nx, rank);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < rank; ++j) F(i, j) = 0.1 * normal(rng);
  }
  c.problem.robust.E1 = F * F.transpose();
  c.problem.state_bounds.lower = Eigen::VectorXd::Constant(nx, -3.0);
  c.problem.state_bounds.upper = Eigen::VectorXd::Constant(nx, 3.0);
  CircleObstacle o;
  o.cx = 0.4;
  o.cy = -0.2;
  o.radius = 0.3;
  o.first_knot = 2;
  o.last_knot = N - 2;
  c.problem.obstacles = {o};
  const double T = 0.5 * (c.problem.time.min_duration + c.problem.time.max_duration);
  ReducedFunnel layout(c.problem, c.robot, N);
  c.y.assign(size_t(layout.num_variables()), 0.0);
  for (int i = 0; i < N; ++i) {
    const double s = double(i) / (N - 1);
    for (int k = 0; k < nx; ++k) {
      c.y[size_t(layout.state_column(i) + k)] =
          (1 - s) * c.problem.x0[k] + s * c.problem.goal[k] + 0.3 * normal(rng);
    }
  }
  for (int i = 0; i + 1 < N; ++i) {
    for (int k = 0; k < nu; ++k) c.y[size_t(layout.input_column(i) + k)] = 0.5 * normal(rng);
  }
  c.y[size_t(layout.time_step_column())] = T / (N - 1);
  return c;
}

// A random linear system (nx = 3, nu = 2, nw = 2) in the pendulum's problem settings.
Case RandomLinearCase(int rank, unsigned seed) {
  Case c = MakeCase("pendulum.yaml", 7, 0, seed);
  std::mt19937 rng(seed + 1);
  std::normal_distribution<double> normal;
  const int nx = 3, nu = 2, nw = 2;
  auto random = [&](int r, int k) {
    Eigen::MatrixXd m(r, k);
    for (int i = 0; i < r; ++i) {
      for (int j = 0; j < k; ++j) m(i, j) = normal(rng);
    }
    return m;
  };
  c.robot = testing::LinearPlugin(0.5 * random(nx, nx), random(nx, nu), random(nx, nw));
  c.name = "random linear, rank E_1 = " + std::to_string(rank);
  c.nonlinear = false;
  Problem& p = c.problem;
  p.robot = "linear";
  p.parameters.clear();
  p.x0 = Eigen::VectorXd::Zero(nx);
  p.goal = Eigen::VectorXd::Ones(nx);
  p.lqr.Q = Eigen::MatrixXd::Identity(nx, nx);
  p.lqr.QN = 10 * Eigen::MatrixXd::Identity(nx, nx);
  p.lqr.R = 0.1 * Eigen::MatrixXd::Identity(nu, nu);
  p.robust.D = Eigen::MatrixXd::Identity(nw, nw) * 0.04;
  p.robust.Ql = p.lqr.Q;
  p.robust.Rl = 2 * p.lqr.R;
  p.robust.QNl = p.lqr.QN;
  const Eigen::MatrixXd F = 0.1 * random(nx, rank);
  p.robust.E1 = F * F.transpose();
  p.input_bounds.lower = Eigen::VectorXd::Constant(nu, -1.0);
  p.input_bounds.upper = Eigen::VectorXd::Constant(nu, 1.0);
  p.state_bounds.lower = Eigen::VectorXd::Constant(nx, -3.0);
  p.state_bounds.upper = Eigen::VectorXd::Constant(nx, 3.0);
  const int N = p.knots;
  ReducedFunnel layout(p, c.robot, N);
  c.y.assign(size_t(layout.num_variables()), 0.0);
  for (double& v : c.y) v = 0.4 * normal(rng);
  c.y[size_t(layout.time_step_column())] = 0.1;
  return c;
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  unsigned seed = 11;
  for (int rank : {0, 1, 2}) cases.push_back(MakeCase("pendulum.yaml", 9, rank, seed++));
  for (int rank : {0, 2, 4}) cases.push_back(MakeCase("cartpole.yaml", 8, rank, seed++));
  for (int rank : {0, 5, 12}) cases.push_back(MakeCase("linear12.yaml", 5, rank, seed++));
  for (int rank : {0, 1, 3}) cases.push_back(RandomLinearCase(rank, seed++));
  return cases;
}

double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(1e-300, b.lpNorm<Eigen::Infinity>());
}

double Step(double v) { return 1e-5 * (std::abs(v) + 1.0); }

// d f / d y by central differences, f: y -> vector.
template <class F>
Eigen::MatrixXd CentralDifferences(const std::vector<double>& y, int rows, F f) {
  Eigen::MatrixXd J(rows, Eigen::Index(y.size()));
  for (size_t k = 0; k < y.size(); ++k) {
    std::vector<double> plus = y, minus = y;
    plus[k] += Step(y[k]);
    minus[k] -= Step(y[k]);
    J.col(Eigen::Index(k)) = (f(plus) - f(minus)) / (plus[k] - minus[k]);
  }
  return J;
}

Eigen::VectorXd Outputs(ReducedFunnel* f, const std::vector<double>& y) {
  EXPECT_TRUE(f->Evaluate(y.data(), false));
  return f->residuals();
}

// l_W by Algorithm 1 (solver/lqr), with TVLQR, from the trajectory alone.
double Algorithm1(const Case& c, const ReducedFunnel& layout, const std::vector<double>& y) {
  const int N = c.problem.knots, nx = c.robot->NumStates(), nu = c.robot->NumInputs();
  Eigen::MatrixXd x(N, nx), u(N - 1, nu);
  for (int i = 0; i < N; ++i) {
    for (int k = 0; k < nx; ++k) x(i, k) = y[size_t(layout.state_column(i) + k)];
  }
  for (int i = 0; i + 1 < N; ++i) {
    for (int k = 0; k < nu; ++k) u(i, k) = y[size_t(layout.input_column(i) + k)];
  }
  const double h = y[size_t(layout.time_step_column())];
  const auto lin = LinearizeTrajectory(c.problem.integrator, *c.robot, x, u, h);
  const TvlqrResult lqr = SolveTvlqr(lin, c.problem.lqr.Q, c.problem.lqr.R, c.problem.lqr.QN);
  const RobustSpec& r = c.problem.robust;
  return RobustCostAlgorithm1(lin, lqr.K, r.D, r.E1, r.Ql, r.Rl, r.QNl).cost;
}

// The cost rows' weights: W = r on the funnel cost rows, 0 elsewhere, so J' W = grad l_W.
Eigen::VectorXd CostRowsOnly(const ReducedFunnel& f, const Eigen::VectorXd& r) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(r.size());
  for (const auto& o : f.outputs()) {
    if (o.kind == LiftedTermKind::kCost)
      w.segment(o.first_row, o.rows) = r.segment(o.first_row, o.rows);
  }
  return w;
}

TEST(ReducedFunnel, RobustCostIsAlgorithm1) {
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    ReducedFunnel f(c.problem, c.robot, c.problem.knots);
    ASSERT_TRUE(f.Evaluate(c.y.data(), false));
    const double l_W = 0.5 * CostRowsOnly(f, f.residuals()).squaredNorm();
    EXPECT_NEAR(l_W, Algorithm1(c, f, c.y), 1e-12 * Algorithm1(c, f, c.y));
  }
}

// grad l_W by one adjoint sweep against central differences of Algorithm 1.
TEST(ReducedFunnel, AdjointGradientOfTheRobustCostMatchesAlgorithm1) {
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    ReducedFunnel f(c.problem, c.robot, c.problem.knots);
    ASSERT_TRUE(f.Evaluate(c.y.data(), true));
    const Eigen::VectorXd gradient = f.Adjoint(CostRowsOnly(f, f.residuals()));
    const Eigen::MatrixXd reference = CentralDifferences(c.y, 1, [&](const std::vector<double>& y) {
      return Eigen::VectorXd::Constant(1, Algorithm1(c, f, y));
    });
    EXPECT_LE(RelativeError(gradient, reference.transpose()), kTolerance);
  }
}

// J' w for random weights on every robust constraint row: the gradient of any penalty of the
// constraints (the PHR penalty's is J' w with w = -rho max(0, lambda / rho - g)).
TEST(ReducedFunnel, AdjointGradientOfTheRobustConstraints) {
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    ReducedFunnel f(c.problem, c.robot, c.problem.knots);
    ASSERT_TRUE(f.Evaluate(c.y.data(), true));
    std::mt19937 rng(7);
    std::normal_distribution<double> normal;
    Eigen::VectorXd w = Eigen::VectorXd::Zero(f.num_rows());
    int inequality_rows = 0;
    for (const auto& o : f.outputs()) {
      if (o.kind != LiftedTermKind::kInequality) continue;
      for (int k = 0; k < o.rows; ++k) w[o.first_row + k] = normal(rng);
      inequality_rows += o.rows;
    }
    ASSERT_GT(inequality_rows, 0);
    const Eigen::VectorXd gradient = f.Adjoint(w);
    ReducedFunnel g(c.problem, c.robot, c.problem.knots);
    const Eigen::MatrixXd reference = CentralDifferences(c.y, 1, [&](const std::vector<double>& y) {
      return Eigen::VectorXd::Constant(1, w.dot(Outputs(&g, y)));
    });
    EXPECT_LE(RelativeError(gradient, reference.transpose()), kTolerance);
  }
}

// The whole reduced Jacobian, by tangent and by adjoint sweeps, against central differences.
TEST(ReducedFunnel, JacobianMatchesCentralDifferencesBothWays) {
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    ReducedFunnel f(c.problem, c.robot, c.problem.knots);
    ASSERT_TRUE(f.Evaluate(c.y.data(), true));
    ReducedFunnel g(c.problem, c.robot, c.problem.knots);
    const Eigen::MatrixXd reference = CentralDifferences(
        c.y, f.num_rows(), [&](const std::vector<double>& y) { return Outputs(&g, y); });
    const Eigen::MatrixXd tangent =
        f.Tangent(Eigen::MatrixXd::Identity(f.num_variables(), f.num_variables()));
    const Eigen::MatrixXd adjoint =
        f.Adjoint(Eigen::MatrixXd::Identity(f.num_rows(), f.num_rows())).transpose();
    EXPECT_LE(RelativeError(tangent, reference), kTolerance);
    EXPECT_LE(RelativeError(adjoint, reference), kTolerance);
    EXPECT_LE(RelativeError(f.Jacobian(), tangent), 1e-12);  // the same sums in another order
    // Large enough to mean something: on a nonlinear model the last interval's robust cost
    // depends on the first input (through S), which the lifted blocks never couple directly.
    if (c.nonlinear) {
      const auto& outputs = f.outputs();
      const auto cost = std::find_if(outputs.rbegin(), outputs.rend(), [](const auto& o) {
        return o.kind == LiftedTermKind::kCost && o.label != "terminal robust cost";
      });
      ASSERT_TRUE(cost != outputs.rend());
      EXPECT_GT(reference.block(cost->first_row, f.input_column(0), cost->rows, 1).norm(), 1e-6);
    }
  }
}

// The Gauss-Newton matrix of weighted rows, summed output by output without forming J, against
// J' diag(w) J of the formed Jacobian; weights 0 on every other output (an inactive
// inequality) and on one row of a kept output.
TEST(ReducedFunnel, WeightedGramIsJtWJ) {
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    ReducedFunnel f(c.problem, c.robot, c.problem.knots);
    ASSERT_TRUE(f.Evaluate(c.y.data(), true));
    Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(f.num_rows(), 0.5, 2.0);
    const auto& outputs = f.outputs();
    for (size_t o = 0; o < outputs.size(); o += 2) {
      w.segment(outputs[o].first_row, outputs[o].rows).setZero();
    }
    if (outputs.size() > 1) w[outputs[1].first_row] = 0.0;
    const Eigen::MatrixXd J = f.Jacobian();
    const Eigen::MatrixXd reference = J.transpose() * w.asDiagonal() * J;
    ASSERT_GT(reference.norm(), 0.0);
    // The same products summed in another order: 1e-12 relative.
    EXPECT_LE(RelativeError(f.WeightedGram(w), reference), 1e-12);
  }
  ReducedFunnel f(Cases().front().problem, Cases().front().robot, Cases().front().problem.knots);
  ASSERT_TRUE(f.Evaluate(Cases().front().y.data(), true));
  EXPECT_THROW(f.WeightedGram(Eigen::VectorXd::Ones(f.num_rows() + 1)), std::logic_error);
  EXPECT_THROW(f.WeightedGram(-Eigen::VectorXd::Ones(f.num_rows())), std::logic_error);
}

// A stage with a wrong Jacobian (values unchanged, so central differences see the truth).
class ScaledArgument final : public ceres::CostFunction {
 public:
  ScaledArgument(std::unique_ptr<ceres::CostFunction> f, int argument, double scale)
      : f_(std::move(f)), argument_(argument), scale_(scale) {
    *mutable_parameter_block_sizes() = f_->parameter_block_sizes();
    set_num_residuals(f_->num_residuals());
  }
  bool Evaluate(double const* const* p, double* r, double** J) const override {
    if (!f_->Evaluate(p, r, J)) return false;
    if (J != nullptr && J[argument_] != nullptr) {
      const int n = num_residuals() * parameter_block_sizes()[size_t(argument_)];
      for (int k = 0; k < n; ++k) J[argument_][k] *= scale_;
    }
    return true;
  }

 private:
  std::unique_ptr<ceres::CostFunction> f_;
  const int argument_;
  const double scale_;
};

// Each broken stage must be caught by the same check the tests above pass.
TEST(ReducedFunnel, ABrokenAdjointStageIsCaught) {
  const Case c = MakeCase("cartpole.yaml", 8, 2, 5);
  struct Break {
    LiftedTermKind kind;
    int argument;  // 3: P_{i+1}, 4: S_i (funnel defect) or P_i's neighbour (Riccati)
    double scale;
  };
  for (const Break& b :
       {Break{LiftedTermKind::kFunnelDefect, 4, -1.0}, Break{LiftedTermKind::kFunnelDefect, 3, 1.1},
        Break{LiftedTermKind::kRiccatiDefect, 3, 0.9}}) {
    ReducedFunnel f(c.problem, c.robot, c.problem.knots, [&](std::vector<LiftedTerm>* terms) {
      for (LiftedTerm& t : *terms) {
        if (t.kind == b.kind && t.interval == 3) {
          t.function = std::make_unique<ScaledArgument>(std::move(t.function), b.argument, b.scale);
        }
      }
    });
    ASSERT_TRUE(f.Evaluate(c.y.data(), true));
    const Eigen::VectorXd gradient = f.Adjoint(CostRowsOnly(f, f.residuals()));
    const Eigen::MatrixXd reference = CentralDifferences(c.y, 1, [&](const std::vector<double>& y) {
      return Eigen::VectorXd::Constant(1, Algorithm1(c, f, y));
    });
    EXPECT_GT(RelativeError(gradient, reference.transpose()), 100 * kTolerance)
        << "argument " << b.argument << " scaled by " << b.scale;
  }
}

}  // namespace
}  // namespace dirtrel
