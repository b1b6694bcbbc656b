#include "rotorsim/assembly/root_components.hpp"

#include <type_traits>
#include <unsupported/Eigen/AutoDiff>

namespace rotorsim {

namespace {

using Derivs = Eigen::Matrix<double, 13, 1>;
using AD = Eigen::AutoDiffScalar<Derivs>;
constexpr int kQ = 0, kT = 3, kF = 4, kM = 7, kS = 10;  // derivative directions: q (3), T, F̂, M̂, s (3)

/// A scalar of the hub evaluation: AD seeds direction `dir` (−1: a constant), a double is the value.
template <class S>
S seed(double v, int dir) {
  if constexpr (std::is_same_v<S, double>) {
    (void)dir;
    return v;
  } else {
    return dir >= 0 ? S(v, 13, dir) : S(v, Derivs::Zero());
  }
}
/// ẋ of an unknown seeded in direction `dir`: ∂ẋ/∂x = c (ẋ = c x + b).
template <class S>
S seedRate(double v, int dir, double c) {
  if constexpr (std::is_same_v<S, double>) {
    (void)dir;
    (void)c;
    return v;
  } else {
    S r(v, Derivs::Zero());
    r.derivatives()(dir) = c;
    return r;
  }
}

/// The hub's residual parts at (x, ẋ); with S = AD differentiated over (q, T, F̂, M̂, s), with S = double
/// the values only (the residual-only evaluations of modified Newton: the same operations on the values).
template <class S>
ArticulatedRootResidual<S> hubResidual(const ArticulatedRoot& a, const SwashplatePort& port,
                                       const ComponentContext& ctx, const BladeRootPorts& ports, int hinges,
                                       int link, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot) {
  Vec3<S> C, Cdot;
  if (port.active) {
    Vec3<S> s, sd;
    for (int k = 0; k < 3; ++k) {
      s(k) = seed<S>(port.s(k), kS + k);
      sd(k) = seedRate<S>(port.sdot(k), kS + k, ctx.c);
    }
    a.drive.lowerEndOnPlate<S>(ctx.psi, ctx.omega, s, sd, C, Cdot);
  } else {
    Eigen::Vector3d c0, cd0;
    a.drive.lowerEnd(ctx.psi, ctx.omega, c0, cd0);
    for (int k = 0; k < 3; ++k) {
      C(k) = seed<S>(c0(k), -1);
      Cdot(k) = seed<S>(cd0(k), -1);
    }
  }
  std::array<S, kMaxHinges> q, qd;
  for (int k = 0; k < kMaxHinges; ++k) {
    if (k < a.n_hinges) {
      q[k] = seed<S>(x(hinges + k), kQ + k);
      qd[k] = seedRate<S>(xdot(hinges + k), kQ + k, ctx.c);
    } else {
      q[k] = seed<S>(0.0, -1);
      qd[k] = seed<S>(0.0, -1);
    }
  }
  const S T = link >= 0 ? seed<S>(x(link), kT) : seed<S>(0.0, -1);
  Vec3<S> F, M;
  for (int k = 0; k < 3; ++k) {
    F(k) = seed<S>(x(ports.root_force + k), kF + k);
    M(k) = seed<S>(x(ports.root_moment + k), kM + k);
  }
  return articulatedRootResidual<S>(a, q, qd, T, F, M, C, Cdot);
}

}  // namespace

struct HubEvaluation {
  ArticulatedRootResidual<AD> res;      // with derivatives (a Jacobian evaluation)
  ArticulatedRootResidual<double> val;  // values only
  bool derivatives = false;             // which one the last evaluation filled
  double link() const { return derivatives ? res.link.value() : val.link; }
  double linkDirectionZ() const { return derivatives ? res.e(2).value() : val.e(2); }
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
  ws_->derivatives = ctx.want_jacobian;
  if (!ctx.want_jacobian) {
    ws_->val = hubResidual<double>(root_, port_, ctx, ports_, off_, link_, x, xdot);
    const auto& v = ws_->val;
    const Vec3<double> rot = rodrigues::compose<double>(v.rot_root, ctx.rel_root);
    for (int k = 0; k < 3; ++k) {
      r(ports_.root_position_row + k) += v.u_root(k);
      r(ports_.root_rotation_row + k) += rot(k);
      if (k < n) r(off_ + k) += v.hinge(k);
    }
    return;
  }
  ws_->res = hubResidual<AD>(root_, port_, ctx, ports_, off_, link_, x, xdot);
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
  if (n == 0) return;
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
  const HubEvaluation& ev = chain_.lastEvaluation();
  r(off_) += ev.link();
  if (port_.active) {
    // generalized force of the link on the plate: the link pulls C toward P with T e; the plate moves C
    // vertically by g·δs, so Q = T e_z g(ψ_C)
    const Eigen::Vector3d g = root_.drive.plateGradient(ctx.psi);
    if (!ev.derivatives) {
      port_.Q = (ev.linkDirectionZ() * x(off_)) * g;
      return;
    }
    const AD tz = ev.res.e(2) * AD(x(off_), 13, kT);
    Eigen::Matrix<double, 1, 13> dtz = tz.derivatives().transpose();
    port_.Q = tz.value() * g;
    port_.dQ_dq = g * dtz.middleCols<3>(kQ);
    port_.dQ_dT = g * dtz(kT);
    port_.dQ_ds = g * dtz.middleCols<3>(kS);
  }
  if (!ev.derivatives) return;
  const auto& res = ev.res;
  const Eigen::Matrix<double, 1, 13> d = res.link.derivatives().transpose();
  if (root_.n_hinges > 0) jac.add(h_T_q_, d.middleCols<3>(kQ));
  jac.add(h_T_T_, d.middleCols<1>(kT));
  if (port_.active) port_.dlink_ds = d.middleCols<3>(kS);
}

}  // namespace rotorsim
