// UnknownMap: the explicit layout of a system's unknowns as named contiguous slices, built once at set-up.
// Each owner (the beam core, a hub or control component) adds its slices in order and then fills, for its
// own index range, the per-unknown properties every solver reads: the unknown's name (for messages), its
// column scale, the scale of the equation row with the same index (systems here are square: a component
// that owns k unknowns also owns k equations), whether its time derivative appears (differential mask) and
// whether an adaptive integrator puts it in the error test. Nothing else recomputes offsets.
#pragma once
#include <Eigen/Dense>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorsim {

struct UnknownSlice {
  std::string name;
  int offset = 0;
  int size = 0;
};

class UnknownMap {
public:
  /// Append a slice of `size` unknowns; returns its offset. Per-unknown names default to "<name> <k+1>".
  int add(const std::string& name, int size, std::vector<std::string> unknown_names = {}) {
    if (size < 0) throw std::invalid_argument("UnknownMap: negative slice size");
    if (!unknown_names.empty() && static_cast<int>(unknown_names.size()) != size)
      throw std::invalid_argument("UnknownMap: slice '" + name + "' names count differs from its size");
    const int off = size_;
    slices_.push_back({name, off, size});
    for (int k = 0; k < size; ++k)
      names_.push_back(unknown_names.empty() ? name + " " + std::to_string(k + 1)
                                             : std::move(unknown_names[static_cast<std::size_t>(k)]));
    size_ += size;
    col_scale_.conservativeResize(size_);
    row_scale_.conservativeResize(size_);
    diff_mask_.conservativeResize(size_);
    error_mask_.conservativeResize(size_);
    col_scale_.tail(size).setOnes();
    row_scale_.tail(size).setOnes();
    diff_mask_.tail(size).setZero();
    error_mask_.tail(size).setZero();
    return off;
  }
  int size() const { return size_; }
  const std::vector<UnknownSlice>& slices() const { return slices_; }
  /// The slice that holds unknown i.
  const UnknownSlice& sliceOf(int i) const {
    for (const auto& s : slices_)
      if (i >= s.offset && i < s.offset + s.size) return s;
    throw std::out_of_range("UnknownMap: index outside every slice");
  }
  /// Offset of the first slice with this name (throws if none).
  int offset(const std::string& name) const {
    for (const auto& s : slices_)
      if (s.name == name) return s.offset;
    throw std::out_of_range("UnknownMap: no slice '" + name + "'");
  }
  const std::string& unknownName(int i) const { return names_.at(static_cast<std::size_t>(i)); }

  // Per-unknown properties (owners fill their ranges after laying out their slices).
  Eigen::VectorXd& colScale() { return col_scale_; }
  Eigen::VectorXd& rowScale() { return row_scale_; }
  Eigen::VectorXd& differentialMask() { return diff_mask_; }
  Eigen::VectorXd& errorControlMask() { return error_mask_; }
  const Eigen::VectorXd& colScale() const { return col_scale_; }
  const Eigen::VectorXd& rowScale() const { return row_scale_; }
  const Eigen::VectorXd& differentialMask() const { return diff_mask_; }
  const Eigen::VectorXd& errorControlMask() const { return error_mask_; }

private:
  std::vector<UnknownSlice> slices_;
  std::vector<std::string> names_;
  int size_ = 0;
  Eigen::VectorXd col_scale_, row_scale_, diff_mask_, error_mask_;
};

}  // namespace rotorsim
