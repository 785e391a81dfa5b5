#include "solver/constraints/penalized_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <ceres/crs_matrix.h>

#include "solver/constraints/cost_term_residual.h"
#include "solver/constraints/equality_penalty_residual.h"
#include "solver/constraints/inequality_residual.h"

namespace dirtrel {

PenalizedProblem::PenalizedProblem(ceres::Problem::Options options)
    : state_(std::make_shared<PenaltyState>()),
      failures_(std::make_shared<EvaluationFailures>()),
      problem_(std::make_unique<ceres::Problem>(options)) {}

namespace {

// Evaluates a cost function's residuals at the parameter blocks, in doubles.
std::function<bool(double*)> RawEvaluator(std::shared_ptr<const ceres::CostFunction> f,
                                          std::vector<double*> blocks) {
  return [f = std::move(f), blocks = std::move(blocks)](double* values) {
    return f->Evaluate(blocks.data(), values, nullptr);
  };
}

}  // namespace

ceres::ResidualBlockId PenalizedProblem::AddCost(std::unique_ptr<ceres::CostFunction> cost,
                               std::vector<double*> blocks, std::string label,
                               std::string group,
                               std::shared_ptr<const WeightedHessian> hessian) {
  std::shared_ptr<const ceres::CostFunction> raw(std::move(cost));
  auto counted = std::make_shared<FailureCountingCostFunction>(raw, label, failures_);
  costs_.push_back({std::move(label), std::move(group), raw->num_residuals(),
                    RawEvaluator(raw, blocks), RawBlock{counted, blocks, std::move(hessian)}});
  costs_.back().id = problem_->AddResidualBlock(
      std::make_unique<CostTermResidual>(counted, state_).release(), nullptr, blocks);
  return costs_.back().id;
}

ceres::ResidualBlockId PenalizedProblem::AddEquality(
    std::unique_ptr<ceres::CostFunction> constraint, std::vector<double*> blocks, std::string label,
    std::shared_ptr<const WeightedHessian> hessian) {
  std::shared_ptr<const ceres::CostFunction> raw(std::move(constraint));
  auto counted = std::make_shared<FailureCountingCostFunction>(raw, label, failures_);
  auto block = NewBlock(raw, counted, blocks, std::move(label), ConstraintKind::kEquality);
  block->raw.hessian = std::move(hessian);
  constraint_ids_.push_back(problem_->AddResidualBlock(
      std::make_unique<EqualityPenaltyResidual>(counted, block).release(), nullptr, blocks));
  return constraint_ids_.back();
}

ceres::ResidualBlockId PenalizedProblem::AddInequality(std::unique_ptr<ceres::CostFunction> constraint,
                                     std::vector<double*> blocks, std::string label,
                                     std::vector<double> delta) {
  std::shared_ptr<const ceres::CostFunction> raw(std::move(constraint));
  auto counted = std::make_shared<FailureCountingCostFunction>(raw, label, failures_);
  auto block = NewBlock(raw, counted, blocks, std::move(label), ConstraintKind::kInequality);
  block->delta = delta.empty() ? std::vector<double>(block->size, 1.0) : std::move(delta);
  constraint_ids_.push_back(problem_->AddResidualBlock(
      std::make_unique<InequalityResidual>(counted, block, state_).release(), nullptr, blocks));
  return constraint_ids_.back();
}

std::shared_ptr<ConstraintBlock> PenalizedProblem::NewBlock(
    std::shared_ptr<const ceres::CostFunction> raw,
    std::shared_ptr<const ceres::CostFunction> counted, const std::vector<double*>& blocks,
    std::string label, ConstraintKind kind) {
  auto block = std::make_shared<ConstraintBlock>();
  block->label = std::move(label);
  block->kind = kind;
  block->size = raw->num_residuals();
  block->lambda.assign(block->size, 0.0);
  block->evaluate = RawEvaluator(std::move(raw), blocks);
  block->raw = RawBlock{std::move(counted), blocks, nullptr};
  constraints_.push_back(block);
  penalized_.push_back(block);
  return block;
}

double PenalizedProblem::Objective(const std::string& group) const {
  double total = 0.0;
  std::vector<double> r;
  for (const auto& term : costs_) {
    if (!group.empty() && term.group != group) continue;
    r.resize(term.size);
    if (!term.evaluate(r.data())) return std::numeric_limits<double>::quiet_NaN();
    for (double v : r) total += 0.5 * v * v;
  }
  return total;
}

ViolationReport PenalizedProblem::Violation() const {
  ViolationReport report;
  double worst = -1.0;
  std::vector<double> v;
  for (const auto& block : constraints_) {
    v.resize(block->size);
    if (!block->evaluate(v.data())) {
      report.evaluation_failed = true;
      report.worst = block->label + " (evaluation failed)";
      report.equality = std::numeric_limits<double>::infinity();
      return report;
    }
    for (size_t row = 0; row < v.size(); ++row) {
      const double value = v[row];
      double violation;
      if (block->kind == ConstraintKind::kEquality) {
        violation = std::abs(value);
        report.equality = std::max(report.equality, violation);
      } else {
        violation = std::max(0.0, -value);
        report.inequality = std::max(report.inequality, violation);
        const double multiplier = block->lambda[row] / block->rho;
        if (value > 0.0 && multiplier > 0.0) {
          report.complementarity = std::max(report.complementarity, std::min(value, multiplier));
        }
        report.min_slack = std::min(report.min_slack, value);
      }
      if (!std::isfinite(value)) violation = std::numeric_limits<double>::infinity();
      if (violation > worst) {
        worst = violation;
        report.worst = block->label;
      }
    }
  }
  return report;
}

std::vector<UnmetConstraint> PenalizedProblem::UnmetConstraints(double tolerance) const {
  std::vector<UnmetConstraint> unmet;
  std::vector<double> v;
  for (const auto& block : constraints_) {
    v.resize(block->size);
    double worst = 0.0;
    if (!block->evaluate(v.data())) {
      worst = std::numeric_limits<double>::infinity();
    } else {
      for (double value : v) {
        const double violation = !std::isfinite(value) ? std::numeric_limits<double>::infinity()
                                 : block->kind == ConstraintKind::kEquality ? std::abs(value)
                                                                             : -value;
        worst = std::max(worst, violation);
      }
    }
    if (worst > tolerance) unmet.push_back({block->label, worst});
  }
  std::stable_sort(unmet.begin(), unmet.end(), [](const UnmetConstraint& a,
                                                  const UnmetConstraint& b) {
    return a.violation > b.violation;
  });
  return unmet;
}

void PenalizedProblem::UpdateMultipliers() {
  std::vector<double> v;
  const bool barrier = state_->inequality_mode == InequalityMode::kBarrier;
  for (auto& block : penalized_) {
    if (barrier && block->kind == ConstraintKind::kInequality) continue;  // barriers have none
    v.resize(block->size);
    if (!block->evaluate(v.data())) continue;
    for (int i = 0; i < block->size; ++i) {
      if (block->kind == ConstraintKind::kEquality) {
        block->lambda[i] += block->rho * v[i];
      } else {
        block->lambda[i] = std::max(0.0, block->lambda[i] - block->rho * v[i]);
      }
    }
  }
}

void PenalizedProblem::SetPenalty(double rho) {
  for (auto& block : penalized_) block->rho = rho;
}

std::vector<ceres::ResidualBlockId> PenalizedProblem::InequalityResidualBlocks() const {
  std::vector<ceres::ResidualBlockId> ids;
  for (size_t k = 0; k < constraints_.size(); ++k) {
    if (constraints_[k]->kind == ConstraintKind::kInequality) ids.push_back(constraint_ids_[k]);
  }
  return ids;
}

std::vector<ceres::ResidualBlockId> PenalizedProblem::SetProjected(
    const std::vector<int>& blocks) {
  std::vector<ceres::ResidualBlockId> ids;
  for (int k : blocks) {
    ConstraintBlock& b = *constraints_.at(size_t(k));
    b.projected = true;
    b.rho = 1.0;
    std::fill(b.lambda.begin(), b.lambda.end(), 0.0);
    ids.push_back(constraint_ids_.at(size_t(k)));
  }
  penalized_.erase(std::remove_if(penalized_.begin(), penalized_.end(),
                                  [](const auto& b) { return b->projected; }),
                   penalized_.end());
  return ids;
}

void PenalizedProblem::GrowPenalty(double factor, double threshold, double max_rho) {
  const bool barrier = state_->inequality_mode == InequalityMode::kBarrier;
  std::vector<double> v;
  for (auto& block : penalized_) {
    if (threshold < 0.0) {
      block->rho = std::min(max_rho, block->rho * factor);
      continue;
    }
    if (barrier && block->kind == ConstraintKind::kInequality) continue;
    v.resize(block->size);
    double violation = std::numeric_limits<double>::infinity();
    if (block->evaluate(v.data())) {
      violation = 0.0;
      for (double value : v) {
        violation = std::max(violation, block->kind == ConstraintKind::kEquality
                                            ? std::abs(value)
                                            : std::max(0.0, -value));
      }
    }
    if (violation > threshold) block->rho = std::min(max_rho, block->rho * factor);
  }
}

double PenalizedProblem::MaxPenalty() const {
  double m = 0.0;
  for (const auto& block : penalized_) m = std::max(m, block->rho);
  return m;
}

void PenalizedProblem::ResetMultipliers() {
  for (auto& block : penalized_) std::fill(block->lambda.begin(), block->lambda.end(), 0.0);
}

bool PenalizedProblem::EstimateEqualityMultipliers() {
  // grad f: the gradient of the cost terms alone (cost_scale 1).
  const double saved_scale = state_->cost_scale;
  const std::vector<double> saved_lambda = [&] {
    std::vector<double> all;
    for (const auto& b : constraints_) all.insert(all.end(), b->lambda.begin(), b->lambda.end());
    return all;
  }();
  state_->cost_scale = 1.0;
  for (auto& b : constraints_) std::fill(b->lambda.begin(), b->lambda.end(), 0.0);
  ceres::Problem::EvaluateOptions cost_options;
  for (const auto& c : costs_) cost_options.residual_blocks.push_back(c.id);
  std::vector<double> gradient;
  bool ok = costs_.empty() ||
            problem_->Evaluate(cost_options, nullptr, nullptr, &gradient, nullptr);
  // J_e: the equality rows, each sqrt(rho) dc/dz (EqualityPenaltyResidual at lambda = 0).
  ceres::Problem::EvaluateOptions eq_options;
  std::vector<std::shared_ptr<ConstraintBlock>> equalities;
  for (size_t k = 0; k < constraints_.size(); ++k) {
    if (constraints_[k]->kind != ConstraintKind::kEquality) continue;
    eq_options.residual_blocks.push_back(constraint_ids_[k]);
    equalities.push_back(constraints_[k]);
  }
  ceres::CRSMatrix jac;
  ok = ok && !equalities.empty() &&
       problem_->Evaluate(eq_options, nullptr, nullptr, nullptr, &jac);
  state_->cost_scale = saved_scale;
  auto restore = [&] {
    size_t k = 0;
    for (auto& b : constraints_) {
      for (double& l : b->lambda) l = saved_lambda[k++];
    }
  };
  if (!ok) {
    restore();
    return false;
  }
  if (gradient.empty()) gradient.assign(jac.num_cols, 0.0);
  std::vector<Eigen::Triplet<double>> triplets;
  for (int r = 0; r < jac.num_rows; ++r) {
    for (int k = jac.rows[r]; k < jac.rows[r + 1]; ++k) {
      triplets.emplace_back(r, jac.cols[k], jac.values[k]);
    }
  }
  Eigen::SparseMatrix<double> J(jac.num_rows, jac.num_cols);
  J.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::Map<const Eigen::VectorXd> g(gradient.data(), Eigen::Index(gradient.size()));
  Eigen::SparseMatrix<double> JJt = J * J.transpose();
  // A tiny ridge keeps redundant rows (e.g. a boundary state also fixed by a bound) solvable.
  const double ridge = 1e-12 * std::max(1.0, JJt.diagonal().cwiseAbs().maxCoeff());
  for (int r = 0; r < JJt.rows(); ++r) JJt.coeffRef(r, r) += ridge;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(JJt);
  if (ldlt.info() != Eigen::Success) {
    restore();
    return false;
  }
  const Eigen::VectorXd mu = ldlt.solve(-(J * g));
  if (ldlt.info() != Eigen::Success || !mu.allFinite()) {
    restore();
    return false;
  }
  // grad f + J_c' lambda = 0 with J_c = J / sqrt(rho) per block: lambda = sqrt(rho) mu.
  int row = 0;
  // Projected blocks take part in the fit (their rows explain part of grad f) but keep
  // lambda = 0: the projection, not a multiplier, holds them at c = 0.
  for (auto& b : equalities) {
    const double s = b->projected ? 0.0 : std::sqrt(b->rho);
    for (double& l : b->lambda) l = s * mu[row++];
  }
  return true;
}

bool PenalizedProblem::HasInequalities() const {
  for (const auto& block : constraints_) {
    if (block->kind == ConstraintKind::kInequality) return true;
  }
  return false;
}

}  // namespace dirtrel
