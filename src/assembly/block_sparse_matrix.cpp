#include "rotorsim/assembly/block_sparse_matrix.hpp"

#include <algorithm>
#include <stdexcept>

namespace rotorsim {

void BlockSparseMatrix::finalize() {
  std::sort(declared_.begin(), declared_.end());
  declared_.erase(std::unique(declared_.begin(), declared_.end()), declared_.end());
  group_col_start_.assign(n_groups_ + 1, 0);
  block_rows_.clear();
  for (const auto& [cg, rg] : declared_) {
    if (cg < 0 || cg >= n_groups_ || rg < 0 || rg >= n_groups_)
      throw std::out_of_range("BlockSparseMatrix: block outside the matrix");
    ++group_col_start_[cg + 1];
    block_rows_.push_back(rg);
  }
  for (int g = 0; g < n_groups_; ++g) group_col_start_[g + 1] += group_col_start_[g];
  const int n = 3 * n_groups_;
  col_ptr_.assign(n + 1, 0);
  row_idx_.clear();
  for (int cg = 0; cg < n_groups_; ++cg) {
    const int nb = group_col_start_[cg + 1] - group_col_start_[cg];
    for (int k = 0; k < 3; ++k) {
      const int col = 3 * cg + k;
      col_ptr_[col + 1] = col_ptr_[col] + 3 * nb;
      for (int b = group_col_start_[cg]; b < group_col_start_[cg + 1]; ++b)
        for (int i = 0; i < 3; ++i) row_idx_.push_back(3 * block_rows_[b] + i);
    }
  }
  values_.assign(row_idx_.size(), 0.0);
  finalized_ = true;
}

BlockHandle BlockSparseMatrix::handle(int row_group, int col_group) const {
  BlockHandle h;
  if (!finalized_) throw std::logic_error("BlockSparseMatrix::handle before finalize");
  const auto b0 = block_rows_.begin() + group_col_start_[col_group];
  const auto b1 = block_rows_.begin() + group_col_start_[col_group + 1];
  const auto it = std::lower_bound(b0, b1, row_group);
  if (it == b1 || *it != row_group) throw std::logic_error("BlockSparseMatrix: block not declared");
  const int pos = static_cast<int>(it - b0);
  for (int k = 0; k < 3; ++k) h.col_offset[k] = col_ptr_[3 * col_group + k] + 3 * pos;
  return h;
}

void BlockSparseMatrix::assignBlockDiagonal(const std::vector<const BlockSparseMatrix*>& parts) {
  n_groups_ = 0;
  col_ptr_.assign(1, 0);
  row_idx_.clear();
  for (const BlockSparseMatrix* m : parts) {
    const int row0 = 3 * n_groups_, nz0 = col_ptr_.back();
    for (int c = 0; c < m->rows(); ++c) col_ptr_.push_back(nz0 + m->col_ptr_[c + 1]);
    for (int r : m->row_idx_) row_idx_.push_back(row0 + r);
    n_groups_ += m->n_groups_;
  }
  values_.assign(row_idx_.size(), 0.0);
  declared_.clear();
  group_col_start_.clear();
  block_rows_.clear();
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
