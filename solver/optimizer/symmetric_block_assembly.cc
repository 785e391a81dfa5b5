#include "solver/optimizer/symmetric_block_assembly.h"

#include <algorithm>

namespace dirtrel {

namespace {

// The value index of (row, col), row >= col, in a compressed column-major matrix.
int ValueIndex(const Eigen::SparseMatrix<double>& m, int row, int col) {
  const int* begin = m.innerIndexPtr() + m.outerIndexPtr()[col];
  const int* end = m.innerIndexPtr() + m.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  return int(it - m.innerIndexPtr());
}

}  // namespace

SymmetricBlockAssembly::SymmetricBlockAssembly(int n,
                                               const std::vector<std::vector<int>>& column_sets)
    : sets_(column_sets), matrix_(n, n) {
  std::vector<Eigen::Triplet<double>> pattern;
  for (int j = 0; j < n; ++j) pattern.emplace_back(j, j, 0.0);
  for (const std::vector<int>& set : sets_) {
    for (int a : set) {
      for (int b : set) {
        if (a >= b) pattern.emplace_back(a, b, 0.0);
      }
    }
  }
  matrix_.setFromTriplets(pattern.begin(), pattern.end());
  matrix_.makeCompressed();
  diagonal_.resize(size_t(n));
  for (int j = 0; j < n; ++j) diagonal_[size_t(j)] = ValueIndex(matrix_, j, j);
  for (const std::vector<int>& set : sets_) {
    const size_t size = set.size();
    std::vector<int> index(size * size, -1);
    for (size_t i = 0; i < size; ++i) {
      for (size_t j = 0; j < size; ++j) {
        const int row = std::max(set[i], set[j]), col = std::min(set[i], set[j]);
        index[i * size + j] = ValueIndex(matrix_, row, col);
      }
    }
    index_.push_back(std::move(index));
  }
}

void SymmetricBlockAssembly::SetZero() {
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros(), 0.0);
}

void SymmetricBlockAssembly::Add(int set, const Eigen::MatrixXd& block) {
  const std::vector<int>& columns = sets_.at(size_t(set));
  const std::vector<int>& index = index_[size_t(set)];
  const size_t size = columns.size();
  double* values = matrix_.valuePtr();
  // Each unordered pair once: (i, j) with column i >= column j carries the lower entry.
  for (size_t i = 0; i < size; ++i) {
    for (size_t j = 0; j < size; ++j) {
      if (columns[i] > columns[j] || (i == j)) {
        values[index[i * size + j]] +=
            block(Eigen::Index(std::max(i, j)), Eigen::Index(std::min(i, j)));
      }
    }
  }
}

void SymmetricBlockAssembly::AddDiagonal(const Eigen::VectorXd& d) {
  for (Eigen::Index j = 0; j < d.size(); ++j) matrix_.valuePtr()[diagonal_[size_t(j)]] += d[j];
}

void SymmetricBlockAssembly::AddDiagonal(double d) {
  for (int k : diagonal_) matrix_.valuePtr()[k] += d;
}

}  // namespace dirtrel
