#include "solver/optimizer/kkt_assembly.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace dirtrel {

KktAssembly::KktAssembly(int num_columns, int free_rows, int constraint_rows,
                         std::vector<Block> blocks, double delta)
    : n_(num_columns),
      free_rows_(free_rows),
      delta_(delta),
      constraint_weight_(1.0 + 1.0 / delta),
      local_(size_t(num_columns), -1) {
  if (!(delta > 0.0)) throw std::logic_error("KktAssembly: delta must be > 0");
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n_; ++j) t.emplace_back(j, j, 0.0);
  // Blocks that span every column and follow each other (the reduced formulation's robust
  // terms) become one: one Gram matrix and one scatter instead of one per block.
  std::vector<Block> merged;
  for (Block& b : blocks) {
    const bool spans = int(b.columns.size()) == n_;
    if (spans && !merged.empty() && merged.back().columns == b.columns &&
        merged.back().first_row + merged.back().rows == b.first_row &&
        (merged.back().first_row >= free_rows) == (b.first_row >= free_rows)) {
      merged.back().rows += b.rows;
      continue;
    }
    merged.push_back(std::move(b));
  }
  for (Block& b : merged) {
    if (b.first_row + b.rows > free_rows + constraint_rows) {
      throw std::logic_error("KktAssembly: a block's rows end past row " +
                             std::to_string(free_rows + constraint_rows));
    }
    Layout l;
    l.constraint = b.first_row >= free_rows_;
    for (int a : b.columns) {
      for (int c : b.columns) {
        if (a >= c) t.emplace_back(a, c, 0.0);
      }
    }
    l.block = std::move(b);
    layout_.push_back(std::move(l));
  }
  matrix_.resize(n_, n_);
  matrix_.setFromTriplets(t.begin(), t.end());
  matrix_.makeCompressed();
  auto index_of = [&](int row, int col) {
    const int* begin = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col];
    const int* end = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col + 1];
    return int(std::lower_bound(begin, end, row) - matrix_.innerIndexPtr());
  };
  for (Layout& l : layout_) {
    const std::vector<int>& cols = l.block.columns;
    const size_t nc = cols.size();
    l.gram_index.assign(nc * nc, -1);
    for (size_t a = 0; a < nc; ++a) {
      for (size_t c = 0; c < nc; ++c) {
        if (cols[a] >= cols[c]) l.gram_index[a * nc + c] = index_of(cols[a], cols[c]);
      }
    }
  }
}

void KktAssembly::Fill(const ceres::CRSMatrix& jacobian, const double* residuals,
                       Eigen::VectorXd* g, Eigen::VectorXd* jtj_diagonal) {
  double* values = matrix_.valuePtr();
  std::fill(values, values + matrix_.nonZeros(), 0.0);
  g->setZero(n_);
  jtj_diagonal->setZero(n_);
  for (const Layout& l : layout_) {
    const Block& b = l.block;
    const int nc = int(b.columns.size());
    for (int a = 0; a < nc; ++a) local_[size_t(b.columns[size_t(a)])] = a;
    dense_.setZero(b.rows, nc);
    for (int i = 0; i < b.rows; ++i) {
      const int row = b.first_row + i;
      for (int k = jacobian.rows[size_t(row)]; k < jacobian.rows[size_t(row) + 1]; ++k) {
        const int a = local_[size_t(jacobian.cols[size_t(k)])];
        if (a < 0) {
          throw std::logic_error("KktAssembly: row " + std::to_string(row) + " has column " +
                                 std::to_string(jacobian.cols[size_t(k)]) +
                                 " outside its block's columns");
        }
        dense_(i, a) = jacobian.values[size_t(k)];
      }
    }
    if (nc == n_) {
      // A block over every column (merged above): the symmetric rank update, half the flops.
      gram_.setZero(nc, nc);
      gram_.selfadjointView<Eigen::Lower>().rankUpdate(dense_.transpose());
      gram_.triangularView<Eigen::StrictlyUpper>() = gram_.transpose();
    } else {
      gram_.noalias() = dense_.transpose() * dense_;
    }
    const double weight = l.constraint ? constraint_weight_ : 1.0;
    for (int a = 0; a < nc; ++a) {
      for (int c = 0; c < nc; ++c) {
        const int at = l.gram_index[size_t(a) * size_t(nc) + size_t(c)];
        if (at >= 0) values[at] += weight * gram_(a, c);
      }
    }
    if (!l.constraint) {
      const Eigen::Map<const Eigen::VectorXd> r(residuals + b.first_row, b.rows);
      jr_.noalias() = dense_.transpose() * r;
      for (int a = 0; a < nc; ++a) {
        (*g)[b.columns[size_t(a)]] += jr_[a];
        (*jtj_diagonal)[b.columns[size_t(a)]] += gram_(a, a);
      }
    }
    for (int a = 0; a < nc; ++a) local_[size_t(b.columns[size_t(a)])] = -1;
  }
}

}  // namespace dirtrel
