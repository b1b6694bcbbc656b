#include "channel_sampler.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "rotorsim/assembly/servo_swashplate_component.hpp"
#include "rotorsim/math/rodrigues.hpp"

namespace rotorsim::detail {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

Eigen::Vector3d outputParameters(const Eigen::Matrix3d& r, bool& clipped) {
  Eigen::Vector3d th;
  if (rodrigues::fromMatrix(r, th, 1e-12)) return th;
  clipped = true;
  th << r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1);
  return th * (2.0 / 1e-12);
}

Eigen::Vector3d toHub(const Eigen::Vector3d& v, double psi, bool cw) {
  const double c = std::cos(psi), s = std::sin(psi);
  Eigen::Vector3d h(c * v(0) - s * v(1), s * v(0) + c * v(1), v(2));
  if (cw) h(1) = -h(1);
  return h;
}

void stationState(const BeamSystem& sys, const Eigen::VectorXd& x, double r, Eigen::Vector3d& u,
                  Eigen::Vector3d& F, Eigen::Vector3d& M) {
  const auto& m = sys.model();
  const double xb = r - m.root_radius;
  if (m.max_order > 1) {  // the element's polynomial fields at the station
    int e;
    double xi;
    m.locate(xb, e, xi);
    const BeamSystem::FieldSample fs = sys.fieldAt(x, e, xi);
    u = fs.u;
    F = fs.F;
    M = fs.M;
    return;
  }
  // order 1: linear between the element centres (the states are constant per element)
  auto centre = [&](int i, int g) { return Eigen::Vector3d(x.segment<3>(BeamSystem::pointState(i, g))); };
  if (m.n == 1 || xb <= m.el[0].x_centre) {
    const int j = m.n > 1 ? 1 : 0;
    const double w = m.n > 1 ? (xb - m.el[0].x_centre) / (m.el[1].x_centre - m.el[0].x_centre) : 0.0;
    u = centre(0, 0) + w * (centre(j, 0) - centre(0, 0));
    F = centre(0, 2) + w * (centre(j, 2) - centre(0, 2));
    M = centre(0, 3) + w * (centre(j, 3) - centre(0, 3));
    return;
  }
  if (xb >= m.el[m.n - 1].x_centre) {  // toward the tip: displacement node, free-end loads (zero)
    const double w = (xb - m.el[m.n - 1].x_centre) / (m.length - m.el[m.n - 1].x_centre);
    const Eigen::Vector3d ut = x.segment<3>(sys.tipDisplacement());
    u = centre(m.n - 1, 0) + w * (ut - centre(m.n - 1, 0));
    F = (1 - w) * centre(m.n - 1, 2);
    M = (1 - w) * centre(m.n - 1, 3);
    return;
  }
  int i = 0;
  while (i + 1 < m.n && m.el[i + 1].x_centre < xb) ++i;
  const double w = (xb - m.el[i].x_centre) / (m.el[i + 1].x_centre - m.el[i].x_centre);
  u = centre(i, 0) + w * (centre(i + 1, 0) - centre(i, 0));
  F = centre(i, 2) + w * (centre(i + 1, 2) - centre(i, 2));
  M = centre(i, 3) + w * (centre(i + 1, 3) - centre(i, 3));
}

double azimuthDeg(const MultiBladeSystem& rotor, double t) {
  double psi = std::fmod(rotor.blade(0).azimuth(t) * kRad2Deg, 360.0);
  if (psi < 0) psi += 360.0;
  if (psi > 360.0 - 1e-9) psi = 0.0;
  return psi;
}

ChannelSampler::ChannelSampler(ChannelSet& set, const Layout& layout, const RotorAerodynamics* aero)
    : layout_(layout), aero_(aero) {
  tip_ = &set.add(ChannelTable("tip",
                               {"time_s", "psi_deg", "blade", "u1_m", "u2_m", "u3_m", "flap_m", "lag_m",
                                "twist_deg", "rot1", "rot2", "rot3"},
                               1));
  root_ = &set.add(ChannelTable(
      "root_loads", {"time_s", "psi_deg", "blade", "F1_N", "F2_N", "F3_N", "M1_Nm", "M2_Nm", "M3_Nm"}, 1));
  span_ = &set.add(ChannelTable("span",
                                {"time_s", "psi_deg", "blade", "element", "r_m", "u1_m", "u2_m", "u3_m",
                                 "rot1", "rot2", "rot3", "F1_N", "F2_N", "F3_N", "M1_Nm", "M2_Nm", "M3_Nm"},
                                2));
  hub_ = &set.add(ChannelTable("hub_loads", {"time_s", "psi_deg", "F1_N", "F2_N", "F3_N", "M1_Nm", "M2_Nm",
                                             "M3_Nm", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"}));
  if (layout.articulated)
    hinges_ = &set.add(ChannelTable("hinges",
                                    {"time_s", "psi_deg", "blade", "flap_deg", "lag_deg", "pitch_deg",
                                     "flap_moment_Nm", "lag_moment_Nm", "pitch_moment_Nm"},
                                    1));
  if (layout.control) {
    link_ =
        &set.add(ChannelTable("pitch_link", {"time_s", "psi_deg", "blade", "elongation_m", "force_N"}, 1));
    swash_ = &set.add(
        ChannelTable("swashplate", {"time_s", "psi_deg", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"}));
  }
  if (layout.servos) {  // the servo swashplate's heave and tilts; each servo's command, travel, force (up)
    std::vector<std::string> cols{"time_s", "psi_deg", "height_m", "tilt_cos_deg", "tilt_sin_deg"};
    for (int j = 1; j <= 3; ++j)
      for (const char* q : {"command_m", "travel_m", "force_N"})
        cols.push_back("servo" + std::to_string(j) + "_" + q);
    servos_ = &set.add(ChannelTable("servos", cols));
  }
  if (!layout.stations_r_over_R.empty())
    stations_ =
        &set.add(ChannelTable("stations",
                              {"time_s", "psi_deg", "blade", "r_over_R", "r_m", "u1_m", "u2_m", "u3_m",
                               "flap_m", "lag_m", "F1_N", "F2_N", "F3_N", "M1_Nm", "M2_Nm", "M3_Nm"},
                              1));
  if (aero) {
    air_ = &set.add(ChannelTable("airloads",
                                 {"time_s", "psi_deg", "blade", "r_m", "r_over_R", "alpha_deg", "mach",
                                  "inflow_m_s", "lift_N_m", "drag_N_m", "moment_Nm_m", "cl", "cd", "cm"},
                                 1));
    rotor_ =
        &set.add(ChannelTable("rotor", {"time_s", "psi_deg", "thrust_N", "torque_Nm", "power_W", "CT",
                                        "CT_over_sigma", "CP", "sectional_power_W", "CL_roll", "CM_pitch"}));
    inflow_ = &set.add(ChannelTable("inflow", {"time_s", "psi_deg", "lambda0"}));
  }
}

// Every row feeds the harmonic analysis: quantity FILE.COLUMN, with the radial station appended for the
// tables with one row per station (stations, span, airloads: "@r/R=0.7").
void ChannelSampler::emit(ChannelTable& t, const double* v, bool store) {
  if (store)
    t.append(v);
  else
    for (std::size_t i = 0; i < t.columnCount(); ++i)
      if (!std::isfinite(v[i]))
        throw NonFiniteOutput("non-finite value in " + t.name() + " column " + t.columns()[i]);
  if (!harmonics_) return;
  const std::string& stem = t.name();
  const auto& cols = t.columns();
  const bool has_blade = t.isInteger(2);
  const int blade = has_blade ? static_cast<int>(std::llround(v[2])) : 0;
  const double psi = v[1] * kDeg + (blade >= 1 ? 2.0 * M_PI * (blade - 1) / blades_ : 0.0);
  std::size_t first = has_blade ? (t.isInteger(3) ? 4 : 3) : 2;
  double station = -1.0;                           // r/R of a per-station row
  if (stem == "stations" || stem == "airloads") {  // columns r_over_R, r_m or r_m, r_over_R name it
    station = stem == "stations" ? v[3] : v[4];
    first = 5;
  } else if (stem == "span") {  // blade, element, then r_m
    station = v[4] / radius_;
    first = 5;
  }
  std::string suffix;
  if (station >= 0.0) {
    char b[32];
    std::snprintf(b, sizeof b, "@r/R=%.4g", station);
    suffix = b;
  }
  for (std::size_t i = first; i < cols.size(); ++i)
    harmonics_->add(stem + "." + cols[i] + suffix, blade, psi, v[i]);
}

void ChannelSampler::sample(const MultiBladeSystem& rotor, double t, const Eigen::VectorXd& X,
                            const Eigen::VectorXd& Xdot, bool store) {
  rotor.syncSwashplate(X, Xdot);  // the links' lower ends at this state (servo swashplate only)
  const double psi = azimuthDeg(rotor, t);
  const bool cw = layout_.clockwise;
  Eigen::Vector3d Fa = Eigen::Vector3d::Zero(), Ma = Eigen::Vector3d::Zero();
  Eigen::Vector3d Fh = Eigen::Vector3d::Zero(), Mh = Eigen::Vector3d::Zero();
  Eigen::Vector3d Fs = Eigen::Vector3d::Zero(), Ms = Eigen::Vector3d::Zero();
  for (int b = 0; b < rotor.blades(); ++b) {
    const BeamSystem& sys = rotor.blade(b);
    const Eigen::VectorXd x = rotor.part(X, b), xd = rotor.part(Xdot, b);
    const double bl = b + 1;
    const auto& m = sys.model();
    {
      const Eigen::Vector3d u = x.segment<3>(sys.tipDisplacement());
      const Eigen::Matrix3d R = sys.tipRotationMatrix(x);
      const Eigen::Vector3d th = outputParameters(R, clipped_);
      const Eigen::AngleAxisd aa(R);
      const double twist = aa.angle() * aa.axis().dot(m.Cab_tip.col(0)) * kRad2Deg;
      const double v[12] = {t, psi, bl, u(0), u(1), u(2), u(2), -u(1), twist, th(0), th(1), th(2)};
      emit(*tip_, v, store);
    }
    {
      const Eigen::Vector3d F = x.segment<3>(BeamSystem::rootForce()),
                            M = x.segment<3>(BeamSystem::rootMoment());
      const double v[9] = {t, psi, bl, F(0), F(1), F(2), M(0), M(1), M(2)};
      emit(*root_, v, store);
    }
    for (int i = 0; i < m.points(); ++i) {  // the Gauss points (order 1: the element centres)
      const Eigen::Vector3d u = x.segment<3>(BeamSystem::pointState(i, 0));
      const Eigen::Vector3d th = outputParameters(sys.pointRotation(x, i), clipped_);
      const Eigen::Vector3d F = x.segment<3>(BeamSystem::pointState(i, 2));
      const Eigen::Vector3d M = x.segment<3>(BeamSystem::pointState(i, 3));
      const double v[17] = {t,         psi,   bl,    double(m.pt[i].element + 1),
                            m.pt[i].r, u(0),  u(1),  u(2),
                            th(0),     th(1), th(2), F(0),
                            F(1),      F(2),  M(0),  M(1),
                            M(2)};
      emit(*span_, v, store);
    }
    for (double rr : layout_.stations_r_over_R) {
      Eigen::Vector3d u, F, M;
      stationState(sys, x, rr * layout_.radius, u, F, M);
      const double v[16] = {
          t,    psi,  bl,   rr,  rr * layout_.radius, u(0), u(1), u(2), u(2), -u(1), F(0), F(1),
          F(2), M(0), M(1), M(2)};
      emit(*stations_, v, store);
    }
    // hub loads: blade m's frame a_m is rotated by 2π(m−1)/N from blade 1's
    Eigen::Vector3d F, M;
    sys.hubLoads(t, x, F, M);
    const double dpsi = sys.bladeAzimuth(t) - sys.azimuth(t);
    Fa += toHub(F, dpsi, false);
    Ma += toHub(M, dpsi, false);
    Fh += toHub(F, sys.bladeAzimuth(t), cw);
    Mh += toHub(M, sys.bladeAzimuth(t), cw);
    if (sys.articulatedRoot()) {
      const auto st = sys.rootState(t, x, xd);
      const int nh = sys.articulatedRoot()->n_hinges;
      double ang[3] = {0, 0, 0}, mom[3] = {0, 0, 0};
      for (int k = 0; k < nh; ++k) {
        const int slot = static_cast<int>(sys.articulatedRoot()->hinges[static_cast<std::size_t>(k)].kind);
        ang[slot] = x(sys.hingeAngles() + k) * kRad2Deg;
        mom[slot] = st.moment_about_hinge(k);
      }
      const double v[9] = {t, psi, bl, ang[0], ang[1], ang[2], mom[0], mom[1], mom[2]};
      emit(*hinges_, v, store);
      if (link_) {
        const double T = x(sys.linkTension());
        const double lv[5] = {t, psi, bl, st.elongation, T};
        emit(*link_, lv, store);
        // the link pulls the swashplate toward the horn: +T e at C (e from C to P)
        Eigen::Vector3d C, Cd;
        sys.linkLowerEnd(t, C, Cd);
        const Eigen::Vector3d f = -st.f_link;
        Fs += toHub(f, sys.bladeAzimuth(t), cw);
        Ms += toHub(C.cross(f), sys.bladeAzimuth(t), cw);
      }
    }
  }
  const double hv[14] = {t,     psi,   Fa(0), Fa(1), Fa(2), Ma(0), Ma(1),
                         Ma(2), Fh(0), Fh(1), Fh(2), Mh(0), Mh(1), Mh(2)};
  emit(*hub_, hv, store);
  if (swash_) {
    const double sv[8] = {t, psi, Fs(0), Fs(1), Fs(2), Ms(0), Ms(1), Ms(2)};
    emit(*swash_, sv, store);
  }
  if (servos_ && rotor.swashplate()) {
    const ServoSwashplateComponent& p = *rotor.swashplate();
    const Eigen::Vector3d sp = p.state(X), l = p.commandedLengths(), z = p.servoTravel(X),
                          f = p.servoForces(X, Xdot);
    const double v[14] = {
        t,    psi,  sp(0), sp(1) * kRad2Deg, sp(2) * kRad2Deg, l(0), z(0), f(0), l(1), z(1), f(1),
        l(2), z(2), f(2)};
    emit(*servos_, v, store);
  }
  if (aero_) {
    const double R = rotor.blade(0).model().root_radius + rotor.blade(0).model().length;
    for (const auto& s : aero_->sections()) {
      const double v[14] = {t,      psi,          double(s.blade), s.r_m,  s.r_m / R, s.alpha * kRad2Deg,
                            s.mach, s.inflow_m_s, s.lift,          s.drag, s.moment,  s.cl,
                            s.cd,   s.cm};
      emit(*air_, v, store);
    }
    const auto& T = aero_->totals();
    const double rv[11] = {
        t,    psi, T.thrust_N, T.torque_Nm, T.power_W, T.CT, T.CT_over_sigma, T.CP, T.sectional_power_W,
        T.CL, T.CM};
    emit(*rotor_, rv, store);
    const double iv[3] = {t, psi, aero_->lambda0()};
    emit(*inflow_, iv, store);
  }
  if (store) ++rows_;
}

}  // namespace rotorsim::detail
