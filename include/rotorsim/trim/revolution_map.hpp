// RevolutionMap: one revolution of the coupled march as a map of a vector, z_end = S(z_start), for the
// periodic solver's extrapolation (trim/periodic_solver.hpp) and the Floquet analysis
// (trim/floquet_analysis.hpp). A march snapshot (trim/rotor_march.hpp) carries more than the state; the
// vector holds what the next revolution depends on:
//   z = [ X_d ; X_{n−1,d} ; Δt Ẋ_d ; inflow states ]
// (d: the differential unknowns of the system's mask; X_{n−1} is BDF2's history, Ẋ the one-step and IDA
// restart rate). The algebraic unknowns, the element references and the last airload totals are taken
// from a template snapshot (they only start Newton or are recomputed before the next step).
// Weights w make ‖w ∘ z‖ a scaled norm: 1/colScale for X, X_{n−1}, Δt Ẋ; 100 for the inflow ratios.
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "rotorsim/trim/rotor_march.hpp"

namespace rotorsim {

class RevolutionMap {
public:
  explicit RevolutionMap(RotorMarch& march);

  int size() const { return static_cast<int>(w_.size()); }
  /// Number of differential unknowns (the first block of z).
  int differentialSize() const { return static_cast<int>(d_.size()); }
  /// Index in the system's unknowns of the differential unknown k (0 ≤ k < differentialSize()).
  int unknownOf(int k) const { return d_[static_cast<std::size_t>(k)]; }
  const Eigen::VectorXd& weights() const { return w_; }

  Eigen::VectorXd pack(const MarchSnapshot& s) const;
  /// `like` with its X_d, X_{n−1,d}, Ẋ_d and inflow states replaced by those of z.
  MarchSnapshot unpack(const MarchSnapshot& like, const Eigen::VectorXd& z) const;
  /// Whether two snapshots express their rotations in the same element references.
  static bool sameReferences(const MarchSnapshot& a, const MarchSnapshot& b);

private:
  RotorMarch& march_;
  std::vector<int> d_;
  int n_inflow_ = 0;
  Eigen::VectorXd w_;
};

}  // namespace rotorsim
