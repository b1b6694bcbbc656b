#include "rotorsim/assembly/beam_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rotorsim/assembly/root_components.hpp"

namespace rotorsim {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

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
    } else if (pl.at == PointLoad::At::Root) {
      p.root = true;
    } else {
      // N_k(ξ) onto the element's test functions (for order 1: 1 − ξ and ξ on its nodes)
      double xi;
      model_.locate(pl.r_m - model_.root_radius, p.element, xi);
      const BeamElementSpan& e = model_.el[p.element];
      p.test.resize(static_cast<std::size_t>(e.order + 1));
      p.trial.resize(static_cast<std::size_t>(e.order));
      e.basis->testAt(xi, p.test.data());
      e.basis->trialAt(xi, p.trial.data());
      p.Cab = model_.sectionFrame(e.x_left + xi * e.h);
    }
    placed_.push_back(p);
  }
  load_quad_.resize(static_cast<std::size_t>(model_.max_order + 1));
  for (const auto& e : model_.el) {
    LoadQuadrature& q = load_quad_[static_cast<std::size_t>(e.order)];
    if (q.nq) continue;
    const int p = e.order;
    q.nq = p + 1;
    gaussLegendreRule(q.nq, q.xi, q.w);
    q.N.resize(static_cast<std::size_t>(q.nq * (p + 1)));
    q.L.resize(static_cast<std::size_t>(q.nq * p));
    for (int k = 0; k < q.nq; ++k) {
      e.basis->testAt(q.xi[k], &q.N[static_cast<std::size_t>(k * (p + 1))]);
      e.basis->trialAt(q.xi[k], &q.L[static_cast<std::size_t>(k * p)]);
    }
  }
  const int pmax = model_.max_order;
  ws_states_.resize(static_cast<std::size_t>(pmax));
  ws_out_.resize(static_cast<std::size_t>(pmax));
  ws_jac_.resize(static_cast<std::size_t>(pmax));
  ws_loads_.resize(static_cast<std::size_t>(pmax + 1));
  buildLayout();
  buildPattern();
}

void BeamSystem::buildPattern() {
  const int np = model_.points();
  jac_.resize(map_.size());
  weak_first_.assign(static_cast<std::size_t>(model_.n), 0);
  int count = 0;
  for (int e = 0; e < model_.n; ++e) {
    weak_first_[static_cast<std::size_t>(e)] = count;
    const int p = model_.el[e].order;
    count += (p + 1) * kWeakRows * p * kCols;
  }
  weak_h_.assign(static_cast<std::size_t>(count), BlockHandle{});
  for (int e = 0; e < model_.n; ++e) {
    const int p = model_.el[e].order, f = model_.el[e].first_point;
    for (int k = 0; k <= p; ++k)
      for (int r = 0; r < kWeakRows; ++r)
        for (int g = 0; g < p; ++g)
          for (int c = 0; c < kCols; ++c)
            if (beamWeakUsed(r, c, model_.damped)) jac_.declare(6 * (f + k) + r, 2 + 6 * (f + g) + c);
  }
  for (int k = 0; k < np; ++k)
    for (int r = 0; r < kVelocityRows; ++r)
      for (int c = 0; c < kCols; ++c)
        if (beamVelocityUsed(r, c)) jac_.declare(6 * k + 4 + r, 2 + 6 * k + c);
  jac_.declare(0, 0);
  jac_.declare(1, 1);
  jac_.declare(6 * np + 2, 6 * np + 2);
  jac_.declare(6 * np + 3, 6 * np + 3);
  jac_.declare(6 * np + 0, 6 * np + 3);  // follower tip force/moment depend on θ̂
  jac_.declare(6 * np + 1, 6 * np + 3);
  for (const auto& c : components_) c->declarePattern(jac_);
  jac_.finalize();
  for (const auto& c : components_) c->bindHandles(jac_);
  for (int e = 0; e < model_.n; ++e) {
    const int p = model_.el[e].order, f = model_.el[e].first_point;
    for (int k = 0; k <= p; ++k)
      for (int r = 0; r < kWeakRows; ++r)
        for (int g = 0; g < p; ++g)
          for (int c = 0; c < kCols; ++c)
            if (beamWeakUsed(r, c, model_.damped))
              weak_h_[static_cast<std::size_t>(weak_first_[e] + ((k * kWeakRows + r) * p + g) * kCols + c)] =
                  jac_.handle(6 * (f + k) + r, 2 + 6 * (f + g) + c);
  }
  vel_h_.resize(static_cast<std::size_t>(np));
  for (int k = 0; k < np; ++k)
    for (int r = 0; r < kVelocityRows; ++r)
      for (int c = 0; c < kCols; ++c)
        if (beamVelocityUsed(r, c))
          vel_h_[static_cast<std::size_t>(k)][r][c] = jac_.handle(6 * k + 4 + r, 2 + 6 * k + c);
  h_root_force_ = jac_.handle(0, 0);
  h_root_moment_ = jac_.handle(1, 1);
  h_tip_pos_ = jac_.handle(6 * np + 2, 6 * np + 2);
  h_tip_rot_ = jac_.handle(6 * np + 3, 6 * np + 3);
  h_tip_follow_f_ = jac_.handle(6 * np + 0, 6 * np + 3);
  h_tip_follow_m_ = jac_.handle(6 * np + 1, 6 * np + 3);
}

void BeamSystem::buildLayout() {
  const int n = model_.points();
  const double L = model_.length;
  const double mu = std::max(model_.max_mass_per_length, 1e-12);
  // Force scale of the residual rows and of F: the load level (centrifugal, applied point and distributed
  // loads); the bending stiffness over L² (the force that bends the beam by a radian) only when there is no
  // load, since for a very stiff blade it would put real loads below Newton's tolerance.
  // (norm() squares: beyond ~1e154 N it overflows to inf, which would scale every residual to 0; the
  // overflow-safe stableNorm() then. NewtonSolver refuses any scale that is still not finite.)
  const auto size = [](const Eigen::Vector3d& v) {
    const double n = v.norm();
    return std::isfinite(n) ? n : v.stableNorm();
  };
  double f_ref = mu * omega0_ * omega0_ * L * L;
  for (const auto& pl : point_loads_) f_ref = std::max({f_ref, size(pl.force_N), size(pl.moment_Nm) / L});
  for (const auto& d : dist_loads_)
    for (const auto& v : d.values) f_ref = std::max({f_ref, size(v.head<3>()) * L, size(v.tail<3>())});
  if (!(f_ref > 0.0)) f_ref = model_.max_bending_stiffness / (L * L);
  f_ref = std::max(f_ref, 1e-9);
  const double v_ref = std::max(std::abs(omega0_) * L, std::sqrt(f_ref / mu));
  double i_max = 1e-12;
  for (const auto& q : model_.pt)
    i_max = std::max(i_max, q.Mass.bottomRightCorner<3, 3>().diagonal().maxCoeff());
  const double p_ref = mu * v_ref, h_ref = std::max(i_max * v_ref / L, 1e-300);

  // The beam core's slices: F̂, M̂, points, û, θ̂ (pointState() etc. assume this order).
  auto named = [](const std::string& prefix) {
    std::vector<std::string> v;
    for (int k = 1; k <= 3; ++k) v.push_back(prefix + std::to_string(k));
    return v;
  };
  map_.add("root force", 3, named("root force F"));
  map_.add("root moment", 3, named("root moment M"));
  static const char* groups[6] = {"u", "theta", "F", "M", "P", "H"};
  for (int i = 0; i < n; ++i) {
    // order 1: "element 3 theta2"; higher orders: "element 3 point 2 theta2"
    const BeamPointProps& q = model_.pt[static_cast<std::size_t>(i)];
    std::string name = "element " + std::to_string(q.element + 1);
    if (model_.el[q.element].order > 1) name += " point " + std::to_string(q.local + 1);
    std::vector<std::string> v;
    for (int g = 0; g < 6; ++g)
      for (int k = 1; k <= 3; ++k) v.push_back(name + " " + groups[g] + std::to_string(k));
    map_.add(name, 18, v);
  }
  tip_ = map_.add("tip displacement", 3, named("tip displacement u"));
  map_.add("tip rotation", 3, named("tip rotation theta"));

  // Equations of the beam core: test function j (force, moment, position, rotation), point j (f_P, f_H).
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
      cs.segment<3>(pointState(i, g)).setConstant(gs[g]);
      if (g == 0 || g == 1 || g == 4 || g == 5) dm.segment<3>(pointState(i, g)).setOnes();
      // structural damping: F, M component j is differential where column j of D S is nonzero
      if ((g == 2 || g == 3) && model_.pt[i].damped)
        for (int j = 0; j < 3; ++j)
          if ((model_.pt[i].DS.col(3 * (g - 2) + j).array() != 0.0).any()) dm(pointState(i, g) + j) = 1.0;
      // the momenta of shear-rigid beams behave like index-2 variables: u, θ only in the error test
      if (g == 0 || g == 1) map_.errorControlMask().segment<3>(pointState(i, g)).setOnes();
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
                                             int k) const {
  BeamElementStates<double> s;
  const int o = pointState(k, 0);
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
  if (model_.damped) {
    s.dF = xd.segment<3>(o + 6);
    s.dM = xd.segment<3>(o + 9);
  }
  return s;
}

void BeamSystem::evaluate(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double c,
                          Eigen::VectorXd& r, bool want_jacobian) {
  const int np = model_.points();
  r.setZero();
  if (want_jacobian) jac_.setZero();
  const double om = omega(t);
  auto rowAt = [&](int group) { return r.segment<3>(3 * group); };

  // Elements: row (test k, weak row q) += Σ_g w_g [dN_k(ξ_g) flux_q,g + h N_k(ξ_g) source_q,g]; the right
  // end's rotation row is composed into the next element's chart.
  for (int e = 0; e < model_.n; ++e) {
    const BeamElementSpan& el = model_.el[e];
    const BeamElementBasis& B = *el.basis;
    const int p = el.order, f = el.first_point;
    for (int g = 0; g < p; ++g) {
      ws_states_[g] = gather(x, xdot, f + g);
      ws_out_[g] = beamPointResidual<double>(model_.pt[f + g], rbar_[e], ws_states_[g], om);
      rowAt(6 * (f + g) + 4) += ws_out_[g].fP;
      rowAt(6 * (f + g) + 5) += ws_out_[g].fH;
    }
    Eigen::Vector3d a_right = Eigen::Vector3d::Zero();  // A⁺: θ at the right end, this element's chart
    for (int k = 0; k <= p; ++k)
      for (int q = 0; q < kWeakRows; ++q) {
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        for (int g = 0; g < p; ++g) {
          const double a = B.weight(g) * B.dN(k, g), b = B.weight(g) * el.h * B.N(k, g);
          v += a * ws_out_[g].flux[q] + b * ws_out_[g].source[q];
        }
        if (q == kRotation && k == p)
          a_right = v;
        else
          rowAt(6 * (f + k) + q) += v;
      }
    const Eigen::Vector3d& rel_right = rel_[e + 1];
    rowAt(6 * (f + p) + 3) += rodrigues::compose<double>(a_right, rel_right);
    if (want_jacobian) {
      const Mat3<double> dcomp = rodrigues::dcompose_da(a_right, rel_right);
      for (int g = 0; g < p; ++g) {
        beamPointJacobian(model_.pt[f + g], rbar_[e], ws_states_[g], om, c, ws_jac_[g]);
        const BeamPointJacobian& J = ws_jac_[g];
        for (int rr = 0; rr < kVelocityRows; ++rr)
          for (int col = 0; col < kCols; ++col)
            if (beamVelocityUsed(rr, col)) jac_.add(vel_h_[f + g][rr][col], J.velocity[rr][col]);
        for (int k = 0; k <= p; ++k) {
          const double a = B.weight(g) * B.dN(k, g), b = B.weight(g) * el.h * B.N(k, g);
          for (int q = 0; q < kWeakRows; ++q)
            for (int col = 0; col < kCols; ++col) {
              if (!beamWeakUsed(q, col, model_.damped)) continue;
              Mat3<double> blk;
              if (beamFluxUsed(q, col, model_.damped) && beamSourceUsed(q, col))
                blk = a * J.flux[q][col] + b * J.source[q][col];
              else if (beamFluxUsed(q, col, model_.damped))
                blk = a * J.flux[q][col];
              else
                blk = b * J.source[q][col];
              if (q == kRotation && k == p) blk = dcomp * blk;
              jac_.add(weakHandle(e, k, q, g, col), blk);
            }
        }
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
  rowAt(6 * np + 2) -= x.segment<3>(tipDisplacement());
  rowAt(6 * np + 3) -= x.segment<3>(tipRotation());
  if (want_jacobian) {
    jac_.addIdentity(h_root_force_, 1.0);
    jac_.addIdentity(h_root_moment_, 1.0);
    jac_.addIdentity(h_tip_pos_, -1.0);
    jac_.addIdentity(h_tip_rot_, -1.0);
  }

  // Loads handed in by other modules (aerodynamics), per test function.
  for (std::size_t j = 0; j < external_.size(); ++j) {
    rowAt(6 * static_cast<int>(j) + 0) -= load_scale_ * external_[j].head<3>();
    rowAt(6 * static_cast<int>(j) + 1) -= load_scale_ * external_[j].tail<3>();
  }
  // Applied point loads: −N_k(ξ) (F, M) on the element's test functions; follower loads turn with the
  // section at the station, R(θ(ξ)) R̄ C^{ab}(ξ), θ(ξ) = Σ_g ℓ_g(ξ) θ_g.
  const Eigen::Vector3d th_tip = x.segment<3>(tipRotation());
  for (std::size_t k = 0; k < point_loads_.size(); ++k) {
    const auto& pl = point_loads_[k];
    const auto& pp = placed_[k];
    const double g = load_scale_ * pl.time_function(t);
    if (g == 0.0) continue;
    Eigen::Vector3d Fa = g * pl.force_N, Ma = g * pl.moment_Nm;
    const bool follower = pl.frame == LoadFrame::B;
    if (pp.tip || pp.root) {
      Mat3<double> Hf = Mat3<double>::Zero();
      if (follower) {
        Mat3<double> C = model_.Cab_root;
        if (pp.tip) {
          C = rodrigues::rotation<double>(th_tip) * rbar_[model_.n] * model_.Cab_tip;
          Hf = rodrigues::H<double>(th_tip);
        }
        Fa = C * Fa;
        Ma = C * Ma;
      }
      const int j = pp.tip ? np : 0;
      rowAt(6 * j + 0) -= Fa;
      rowAt(6 * j + 1) -= Ma;
      if (want_jacobian && follower && pp.tip) {  // ∂(−C v)/∂θ = (C v)~ H
        jac_.add(h_tip_follow_f_, skew(Fa) * Hf);
        jac_.add(h_tip_follow_m_, skew(Ma) * Hf);
      }
      continue;
    }
    const int e = pp.element;
    const BeamElementSpan& el = model_.el[e];
    const int p = el.order, f = el.first_point;
    Mat3<double> Hf = Mat3<double>::Zero();
    if (follower) {
      Eigen::Vector3d th = Eigen::Vector3d::Zero();
      for (int q = 0; q < p; ++q) th += pp.trial[q] * x.segment<3>(pointState(f + q, 1));
      const Mat3<double> C = rodrigues::rotation<double>(th) * rbar_[e] * pp.Cab;
      Hf = rodrigues::H<double>(th);
      Fa = C * Fa;
      Ma = C * Ma;
    }
    for (int kk = 0; kk <= p; ++kk) {
      const double w = pp.test[kk];
      if (w == 0.0) continue;
      rowAt(6 * (f + kk) + 0) -= w * Fa;
      rowAt(6 * (f + kk) + 1) -= w * Ma;
      if (want_jacobian && follower)
        for (int q = 0; q < p; ++q) {
          // ∂(−w C v)/∂θ_q = w (C v)~ H ℓ_q
          jac_.add(weakHandle(e, kk, kForce, q, kTh), (w * pp.trial[q]) * skew(Fa) * Hf);
          jac_.add(weakHandle(e, kk, kMoment, q, kTh), (w * pp.trial[q]) * skew(Ma) * Hf);
        }
    }
  }

  // Distributed loads: consistent loads ∫ N_k f dx with order + 1 Gauss points per element.
  if (!dist_loads_.empty()) {
    const double psi = bladeAzimuth(t);
    for (const auto& d : dist_loads_) {
      const double g = load_scale_ * d.time_function(t);
      if (g == 0.0) continue;
      for (int e = 0; e < model_.n; ++e) {
        const BeamElementSpan& el = model_.el[e];
        const int p = el.order, f = el.first_point;
        const LoadQuadrature& Q = load_quad_[static_cast<std::size_t>(p)];
        for (int k = 0; k <= p; ++k) ws_loads_[k].setZero();
        const bool follower = d.frame == LoadFrame::B;
        if (p == 1 || !follower) {
          // one frame per element (order 1: the element's), so the loads rotate after the sum
          for (int qd = 0; qd < Q.nq; ++qd) {
            const Vec6 fq =
                sampleDistributed(d, model_.root_radius + model_.node_x[e] + Q.xi[qd] * el.h, psi);
            for (int k = 0; k <= p; ++k) ws_loads_[k] += (Q.w[qd] * el.h * Q.N[qd * (p + 1) + k] * g) * fq;
          }
          if (follower) {
            const Eigen::Vector3d th = x.segment<3>(pointState(f, 1));
            const Mat3<double> C = rodrigues::rotation<double>(th) * rbar_[e] * model_.pt[f].Cab;
            const Mat3<double> Hf = rodrigues::H<double>(th);
            for (int k = 0; k <= 1; ++k) {
              Vec6& fl = ws_loads_[k];
              fl.head<3>() = C * fl.head<3>();
              fl.tail<3>() = C * fl.tail<3>();
              if (want_jacobian) {
                jac_.add(weakHandle(e, k, kForce, 0, kTh), skew(Eigen::Vector3d(fl.head<3>())) * Hf);
                jac_.add(weakHandle(e, k, kMoment, 0, kTh), skew(Eigen::Vector3d(fl.tail<3>())) * Hf);
              }
            }
          }
        } else {
          // follower loads of a higher-order element turn with the section at each quadrature point
          for (int qd = 0; qd < Q.nq; ++qd) {
            const double xq = model_.node_x[e] + Q.xi[qd] * el.h;
            const Vec6 fq = sampleDistributed(d, model_.root_radius + xq, psi);
            const double* L = &Q.L[static_cast<std::size_t>(qd * p)];
            Eigen::Vector3d th = Eigen::Vector3d::Zero();
            for (int gg = 0; gg < p; ++gg) th += L[gg] * x.segment<3>(pointState(f + gg, 1));
            const Mat3<double> C = rodrigues::rotation<double>(th) * rbar_[e] * model_.sectionFrame(xq);
            const Mat3<double> Hf = rodrigues::H<double>(th);
            const Eigen::Vector3d fa = C * fq.head<3>(), ma = C * fq.tail<3>();
            for (int k = 0; k <= p; ++k) {
              const double wk = Q.w[qd] * el.h * Q.N[qd * (p + 1) + k] * g;
              ws_loads_[k].head<3>() += wk * fa;
              ws_loads_[k].tail<3>() += wk * ma;
              if (want_jacobian)
                for (int gg = 0; gg < p; ++gg) {
                  jac_.add(weakHandle(e, k, kForce, gg, kTh), (wk * L[gg]) * skew(fa) * Hf);
                  jac_.add(weakHandle(e, k, kMoment, gg, kTh), (wk * L[gg]) * skew(ma) * Hf);
                }
            }
          }
        }
        for (int k = 0; k <= p; ++k) {
          rowAt(6 * (f + k) + 0) -= ws_loads_[k].head<3>();
          rowAt(6 * (f + k) + 1) -= ws_loads_[k].tail<3>();
        }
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
  const int np = model_.points();
  if (centrifugal_tension) {
    // T(x) = ∫_x^L μ Ω² r dr by the points' quadrature (order 1: the midpoint rule per element); F̂ = T(0)
    // along the blade axis.
    double outboard = 0.0;
    for (int k = np - 1; k >= 0; --k) {
      const auto& q = model_.pt[k];
      const double w = q.Mass(0, 0) * om(2) * om(2) * q.length * q.r;
      x(pointState(k, 2)) = outboard + 0.5 * w;
      outboard += w;
    }
    x.segment<3>(rootForce()) = outboard * model_.Cab_root.col(0);
  }
  for (int k = 0; k < np; ++k) {
    const auto& q = model_.pt[k];
    // θ such that R(θ) R̄ = Δ (references are the identity unless rebased)
    Eigen::Vector3d th = Eigen::Vector3d::Zero();
    rodrigues::fromMatrix(rbar_[q.element].transpose(), th);
    const Mat3<double> Ca = q.Cab;
    Vec6 vw;
    vw << Ca.transpose() * om.cross(q.r0), Ca.transpose() * om;
    const Vec6 ph = q.Mass * vw;
    x.segment<3>(pointState(k, 1)) = th;
    x.segment<3>(pointState(k, 4)) = ph.head<3>();
    x.segment<3>(pointState(k, 5)) = ph.tail<3>();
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
  // Move reference `ref` by R(θc): every parameter θ of its points becomes compose(θ, −θc).
  auto move = [&](int first_offset, int count, const Eigen::Vector3d& thc, Eigen::Matrix3d& ref) {
    ref = rodrigues::rotation<double>(thc) * ref;
    for (int g = 0; g < count; ++g) {
      const int off = first_offset + 18 * g;
      for (Eigen::VectorXd* h : history) {
        const Eigen::Vector3d old = h->segment<3>(off);
        h->segment<3>(off) = rodrigues::compose<double>(old, Eigen::Vector3d(-thc));
      }
      const Eigen::Vector3d th = x.segment<3>(off);
      if (th == thc)
        x.segment<3>(off).setZero();
      else
        x.segment<3>(off) = rodrigues::compose<double>(th, Eigen::Vector3d(-thc));
    }
    ++moved;
  };
  double l[BeamElementBasis::kMaxOrder];
  for (int e = 0; e < model_.n; ++e) {
    const BeamElementSpan& el = model_.el[e];
    double largest = 0.0;
    for (int g = 0; g < el.order; ++g)
      largest = std::max(largest, x.segment<3>(pointState(el.first_point + g, 1)).norm());
    if (largest <= threshold) continue;
    // the new reference: the rotation at the element centre
    el.basis->trialAt(0.5, l);
    Eigen::Vector3d thc = Eigen::Vector3d::Zero();
    for (int g = 0; g < el.order; ++g) thc += l[g] * x.segment<3>(pointState(el.first_point + g, 1));
    move(pointState(el.first_point, 1), el.order, thc, rbar_[e]);
  }
  {
    const Eigen::Vector3d th = x.segment<3>(tipRotation());
    if (th.norm() > threshold) {
      rbar_[model_.n] = rodrigues::rotation<double>(th) * rbar_[model_.n];
      for (Eigen::VectorXd* h : history) {
        const Eigen::Vector3d old = h->segment<3>(tipRotation());
        h->segment<3>(tipRotation()) = rodrigues::compose<double>(old, Eigen::Vector3d(-th));
      }
      x.segment<3>(tipRotation()).setZero();
      ++moved;
    }
  }
  if (moved) updateRelativeReferences();
  return moved;
}

double BeamSystem::maxRelativeRotation(const Eigen::VectorXd& x) const {
  double m = x.segment<3>(tipRotation()).norm();
  for (int k = 0; k < model_.points(); ++k) m = std::max(m, x.segment<3>(pointState(k, 1)).norm());
  return m;
}

Eigen::Matrix3d BeamSystem::pointRotation(const Eigen::VectorXd& x, int k) const {
  return rodrigues::rotation<double>(Eigen::Vector3d(x.segment<3>(pointState(k, 1)))) *
         rbar_[model_.pt[k].element];
}

Eigen::Matrix3d BeamSystem::tipRotationMatrix(const Eigen::VectorXd& x) const {
  return rodrigues::rotation<double>(Eigen::Vector3d(x.segment<3>(tipRotation()))) * rbar_[model_.n];
}

BeamSystem::FieldSample BeamSystem::fieldAt(const Eigen::VectorXd& x, int element, double xi) const {
  const BeamElementSpan& el = model_.el[element];
  const BeamElementBasis& B = *el.basis;
  const int p = el.order, f = el.first_point;
  double l[BeamElementBasis::kMaxOrder];
  B.trialAt(xi, l);
  FieldSample s;
  Eigen::Vector3d* fld[6] = {&s.u, &s.theta, &s.F, &s.M, &s.P, &s.H};
  for (auto* v : fld) v->setZero();
  s.V.setZero();
  s.W.setZero();
  for (int g = 0; g < p; ++g) {
    const int k = f + g;
    for (int grp = 0; grp < 6; ++grp) *fld[grp] += l[g] * x.segment<3>(pointState(k, grp));
    Vec6 ph;
    ph << x.segment<3>(pointState(k, 4)), x.segment<3>(pointState(k, 5));
    const Vec6 vw = model_.pt[k].Minv * ph;
    s.V += l[g] * vw.head<3>();
    s.W += l[g] * vw.tail<3>();
  }
  if (p > 1) {
    // u and θ from the element's collocation polynomials, one degree higher than the fields through the
    // points: y(ξ) = y(0) + h Σ_g (∫_0^ξ ℓ_g) y'_g with y'_g the compatibility sources (u' = C(e1+γ) −
    // C^{ab}e1, θ' = H⁻ᵀ R̄ C^{ab} κ) and y(0) = −Σ_g w_g [N_0'(ξ_g) y_g + h N_0(ξ_g) y'_g], the left end as
    // the weak form gives it (exact for the collocation solution).
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    Eigen::Vector3d u0 = zero, th0 = zero, du = zero, dth = zero;
    // ∫_0^ξ ℓ_g for every g by the p-point rule on [0, ξ] (exact: ℓ_g has degree p − 1)
    double integral[BeamElementBasis::kMaxOrder] = {};
    double lq[BeamElementBasis::kMaxOrder];
    for (int q = 0; q < p; ++q) {
      B.trialAt(xi * B.xi(q), lq);
      for (int g = 0; g < p; ++g) integral[g] += B.weight(q) * xi * lq[g];
    }
    for (int g = 0; g < p; ++g) {
      BeamElementStates<double> st;
      const int k = f + g;
      st.u = x.segment<3>(pointState(k, 0));
      st.th = x.segment<3>(pointState(k, 1));
      st.F = x.segment<3>(pointState(k, 2));
      st.M = x.segment<3>(pointState(k, 3));
      st.P = x.segment<3>(pointState(k, 4));
      st.H = x.segment<3>(pointState(k, 5));
      st.du = st.dth = st.dP = st.dH = zero;
      const auto o = beamPointResidual<double>(model_.pt[k], rbar_[element], st, 0.0);
      const double a = B.weight(g) * B.dN(0, g), b = B.weight(g) * el.h * B.N(0, g);
      u0 -= a * st.u + b * o.source[kPosition];
      th0 -= a * st.th + b * o.source[kRotation];
      du += (el.h * integral[g]) * o.source[kPosition];
      dth += (el.h * integral[g]) * o.source[kRotation];
    }
    s.u = u0 + du;
    s.theta = th0 + dth;
  }
  const double xb = el.x_left + xi * el.h;
  const Eigen::Matrix3d Cab = el.order == 1 ? model_.pt[el.first_point].Cab : model_.sectionFrame(xb);
  s.C = rodrigues::rotation<double>(s.theta) * rbar_[element] * Cab;
  s.r0 = model_.sectionPosition(xb);
  return s;
}

}  // namespace rotorsim
