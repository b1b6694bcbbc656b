// BeamSystem: the clamped-root intrinsic beam in the rotating frame a as one DaeSystem.
//
// Unknowns (seed eq. 11), in 3-vector groups:
//   0: F̂_root  1: M̂_root  |  2+6i+{0..5}: u_i θ_i F_i M_i P_i H_i  |  6N+2: û_tip  6N+3: θ̂_tip
// Equations, in 3-row groups: node j (0..N): 6j+{0 force, 1 moment, 2 position, 3 rotation};
//   element i: 6i+4 (f_P), 6i+5 (f_H).
//   force/moment rows:   Σ element end contributions + F̂/M̂ (root) − applied point and distributed loads
//   position rows:       b⁺_{j−1} − b⁻_j   (root: û_root = 0 on the left; tip: û_tip on the right)
//   rotation rows:       compose(a⁺_{j−1}, r_{j−1,j}) − a⁻_j
// The layout is an explicit UnknownMap (assembly/unknown_map.hpp): the beam core's slices (root force, root
// moment, element 1..N, tip displacement, tip rotation) and then the slices of the root components
// (assembly/root_components.hpp), each with its own equations at the same indices:
//   clamped:     ClampComponent (no unknowns; û_root = 0, R_root = Δ)
//   articulated: HingeChainComponent (n_hinges angles q, hinge moment equations; the root position/rotation
//                rows take û_root(q), R_root(q)) and, with a control system, PitchLinkComponent (the link
//                tension T, 1 unknown, the link equation).
//
// Large rotations: each element (and the tip) carries a reference rotation R̄ and θ parametrises
// R = R(θ) R̄. After each converged step `rebase` moves any element whose |θ| exceeds a threshold onto a
// new reference (R̄ ← R, θ ← 0), so Rodrigues parameters never approach their 180° singularity. Adjacent
// references differ by r_{j−1,j} = param(R̄_{j−1} R̄_jᵀ); with all R̄ = Δ the equations are exactly the seed's.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotorsim/assembly/component.hpp"
#include "rotorsim/assembly/dae_system.hpp"
#include "rotorsim/assembly/unknown_map.hpp"
#include "rotorsim/hub/articulated_root.hpp"
#include "rotorsim/model/applied_loads.hpp"
#include "rotorsim/structure/beam_element.hpp"
#include "rotorsim/structure/beam_model.hpp"

namespace rotorsim {

class BeamSystem final : public DaeSystem {
public:
  BeamSystem(BeamModel model, double omega_rad_s, TimeFunction omega_function,
             std::vector<PointLoad> point_loads, std::vector<DistributedLoad> distributed_loads,
             std::optional<ArticulatedRoot> root = std::nullopt, double psi_offset = 0.0);
  // Components keep references into this object (the root, the swashplate port): neither copied nor moved.
  BeamSystem(const BeamSystem&) = delete;
  BeamSystem& operator=(const BeamSystem&) = delete;

  int size() const override { return map_.size(); }
  BlockSparseMatrix& jacobian() override { return jac_; }
  void evaluate(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double c, Eigen::VectorXd& r,
                bool want_jacobian) override;
  const Eigen::VectorXd& rowScale() const override { return map_.rowScale(); }
  const Eigen::VectorXd& colScale() const override { return map_.colScale(); }
  const Eigen::VectorXd& differentialMask() const override { return map_.differentialMask(); }
  const Eigen::VectorXd& errorControlMask() const override { return map_.errorControlMask(); }
  /// The layout of the unknowns (named slices; names, scales and masks per unknown).
  const UnknownMap& unknownMap() const { return map_; }

  /// Loads from another module (the aerodynamics), consistent nodal forces and moments in frame a, size
  /// n + 1, held fixed during a Newton solve (loose coupling); multiplied by the load scale like all loads.
  void setExternalNodalLoads(const std::vector<Eigen::Matrix<double, 6, 1>>& loads) { external_ = loads; }
  /// Continuation scales the applied loads; the spin rate stays (its centrifugal stiffening helps).
  void setContinuation(double lambda) override { setLoadScale(lambda); }
  void acceptState(Eigen::VectorXd& x, const std::vector<Eigen::VectorXd*>& history) override {
    rebase(x, history, kRebaseThreshold);
  }
  /// |θ| ≤ 2 tan(60°): no relative rotation beyond 120° inside one step.
  bool stateAcceptable(const Eigen::VectorXd& x) const override { return maxRelativeRotation(x) <= 3.4641; }
  // Rebase only beyond 90° (|θ| = 2): moving charts perturb BDF2 (its difference quotients are not
  // invariant under the nonlinear change of parameters), so a transient should change charts rarely.
  static constexpr double kRebaseThreshold = 2.0;

  const BeamModel& model() const { return model_; }
  int elements() const { return model_.n; }

  // Offsets of the unknowns (the beam core's slices come first, in this fixed order).
  static constexpr int rootForce() { return 0; }
  static constexpr int rootMoment() { return 3; }
  static constexpr int elementState(int i, int group) { return 6 + 18 * i + 3 * group; }
  int tipDisplacement() const { return tip_; }
  int tipRotation() const { return tip_ + 3; }
  int hingeAngles() const { return hinges_; }  // articulated only: q_1..q_{n_hinges}, else −1
  int linkTension() const { return link_; }    // with a pitch link only: T, else −1
  const std::optional<ArticulatedRoot>& articulatedRoot() const { return root_; }
  /// The articulated root's residual parts at (t, x, xdot): kinematics, link elongation, hinge moments.
  ArticulatedRootResidual<double> rootState(double t, const Eigen::VectorXd& x,
                                            const Eigen::VectorXd& xdot) const;
  /// Force and moment (about the hub centre) that the blade assembly exerts on the hub, frame a.
  void hubLoads(double t, const Eigen::VectorXd& x, Eigen::Vector3d& F, Eigen::Vector3d& M) const;

  /// Continuation parameter: every applied load × load_scale.
  void setLoadScale(double s) { load_scale_ = s; }
  double omega(double t) const { return omega0_ * omega_fn_(t); }
  /// Rotor azimuth ψ(t) = ∫ Ω dt (rad), the reference for this blade (blade 1).
  double azimuth(double t) const { return omega0_ * omega_fn_.integral(t); }
  /// This blade's azimuth ψ_m = ψ + 2π(m−1)/N.
  double bladeAzimuth(double t) const { return azimuth(t) + psi_offset_; }

  /// State of the undeformed beam moving rigidly with frame a at time t. With `centrifugal_tension` the
  /// internal axial force of the rigidly spinning blade is filled in too (a start for steady solves that
  /// gives free hinges their centrifugal stiffness from the first iteration).
  Eigen::VectorXd undeformedState(double t, bool centrifugal_tension = false) const;
  /// Move elements with |θ| > threshold onto new references; re-express past states in them.
  /// Returns the number of references moved.
  int rebase(Eigen::VectorXd& x, const std::vector<Eigen::VectorXd*>& history, double threshold = 1.0);
  /// Largest |θ| (relative parameter) over elements and tip: a Newton step leaving it large is suspect.
  double maxRelativeRotation(const Eigen::VectorXd& x) const;

  /// Total rotation (relative to the undeformed section) of element i / of the tip section.
  Eigen::Matrix3d elementRotation(const Eigen::VectorXd& x, int i) const;
  Eigen::Matrix3d tipRotationMatrix(const Eigen::VectorXd& x) const;
  const std::vector<Eigen::Matrix3d>& references() const { return rbar_; }
  /// What unknown i is, for messages ("element 3 theta2", "lag hinge angle", "link tension").
  std::string unknownName(int i) const;
  /// Restore references saved from references() (a march snapshot); states saved with them stay valid.
  void setReferences(const std::vector<Eigen::Matrix3d>& refs);
  /// The swashplate drive of the pitch link (controls or swashplate height and tilts); null without a link.
  PitchLinkDrive* pitchDrive() { return root_ && root_->has_link ? &root_->drive : nullptr; }
  /// The link's lower end C and its velocity (frame a) at time t: prescribed by the drive, or on the rotor's
  /// swashplate at the state last handed in (setSwashplateState).
  void linkLowerEnd(double t, Eigen::Vector3d& C, Eigen::Vector3d& Cdot) const;
  /// Connect the pitch link's lower end to a rotor-level swashplate (MultiBladeSystem with a servo
  /// swashplate); its state s = (h, α_c, α_s) and ṡ are then handed in before each evaluation.
  /// Until a state is handed in, the plate is where the controls command it (a blade evaluated without its
  /// rotor sees the rigid, prescribed swashplate).
  void connectSwashplate() {
    port_.active = true;
    if (root_) port_.s = Eigen::Vector3d(root_->drive.height, root_->drive.tilt_c, root_->drive.tilt_s);
  }
  /// (const: the port caches the rotor's unknowns, so a const rotor can be brought to a given state for
  /// outputs; see MultiBladeSystem::syncSwashplate.)
  void setSwashplateState(const Eigen::Vector3d& s, const Eigen::Vector3d& sdot) const {
    port_.s = s;
    port_.sdot = sdot;
  }
  /// The coupling with the swashplate: this blade's rows' derivatives with respect to s and the link's
  /// generalized force on the plate (valid after evaluate).
  const SwashplatePort& swashplatePort() const { return port_; }

private:
  void buildLayout();
  void buildPattern();
  void updateRelativeReferences();
  BeamElementStates<double> gather(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, int i) const;

  BeamModel model_;
  double omega0_;
  TimeFunction omega_fn_;
  std::vector<PointLoad> point_loads_;
  std::vector<DistributedLoad> dist_loads_;
  double load_scale_ = 1.0;

  std::vector<Eigen::Matrix3d> rbar_;  // N element references + 1 tip reference
  std::vector<Eigen::Vector3d> rel_;   // r_{j−1,j} for node j = 0..N (node 0: root clamp → element 0)
  BlockSparseMatrix jac_;
  UnknownMap map_;
  int tip_ = 0, hinges_ = -1, link_ = -1;
  mutable SwashplatePort port_;
  std::vector<std::unique_ptr<Component>> components_;
  struct ElementHandles {
    std::array<std::array<BlockHandle, kCols>, kRows> h;
  };
  std::vector<ElementHandles> eh_;
  BlockHandle h_root_force_, h_root_moment_, h_tip_pos_, h_tip_rot_, h_tip_follow_f_, h_tip_follow_m_;
  std::optional<ArticulatedRoot> root_;
  std::vector<Eigen::Matrix<double, 6, 1>> external_;
  double psi_offset_ = 0.0;

  // Precomputed load placement.
  struct NodalWeight {
    int node;
    double w;
  };
  struct PlacedPointLoad {
    std::array<NodalWeight, 2> nodes;
    int element = -1;  // for follower loads off the tip/root: the element whose rotation carries them
    bool tip = false, root = false;
  };
  std::vector<PlacedPointLoad> placed_;
  // Workspace (no allocation inside evaluate).
  BeamElementJacobian ej_;
};

}  // namespace rotorsim
