#include "rotorsim/assembly/beam_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rotorsim/assembly/root_components.hpp"

namespace rotorsim {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

int rowGroupOfElementRow(int i, int row) {
  switch (row) {
    case kForceM: return 6 * i + 0;
    case kMomentM: return 6 * i + 1;
    case kPosM: return 6 * i + 2;
    case kRotM: return 6 * i + 3;
    case kForceP: return 6 * (i + 1) + 0;
    case kMomentP: return 6 * (i + 1) + 1;
    case kPosP: return 6 * (i + 1) + 2;
    case kRotP: return 6 * (i + 1) + 3;
    case kFP: return 6 * i + 4;
    default: return 6 * i + 5;  // kFH
  }
}

/// Distributed load per length at (r, ψ): bilinear in r and periodic ψ; zero outside the r range.
Vec6 sampleDistributed(const DistributedLoad& d, double r, double psi) {
  const auto& rr = d.r_m;
  if (rr.empty() || r < rr.front() - 1e-12 || r > rr.back() + 1e-12) return Vec6::Zero();
  const int nr = static_cast<int>(rr.size());
  const int np = std::max<int>(1, static_cast<int>(d.psi_rad.size()));
  int ir = 0;
  double wr = 0.0;
  if (nr > 1) {
    ir = static_cast<int>(std::upper_bound(rr.begin(), rr.end(), r) - rr.begin()) - 1;
    ir = std::clamp(ir, 0, nr - 2);
    wr = std::clamp((r - rr[ir]) / (rr[ir + 1] - rr[ir]), 0.0, 1.0);
  }
  auto at = [&](int a, int b) -> Vec6 { return d.values[static_cast<std::size_t>(a * np + b)]; };
  auto alongR = [&](int b) -> Vec6 {
    return nr > 1 ? Vec6((1.0 - wr) * at(ir, b) + wr * at(ir + 1, b)) : at(0, b);
  };
  if (np == 1) return alongR(0);
  const double two_pi = 2.0 * M_PI;
  double p = std::fmod(psi, two_pi);
  if (p < 0) p += two_pi;
  const auto& ps = d.psi_rad;
  // find the bracketing pair, wrapping from the last to the first azimuth + 2π
  int ia = np - 1, ib = 0;
  double pa = ps[np - 1] - two_pi, pb = ps[0];
  for (int k = 0; k < np; ++k) {
    if (ps[k] > p) {
      ib = k;
      pb = ps[k];
      ia = k == 0 ? np - 1 : k - 1;
      pa = k == 0 ? ps[np - 1] - two_pi : ps[k - 1];
      break;
    }
    if (k == np - 1) {
      ia = np - 1;
      pa = ps[np - 1];
      ib = 0;
      pb = ps[0] + two_pi;
    }
  }
  const double wp = pb > pa ? (p - pa) / (pb - pa) : 0.0;
  return (1.0 - wp) * alongR(ia) + wp * alongR(ib);
}

}  // namespace

BeamSystem::BeamSystem(BeamModel model, double omega_rad_s, TimeFunction omega_function,
                       std::vector<PointLoad> point_loads, std::vector<DistributedLoad> distributed_loads,
                       std::optional<ArticulatedRoot> root, double psi_offset)
    : model_(std::move(model)), omega0_(omega_rad_s), omega_fn_(std::move(omega_function)),
      point_loads_(std::move(point_loads)), dist_loads_(std::move(distributed_loads)), root_(std::move(root)),
      psi_offset_(psi_offset) {
  if (model_.n < 1) throw std::invalid_argument("BeamSystem needs at least one element");
  rbar_.assign(model_.n + 1, Eigen::Matrix3d::Identity());
  rel_.assign(model_.n + 1, Eigen::Vector3d::Zero());
  for (const auto& pl : point_loads_) {
    PlacedPointLoad p;
    if (pl.at == PointLoad::At::Tip) {
      p.tip = true;
      p.nodes = {NodalWeight{model_.n, 1.0}, NodalWeight{model_.n, 0.0}};
      p.element = model_.n - 1;
    } else if (pl.at == PointLoad::At::Root) {
      p.root = true;
      p.nodes = {NodalWeight{0, 1.0}, NodalWeight{0, 0.0}};
      p.element = 0;
    } else {
      int e;
      double xi;
      model_.locate(pl.r_m - model_.root_radius, e, xi);
      p.nodes = {NodalWeight{e, 1.0 - xi}, NodalWeight{e + 1, xi}};
      p.element = e;
    }
    placed_.push_back(p);
  }
  buildLayout();
  buildPattern();
}

void BeamSystem::buildPattern() {
  const int n = model_.n;
  jac_.resize(map_.size());
  for (int i = 0; i < n; ++i)
    for (int row = 0; row < kRows; ++row)
      for (int col = 0; col < kCols; ++col)
        if (beamElementBlockUsed(row, col)) jac_.declare(rowGroupOfElementRow(i, row), 2 + 6 * i + col);
  jac_.declare(0, 0);
  jac_.declare(1, 1);
  jac_.declare(6 * n + 2, 6 * n + 2);
  jac_.declare(6 * n + 3, 6 * n + 3);
  jac_.declare(6 * n + 0, 6 * n + 3);  // follower tip force/moment depend on θ̂
  jac_.declare(6 * n + 1, 6 * n + 3);
  for (const auto& c : components_) c->declarePattern(jac_);
  jac_.finalize();
  for (const auto& c : components_) c->bindHandles(jac_);
  eh_.resize(n);
  for (int i = 0; i < n; ++i)
    for (int row = 0; row < kRows; ++row)
      for (int col = 0; col < kCols; ++col)
        if (beamElementBlockUsed(row, col))
          eh_[i].h[row][col] = jac_.handle(rowGroupOfElementRow(i, row), 2 + 6 * i + col);
  h_root_force_ = jac_.handle(0, 0);
  h_root_moment_ = jac_.handle(1, 1);
  h_tip_pos_ = jac_.handle(6 * n + 2, 6 * n + 2);
  h_tip_rot_ = jac_.handle(6 * n + 3, 6 * n + 3);
  h_tip_follow_f_ = jac_.handle(6 * n + 0, 6 * n + 3);
  h_tip_follow_m_ = jac_.handle(6 * n + 1, 6 * n + 3);
}

void BeamSystem::buildLayout() {
  const int n = model_.n;
  const double L = model_.length;
  const double mu = std::max(model_.max_mass_per_length, 1e-12);
  // Force scale of the residual rows and of F: the load level (centrifugal, applied point and distributed
  // loads); the bending stiffness over L² (the force that bends the beam by a radian) only when there is no
  // load, since for a very stiff blade it would put real loads below Newton's tolerance.
  double f_ref = mu * omega0_ * omega0_ * L * L;
  for (const auto& pl : point_loads_) f_ref = std::max({f_ref, pl.force_N.norm(), pl.moment_Nm.norm() / L});
  for (const auto& d : dist_loads_)
    for (const auto& v : d.values) f_ref = std::max({f_ref, v.head<3>().norm() * L, v.tail<3>().norm()});
  if (!(f_ref > 0.0)) f_ref = model_.max_bending_stiffness / (L * L);
  f_ref = std::max(f_ref, 1e-9);
  const double v_ref = std::max(std::abs(omega0_) * L, std::sqrt(f_ref / mu));
  double i_max = 1e-12;
  for (const auto& e : model_.el)
    i_max = std::max(i_max, e.Mass.bottomRightCorner<3, 3>().diagonal().maxCoeff());
  const double p_ref = mu * v_ref, h_ref = std::max(i_max * v_ref / L, 1e-300);

  // The beam core's slices: F̂, M̂, elements, û, θ̂ (elementState() etc. assume this order).
  auto named = [](const std::string& prefix) {
    std::vector<std::string> v;
    for (int k = 1; k <= 3; ++k) v.push_back(prefix + std::to_string(k));
    return v;
  };
  map_.add("root force", 3, named("root force F"));
  map_.add("root moment", 3, named("root moment M"));
  static const char* groups[6] = {"u", "theta", "F", "M", "P", "H"};
  for (int i = 0; i < n; ++i) {
    std::vector<std::string> v;
    for (int g = 0; g < 6; ++g)
      for (int k = 1; k <= 3; ++k)
        v.push_back("element " + std::to_string(i + 1) + " " + groups[g] + std::to_string(k));
    map_.add("element " + std::to_string(i + 1), 18, v);
  }
  tip_ = map_.add("tip displacement", 3, named("tip displacement u"));
  map_.add("tip rotation", 3, named("tip rotation theta"));

  // Equations of the beam core: node j (force, moment, position, rotation), element j (f_P, f_H).
  Eigen::VectorXd& rs = map_.rowScale();
  Eigen::VectorXd& cs = map_.colScale();
  Eigen::VectorXd& dm = map_.differentialMask();
  for (int j = 0; j <= n; ++j) {
    rs.segment<3>(3 * (6 * j + 0)).setConstant(f_ref);
    rs.segment<3>(3 * (6 * j + 1)).setConstant(f_ref * L);
    rs.segment<3>(3 * (6 * j + 2)).setConstant(L);
    rs.segment<3>(3 * (6 * j + 3)).setConstant(1.0);
    if (j < n) {
      rs.segment<3>(3 * (6 * j + 4)).setConstant(v_ref);
      rs.segment<3>(3 * (6 * j + 5)).setConstant(v_ref / L);
    }
  }
  cs.segment<3>(rootForce()).setConstant(f_ref);
  cs.segment<3>(rootMoment()).setConstant(f_ref * L);
  const double gs[6] = {L, 1.0, f_ref, f_ref * L, p_ref, h_ref};
  for (int i = 0; i < n; ++i)
    for (int g = 0; g < 6; ++g) {
      cs.segment<3>(elementState(i, g)).setConstant(gs[g]);
      if (g == 0 || g == 1 || g == 4 || g == 5) dm.segment<3>(elementState(i, g)).setOnes();
      // the momenta of shear-rigid beams behave like index-2 variables: u, θ only in the error test
      if (g == 0 || g == 1) map_.errorControlMask().segment<3>(elementState(i, g)).setOnes();
    }
  cs.segment<3>(tipDisplacement()).setConstant(L);
  cs.segment<3>(tipRotation()).setConstant(1.0);

  // The root components.
  BladeRootPorts ports;
  ports.root_force = rootForce();
  ports.root_moment = rootMoment();
  ports.root_position_row = 3 * 2;
  ports.root_rotation_row = 3 * 3;
  const ComponentScales sc{f_ref, L};
  if (!root_) {
    components_.push_back(std::make_unique<ClampComponent>(ports));
  } else {
    auto hinge = std::make_unique<HingeChainComponent>(*root_, ports, port_);
    hinge->layout(map_, sc);
    hinges_ = hinge->offset();
    if (root_->has_link) {
      hinge->setLinkOffset(map_.size());  // the link's slice comes next
      auto link = std::make_unique<PitchLinkComponent>(*root_, *hinge, port_);
      link->layout(map_, sc);
      link_ = link->offset();
      hinge->setLinkOffset(link_);
      components_.push_back(std::move(hinge));
      components_.push_back(std::move(link));
    } else {
      components_.push_back(std::move(hinge));
    }
  }
}

BeamElementStates<double> BeamSystem::gather(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                             int i) const {
  BeamElementStates<double> s;
  const int o = elementState(i, 0);
  s.u = x.segment<3>(o);
  s.th = x.segment<3>(o + 3);
  s.F = x.segment<3>(o + 6);
  s.M = x.segment<3>(o + 9);
  s.P = x.segment<3>(o + 12);
  s.H = x.segment<3>(o + 15);
  s.du = xd.segment<3>(o);
  s.dth = xd.segment<3>(o + 3);
  s.dP = xd.segment<3>(o + 12);
  s.dH = xd.segment<3>(o + 15);
  return s;
}

void BeamSystem::evaluate(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double c,
                          Eigen::VectorXd& r, bool want_jacobian) {
  const int n = model_.n;
  r.setZero();
  if (want_jacobian) jac_.setZero();
  const double om = omega(t);
  auto rowAt = [&](int group) { return r.segment<3>(3 * group); };

  for (int i = 0; i < n; ++i) {
    const auto& p = model_.el[i];
    const auto s = gather(x, xdot, i);
    const auto o = beamElementResidual<double>(p, rbar_[i], s, om);
    const Eigen::Vector3d& rel_right = rel_[i + 1];
    rowAt(6 * i + 0) += o.force_m;
    rowAt(6 * i + 1) += o.moment_m;
    rowAt(6 * i + 2) -= o.pos_m;
    rowAt(6 * i + 3) -= o.rot_m;
    rowAt(6 * (i + 1) + 0) += o.force_p;
    rowAt(6 * (i + 1) + 1) += o.moment_p;
    rowAt(6 * (i + 1) + 2) += o.pos_p;
    rowAt(6 * (i + 1) + 3) += rodrigues::compose<double>(o.rot_p, rel_right);
    rowAt(6 * i + 4) += o.fP;
    rowAt(6 * i + 5) += o.fH;
    if (want_jacobian) {
      beamElementJacobian(p, rbar_[i], s, om, c, ej_);
      const Mat3<double> dcomp = rodrigues::dcompose_da(o.rot_p, rel_right);
      for (int row = 0; row < kRows; ++row)
        for (int col = 0; col < kCols; ++col) {
          if (!beamElementBlockUsed(row, col)) continue;
          const auto& b = ej_.J[row][col];
          const auto& h = eh_[i].h[row][col];
          if (row == kPosM || row == kRotM)
            jac_.add(h, -b);
          else if (row == kRotP)
            jac_.add(h, dcomp * b);
          else
            jac_.add(h, b);
        }
    }
  }
  // Root: F̂, M̂ close the nodal equilibrium. Clamped: û_root = 0 and the root rotation is the identity;
  // articulated: the hinge chain gives them (evaluateRoot).
  rowAt(0) += x.segment<3>(rootForce());
  rowAt(1) += x.segment<3>(rootMoment());
  {
    ComponentContext ctx;
    ctx.t = t;
    ctx.omega = om;
    ctx.psi = bladeAzimuth(t);
    ctx.c = c;
    ctx.rel_root = rel_[0];
    ctx.want_jacobian = want_jacobian;
    for (const auto& comp : components_) comp->evaluate(ctx, x, xdot, r, jac_);
  }
  // Tip: free end, û and θ̂ unknown.
  rowAt(6 * n + 2) -= x.segment<3>(tipDisplacement());
  rowAt(6 * n + 3) -= x.segment<3>(tipRotation());
  if (want_jacobian) {
    jac_.addIdentity(h_root_force_, 1.0);
    jac_.addIdentity(h_root_moment_, 1.0);
    jac_.addIdentity(h_tip_pos_, -1.0);
    jac_.addIdentity(h_tip_rot_, -1.0);
  }

  // Loads handed in by other modules (aerodynamics).
  for (std::size_t j = 0; j < external_.size(); ++j) {
    rowAt(6 * static_cast<int>(j) + 0) -= load_scale_ * external_[j].head<3>();
    rowAt(6 * static_cast<int>(j) + 1) -= load_scale_ * external_[j].tail<3>();
  }
  // Applied point loads.
  const Eigen::Vector3d th_tip = x.segment<3>(tipRotation());
  for (std::size_t k = 0; k < point_loads_.size(); ++k) {
    const auto& pl = point_loads_[k];
    const auto& pp = placed_[k];
    const double g = load_scale_ * pl.time_function(t);
    if (g == 0.0) continue;
    Eigen::Vector3d Fa = g * pl.force_N, Ma = g * pl.moment_Nm;
    Mat3<double> Hf = Mat3<double>::Zero();
    BlockHandle hf, hm;
    const bool follower = pl.frame == LoadFrame::B;
    if (follower) {
      Mat3<double> C;
      if (pp.tip) {
        C = rodrigues::rotation<double>(th_tip) * rbar_[n] * model_.Cab_tip;
        Hf = rodrigues::H<double>(th_tip);
      } else if (pp.root) {
        C = model_.Cab_root;
      } else {
        const Eigen::Vector3d th = x.segment<3>(elementState(pp.element, 1));
        C = rodrigues::rotation<double>(th) * rbar_[pp.element] * model_.el[pp.element].Cab;
        Hf = rodrigues::H<double>(th);
      }
      Fa = C * Fa;
      Ma = C * Ma;
    }
    for (const auto& nw : pp.nodes) {
      if (nw.w == 0.0) continue;
      rowAt(6 * nw.node + 0) -= nw.w * Fa;
      rowAt(6 * nw.node + 1) -= nw.w * Ma;
      if (want_jacobian && follower && !pp.root) {
        // ∂(−w C v)/∂θ = w (C v)~ H
        if (pp.tip) {
          jac_.add(h_tip_follow_f_, nw.w * skew(Fa) * Hf);
          jac_.add(h_tip_follow_m_, nw.w * skew(Ma) * Hf);
        } else {
          const int e = pp.element;
          const bool left = nw.node == e;
          jac_.add(eh_[e].h[left ? kForceM : kForceP][kTh], nw.w * skew(Fa) * Hf);
          jac_.add(eh_[e].h[left ? kMomentM : kMomentP][kTh], nw.w * skew(Ma) * Hf);
        }
      }
    }
  }

  // Distributed loads: consistent nodal loads ∫ N∓ f dx with 2-point Gauss quadrature per element.
  if (!dist_loads_.empty()) {
    const double psi = bladeAzimuth(t);
    const double gp = 0.5 / std::sqrt(3.0);
    for (const auto& d : dist_loads_) {
      const double g = load_scale_ * d.time_function(t);
      if (g == 0.0) continue;
      for (int i = 0; i < n; ++i) {
        const auto& p = model_.el[i];
        Vec6 fl = Vec6::Zero(), fr = Vec6::Zero();
        for (int q = -1; q <= 1; q += 2) {
          const double xi = 0.5 + q * gp;
          const Vec6 f = sampleDistributed(d, model_.root_radius + model_.node_x[i] + xi * p.h, psi);
          fl += (0.5 * p.h * (1.0 - xi) * g) * f;
          fr += (0.5 * p.h * xi * g) * f;
        }
        if (d.frame == LoadFrame::B) {
          const Eigen::Vector3d th = x.segment<3>(elementState(i, 1));
          const Mat3<double> C = rodrigues::rotation<double>(th) * rbar_[i] * p.Cab;
          const Mat3<double> Hf = rodrigues::H<double>(th);
          for (Vec6* f : {&fl, &fr}) {
            f->head<3>() = C * f->head<3>();
            f->tail<3>() = C * f->tail<3>();
          }
          if (want_jacobian) {
            jac_.add(eh_[i].h[kForceM][kTh], skew(Eigen::Vector3d(fl.head<3>())) * Hf);
            jac_.add(eh_[i].h[kMomentM][kTh], skew(Eigen::Vector3d(fl.tail<3>())) * Hf);
            jac_.add(eh_[i].h[kForceP][kTh], skew(Eigen::Vector3d(fr.head<3>())) * Hf);
            jac_.add(eh_[i].h[kMomentP][kTh], skew(Eigen::Vector3d(fr.tail<3>())) * Hf);
          }
        }
        rowAt(6 * i + 0) -= fl.head<3>();
        rowAt(6 * i + 1) -= fl.tail<3>();
        rowAt(6 * (i + 1) + 0) -= fr.head<3>();
        rowAt(6 * (i + 1) + 1) -= fr.tail<3>();
      }
    }
  }
}

ArticulatedRootResidual<double> BeamSystem::rootState(double t, const Eigen::VectorXd& x,
                                                      const Eigen::VectorXd& xdot) const {
  const ArticulatedRoot& a = *root_;
  Eigen::Vector3d C, Cdot;
  linkLowerEnd(t, C, Cdot);
  std::array<double, kMaxHinges> q{0.0, 0.0, 0.0}, qd{0.0, 0.0, 0.0};
  for (int k = 0; k < a.n_hinges; ++k) {
    q[k] = x(hingeAngles() + k);
    qd[k] = xdot(hingeAngles() + k);
  }
  return articulatedRootResidual<double>(a, q, qd, link_ >= 0 ? x(linkTension()) : 0.0,
                                         Eigen::Vector3d(x.segment<3>(rootForce())),
                                         Eigen::Vector3d(x.segment<3>(rootMoment())), C, Cdot);
}

void BeamSystem::linkLowerEnd(double t, Eigen::Vector3d& C, Eigen::Vector3d& Cdot) const {
  if (!root_) {
    C.setZero();
    Cdot.setZero();
    return;
  }
  if (port_.active)
    root_->drive.lowerEndOnPlate<double>(bladeAzimuth(t), omega(t), port_.s, port_.sdot, C, Cdot);
  else
    root_->drive.lowerEnd(bladeAzimuth(t), omega(t), C, Cdot);
}

void BeamSystem::hubLoads(double t, const Eigen::VectorXd& x, Eigen::Vector3d& F, Eigen::Vector3d& M) const {
  const Eigen::Vector3d Fr = x.segment<3>(rootForce()), Mr = x.segment<3>(rootMoment());
  if (!root_) {  // clamped at the beam root
    F = Fr;
    M = Mr + model_.root_point.cross(Fr);
    return;
  }
  const auto st = rootState(t, x, Eigen::VectorXd::Zero(size()));
  const Eigen::Vector3d rr = root_->root_point + st.u_root;
  F = Fr + st.f_link;
  M = Mr + rr.cross(Fr) + st.r_P.cross(st.f_link);
}

Eigen::VectorXd BeamSystem::undeformedState(double t, bool centrifugal_tension) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(size());
  const Eigen::Vector3d om(0.0, 0.0, omega(t));
  if (centrifugal_tension) {
    // T(x) = ∫_x^L μ Ω² r dr, midpoint rule per element; F̂ = T(0) along the blade axis.
    double outboard = 0.0;
    for (int i = model_.n - 1; i >= 0; --i) {
      const auto& p = model_.el[i];
      const double w = p.Mass(0, 0) * om(2) * om(2) * p.h * p.r_centre;
      x(elementState(i, 2)) = outboard + 0.5 * w;
      outboard += w;
    }
    x.segment<3>(rootForce()) = outboard * model_.Cab_root.col(0);
  }
  for (int i = 0; i < model_.n; ++i) {
    const auto& p = model_.el[i];
    // θ such that R(θ) R̄ = Δ (references are the identity unless rebased)
    Eigen::Vector3d th = Eigen::Vector3d::Zero();
    rodrigues::fromMatrix(rbar_[i].transpose(), th);
    const Mat3<double> Ca = p.Cab;
    Vec6 vw;
    vw << Ca.transpose() * om.cross(p.r0), Ca.transpose() * om;
    const Vec6 ph = p.Mass * vw;
    x.segment<3>(elementState(i, 1)) = th;
    x.segment<3>(elementState(i, 4)) = ph.head<3>();
    x.segment<3>(elementState(i, 5)) = ph.tail<3>();
  }
  Eigen::Vector3d th = Eigen::Vector3d::Zero();
  rodrigues::fromMatrix(rbar_[model_.n].transpose(), th);
  x.segment<3>(tipRotation()) = th;
  return x;
}

void BeamSystem::updateRelativeReferences() {
  const int n = model_.n;
  auto rel = [](const Eigen::Matrix3d& m) {
    Eigen::Vector3d v;
    if (!rodrigues::fromMatrix(m, v, 1e-6))
      throw std::runtime_error("adjacent element reference rotations differ by 180 degrees");
    return v;
  };
  rel_[0] = rel(rbar_[0].transpose());
  for (int j = 1; j < n; ++j) rel_[j] = rel(rbar_[j - 1] * rbar_[j].transpose());
  rel_[n] = rel(rbar_[n - 1] * rbar_[n].transpose());
}

std::string BeamSystem::unknownName(int i) const { return map_.unknownName(i); }

void BeamSystem::setReferences(const std::vector<Eigen::Matrix3d>& refs) {
  if (refs.size() != rbar_.size()) throw std::invalid_argument("BeamSystem::setReferences: wrong count");
  rbar_ = refs;
  updateRelativeReferences();
}

int BeamSystem::rebase(Eigen::VectorXd& x, const std::vector<Eigen::VectorXd*>& history, double threshold) {
  int moved = 0;
  auto move = [&](int offset, Eigen::Matrix3d& ref) {
    const Eigen::Vector3d th = x.segment<3>(offset);
    if (th.norm() <= threshold) return;
    ref = rodrigues::rotation<double>(th) * ref;
    for (Eigen::VectorXd* h : history) {
      const Eigen::Vector3d old = h->segment<3>(offset);
      h->segment<3>(offset) = rodrigues::compose<double>(old, Eigen::Vector3d(-th));
    }
    x.segment<3>(offset).setZero();
    ++moved;
  };
  for (int i = 0; i < model_.n; ++i) move(elementState(i, 1), rbar_[i]);
  move(tipRotation(), rbar_[model_.n]);
  if (moved) updateRelativeReferences();
  return moved;
}

double BeamSystem::maxRelativeRotation(const Eigen::VectorXd& x) const {
  double m = x.segment<3>(tipRotation()).norm();
  for (int i = 0; i < model_.n; ++i) m = std::max(m, x.segment<3>(elementState(i, 1)).norm());
  return m;
}

Eigen::Matrix3d BeamSystem::elementRotation(const Eigen::VectorXd& x, int i) const {
  return rodrigues::rotation<double>(Eigen::Vector3d(x.segment<3>(elementState(i, 1)))) * rbar_[i];
}

Eigen::Matrix3d BeamSystem::tipRotationMatrix(const Eigen::VectorXd& x) const {
  return rodrigues::rotation<double>(Eigen::Vector3d(x.segment<3>(tipRotation()))) * rbar_[model_.n];
}

}  // namespace rotorsim
