#include "solver/tools/sweep_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "plugins/loader.h"
#include "solver/error.h"
#include "solver/prepare_problem.h"
#include "solver/reduced/reduced_funnel.h"

namespace dirtrel {
namespace {

struct SweepTimes {
  double blocks = 0, gradient = 0, tangent = 0;  // ms
};

template <class F>
double MedianMs(int repeats, F f) {
  std::vector<double> t;
  for (int k = 0; k < repeats; ++k) {
    const auto start = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

SweepTimes Measure(int nx, int N, int repeats) {
  PreparedProblem p = PrepareProblemFile("data/problems/linear12.yaml");
  const int nu = std::max(1, nx / 3), nw = 3;
  std::mt19937 rng(unsigned(nx * 1000 + N));
  std::normal_distribution<double> normal;
  auto set = [&](const std::string& name, double v) {
    std::string error;
    if (!p.robot->SetParameter(name, v, &error)) throw InputError(error);
  };
  set("nx", nx);
  set("nu", nu);
  set("nw", nw);
  set("nq", 0);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < nx; ++j)
      set("A[" + std::to_string(i) + "," + std::to_string(j) + "]", 0.3 * normal(rng));
    for (int j = 0; j < nu; ++j)
      set("B[" + std::to_string(i) + "," + std::to_string(j) + "]", normal(rng));
    for (int j = 0; j < nw; ++j)
      set("G[" + std::to_string(i) + "," + std::to_string(j) + "]", normal(rng));
  }
  Problem& q = p.problem;
  q.knots = N;
  q.x0 = Eigen::VectorXd::Zero(nx);
  q.goal = Eigen::VectorXd::Ones(nx);
  q.lqr.Q = q.lqr.QN = q.robust.Ql = q.robust.QNl = Eigen::MatrixXd::Identity(nx, nx);
  q.lqr.R = q.robust.Rl = 0.1 * Eigen::MatrixXd::Identity(nu, nu);
  q.robust.D = 0.04 * Eigen::MatrixXd::Identity(nw, nw);
  q.robust.E1 = Eigen::MatrixXd::Zero(nx, nx);
  q.input_bounds.lower = Eigen::VectorXd::Constant(nu, -4.0);
  q.input_bounds.upper = Eigen::VectorXd::Constant(nu, 4.0);
  q.state_bounds = Bounds();
  q.obstacles.clear();
  ReducedFunnel f(q, p.robot, N);
  std::vector<double> y(size_t(f.num_variables()));
  for (double& v : y) v = 0.1 * normal(rng);
  y[size_t(f.time_step_column())] = 3.0 / (N - 1);
  SweepTimes t;
  t.blocks = MedianMs(repeats, [&] {
    if (!f.Evaluate(y.data(), true)) throw InputError("sweep benchmark: evaluation failed");
  });
  const Eigen::VectorXd w = Eigen::VectorXd::Random(f.num_rows());
  const Eigen::VectorXd v = Eigen::VectorXd::Random(f.num_variables());
  double sink = 0;
  t.gradient = MedianMs(repeats, [&] { sink += f.Adjoint(w).sum(); });
  t.tangent = MedianMs(repeats, [&] { sink += f.Tangent(v).sum(); });
  if (!std::isfinite(sink)) throw InputError("sweep benchmark: non-finite sweep");
  return t;
}

// Least-squares slope of log(t) against log(x).
double Slope(const std::vector<int>& x, const std::vector<double>& t) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(x.size());
  for (size_t k = 0; k < x.size(); ++k) {
    const double a = std::log(double(x[k])), b = std::log(t[k]);
    sx += a;
    sy += b;
    sxx += a * a;
    sxy += a * b;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void Table(const char* title, const char* axis, const std::vector<int>& values, bool vary_n,
           int fixed, int repeats) {
  std::printf(
      "%s\n\n| %s | blocks ms | gradient sweep ms | tangent sweep ms |\n|---|---|---|---|\n", title,
      axis);
  std::vector<double> b, g, t;
  for (int v : values) {
    const SweepTimes s = vary_n ? Measure(fixed, v, repeats) : Measure(v, fixed, repeats);
    b.push_back(s.blocks);
    g.push_back(s.gradient);
    t.push_back(s.tangent);
    std::printf("| %d | %.3f | %.3f | %.3f |\n", v, s.blocks, s.gradient, s.tangent);
    std::fflush(stdout);
  }
  std::printf("| log-log slope | %.2f | %.2f | %.2f |\n\n", Slope(values, b), Slope(values, g),
              Slope(values, t));
}

}  // namespace

int SweepMode(const std::vector<int>& knots, const std::vector<int>& states, int repeats) {
  Table("Reduced sweeps against N (nx = 4, nu = 1, nw = 3), median of repeated calls", "N", knots,
        true, 4, repeats);
  Table("Reduced sweeps against nx (N = 101, nu = max(1, nx / 3), nw = 3)", "nx", states, false,
        101, repeats);
  return 0;
}

}  // namespace dirtrel
