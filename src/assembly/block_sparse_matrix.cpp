#include "rotorsim/assembly/block_sparse_matrix.hpp"

#include <algorithm>
#include <stdexcept>

namespace rotorsim {

void BlockSparseMatrix::finalize() {
  // Entries (col, row) of every declared block, sorted and unique: the CSC pattern.
  std::vector<std::pair<int, int>> e;
  std::size_t count = 0;
  for (const auto& d : declared_) count += static_cast<std::size_t>(d.nr) * static_cast<std::size_t>(d.nc);
  e.reserve(count);
  for (const auto& d : declared_) {
    if (d.row < 0 || d.col < 0 || d.nr < 1 || d.nc < 1 || d.row + d.nr > n_ || d.col + d.nc > n_)
      throw std::out_of_range("BlockSparseMatrix: block outside the matrix");
    for (int k = 0; k < d.nc; ++k)
      for (int i = 0; i < d.nr; ++i) e.emplace_back(d.col + k, d.row + i);
  }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  col_ptr_.assign(n_ + 1, 0);
  row_idx_.clear();
  row_idx_.reserve(e.size());
  for (const auto& [c, r] : e) {
    ++col_ptr_[c + 1];
    row_idx_.push_back(r);
  }
  for (int c = 0; c < n_; ++c) col_ptr_[c + 1] += col_ptr_[c];
  values_.assign(row_idx_.size(), 0.0);
  finalized_ = true;
}

int BlockSparseMatrix::entryIndex(int row, int col) const {
  if (!finalized_) throw std::logic_error("BlockSparseMatrix::handle before finalize");
  if (col < 0 || col >= n_) throw std::logic_error("BlockSparseMatrix: block not declared");
  const auto b0 = row_idx_.begin() + col_ptr_[col];
  const auto b1 = row_idx_.begin() + col_ptr_[col + 1];
  const auto it = std::lower_bound(b0, b1, row);
  if (it == b1 || *it != row) throw std::logic_error("BlockSparseMatrix: block not declared");
  return static_cast<int>(it - row_idx_.begin());
}

void BlockSparseMatrix::assignBlockDiagonal(const std::vector<const BlockSparseMatrix*>& parts) {
  n_ = 0;
  col_ptr_.assign(1, 0);
  row_idx_.clear();
  for (const BlockSparseMatrix* m : parts) {
    const int row0 = n_, nz0 = col_ptr_.back();
    for (int c = 0; c < m->rows(); ++c) col_ptr_.push_back(nz0 + m->col_ptr_[c + 1]);
    for (int r : m->row_idx_) row_idx_.push_back(row0 + r);
    n_ += m->n_;
  }
  values_.assign(row_idx_.size(), 0.0);
  declared_.clear();
  finalized_ = true;
}

void BlockSparseMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  y.setZero(rows());
  for (int c = 0; c < rows(); ++c)
    for (int k = col_ptr_[c]; k < col_ptr_[c + 1]; ++k) y(row_idx_[k]) += values_[k] * x(c);
}

Eigen::SparseMatrix<double> BlockSparseMatrix::toEigen() const {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(values_.size());
  for (int c = 0; c < rows(); ++c)
    for (int k = col_ptr_[c]; k < col_ptr_[c + 1]; ++k) t.emplace_back(row_idx_[k], c, values_[k]);
  Eigen::SparseMatrix<double> m(rows(), rows());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

}  // namespace rotorsim
