// MultiBladeSystem: the N blades of a rotor as one DaeSystem, so they advance in lockstep with one Newton
// solve per step (the form later couplings — inflow, a moving hub — need). With a fixed hub and a
// prescribed swashplate the blades do not interact, so the Jacobian is block diagonal: its CSC arrays are
// the blades' concatenated and their values are copied in, with no search and no allocation.
// Blade m sits at ψ_m = ψ + 2π(m−1)/N (BeamSystem's psi_offset).
#pragma once
#include <memory>
#include <vector>

#include "rotorsim/assembly/beam_system.hpp"

namespace rotorsim {

class MultiBladeSystem final : public DaeSystem {
public:
  explicit MultiBladeSystem(std::vector<std::unique_ptr<BeamSystem>> blades);

  int size() const override { return size_; }
  BlockSparseMatrix& jacobian() override { return jac_; }
  void evaluate(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double c, Eigen::VectorXd& r,
                bool want_jacobian) override;
  const Eigen::VectorXd& rowScale() const override { return row_scale_; }
  const Eigen::VectorXd& colScale() const override { return col_scale_; }
  const Eigen::VectorXd& differentialMask() const override { return mask_; }
  const Eigen::VectorXd& errorControlMask() const override { return error_mask_; }
  void setContinuation(double lambda) override;
  void acceptState(Eigen::VectorXd& x, const std::vector<Eigen::VectorXd*>& history) override;
  bool stateAcceptable(const Eigen::VectorXd& x) const override;

  int blades() const { return static_cast<int>(blades_.size()); }
  BeamSystem& blade(int m) { return *blades_[static_cast<std::size_t>(m)]; }
  const BeamSystem& blade(int m) const { return *blades_[static_cast<std::size_t>(m)]; }
  int offset(int m) const { return offsets_[static_cast<std::size_t>(m)]; }
  /// Blade m's part of a global vector.
  Eigen::VectorXd part(const Eigen::VectorXd& x, int m) const {
    return x.segment(offset(m), blade(m).size());
  }
  Eigen::VectorXd undeformedState(double t, bool centrifugal_tension) const;
  /// "blade m: <the blade's name of the unknown>".
  std::string unknownName(int i) const {
    int m = 0;
    while (m + 1 < blades() && offset(m + 1) <= i) ++m;
    return "blade " + std::to_string(m + 1) + " " + blade(m).unknownName(i - offset(m));
  }

private:
  std::vector<std::unique_ptr<BeamSystem>> blades_;
  std::vector<int> offsets_, nz_offsets_;
  int size_ = 0;
  BlockSparseMatrix jac_;
  Eigen::VectorXd row_scale_, col_scale_, mask_, error_mask_;
  // workspace: per-blade state, derivative, residual and history copies
  std::vector<Eigen::VectorXd> xb_, xdb_, rb_;
  std::vector<std::vector<Eigen::VectorXd>> hb_;
  std::vector<std::vector<Eigen::VectorXd*>> hbp_;
};

}  // namespace rotorsim
