// The fully resolved case (after defaults, unit conversion, interpolation), all in SI.
// The case reader (io/case_reader.hpp) builds it from YAML; the simulation consumes it; run.yaml echoes it.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "rotorsim/math/time_function.hpp"

namespace rotorsim {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Sectional properties at one radial station, Hodges/VABS order (CONVENTIONS.md).
struct SectionStation {
  double r_m = 0.0;     // radial station, from the rotation axis (hub centre)
  Matrix6d stiffness;   // K: [F1 F2 F3 M1 M2 M3] = K [g11 2g12 2g13 k1 k2 k3]
  Matrix6d compliance;  // S = K^-1, built exactly where the input allows (diagonal / engineering form)
  Matrix6d mass;        // [[mu I, -mu xi~], [mu xi~, i]] about the reference line
};

struct TwistStation {
  double r_m = 0.0;
  double twist_rad = 0.0;  // pretwist, nose up positive (rotation about a1)
};

enum class LoadFrame { A, B };  // A: dead (hub rotating frame a), B: follower (deformed section frame)

struct PointLoad {
  enum class At { Tip, Root, Station };
  At at = At::Tip;
  double r_m = 0.0;  // for Station: radial station from the rotation axis
  LoadFrame frame = LoadFrame::A;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();
  TimeFunction time_function;
};

/// Distributed loads per unit length from a table over r (and optionally azimuth psi):
/// values[(ir * npsi + ipsi)] = [fx fy fz mx my mz] (N/m, N m/m), bilinear interpolation,
/// periodic in psi. psi_rad empty means no azimuth dependence.
struct DistributedLoad {
  std::string file;
  LoadFrame frame = LoadFrame::A;
  std::vector<double> r_m;
  std::vector<double> psi_rad;
  std::vector<Eigen::Matrix<double, 6, 1>> values;
  TimeFunction time_function;
};

struct NewtonSettings {
  double tol = 1.0e-10;  // on the scaled residual and update (inf-norm)
  int max_iter = 25;
};

/// analysis.type: modes — eigen-analysis about the steady state, optionally over a list of spin rates.
struct ModesSpec {
  int count = 20;                         // modes written per spin rate
  std::vector<double> omega_sweep_rad_s;  // fan plot spin rates; empty: only rotor.omega_rad_s
};

/// analysis.integrator: ida — SUNDIALS IDA settings.
struct IdaSpec {
  double rtol = 1e-6;
  double atol = 1e-6;  // multiplied by each unknown's characteristic size
  int max_order = 2;   // BDF orders > 2 are not A-stable: undamped stiff beam modes need ≤ 2
  enum class Linear { Project, SundialsKlu };
  Linear linear = Linear::Project;
  bool calc_ic = false;  // IDACalcIC for inconsistent starts (initial_state: undeformed)
};

/// analysis.periodic — the periodic march (analysis.type periodic | trim): revolution-to-revolution changes
/// below which the response counts as periodic. Under trim, unset output tolerances are a tenth of the trim
/// tolerances.
struct PeriodicSpec {
  double tol_state = 1.0e-4;  // ‖(X_k − X_{k−1})/scale‖_∞ at ψ = 0
  double tol_CT_over_sigma = 1.0e-6;
  double tol_beta_rad = 1.0e-3 * 3.14159265358979323846 / 180.0;
  bool tol_CT_over_sigma_given = false, tol_beta_given = false;
  int min_revolutions = 2;
  int max_revolutions = 60;  // per periodic solution
};

/// Top-level `trim` (analysis.type: trim): wind-tunnel trim of the controls to targets.
struct TrimSpec {
  enum class Target { CT_over_sigma, Beta1c, Beta1s };
  enum class Control { Collective, CyclicCos, CyclicSin, Height, TiltCos, TiltSin };
  std::vector<Target> targets;
  std::vector<double> target_values;  // SI (β in rad)
  std::vector<Control> controls;      // as many as targets
  double tol_CT_over_sigma = 1.0e-5;
  double tol_beta_rad = 0.005 * 3.14159265358979323846 / 180.0;
  int max_iter = 20;
  double max_step_rad = 2.0 * 3.14159265358979323846 / 180.0;      // per iteration, per control
  double perturbation_rad = 0.1 * 3.14159265358979323846 / 180.0;  // finite-difference step
};

struct AnalysisSpec {
  enum class Type { Static, Transient, Modes, Periodic, Trim };
  enum class Integrator { Bdf2, Ida };
  enum class InitialState { Steady, Undeformed };
  enum class LinearSolver { Umfpack, Klu };
  enum class JacobianUpdate { Full, Modified };
  Type type = Type::Static;
  Integrator integrator = Integrator::Bdf2;
  double dt_s = 1.0e-3;
  double t_end_s = 1.0;
  NewtonSettings newton;
  InitialState initial_state = InitialState::Steady;
  int output_every = 1;
  LinearSolver linear_solver = LinearSolver::Klu;
  JacobianUpdate jacobian_update = JacobianUpdate::Modified;  // fastest robust choice (bench/)
  // Static continuation (automatic load stepping).
  double continuation_min_fraction = 1.0e-6;
  int continuation_max_steps = 2000;
  ModesSpec modes;
  IdaSpec ida;
  int steps_per_rev = 0;  // periodic | trim: steps per revolution (from steps_per_rev or dt_s)
  PeriodicSpec periodic;
};

struct BladeSpec {
  double root_radius_m = 0.0;  // where the beam starts (distance from the rotation axis)
  double length_m = 1.0;       // beam length, root attachment to tip
  int elements = 10;
  std::vector<SectionStation> sections;  // sorted by r_m; linear interpolation, held at the ends
  std::vector<TwistStation> twist;       // sorted by r_m; empty = no pretwist
};

/// One hinge of an articulated root (rotor.root.hinges, from the hub outwards).
struct HingeSpec {
  enum class Type { Flap, Lag, Pitch };
  Type type = Type::Flap;
  double radius_m = 0.0;  // distance of the hinge from the rotation axis (along the arm)
  double spring_Nm_per_rad = 0.0;
  double damper_Nms_per_rad = 0.0;
  double delta3_rad = 0.0;  // flap hinge only: pitch–flap coupling, δ3 > 0 pitch down for flap up
};

/// Control system (seed eqs. 13–16): rigid pitch horn, elastic pitch link, rigid rotating swashplate.
struct ControlSpec {
  bool enabled = false;
  Eigen::Vector3d horn_attach_m =
      Eigen::Vector3d::Zero();  // P relative to the pitch bearing, frame a, zero pitch
  Eigen::Vector3d link_lower_end_m = Eigen::Vector3d::Zero();  // C at zero controls, frame a (absolute)
  double link_stiffness_N_m = 0.0;
  double link_damping_Ns_m = 0.0;
  double link_length_m = -1.0;        // undeformed length; < 0: |P − C| at zero controls (unstressed)
  double swashplate_phase_rad = 0.0;  // azimuth of the link's lower end relative to its blade
  enum class Mode { Controls, Swashplate };
  Mode mode = Mode::Controls;
  double collective_rad = 0.0, cyclic_cos_rad = 0.0, cyclic_sin_rad = 0.0;  // θ0, θ1c, θ1s
  double height_m = 0.0, tilt_cos_rad = 0.0, tilt_sin_rad = 0.0;            // swashplate form
  // swashplate.servos: the elastic non-rotating swashplate on three servos (control/servo_swashplate.hpp);
  // absent: the prescribed (rigid) swashplate. Needs the swashplate form of the controls.
  bool servos = false;
  double servo_radius_m = 0.0, servo_stiffness_N_m = 0.0, servo_damping_Ns_m = 0.0;
  std::array<double, 3> servo_azimuths_rad{0.0, 0.0, 0.0};
};

/// rotor.aero: lifting line (aero/lifting_line_section.hpp).
struct AeroSpec {
  bool enabled = false;
  std::vector<std::pair<double, double>> chord_m;  // (r_m, chord); one entry: constant
  enum class Airfoil { Linear, C81, Csv };
  Airfoil airfoil = Airfoil::Linear;
  double cl_alpha_per_rad = 5.73, alpha0_rad = 0.0, cd0 = 0.01, cm0 = 0.0;
  std::string airfoil_file;
  /// `airfoils:` spanwise distribution (instead of `airfoil:`): coefficients blended linearly in r between
  /// the stations, constant outside.
  struct Station {
    double r_m = 0.0;
    Airfoil airfoil = Airfoil::Linear;
    double cl_alpha_per_rad = 5.73, alpha0_rad = 0.0, cd0 = 0.01, cm0 = 0.0;
    std::string file;
  };
  std::vector<Station> stations;
  double ac_offset_m = 0.0;       // chordwise, positive toward the leading edge
  double root_cutout_m = 0.0;     // radial station where the lifting surface starts
  bool tip_loss = false;          // Prandtl
  int gauss_points = 2;           // per element
  bool pitch_rate_terms = false;  // quasi-steady pitch-rate lift and moment (aero/lifting_line_section.hpp)
};

/// rotor.inflow
struct InflowSpec {
  enum class Model { None, Uniform, Drees, PittPeters, PetersHe };
  Model model = Model::Uniform;
  int harmonics = 4, radial_shapes = 6;
};

/// flight: the wind-tunnel condition (shaft fixed).
struct FlightSpec {
  double air_density_kg_m3 = 1.225;
  double speed_of_sound_m_s = 340.3;
  double advance_ratio = 0.0;       // μ = V cos αs / (ΩR)
  double shaft_angle_rad = 0.0;     // positive aft
  double climb_inflow_ratio = 0.0;  // λ_c = V_climb/(ΩR), positive up the shaft (axial climb)
};

struct RotorSpec {
  int blades = 1;
  double omega_rad_s = 0.0;
  bool clockwise = false;            // rotation: cw mirrors the fixed-frame y axis only
  TimeFunction omega_time_function;  // Omega(t) = omega_rad_s * g(t) (spin-up); constant 1 by default
  enum class Root { Clamped, Articulated };
  Root root = Root::Clamped;
  double precone_rad = 0.0;
  std::vector<HingeSpec> hinges;  // articulated: from the hub outwards, at most one of each type
  ControlSpec control;
  AeroSpec aero;
  InflowSpec inflow;
  double radius_m = 0.0;  // hub centre to tip (root radius + length)
  BladeSpec blade;
};

struct OutputSpec {
  int every = 1;
  int harmonics = -1;                     // highest harmonic in harmonics.csv; < 0: max(10, 2 N_blades)
  std::vector<double> stations_r_over_R;  // stations.csv: states interpolated at these r/R
};

struct CaseSpec {
  std::string file;  // path of the case file, as given
  int schema_version = 1;
  std::string name;
  AnalysisSpec analysis;
  RotorSpec rotor;
  std::vector<PointLoad> point_loads;
  std::vector<DistributedLoad> distributed_loads;
  FlightSpec flight;
  TrimSpec trim;
  OutputSpec output;
};

}  // namespace rotorsim
