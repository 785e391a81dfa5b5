#include "solver/optimizer/structured_quasi_newton.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/SparseCore>
#include <ceres/crs_matrix.h>

#include "solver/optimizer/damped_bfgs.h"

namespace dirtrel {
namespace {

// The sparse part at the current parameter values: 1/2 |r_s|^2, and with `jacobian` also
// J_s'r_s and J_s'J_s (dense, n x n).
struct SparsePart {
  double cost = 0.0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd gauss_newton;
};

bool EvaluateSparse(ceres::Problem* problem, const StructuredQuasiNewtonOptions& options, int n,
                    bool jacobian, SparsePart* out) {
  out->cost = 0.0;
  if (jacobian) {
    // In place: the n x n storage of an earlier evaluation is reused.
    out->gradient.setZero(n);
    out->gauss_newton.setZero(n, n);
  }
  // Ceres reads an empty residual block list as "all of them".
  if (options.sparse_residuals.empty()) return true;
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = options.parameter_blocks;
  eo.residual_blocks = options.sparse_residuals;
  std::vector<double> gradient;
  ceres::CRSMatrix crs;
  if (!problem->Evaluate(eo, &out->cost, nullptr, jacobian ? &gradient : nullptr,
                         jacobian ? &crs : nullptr)) {
    return false;
  }
  if (!std::isfinite(out->cost)) return false;
  if (!jacobian) return true;
  // Ceres gives constant blocks zero columns; any other shape is not this solver's column order.
  if (crs.num_cols != n || gradient.size() != size_t(n)) return false;
  out->gradient = Eigen::Map<const Eigen::VectorXd>(gradient.data(), n);
  const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor, int>> J(
      crs.num_rows, crs.num_cols, int(crs.values.size()), crs.rows.data(), crs.cols.data(),
      crs.values.data());
  const Eigen::SparseMatrix<double> JtJ = J.transpose() * J;
  out->gauss_newton = JtJ;
  return out->gradient.allFinite() && out->gauss_newton.allFinite();
}

class Parameters {
 public:
  Parameters(ceres::Problem* problem, std::vector<double*> blocks) : blocks_(std::move(blocks)) {
    for (double* b : blocks_) {
      const int size = problem->ParameterBlockSize(b);
      if (!problem->IsParameterBlockConstant(b)) {
        for (int j = 0; j < size; ++j) free_.push_back(n_ + j);
      }
      sizes_.push_back(size);
      n_ += size;
    }
  }
  int size() const { return n_; }
  // The columns of the blocks that are not held constant.
  const std::vector<int>& free() const { return free_; }
  Eigen::VectorXd Get() const {
    Eigen::VectorXd y(n_);
    int k = 0;
    for (size_t b = 0; b < blocks_.size(); ++b) {
      std::copy_n(blocks_[b], sizes_[b], y.data() + k);
      k += sizes_[b];
    }
    return y;
  }
  void Set(const Eigen::VectorXd& y) const {
    int k = 0;
    for (size_t b = 0; b < blocks_.size(); ++b) {
      std::copy_n(y.data() + k, sizes_[b], blocks_[b]);
      k += sizes_[b];
    }
  }

 private:
  std::vector<double*> blocks_;
  std::vector<int> sizes_;
  std::vector<int> free_;
  int n_ = 0;
};

}  // namespace

StructuredQuasiNewtonSummary SolveStructuredQuasiNewton(
    ceres::Problem* problem, DenseResidualPart* dense,
    const StructuredQuasiNewtonOptions& options) {
  StructuredQuasiNewtonSummary summary;
  const Parameters parameters(problem, options.parameter_blocks);
  const int n = parameters.size();
  const std::vector<int>& free = parameters.free();
  Eigen::VectorXd y = parameters.Get();

  SparsePart sparse;
  double dense_cost = 0.0;
  Eigen::VectorXd dense_gradient;
  Eigen::MatrixXd B;
  if (!EvaluateSparse(problem, options, n, true, &sparse) ||
      !dense->Evaluate(&dense_cost, &dense_gradient) || !dense->GaussNewton(&B) ||
      dense_gradient.size() != n || B.rows() != n || B.cols() != n) {
    summary.failed = true;
    summary.message = "cannot evaluate the objective at the starting point";
    return summary;
  }
  double F = sparse.cost + dense_cost;
  summary.initial_cost = summary.final_cost = F;
  double mu = options.initial_mu, nu = 2.0;
  // The iteration's n x n matrices, allocated once.
  Eigen::MatrixXd H, M;
  Eigen::LLT<Eigen::MatrixXd> llt;
  SparsePart trial;

  while (summary.iterations() < options.max_iterations) {
    if (options.stop_requested && options.stop_requested()) {
      summary.message = "stop requested";
      break;
    }
    const Eigen::VectorXd g = (sparse.gradient + dense_gradient)(free);
    if (g.lpNorm<Eigen::Infinity>() <= options.gradient_tolerance) {
      summary.converged = true;
      summary.message = "gradient tolerance";
      break;
    }
    H = (sparse.gauss_newton + B)(free, free);
    M = H;
    M.diagonal() += mu * H.diagonal().cwiseMax(1e-6).cwiseMin(1e32);
    llt.compute(M);
    if (llt.info() != Eigen::Success) {
      ++summary.unsuccessful_steps;
      mu *= nu;
      nu *= 2.0;
      continue;
    }
    Eigen::VectorXd p = Eigen::VectorXd::Zero(n);
    p(free) = -llt.solve(g);
    if (p.norm() <= options.parameter_tolerance * (y.norm() + options.parameter_tolerance)) {
      summary.converged = true;
      summary.message = "parameter tolerance";
      break;
    }
    const Eigen::VectorXd p_free = p(free);
    const double predicted = -(g.dot(p_free) + 0.5 * p_free.dot(H * p_free));
    parameters.Set(y + p);
    double trial_dense = 0.0;
    const bool evaluated = EvaluateSparse(problem, options, n, false, &trial) &&
                           dense->Evaluate(&trial_dense, nullptr);
    const double trial_F = trial.cost + trial_dense;
    const double ratio =
        evaluated && std::isfinite(trial_F) && predicted > 0.0 ? (F - trial_F) / predicted : -1.0;
    Eigen::VectorXd trial_gradient;
    if (ratio > 1e-3 && EvaluateSparse(problem, options, n, true, &trial) &&
        dense->Evaluate(&trial_dense, &trial_gradient)) {
      ++summary.successful_steps;
      const BfgsUpdate update = DampedBfgsUpdate(p, trial_gradient - dense_gradient, &B);
      if (update == BfgsUpdate::kDamped) ++summary.damped_updates;
      if (update == BfgsUpdate::kSkipped) ++summary.skipped_updates;
      const double change = F - trial_F;
      y += p;
      F = trial_F;
      std::swap(sparse, trial);
      dense_gradient = std::move(trial_gradient);
      summary.final_cost = F;
      mu *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * ratio - 1.0, 3));
      nu = 2.0;
      if (std::abs(change) <= options.function_tolerance * F) {
        summary.converged = true;
        summary.message = "function tolerance";
        break;
      }
    } else {
      ++summary.unsuccessful_steps;
      parameters.Set(y);
      mu *= nu;
      nu *= 2.0;
      if (mu > 1e32) {
        summary.message = "trust region collapsed";
        break;
      }
    }
  }
  parameters.Set(y);
  if (summary.message.empty()) summary.message = "iteration budget";
  return summary;
}

}  // namespace dirtrel
