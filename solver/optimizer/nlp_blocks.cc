#include "solver/optimizer/nlp_blocks.h"

#include <cmath>
#include <limits>
#include <map>

#include <ceres/cost_function.h>
#include <ceres/problem.h>

#include "solver/residuals/weighted_hessian.h"

namespace dirtrel {

NlpBlocks::NlpBlocks(PenalizedProblem* problem) {
  ceres::Problem& p = problem->problem();
  // The free parameter blocks in the order the blocks first use them (costs, then
  // constraints), then any other free one in Ceres' order: a column order that does not depend
  // on where the blocks lie in memory (Ceres lists them by address), so that the factorisation,
  // its rounding and the iterates are the same in every run.
  std::map<const double*, int> offset;  // free parameter block -> first column
  auto place = [&](double* block) {
    if (offset.count(block) || p.IsParameterBlockConstant(block)) return;
    const int size = p.ParameterBlockSize(block);
    offset[block] = num_variables_;
    parameters_.push_back(block);
    sizes_.push_back(size);
    offsets_.push_back(num_variables_);
    num_variables_ += size;
  };
  for (int k = 0; k < problem->NumCostTerms(); ++k) {
    for (double* block : problem->cost_raw(k).parameters) place(block);
  }
  for (int k = 0; k < problem->NumConstraintBlocks(); ++k) {
    for (double* block : problem->constraint_block(k).raw.parameters) place(block);
  }
  std::vector<double*> all;
  p.GetParameterBlocks(&all);
  for (double* block : all) place(block);
  auto add = [&](Kind kind, std::string label, const RawBlock& raw, int constraint, int* rows) {
    Block b;
    b.kind = kind;
    b.label = std::move(label);
    b.raw = raw;
    b.constraint = constraint;
    b.rows = raw.function->num_residuals();
    b.first_row = *rows;
    *rows += b.rows;
    const std::vector<int32_t>& sizes = raw.function->parameter_block_sizes();
    for (size_t k = 0; k < raw.parameters.size(); ++k) {
      const auto it = offset.find(raw.parameters[k]);
      for (int j = 0; j < sizes[k] && it != offset.end(); ++j) {
        b.parameter.push_back(int(k));
        b.entry.push_back(j);
        b.columns.push_back(it->second + j);
        b.local.push_back(b.local_size + j);
      }
      b.local_size += sizes[k];
    }
    b.value.resize(b.rows);
    b.jacobian.resize(b.rows, Eigen::Index(b.columns.size()));
    blocks_.push_back(std::move(b));
  };
  for (int k = 0; k < problem->NumCostTerms(); ++k) {
    add(Kind::kCost, problem->cost_label(k), problem->cost_raw(k), -1, &num_costs_);
  }
  for (int k = 0; k < problem->NumConstraintBlocks(); ++k) {
    const ConstraintBlock& c = problem->constraint_block(k);
    if (c.kind == ConstraintKind::kEquality) {
      add(Kind::kEquality, c.label, c.raw, k, &num_equalities_);
    } else {
      add(Kind::kInequality, c.label, c.raw, k, &num_inequalities_);
    }
  }
}

Eigen::VectorXd NlpBlocks::Gather() const {
  Eigen::VectorXd z(num_variables_);
  for (size_t k = 0; k < parameters_.size(); ++k) {
    z.segment(offsets_[k], sizes_[k]) =
        Eigen::Map<const Eigen::VectorXd>(parameters_[k], sizes_[k]);
  }
  return z;
}

void NlpBlocks::Scatter(const Eigen::VectorXd& z) {
  for (size_t k = 0; k < parameters_.size(); ++k) {
    Eigen::Map<Eigen::VectorXd>(parameters_[k], sizes_[k]) = z.segment(offsets_[k], sizes_[k]);
  }
}

bool NlpBlocks::EvaluateBlock(const Block& block, double* value, Eigen::MatrixXd* jacobian) const {
  const std::vector<int32_t>& sizes = block.raw.function->parameter_block_sizes();
  // Row-major Jacobians of every parameter block, constant ones included (then unused).
  if (jacobian) {
    scratch_.resize(size_t(block.rows) * size_t(block.local_size));
    pointers_.resize(sizes.size());
    size_t at = 0;
    for (size_t k = 0; k < sizes.size(); ++k) {
      pointers_[k] = scratch_.data() + at * size_t(block.rows);
      at += size_t(sizes[k]);
    }
  }
  if (!block.raw.function->Evaluate(block.raw.parameters.data(), value,
                                    jacobian ? pointers_.data() : nullptr)) {
    return false;
  }
  for (int i = 0; i < block.rows; ++i) {
    if (!std::isfinite(value[i])) return false;
  }
  if (!jacobian) return true;
  for (size_t j = 0; j < block.columns.size(); ++j) {
    const size_t k = size_t(block.parameter[j]);
    for (int i = 0; i < block.rows; ++i) {
      const double v = pointers_[k][size_t(i) * size_t(sizes[k]) + size_t(block.entry[j])];
      if (!std::isfinite(v)) return false;
      (*jacobian)(i, Eigen::Index(j)) = v;
    }
  }
  return true;
}

bool NlpBlocks::Evaluate(bool jacobians, std::string* failed) {
  for (Block& b : blocks_) {
    if (!EvaluateBlock(b, b.value.data(), jacobians ? &b.jacobian : nullptr)) {
      if (failed) *failed = b.label;
      return false;
    }
  }
  return true;
}

double NlpBlocks::Objective() const {
  double f = 0.0;
  for (const Block& b : blocks_) {
    if (b.kind == Kind::kCost) f += 0.5 * b.value.squaredNorm();
  }
  return f;
}

Eigen::VectorXd NlpBlocks::Stack(Kind kind, int rows) const {
  Eigen::VectorXd v(rows);
  for (const Block& b : blocks_) {
    if (b.kind == kind) v.segment(b.first_row, b.rows) = b.value;
  }
  return v;
}

Eigen::VectorXd NlpBlocks::TransposeTimes(Kind kind, const Eigen::VectorXd& v) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(num_variables_);
  for (const Block& b : blocks_) {
    if (b.kind != kind) continue;
    const Eigen::VectorXd local = b.jacobian.transpose() * v.segment(b.first_row, b.rows);
    for (size_t j = 0; j < b.columns.size(); ++j) out[b.columns[j]] += local[Eigen::Index(j)];
  }
  return out;
}

Eigen::VectorXd NlpBlocks::Times(Kind kind, int rows, const Eigen::VectorXd& v) const {
  Eigen::VectorXd out(rows);
  for (const Block& b : blocks_) {
    if (b.kind != kind) continue;
    Eigen::VectorXd local(Eigen::Index(b.columns.size()));
    for (size_t j = 0; j < b.columns.size(); ++j) local[Eigen::Index(j)] = v[b.columns[j]];
    out.segment(b.first_row, b.rows) = b.jacobian * local;
  }
  return out;
}

Eigen::VectorXd NlpBlocks::EqualityTimes(const Eigen::VectorXd& v) const {
  return Times(Kind::kEquality, num_equalities_, v);
}
Eigen::VectorXd NlpBlocks::InequalityTimes(const Eigen::VectorXd& v) const {
  return Times(Kind::kInequality, num_inequalities_, v);
}

Eigen::VectorXd NlpBlocks::Gradient() const {
  return TransposeTimes(Kind::kCost, Stack(Kind::kCost, num_costs_));
}
Eigen::VectorXd NlpBlocks::Equalities() const { return Stack(Kind::kEquality, num_equalities_); }
Eigen::VectorXd NlpBlocks::Inequalities() const {
  return Stack(Kind::kInequality, num_inequalities_);
}
Eigen::VectorXd NlpBlocks::EqualityTransposeTimes(const Eigen::VectorXd& a) const {
  return TransposeTimes(Kind::kEquality, a);
}
Eigen::VectorXd NlpBlocks::InequalityTransposeTimes(const Eigen::VectorXd& b) const {
  return TransposeTimes(Kind::kInequality, b);
}

bool NlpBlocks::BlockHessian(int index, const Eigen::VectorXd& w, Eigen::MatrixXd* hessian) const {
  const Block& b = blocks_.at(size_t(index));
  const Eigen::Index n = Eigen::Index(b.columns.size());
  // The exact one, over all the block's coordinates: keep the free ones'. Where it cannot be
  // evaluated, the differences below try (and count their failures with the block's).
  Eigen::MatrixXd full;
  if (b.raw.hessian && b.raw.hessian->Evaluate(b.raw.parameters.data(), w.data(), &full)) {
    hessian->resize(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index i = 0; i < n; ++i) (*hessian)(i, j) = full(b.local[i], b.local[j]);
    }
    return true;
  }
  hessian->setZero(n, n);
  const double step = std::cbrt(std::numeric_limits<double>::epsilon());
  Eigen::VectorXd value(b.rows);
  Eigen::MatrixXd jacobian(b.rows, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double* x = b.Coordinate(size_t(j));
    const double x0 = *x, dx = step * (1.0 + std::abs(x0));
    *x = x0 + dx;
    bool ok = EvaluateBlock(b, value.data(), &jacobian);
    const Eigen::VectorXd plus = jacobian.transpose() * w;
    *x = x0 - dx;
    ok = ok && EvaluateBlock(b, value.data(), &jacobian);
    *x = x0;
    if (!ok) return false;
    hessian->col(j) = (plus - jacobian.transpose() * w) / (2.0 * dx);
  }
  *hessian = 0.5 * (*hessian + hessian->transpose()).eval();
  return true;
}

}  // namespace dirtrel
