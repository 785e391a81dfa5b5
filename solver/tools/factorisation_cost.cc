#include "solver/tools/factorisation_cost.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>

#include "solver/linalg/crs_view.h"

namespace dirtrel {
namespace {

using Clock = std::chrono::steady_clock;
using Sparse = Eigen::SparseMatrix<double>;

struct Timed {
  double flops = 0, nonzeros = 0, seconds = std::numeric_limits<double>::infinity();
};

// `lower`: the lower triangle of an SPD matrix.
Timed FactorTimed(const Sparse& lower, int repeats) {
  Eigen::CholmodDecomposition<Sparse, Eigen::Lower> cholesky;
  cholesky.cholmod().nmethods = 1;
  cholesky.cholmod().method[0].ordering = CHOLMOD_AMD;
  cholesky.analyzePattern(lower);
  Timed t;
  t.flops = cholesky.cholmod().fl;
  t.nonzeros = cholesky.cholmod().lnz;
  for (int k = 0; k < std::max(1, repeats); ++k) {
    const auto start = Clock::now();
    cholesky.factorize(lower);
    t.seconds = std::min(t.seconds, std::chrono::duration<double>(Clock::now() - start).count());
    if (cholesky.info() != Eigen::Success) {
      throw std::runtime_error("factorisation cost: CHOLMOD could not factor J'J + I");
    }
  }
  return t;
}

}  // namespace

FactorisationCost MeasureFactorisation(ceres::Problem& problem, int repeats) {
  ceres::CRSMatrix crs;
  if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &crs)) {
    throw std::runtime_error("factorisation cost: the problem's Jacobian could not be evaluated");
  }
  FactorisationCost c;
  c.unknowns = crs.num_cols;
  c.rows = crs.num_rows;
  c.jacobian_nonzeros = static_cast<long long>(crs.values.size());
  for (int r = 0; r < crs.num_rows; ++r) {
    const double n = crs.rows[r + 1] - crs.rows[r];
    c.normal_flops += n * (n + 1);
  }
  const CrsMap J = CrsView(crs);
  Sparse identity(crs.num_cols, crs.num_cols);
  identity.setIdentity();
  const Sparse normal = Sparse(J.transpose() * J) + identity;
  const Timed t = FactorTimed(normal.triangularView<Eigen::Lower>(), repeats);
  c.factor_flops = t.flops;
  c.factor_nonzeros = t.nonzeros;
  c.factor_seconds = t.seconds;
  return c;
}

double DenseFactorisationRate(int n, int repeats) {
  // A + A' + n I with A in [0, 1): symmetric and diagonally dominant, so SPD.
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n).cwiseAbs();
  Eigen::MatrixXd dense = a + a.transpose();
  dense.diagonal().array() += 2.0 * n;
  const Sparse lower = Sparse(dense.sparseView()).triangularView<Eigen::Lower>();
  const Timed t = FactorTimed(lower, repeats);
  return t.flops / t.seconds;
}

}  // namespace dirtrel
