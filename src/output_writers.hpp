// Internal to the library: the per-step CSV writers shared by the run paths (src/simulation.cpp,
// src/periodic_simulation.cpp), following CASE_FORMAT.md.
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/assembly/multi_blade_system.hpp"
#include "rotorsim/coupling/rotor_aerodynamics.hpp"
#include "rotorsim/io/csv_writer.hpp"
#include "rotorsim/math/rodrigues.hpp"
#include "rotorsim/solve/sparse_linear_solver.hpp"
#include "rotorsim/solve/steady_solver.hpp"

namespace rotorsim::detail {

inline constexpr double kRad2Deg = 180.0 / M_PI;

/// Rodrigues parameters of a rotation matrix for output; the denominator is clipped within 1e-12 of the
/// 180° singularity (flagged by `clipped`).
inline Eigen::Vector3d outputParameters(const Eigen::Matrix3d& r, bool& clipped) {
  Eigen::Vector3d th;
  if (rodrigues::fromMatrix(r, th, 1e-12)) return th;
  clipped = true;
  th << r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1);
  return th * (2.0 / 1e-12);
}

/// Fixed hub frame H components of a frame-a vector of blade m at azimuth ψ_m: rotation by ψ_m about z;
/// a clockwise rotor mirrors the fixed-frame y axis (CONVENTIONS.md).
inline Eigen::Vector3d toHub(const Eigen::Vector3d& v, double psi, bool cw) {
  const double c = std::cos(psi), s = std::sin(psi);
  Eigen::Vector3d h(c * v(0) - s * v(1), s * v(0) + c * v(1), v(2));
  if (cw) h(1) = -h(1);
  return h;
}

/// Element-centre states interpolated linearly in the beam coordinate at radial station r (beyond the last
/// centre toward the tip node, before the first centre extrapolated from the first two): u (frame a) and
/// F, M (frame B).
inline void stationState(const BeamSystem& sys, const Eigen::VectorXd& x, double r, Eigen::Vector3d& u,
                         Eigen::Vector3d& F, Eigen::Vector3d& M) {
  const auto& m = sys.model();
  const double xb = r - m.root_radius;
  auto centre = [&](int i, int g) { return Eigen::Vector3d(x.segment<3>(BeamSystem::elementState(i, g))); };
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

struct Outputs {
  std::vector<double> station_r_over_R;
  double radius = 1.0;
  CsvWriter tip, root, span, hub;
  std::unique_ptr<CsvWriter> hinges, link, swash, stations;
  std::unique_ptr<CsvWriter> servos;  // servos.csv (rotor.control.swashplate.servos), see enableServos
  bool clipped = false;
  bool cw = false;

  /// All per-step writers (for file-output switching and sinks).
  std::vector<CsvWriter*> writers() {
    std::vector<CsvWriter*> w{&tip, &root, &span, &hub};
    for (auto* p : {hinges.get(), link.get(), swash.get(), stations.get(), servos.get()})
      if (p) w.push_back(p);
    return w;
  }
  void setFileOutput(bool on) {
    for (CsvWriter* w : writers()) w->setFileOutput(on);
  }

  Outputs(const std::string& dir, bool articulated, bool control, bool clockwise,
          const std::vector<double>& stations_r_over_R = {}, double rotor_radius = 1.0)
      : station_r_over_R(stations_r_over_R), radius(rotor_radius),
        tip(dir + "/tip.csv", {"time_s", "psi_deg", "blade", "u1_m", "u2_m", "u3_m", "flap_m", "lag_m",
                               "twist_deg", "rot1", "rot2", "rot3"}),
        root(dir + "/root_loads.csv",
             {"time_s", "psi_deg", "blade", "F1_N", "F2_N", "F3_N", "M1_Nm", "M2_Nm", "M3_Nm"}),
        span(dir + "/span.csv", {"time_s", "psi_deg", "blade", "element", "r_m", "u1_m", "u2_m", "u3_m",
                                 "rot1", "rot2", "rot3", "F1_N", "F2_N", "F3_N", "M1_Nm", "M2_Nm", "M3_Nm"}),
        hub(dir + "/hub_loads.csv", {"time_s", "psi_deg", "F1_N", "F2_N", "F3_N", "M1_Nm", "M2_Nm", "M3_Nm",
                                     "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"}),
        cw(clockwise) {
    if (articulated)
      hinges = std::make_unique<CsvWriter>(
          dir + "/hinges.csv",
          std::vector<std::string>{"time_s", "psi_deg", "blade", "flap_deg", "lag_deg", "pitch_deg",
                                   "flap_moment_Nm", "lag_moment_Nm", "pitch_moment_Nm"});
    if (control) {
      link = std::make_unique<CsvWriter>(
          dir + "/pitch_link.csv",
          std::vector<std::string>{"time_s", "psi_deg", "blade", "elongation_m", "force_N"});
      swash = std::make_unique<CsvWriter>(
          dir + "/swashplate.csv",
          std::vector<std::string>{"time_s", "psi_deg", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"});
    }
    if (!station_r_over_R.empty())
      stations = std::make_unique<CsvWriter>(
          dir + "/stations.csv",
          std::vector<std::string>{"time_s", "psi_deg", "blade", "r_over_R", "r_m", "u1_m", "u2_m", "u3_m",
                                   "flap_m", "lag_m", "F1_N", "F2_N", "F3_N", "M1_Nm", "M2_Nm", "M3_Nm"});
  }

  /// servos.csv: the servo swashplate's heave and tilts and each servo's command, travel and force on the
  /// plate (up positive). Call right after construction when the rotor has servos.
  void enableServos(const std::string& dir) {
    std::vector<std::string> cols{"time_s", "psi_deg", "height_m", "tilt_cos_deg", "tilt_sin_deg"};
    for (int j = 1; j <= 3; ++j)
      for (const char* q : {"command_m", "travel_m", "force_N"})
        cols.push_back("servo" + std::to_string(j) + "_" + q);
    servos = std::make_unique<CsvWriter>(dir + "/servos.csv", cols);
  }

  void write(const MultiBladeSystem& rotor, double t, const Eigen::VectorXd& X, const Eigen::VectorXd& Xdot) {
    rotor.syncSwashplate(X, Xdot);  // the links' lower ends at this state (servo swashplate only)
    double psi = std::fmod(rotor.blade(0).azimuth(t) * kRad2Deg, 360.0);
    if (psi < 0) psi += 360.0;
    if (psi > 360.0 - 1e-9) psi = 0.0;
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
        const Eigen::Vector3d th = outputParameters(R, clipped);
        const Eigen::AngleAxisd aa(R);
        const double twist = aa.angle() * aa.axis().dot(m.Cab_tip.col(0)) * kRad2Deg;
        const double v[12] = {t, psi, bl, u(0), u(1), u(2), u(2), -u(1), twist, th(0), th(1), th(2)};
        tip.row(v, 1);
      }
      {
        const Eigen::Vector3d F = x.segment<3>(BeamSystem::rootForce()),
                              M = x.segment<3>(BeamSystem::rootMoment());
        const double v[9] = {t, psi, bl, F(0), F(1), F(2), M(0), M(1), M(2)};
        root.row(v, 1);
      }
      for (int i = 0; i < m.n; ++i) {
        const Eigen::Vector3d u = x.segment<3>(BeamSystem::elementState(i, 0));
        const Eigen::Vector3d th = outputParameters(sys.elementRotation(x, i), clipped);
        const Eigen::Vector3d F = x.segment<3>(BeamSystem::elementState(i, 2));
        const Eigen::Vector3d M = x.segment<3>(BeamSystem::elementState(i, 3));
        const double v[17] = {t,     psi,  bl,   double(i + 1), m.el[i].r_centre,
                              u(0),  u(1), u(2), th(0),         th(1),
                              th(2), F(0), F(1), F(2),          M(0),
                              M(1),  M(2)};
        span.row(v, 2);
      }
      for (double rr : station_r_over_R) {
        Eigen::Vector3d u, F, M;
        stationState(sys, x, rr * radius, u, F, M);
        const double v[16] = {t,    psi,   bl,   rr,   rr * radius, u(0), u(1), u(2),
                              u(2), -u(1), F(0), F(1), F(2),        M(0), M(1), M(2)};
        stations->row(v, 1);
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
        hinges->row(v, 1);
        if (link) {
          const double T = x(sys.linkTension());
          const double lv[5] = {t, psi, bl, st.elongation, T};
          link->row(lv, 1);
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
    hub.row(hv, 0);
    if (swash) {
      const double sv[8] = {t, psi, Fs(0), Fs(1), Fs(2), Ms(0), Ms(1), Ms(2)};
      swash->row(sv, 0);
    }
    if (servos && rotor.swashplate()) {
      const ServoSwashplateComponent& p = *rotor.swashplate();
      const Eigen::Vector3d s = p.state(X), l = p.commandedLengths(), z = p.servoTravel(X),
                            f = p.servoForces(X, Xdot);
      const double v[14] = {
          t,    psi,  s(0), s(1) * kRad2Deg, s(2) * kRad2Deg, l(0), z(0), f(0), l(1), z(1), f(1),
          l(2), z(2), f(2)};
      servos->row(v, 0);
    }
  }
  void flush() {
    for (CsvWriter* w : writers()) w->flush();
  }
};

/// airloads.csv, rotor.csv, inflow.csv (CASE_FORMAT.md).
struct AeroOutputs {
  CsvWriter air, rotor, inflow;
  explicit AeroOutputs(const std::string& dir)
      : air(dir + "/airloads.csv", {"time_s", "psi_deg", "blade", "r_m", "r_over_R", "alpha_deg", "mach",
                                    "inflow_m_s", "lift_N_m", "drag_N_m", "moment_Nm_m", "cl", "cd", "cm"}),
        rotor(dir + "/rotor.csv", {"time_s", "psi_deg", "thrust_N", "torque_Nm", "power_W", "CT",
                                   "CT_over_sigma", "CP", "sectional_power_W", "CL_roll", "CM_pitch"}),
        inflow(dir + "/inflow.csv", {"time_s", "psi_deg", "lambda0"}) {}
  void setFileOutput(bool on) {
    for (CsvWriter* w : {&air, &rotor, &inflow}) w->setFileOutput(on);
  }
  void write(const RotorAerodynamics& a, const MultiBladeSystem& sys, double t) {
    double psi = std::fmod(sys.blade(0).azimuth(t) * kRad2Deg, 360.0);
    if (psi < 0) psi += 360.0;
    if (psi > 360.0 - 1e-9) psi = 0.0;
    const double R = sys.blade(0).model().root_radius + sys.blade(0).model().length;
    for (const auto& s : a.sections()) {
      const double v[14] = {t,      psi,          double(s.blade), s.r_m,  s.r_m / R, s.alpha * kRad2Deg,
                            s.mach, s.inflow_m_s, s.lift,          s.drag, s.moment,  s.cl,
                            s.cd,   s.cm};
      air.row(v, 1);
    }
    const auto& T = a.totals();
    const double rv[11] = {
        t,    psi, T.thrust_N, T.torque_Nm, T.power_W, T.CT, T.CT_over_sigma, T.CP, T.sectional_power_W,
        T.CL, T.CM};
    rotor.row(rv, 0);
    const double iv[3] = {t, psi, a.lambda0()};
    inflow.row(iv, 0);
    air.flush();
    rotor.flush();
    inflow.flush();
  }
};

inline std::unique_ptr<SparseLinearSolver> makeSolver(AnalysisSpec::LinearSolver s) {
  return s == AnalysisSpec::LinearSolver::Umfpack ? makeUmfpackSolver() : makeKluSolver();
}

inline std::string yamlString(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') o += '\\';
    o += ch;
  }
  return o + "\"";
}

/// The steady start of a run: frame a at t = 0 from the undeformed state with its centrifugal tension,
/// coupled with the airloads (and a consistent inflow) when there are any. `reason` keeps the text that the
/// result's reason points into.
inline SteadyResult steadyStart(const AnalysisSpec& an, MultiBladeSystem& sys, RotorAerodynamics* aero,
                                NewtonSolver& newton, Eigen::VectorXd& x, std::string& reason) {
  x = sys.undeformedState(0.0, true);
  SteadyOptions so;
  so.min_fraction = an.continuation_min_fraction;
  so.max_steps = an.continuation_max_steps;
  if (!aero) return solveSteady(sys, newton, 0.0, x, so);
  const CoupledSteadyResult cs = solveCoupledSteady(sys, *aero, newton, x, so);
  SteadyResult st;
  st.converged = cs.converged;
  st.newton_iterations = cs.newton_iterations;
  st.load_steps = cs.coupling_iterations;
  st.residual = cs.thrust_change;
  reason = cs.reason;
  st.reason = reason.c_str();
  return st;
}

/// The first lines of run.yaml: status and reason (then the failure block, if any).
inline void writeRunStatus(std::ostream& y, bool failed, const std::string& reason) {
  y << std::setprecision(12);
  y << "status: " << (failed ? "failed" : "complete") << "\n";
  y << "reason: " << yamlString(reason) << "\n";
}

/// The lines of run.yaml common to every run after status and failure: code version, case file, wall time
/// and the start of `statistics:` (size of the system, linear solver, Jacobian update).
inline void writeRunHeader(std::ostream& y, const CaseSpec& spec, double wall_time_s, MultiBladeSystem& sys,
                           const SparseLinearSolver& lin, bool modified, const char* update_note) {
  y << "code_version: " << yamlString(ROTORSIM_VERSION) << "\n";
  y << "case_file: " << yamlString(spec.file) << "\n";
  y << "wall_time_s: " << wall_time_s << "\n";
  y << "statistics:\n";
  y << "  unknowns: " << sys.size() << "\n";
  y << "  jacobian_nonzeros: " << sys.jacobian().nonZeros() << "\n";
  y << "  linear_solver: " << lin.name() << "\n";
  y << "  jacobian_update: " << (modified ? "modified" : "full") << "  # " << update_note << "\n";
}

/// The conventions block of run.yaml.
inline void writeConventions(std::ostream& y) {
  y << "conventions:\n"
    << "  units: SI\n"
    << "  frame_a: \"hub rotating frame: a1 radial along the undeformed blade, a3 up the shaft, a2 = a3 x a1 "
       "(direction of rotation)\"\n"
    << "  rotations: \"rot1..rot3 are Rodrigues parameters 2 tan(phi/2) e of the section rotation relative "
       "to its "
       "undeformed orientation, components in frame a\"\n"
    << "  span_loads: \"span.csv F, M are element-centre internal loads in the deformed section frame B\"\n"
    << "  root_loads: \"internal force and moment at the root (load the blade transmits to the hub), frame "
       "a, "
       "tension positive\"\n"
    << "  flap_lag: \"flap_m = u3, lag_m = -u2 (positive aft)\"\n";
}

}  // namespace rotorsim::detail
