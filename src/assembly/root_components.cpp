#include "rotorsim/assembly/root_components.hpp"

#include <unsupported/Eigen/AutoDiff>

namespace rotorsim {

namespace {

using Derivs = Eigen::Matrix<double, 13, 1>;
using AD = Eigen::AutoDiffScalar<Derivs>;
constexpr int kQ = 0, kT = 3, kF = 4, kM = 7, kS = 10;  // derivative directions: q (3), T, F̂, M̂, s (3)

/// The hub's residual parts at (x, ẋ), differentiated over (q, T, F̂, M̂, s); ẋ = c x + b gives ∂ẋ/∂x = c.
ArticulatedRootResidual<AD> hubResidualAD(const ArticulatedRoot& a, const SwashplatePort& port,
                                          const ComponentContext& ctx, const BladeRootPorts& ports,
                                          int hinges, int link, const Eigen::VectorXd& x,
                                          const Eigen::VectorXd& xdot) {
  Vec3<AD> C, Cdot;
  if (port.active) {
    Vec3<AD> s, sd;
    for (int k = 0; k < 3; ++k) {
      s(k) = AD(port.s(k), 13, kS + k);
      sd(k) = AD(port.sdot(k), Derivs::Zero());
      sd(k).derivatives()(kS + k) = ctx.c;
    }
    a.drive.lowerEndOnPlate<AD>(ctx.psi, ctx.omega, s, sd, C, Cdot);
  } else {
    Eigen::Vector3d c0, cd0;
    a.drive.lowerEnd(ctx.psi, ctx.omega, c0, cd0);
    for (int k = 0; k < 3; ++k) {
      C(k) = AD(c0(k), Derivs::Zero());
      Cdot(k) = AD(cd0(k), Derivs::Zero());
    }
  }
  std::array<AD, kMaxHinges> q, qd;
  for (int k = 0; k < kMaxHinges; ++k) {
    if (k < a.n_hinges) {
      q[k] = AD(x(hinges + k), 13, kQ + k);
      qd[k] = AD(xdot(hinges + k), Derivs::Zero());
      qd[k].derivatives()(kQ + k) = ctx.c;
    } else {
      q[k] = AD(0.0, Derivs::Zero());
      qd[k] = AD(0.0, Derivs::Zero());
    }
  }
  const AD T = link >= 0 ? AD(x(link), 13, kT) : AD(0.0, Derivs::Zero());
  Vec3<AD> F, M;
  for (int k = 0; k < 3; ++k) {
    F(k) = AD(x(ports.root_force + k), 13, kF + k);
    M(k) = AD(x(ports.root_moment + k), 13, kM + k);
  }
  return articulatedRootResidual<AD>(a, q, qd, T, F, M, C, Cdot);
}

}  // namespace

struct HubEvaluation {
  ArticulatedRootResidual<AD> res;
};

// ---- hinge chain ---------------------------------------------------------------------------------------

HingeChainComponent::HingeChainComponent(const ArticulatedRoot& root, const BladeRootPorts& ports,
                                         SwashplatePort& port)
    : root_(root), ports_(ports), port_(port), ws_(std::make_unique<HubEvaluation>()) {}

HingeChainComponent::~HingeChainComponent() = default;

void HingeChainComponent::layout(UnknownMap& map, const ComponentScales& scales) {
  const int n = root_.n_hinges;
  std::vector<std::string> names;
  static const char* kinds[3] = {"flap", "lag", "pitch"};
  for (int k = 0; k < n; ++k)
    names.push_back(std::string(kinds[static_cast<int>(root_.hinges[static_cast<std::size_t>(k)].kind)]) +
                    " hinge angle");
  off_ = map.add("hinge angles", n, names);
  map.rowScale().segment(off_, n).setConstant(scales.force * scales.length);
  map.colScale().segment(off_, n).setConstant(1.0);
  for (int k = 0; k < n; ++k) {
    const bool damped = root_.hinges[static_cast<std::size_t>(k)].damper != 0.0 ||
                        (root_.has_link && root_.c_pl != 0.0 && k + 1 <= root_.horn_body);
    map.differentialMask()(off_ + k) = damped ? 1.0 : 0.0;
    map.errorControlMask()(off_ + k) = damped ? 1.0 : 0.0;
  }
  port_.hinge_row = off_;
  port_.n_hinges = n;
}

void HingeChainComponent::declarePattern(BlockSparseMatrix& jac) const {
  const int n = root_.n_hinges;
  if (n == 0) return;
  jac.declareBlock(ports_.root_position_row, off_, 3, n);
  jac.declareBlock(ports_.root_rotation_row, off_, 3, n);
  jac.declareBlock(off_, ports_.root_force, n, 3);
  jac.declareBlock(off_, ports_.root_moment, n, 3);
  jac.declareBlock(off_, off_, n, n);
  if (link_ >= 0) jac.declareBlock(off_, link_, n, 1);
}

void HingeChainComponent::bindHandles(const BlockSparseMatrix& jac) {
  const int n = root_.n_hinges;
  if (n == 0) return;
  h_pos_q_ = jac.blockHandle<3>(ports_.root_position_row, off_, 3, n);
  h_rot_q_ = jac.blockHandle<3>(ports_.root_rotation_row, off_, 3, n);
  h_q_F_ = jac.blockHandle<3>(off_, ports_.root_force, n, 3);
  h_q_M_ = jac.blockHandle<3>(off_, ports_.root_moment, n, 3);
  h_q_q_ = jac.blockHandle<3>(off_, off_, n, n);
  if (link_ >= 0) h_q_T_ = jac.blockHandle<1>(off_, link_, n, 1);
}

void HingeChainComponent::evaluate(const ComponentContext& ctx, const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& xdot, Eigen::VectorXd& r, BlockSparseMatrix& jac) {
  const int n = root_.n_hinges;
  ws_->res = hubResidualAD(root_, port_, ctx, ports_, off_, link_, x, xdot);
  const auto& res = ws_->res;
  const Vec3<AD> rot = rodrigues::compose<AD>(res.rot_root, ctx.rel_root.cast<AD>());
  Eigen::Matrix<double, 3, 13> dpos, drot, dhinge;
  for (int k = 0; k < 3; ++k) {
    r(ports_.root_position_row + k) += res.u_root(k).value();
    r(ports_.root_rotation_row + k) += rot(k).value();
    if (k < n) r(off_ + k) += res.hinge(k).value();
    dpos.row(k) = res.u_root(k).derivatives().transpose();
    drot.row(k) = rot(k).derivatives().transpose();
    dhinge.row(k) = res.hinge(k).derivatives().transpose();
  }
  if (!ctx.want_jacobian || n == 0) return;
  jac.add(h_pos_q_, dpos.middleCols<3>(kQ));
  jac.add(h_rot_q_, drot.middleCols<3>(kQ));
  jac.add(h_q_q_, dhinge.middleCols<3>(kQ));
  jac.add(h_q_F_, dhinge.middleCols<3>(kF));
  jac.add(h_q_M_, dhinge.middleCols<3>(kM));
  if (link_ >= 0) jac.add(h_q_T_, dhinge.middleCols<1>(kT));
  if (port_.active) port_.dhinge_ds = dhinge.middleCols<3>(kS);
}

// ---- pitch link ----------------------------------------------------------------------------------------

void PitchLinkComponent::layout(UnknownMap& map, const ComponentScales& scales) {
  off_ = map.add("pitch link", 1, {"pitch link tension"});
  map.rowScale()(off_) = scales.force;
  map.colScale()(off_) = scales.force;
  port_.link_row = off_;
}

void PitchLinkComponent::declarePattern(BlockSparseMatrix& jac) const {
  if (root_.n_hinges > 0) jac.declareBlock(off_, hinges_, 1, root_.n_hinges);
  jac.declareBlock(off_, off_, 1, 1);
}

void PitchLinkComponent::bindHandles(const BlockSparseMatrix& jac) {
  if (root_.n_hinges > 0) h_T_q_ = jac.blockHandle<3>(off_, hinges_, 1, root_.n_hinges);
  h_T_T_ = jac.blockHandle<1>(off_, off_, 1, 1);
}

void PitchLinkComponent::evaluate(const ComponentContext& ctx, const Eigen::VectorXd& x,
                                  const Eigen::VectorXd& /*xdot: read by the hinge chain's evaluation*/,
                                  Eigen::VectorXd& r, BlockSparseMatrix& jac) {
  const auto& res = chain_.lastEvaluation().res;
  r(off_) += res.link.value();
  if (port_.active) {
    // generalized force of the link on the plate: the link pulls C toward P with T e; the plate moves C
    // vertically by g·δs, so Q = T e_z g(ψ_C)
    const Eigen::Vector3d g = root_.drive.plateGradient(ctx.psi);
    const AD tz = res.e(2) * AD(x(off_), 13, kT);
    Eigen::Matrix<double, 1, 13> dtz = tz.derivatives().transpose();
    port_.Q = tz.value() * g;
    if (ctx.want_jacobian) {
      port_.dQ_dq = g * dtz.middleCols<3>(kQ);
      port_.dQ_dT = g * dtz(kT);
      port_.dQ_ds = g * dtz.middleCols<3>(kS);
    }
  }
  if (!ctx.want_jacobian) return;
  const Eigen::Matrix<double, 1, 13> d = res.link.derivatives().transpose();
  if (root_.n_hinges > 0) jac.add(h_T_q_, d.middleCols<3>(kQ));
  jac.add(h_T_T_, d.middleCols<1>(kT));
  if (port_.active) port_.dlink_ds = d.middleCols<3>(kS);
}

}  // namespace rotorsim
