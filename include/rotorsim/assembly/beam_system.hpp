// BeamSystem: the clamped-root intrinsic beam in the rotating frame a as one DaeSystem, with elements of any
// order (structure/beam_element.hpp, structure/beam_element_basis.hpp).
//
// Unknowns (seed eq. 11), in 3-vector groups, with P = Σ_e p_e Gauss points (P = N for order 1):
//   0: F̂_root  1: M̂_root  |  2+6k+{0..5}: u_k θ_k F_k M_k P_k H_k at point k  |  6P+2: û_tip  6P+3: θ̂_tip
// Equations, in 3-row groups: test function j (0..P): 6j+{0 force, 1 moment, 2 position, 3 rotation};
//   point k: 6k+4 (f_P), 6k+5 (f_H). Element e's test functions are j = first_point(e) + 0..p_e, the ends
//   shared with the neighbours (for order 1 these are the nodes, exactly the seed's layout).
//   force/moment rows:   Σ element contributions + F̂/M̂ (root) − applied point and distributed loads
//   position rows:       Σ element contributions (root: û_root on the left; tip: −û_tip on the right)
//   rotation rows:       element contributions in the chart of the element that owns the row; at an
//                        element's right end: compose(A⁺_{e}, r_{e,e+1}) from the left element
// The layout is an explicit UnknownMap (assembly/unknown_map.hpp): the beam core's slices (root force, root
// moment, point 1..P, tip displacement, tip rotation) and then the slices of the root components
// (assembly/root_components.hpp), each with its own equations at the same indices:
//   clamped:     ClampComponent (no unknowns; û_root = 0, R_root = Δ)
//   articulated: HingeChainComponent (n_hinges angles q, hinge moment equations; the root position/rotation
//                rows take û_root(q), R_root(q)) and, with a control system, PitchLinkComponent (the link
//                tension T, 1 unknown, the link equation).
//
// Large rotations: each element (and the tip) carries a reference rotation R̄ and θ parametrises
// R = R(θ) R̄ at all of its points. After each converged step `rebase` moves any element whose |θ| exceeds a
// threshold at one of its points onto a new reference (R̄ ← R(θ(½)) R̄, θ_k ← compose(θ_k, −θ(½))), so
// Rodrigues parameters never approach their 180° singularity. Adjacent references differ by
// r_{j−1,j} = param(R̄_{j−1} R̄_jᵀ); with all R̄ = Δ the equations are exactly the seed's.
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

  /// Loads from another module (the aerodynamics), consistent forces and moments ∫ N_j f dx in frame a per
  /// test function j (size model().tests(); the nodes for order 1), held fixed during a Newton solve (loose
  /// coupling); multiplied by the load scale like all loads.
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
  int points() const { return model_.points(); }

  // Offsets of the unknowns (the beam core's slices come first, in this fixed order).
  static constexpr int rootForce() { return 0; }
  static constexpr int rootMoment() { return 3; }
  /// Group (0 u, 1 θ, 2 F, 3 M, 4 P, 5 H) of Gauss point k (model().pt[k]).
  static constexpr int pointState(int k, int group) { return 6 + 18 * k + 3 * group; }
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
  /// Largest |θ| (relative parameter) over points and tip: a Newton step leaving it large is suspect.
  double maxRelativeRotation(const Eigen::VectorXd& x) const;

  /// Total rotation (relative to the undeformed section) at point k / of the tip section.
  Eigen::Matrix3d pointRotation(const Eigen::VectorXd& x, int k) const;
  Eigen::Matrix3d tipRotationMatrix(const Eigen::VectorXd& x) const;
  const std::vector<Eigen::Matrix3d>& references() const { return rbar_; }
  /// The fields of element e at local coordinate ξ: F, M, P, H and [V; Ω] = M⁻¹[P; H] from the polynomials
  /// through its Gauss points; u and θ (order > 1) from the element's collocation polynomials, one degree
  /// higher (their left-end value and the compatibility rates u', θ' at the points); the section's frame
  /// C^{aB} = R(θ(ξ)) R̄_e C^{ab}(ξ) and its undeformed position. Order 1: the element-centre values.
  struct FieldSample {
    Eigen::Vector3d u, theta, F, M, P, H, V, W, r0;
    Eigen::Matrix3d C;
  };
  FieldSample fieldAt(const Eigen::VectorXd& x, int element, double xi) const;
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
  BeamElementStates<double> gather(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, int k) const;
  /// Handle of element e's block (test function k, weak row r) × (its point g, column c).
  const BlockHandle& weakHandle(int e, int k, int r, int g, int c) const {
    const int p = model_.el[e].order;
    return weak_h_[static_cast<std::size_t>(weak_first_[e] + ((k * kWeakRows + r) * p + g) * kCols + c)];
  }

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
  std::vector<BlockHandle> weak_h_;  // per element, (order + 1) × kWeakRows × order × kCols
  std::vector<int> weak_first_;
  std::vector<std::array<std::array<BlockHandle, kCols>, kVelocityRows>> vel_h_;  // per point
  BlockHandle h_root_force_, h_root_moment_, h_tip_pos_, h_tip_rot_, h_tip_follow_f_, h_tip_follow_m_;
  std::optional<ArticulatedRoot> root_;
  std::vector<Eigen::Matrix<double, 6, 1>> external_;
  double psi_offset_ = 0.0;

  // Precomputed load placement.
  struct PlacedPointLoad {
    int element = -1;           // for loads off the tip/root: the element carrying them
    std::vector<double> test;   // N_k(ξ), k = 0..p (onto test functions first_point + k)
    std::vector<double> trial;  // ℓ_g(ξ): the rotation at the station, for follower loads
    Eigen::Matrix3d Cab = Eigen::Matrix3d::Identity();  // undeformed frame at the station
    bool tip = false, root = false;
  };
  std::vector<PlacedPointLoad> placed_;
  // Quadrature of distributed loads: order + 1 Gauss points per element (exact for N_k × linear loads).
  struct LoadQuadrature {
    int nq = 0;
    std::vector<double> xi, w, N, L;  // N: nq × (p + 1), L (ℓ_g): nq × p
  };
  std::vector<LoadQuadrature> load_quad_;  // by order
  // Workspace (no allocation inside evaluate).
  std::vector<BeamElementStates<double>> ws_states_;
  std::vector<BeamPointOutputs<double>> ws_out_;
  std::vector<BeamPointJacobian> ws_jac_;
  std::vector<Eigen::Matrix<double, 6, 1>> ws_loads_;
};

}  // namespace rotorsim
