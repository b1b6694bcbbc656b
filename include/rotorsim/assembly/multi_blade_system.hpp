// MultiBladeSystem: the N blades of a rotor as one DaeSystem, so they advance in lockstep with one Newton
// solve per step. Unknowns (an UnknownMap): blade 1 … blade N, then the rotor-level components' slices.
// With a fixed hub and a prescribed swashplate the blades do not interact and the Jacobian is block
// diagonal. A rotor-level component (the servo swashplate, assembly/servo_swashplate_component.hpp) adds
// its own unknowns and the coupling blocks with the blades. The pattern is built once (the blades'
// patterns at their offsets plus the components' blocks); each evaluation copies the blades' values to
// precomputed positions and lets the components add theirs, with no search and no allocation.
// Blade m sits at ψ_m = ψ + 2π(m−1)/N (BeamSystem's psi_offset).
#pragma once
#include <memory>
#include <vector>

#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/assembly/servo_swashplate_component.hpp"

namespace rotorsim {

class MultiBladeSystem final : public DaeSystem {
public:
  /// `swashplate` (optional): the elastic swashplate on servos that carries every blade's pitch link.
  explicit MultiBladeSystem(std::vector<std::unique_ptr<BeamSystem>> blades,
                            std::unique_ptr<ServoSwashplateComponent> swashplate = nullptr);

  int size() const override { return size_; }
  BlockSparseMatrix& jacobian() override { return jac_; }
  void evaluate(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double c, Eigen::VectorXd& r,
                bool want_jacobian) override;
  const Eigen::VectorXd& rowScale() const override { return map_.rowScale(); }
  const Eigen::VectorXd& colScale() const override { return map_.colScale(); }
  const Eigen::VectorXd& differentialMask() const override { return map_.differentialMask(); }
  const Eigen::VectorXd& errorControlMask() const override { return map_.errorControlMask(); }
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
  /// "blade m <the blade's name of the unknown>", or the rotor-level component's name of it.
  std::string unknownName(int i) const {
    if (i >= blades_end_) return map_.unknownName(i);
    int m = 0;
    while (m + 1 < blades() && offset(m + 1) <= i) ++m;
    return "blade " + std::to_string(m + 1) + " " + blade(m).unknownName(i - offset(m));
  }
  /// Hand the plate state of (X, Ẋ) to every blade's pitch link (evaluate does it; outputs and other
  /// readers of a state call it before BeamSystem::rootState / linkLowerEnd / hubLoads). No-op without a
  /// plate.
  void syncSwashplate(const Eigen::VectorXd& X, const Eigen::VectorXd& Xdot) const {
    if (!plate_) return;
    for (const auto& b : blades_) b->setSwashplateState(plate_->state(X), plate_->state(Xdot));
  }
  /// The servo swashplate, if the rotor has one (null: prescribed swashplate).
  const ServoSwashplateComponent* swashplate() const { return plate_.get(); }
  const UnknownMap& unknownMap() const { return map_; }

private:
  std::vector<std::unique_ptr<BeamSystem>> blades_;
  std::unique_ptr<ServoSwashplateComponent> plate_;
  UnknownMap map_;
  std::vector<int> offsets_;
  std::vector<std::vector<int>> dest_;  // per blade: position in jac_.values() of each blade value
  int size_ = 0, blades_end_ = 0;
  BlockSparseMatrix jac_;
  // workspace: per-blade state, derivative, residual and history copies
  std::vector<Eigen::VectorXd> xb_, xdb_, rb_;
  std::vector<std::vector<Eigen::VectorXd>> hb_;
  std::vector<std::vector<Eigen::VectorXd*>> hbp_;
};

}  // namespace rotorsim
