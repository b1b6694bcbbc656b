// ServoSwashplateComponent: the elastic non-rotating swashplate (control/servo_swashplate.hpp) as a
// rotor-level component of MultiBladeSystem. It owns the slice "swashplate" (h, α_c, α_s) and its three
// equilibrium equations, and the coupling blocks with every blade (through each blade's SwashplatePort):
//   plate rows × plate:        k_s GᵀG + c c_s GᵀG − Σ_m ∂Q_m/∂s            (3×3)
//   plate rows × blade m q, T: −∂Q_m/∂q (3×n_hinges), −∂Q_m/∂T (3×1)
//   blade m hinge rows × s:    ∂(hinge moments)/∂s (n_hinges×3; the link force's direction follows C)
//   blade m link row × s:      ∂(T − k_pl E − c_pl Ė)/∂s (1×3)
// The blades write their ports during their own evaluation (evaluated first); this component only copies
// them into the rotor Jacobian at precomputed handles, so the blades stay coupled through the plate alone.
// The command s* is the swashplate form of the controls of blade 1's drive (which trim turns).
#pragma once
#include <vector>

#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/assembly/component.hpp"
#include "rotorsim/control/servo_swashplate.hpp"

namespace rotorsim {

class ServoSwashplateComponent final : public Component {
public:
  explicit ServoSwashplateComponent(ServoSwashplate servos) : servos_(servos) {}
  std::string name() const override { return "servo swashplate"; }
  /// The blades this plate carries and their offsets in the rotor's unknowns (before layout).
  void connect(std::vector<BeamSystem*> blades, std::vector<int> offsets);
  void layout(UnknownMap& map, const ComponentScales& scales) override;
  void declarePattern(BlockSparseMatrix& jac) const override;
  void bindHandles(const BlockSparseMatrix& jac) override;
  void evaluate(const ComponentContext& ctx, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot,
                Eigen::VectorXd& r, BlockSparseMatrix& jac) override;

  int offset() const { return off_; }
  const ServoSwashplate& servos() const { return servos_; }
  /// The commanded plate position s* = (height, tilt_c, tilt_s) of blade 1's drive.
  Eigen::Vector3d command() const;
  /// Plate state s of a rotor vector.
  Eigen::Vector3d state(const Eigen::VectorXd& x) const { return x.segment<3>(off_); }
  /// Servo forces on the plate (up positive), commanded lengths ℓ_j and plate-point travels G_j s.
  Eigen::Vector3d servoForces(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot) const {
    return servos_.servoForces(state(x), xdot.segment<3>(off_), command());
  }
  Eigen::Vector3d commandedLengths() const { return servos_.commandedLengths(command()); }
  Eigen::Vector3d servoTravel(const Eigen::VectorXd& x) const { return servos_.geometry() * state(x); }

private:
  ServoSwashplate servos_;
  std::vector<BeamSystem*> blades_;
  std::vector<int> offsets_;
  int off_ = -1;
  BlockHandleN<3> h_ss_;
  struct BladeHandles {
    BlockHandleN<3> hinge_s, link_s, s_q;
    BlockHandleN<1> s_T;
  };
  std::vector<BladeHandles> bh_;
};

}  // namespace rotorsim
