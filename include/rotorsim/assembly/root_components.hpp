// The components at a blade root (assembly/component.hpp): what closes the beam's root boundary.
//   ClampComponent      no unknowns: û_root = 0, R_root = Δ (adds to the root position/rotation equations).
//   HingeChainComponent the hinge angles q (one per hinge, hub outward) and their moment equations
//                       w_k·[M̂ + (r_root − c_k)×F̂ + (r_P − c_k)×f_link] − K_k q_k − C_k q̇_k = 0; it also
//                       gives the beam root position and rotation û_root(q), R_root(q)
//                       (hub/articulated_root).
//   PitchLinkComponent  the link tension T (1 unknown) and the link equation T − k_pl E − c_pl Ė = 0, the
//                       lower end C prescribed by the drive or, with a SwashplatePort, on the rotor's plate.
// The hub rows' Jacobian is forward-mode AD of articulatedRootResidual over (q, T, F̂, M̂, s), fixed size.
#pragma once
#include <memory>

#include "rotorsim/assembly/component.hpp"
#include "rotorsim/hub/articulated_root.hpp"

namespace rotorsim {

class ClampComponent final : public Component {
public:
  explicit ClampComponent(const BladeRootPorts& ports) : ports_(ports) {}
  std::string name() const override { return "clamp"; }
  void layout(UnknownMap&, const ComponentScales&) override {}
  void declarePattern(BlockSparseMatrix&) const override {}
  void bindHandles(const BlockSparseMatrix&) override {}
  void evaluate(const ComponentContext& ctx, const Eigen::VectorXd&, const Eigen::VectorXd&,
                Eigen::VectorXd& r, BlockSparseMatrix&) override {
    // û_root = 0 (nothing to add); root rotation: compose(0, r_{root,0}) = r_{root,0}
    r.segment<3>(ports_.root_rotation_row) += ctx.rel_root;
  }

private:
  BladeRootPorts ports_;
};

/// The hub's AD evaluation shared by the hinge chain (which evaluates it) and the pitch link (which reads
/// it; evaluated after the hinge chain), defined in the source file.
struct HubEvaluation;

class HingeChainComponent final : public Component {
public:
  /// `port` may be inactive (prescribed lower end).
  HingeChainComponent(const ArticulatedRoot& root, const BladeRootPorts& ports, SwashplatePort& port);
  ~HingeChainComponent() override;
  std::string name() const override { return "hinge chain"; }
  void layout(UnknownMap& map, const ComponentScales& scales) override;
  /// The link's tension unknown (set by the host once the link is laid out; −1: no link).
  void setLinkOffset(int off) { link_ = off; }
  void declarePattern(BlockSparseMatrix& jac) const override;
  void bindHandles(const BlockSparseMatrix& jac) override;
  void evaluate(const ComponentContext& ctx, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot,
                Eigen::VectorXd& r, BlockSparseMatrix& jac) override;
  int offset() const { return off_; }
  /// The hub residual and its derivatives at the last evaluation.
  const HubEvaluation& lastEvaluation() const { return *ws_; }

private:
  const ArticulatedRoot& root_;
  BladeRootPorts ports_;
  SwashplatePort& port_;
  int off_ = -1, link_ = -1;
  std::unique_ptr<HubEvaluation> ws_;
  BlockHandleN<3> h_pos_q_, h_rot_q_, h_q_F_, h_q_M_, h_q_q_;
  BlockHandleN<1> h_q_T_;
};

class PitchLinkComponent final : public Component {
public:
  /// The link reads the hub evaluation of `hinges` (evaluated first).
  PitchLinkComponent(const ArticulatedRoot& root, const HingeChainComponent& hinges, SwashplatePort& port)
      : root_(root), chain_(hinges), port_(port), hinges_(hinges.offset()) {}
  std::string name() const override { return "pitch link"; }
  void layout(UnknownMap& map, const ComponentScales& scales) override;
  void declarePattern(BlockSparseMatrix& jac) const override;
  void bindHandles(const BlockSparseMatrix& jac) override;
  void evaluate(const ComponentContext& ctx, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot,
                Eigen::VectorXd& r, BlockSparseMatrix& jac) override;
  int offset() const { return off_; }

private:
  const ArticulatedRoot& root_;
  const HingeChainComponent& chain_;
  SwashplatePort& port_;
  int hinges_ = -1, off_ = -1;
  BlockHandleN<3> h_T_q_;
  BlockHandleN<1> h_T_T_;
};

}  // namespace rotorsim
