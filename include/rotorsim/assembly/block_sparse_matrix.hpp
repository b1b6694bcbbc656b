// A sparse matrix made of dense blocks whose pattern is declared once (set-up) and stored in compressed
// sparse column (CSC) form with int indices, as UMFPACK and KLU take it. Each iteration zeroes the values
// and adds blocks at precomputed offsets (a handle), so assembly never searches or allocates.
// Blocks have any size (the beam's 3×3, a pitch link's 1×1 or 3×1, …): declareBlock(row, col, nr, nc)
// covers rows [row, row + nr) × columns [col, col + nc) of the scalar matrix; overlapping declarations
// merge. The 3×3 group API (reset / declare / handle on group indices, group g = scalars 3g..3g+2) is the
// same pattern with nr = nc = 3.
#pragma once
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rotorsim {

/// Where the block's columns start in values(): col_offset[k] is the index of the block's (0, k) entry.
/// A block's rows are contiguous in every one of its columns, so entry (i, k) is at col_offset[k] + i.
/// Room for NC columns; the block is nr × nc (nc ≤ NC: a hinge block has as many columns as hinges).
template <int NC>
struct BlockHandleN {
  std::array<int, NC> col_offset = [] {
    std::array<int, NC> a{};
    a.fill(-1);
    return a;
  }();
  int nr = 0, nc = 0;
  bool valid() const { return col_offset[0] >= 0; }
};
using BlockHandle = BlockHandleN<3>;

class BlockSparseMatrix {
public:
  /// Start declaring a pattern of an n × n scalar matrix.
  void resize(int n) {
    n_ = n;
    declared_.clear();
    finalized_ = false;
  }
  /// Start declaring a pattern of n_groups × n_groups 3×3 blocks (a 3 n_groups square matrix).
  void reset(int n_groups) { resize(3 * n_groups); }
  /// Declare the nr × nc block at scalar (row, col).
  void declareBlock(int row, int col, int nr, int nc) { declared_.push_back({row, col, nr, nc}); }
  void declare(int row_group, int col_group) { declareBlock(3 * row_group, 3 * col_group, 3, 3); }
  /// Build the CSC arrays (structural zeros kept, so the pattern never changes).
  void finalize();
  /// Handle of a declared block with NC columns at scalar (row, col) (any row count up to the declared).
  template <int NC>
  BlockHandleN<NC> blockHandle(int row, int col, int nr, int nc = NC) const {
    BlockHandleN<NC> h;
    h.nr = nr;
    h.nc = nc;
    for (int k = 0; k < nc; ++k) {
      h.col_offset[k] = entryIndex(row, col + k);
      if (entryIndex(row + nr - 1, col + k) != h.col_offset[k] + nr - 1)
        throw std::logic_error("BlockSparseMatrix: block rows not contiguous");
    }
    return h;
  }
  BlockHandle handle(int row_group, int col_group) const {
    return blockHandle<3>(3 * row_group, 3 * col_group, 3, 3);
  }
  /// Index in values() of the structural entry (row, col); throws if it is not in the pattern.
  int entryIndex(int row, int col) const;
  /// Pattern of the block-diagonal matrix diag(parts) (values are then parts' values, concatenated).
  void assignBlockDiagonal(const std::vector<const BlockSparseMatrix*>& parts);

  void setZero() { std::fill(values_.begin(), values_.end(), 0.0); }
  /// Add the top-left nr × nc part of b to the block.
  template <int NC, class Derived>
  void add(const BlockHandleN<NC>& h, const Eigen::MatrixBase<Derived>& b) {
    if constexpr (NC == 3 && Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 3) {
      if (h.nr == 3 && h.nc == 3) {  // the beam's 3×3 blocks: unrolled
        const Eigen::Matrix3d m = b;
        for (int k = 0; k < 3; ++k) {
          double* col = values_.data() + h.col_offset[k];
          col[0] += m(0, k);
          col[1] += m(1, k);
          col[2] += m(2, k);
        }
        return;
      }
    }
    for (int k = 0; k < h.nc; ++k) {
      double* col = values_.data() + h.col_offset[k];
      for (int i = 0; i < h.nr; ++i) col[i] += b(i, k);
    }
  }
  template <int NC>
  void addIdentity(const BlockHandleN<NC>& h, double s) {
    for (int k = 0; k < h.nc; ++k) values_[h.col_offset[k] + k] += s;
  }

  int rows() const { return n_; }
  int nonZeros() const { return static_cast<int>(values_.size()); }
  const std::vector<int>& colPtr() const { return col_ptr_; }
  const std::vector<int>& rowIdx() const { return row_idx_; }
  const std::vector<double>& values() const { return values_; }
  std::vector<double>& values() { return values_; }
  /// y = A x (for tests and residual checks).
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// A copy as an Eigen sparse matrix (tests, diagnostics; allocates).
  Eigen::SparseMatrix<double> toEigen() const;

private:
  struct Declared {
    int row, col, nr, nc;
  };
  int n_ = 0;
  std::vector<Declared> declared_;
  std::vector<int> col_ptr_, row_idx_;
  std::vector<double> values_;
  bool finalized_ = false;
};

}  // namespace rotorsim
