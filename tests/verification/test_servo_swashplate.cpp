// The servo swashplate against today's prescribed swashplate (rigid limit) and against a hand-derived
// swashplate tilt frequency (docs/theory.md, "Servo swashplate").
#include <catch2/catch.hpp>

#include <cmath>
#include "steady_rotor.hpp"

#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/solve/modal_analysis.hpp"
#include "rotorsim/solve/newton.hpp"
#include "rotorsim/solve/sparse_linear_solver.hpp"
#include "rotorsim/solve/steady_solver.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

HingeSpec hinge(HingeSpec::Type t, double r) {
  HingeSpec h;
  h.type = t;
  h.radius_m = r;
  return h;
}

constexpr double kHinge = 0.1, kHorn = 0.03, kLink = 2e4, kServoRadius = 0.15;
constexpr double kI22 = 2e-4, kI33 = 3e-3;  // i11 = i22 + i33

/// N stiff blades (R = 1 m) on flap (optional) and pitch hinges at 0.1 m, horn arm h = 0.03 m along a2, a
/// vertical link to the swashplate (lower end 0.2 m below the horn point), swashplate form of the controls.
CaseSpec plateRotor(int blades, double omega, bool flap, double height, double tilt_c, double tilt_s,
                    int elements = 8) {
  CaseSpec c;
  c.rotor.blades = blades;
  c.rotor.omega_rad_s = omega;
  c.rotor.root = RotorSpec::Root::Articulated;
  if (flap) c.rotor.hinges.push_back(hinge(HingeSpec::Type::Flap, kHinge));
  c.rotor.hinges.push_back(hinge(HingeSpec::Type::Pitch, kHinge));
  c.rotor.blade = uniformBlade(1.0 - kHinge, elements,
                               diagonalSection(0, diag6(1e9, 1e20, 1e20, 1e6, 1e6, 1e6), 1.0,
                                               Eigen::Vector3d(kI22 + kI33, kI22, kI33)),
                               kHinge);
  ControlSpec& ctl = c.rotor.control;
  ctl.enabled = true;
  ctl.horn_attach_m = Eigen::Vector3d(0, kHorn, 0);
  ctl.link_lower_end_m = Eigen::Vector3d(kHinge, kHorn, -0.2);
  ctl.link_stiffness_N_m = kLink;
  ctl.mode = ControlSpec::Mode::Swashplate;
  ctl.height_m = height;
  ctl.tilt_cos_rad = tilt_c;
  ctl.tilt_sin_rad = tilt_s;
  return c;
}

void addServos(CaseSpec& c, double stiffness) {
  ControlSpec& ctl = c.rotor.control;
  ctl.servos = true;
  ctl.servo_radius_m = kServoRadius;
  ctl.servo_azimuths_rad = {0.0, 2.0 * M_PI / 3.0, 4.0 * M_PI / 3.0};
  ctl.servo_stiffness_N_m = stiffness;
}

using Steady = rotorsim::test::SteadyRotor;
Steady steady(const CaseSpec& c) { return rotorsim::test::steadyRotor(c); }

}  // namespace

TEST_CASE("Servo swashplate, rigid limit: stiff servos reproduce the prescribed swashplate",
          "[verification]") {
  // Steady state (Ω = 50 rad/s, vacuum: the links carry the propeller moment) of 3 blades with flap and pitch
  // hinges, collective 8° and both tilts commanded. Prescribed swashplate (today's swashplate form) against
  // servos of stiffness k_s. The plate settles at s = s* + δs with δs = K⁻¹ Q (K = k_s GᵀG, Q the links'
  // generalized force); the lower end of link m then sits g_m·δs higher than prescribed, and the link and
  // blade (pitch stiffness K_p from the propeller moment, in series with the link k_pl h²) answer with
  //   |ΔT_m| = k_pl K_p/(K_p + k_pl h²) |g_m·δs| ≤ k_pl |g_m·δs|,   |Δθ_m| ≤ |g_m·δs| / (h cos θ),
  // to first order, so the difference is of the order of the stiffness ratio k_pl/k_s. The bounds are
  // checked with 10% margin for the second-order terms (plus Newton's tolerance), and the difference must
  // fall as 1/k_s (ratio 10 ± 3% between k_s = 1e8 and 1e9 N/m).
  const double height = kHorn * std::sin(8.0 * M_PI / 180.0), tc = 0.02, ts = -0.015;
  const CaseSpec base = plateRotor(3, 50.0, true, height, tc, ts);
  const Steady ref = steady(base);
  const int nb = 3;
  std::vector<double> dT_max;
  for (double ks : {1e8, 1e9}) {
    CaseSpec c = base;
    addServos(c, ks);
    const Steady s = steady(c);
    const ServoSwashplateComponent& plate = *s.rotor->swashplate();
    const Eigen::Vector3d ds = plate.state(s.x) - plate.command();
    double worst_T = 0.0, worst_bound_ratio = 0.0, worst_theta = 0.0;
    for (int m = 0; m < nb; ++m) {
      const BeamSystem& bp = ref.rotor->blade(m);
      const BeamSystem& bs = s.rotor->blade(m);
      const Eigen::VectorXd xr = ref.rotor->part(ref.x, m), xs = s.rotor->part(s.x, m);
      const double dT = xs(bs.linkTension()) - xr(bp.linkTension());
      const double theta = xr(bp.hingeAngles() + 1);
      const double dth = xs(bs.hingeAngles() + 1) - theta;
      const double gds = std::abs(bs.articulatedRoot()->drive.plateGradient(bs.bladeAzimuth(0.0)).dot(ds));
      INFO("k_s " << ks << " blade " << m + 1 << ": T " << xr(bp.linkTension()) << " N, dT " << dT
                  << " N, bound " << kLink * gds << "; pitch " << theta << " rad, dtheta " << dth
                  << ", bound " << gds / (kHorn * std::cos(theta)));
      CHECK(std::abs(dT) <= 1.1 * kLink * gds + 1e-9);
      CHECK(std::abs(dth) <= 1.1 * gds / (kHorn * std::cos(theta)) + 1e-12);
      worst_T = std::max(worst_T, std::abs(dT));
      worst_theta = std::max(worst_theta, std::abs(dth));
      worst_bound_ratio = std::max(worst_bound_ratio, std::abs(dT) / (kLink * gds));
    }
    WARN("rigid limit k_s = " << ks << " N/m: max |dT| = " << worst_T << " N, max |dtheta| = " << worst_theta
                              << " rad, max |dT|/(k_pl |g.ds|) = " << worst_bound_ratio
                              << ", |ds| = " << ds.transpose());
    dT_max.push_back(worst_T);
  }
  CHECK(dT_max[0] / dT_max[1] == Approx(10.0).epsilon(0.03));
}

TEST_CASE("Servo swashplate tilt frequency = hand-derived series-spring formula", "[verification]") {
  // Non-rotating (Ω = 0) rotor of N = 4 stiff blades on pitch bearings only, vertical links, servos 120°
  // apart. Blade m feathers by θ_m (inertia I_f = i11 L about the pitch axis); the horn point rises h θ_m and
  // the lower end g_m·s (g_m = (1, r_C cos ψ_m, r_C sin ψ_m)), so the link stretches by h θ_m − g_m·s.
  //   T = ½ I_f Σ θ̇_m²,  V = ½ k_pl Σ (h θ_m − g_m·s)² + ½ sᵀ K s,  K = k_s GᵀG = k_s diag(3, 3r_s²/2,
  //   3r_s²/2).
  // The plate is massless: ∂V/∂s = 0. In the tilt mode θ_m = θ cos ψ_m, s = (0, α, 0), with Σ cos² ψ_m = N/2:
  //   K_α α = k_pl r_C h (N/2) θ − k_pl r_C² (N/2) α  →  α = (N/2) k_pl r_C h θ / (K_α + (N/2) k_pl r_C²),
  // and each blade I_f θ̈ + k_pl h (h θ − r_C α) = 0, so the link and the plate act as springs in series:
  //   ω_tilt² = k_pl h² K_α / [(K_α + (N/2) k_pl r_C²) I_f],   K_α = (3/2) k_s r_s².
  // Likewise the heave mode (θ_m = θ, s = (h_s, 0, 0)): ω_heave² = k_pl h² K_h / [(K_h + N k_pl) I_f], K_h =
  // 3k_s, and the reactionless mode (θ_m ∝ cos 2ψ_m, plate still): ω² = k_pl h² / I_f. Rigid servos (k_s → ∞)
  // give ω_tilt² = K_α h² / ((N/2) r_C² I_f) in the rigid-link limit. k_s is chosen so that K_α ≈ (N/2) k_pl
  // r_C² (the plate halves the tilt stiffness: a sharp test of the coupling). Model error: the blades'
  // elastic torsion (GJ = 1e6 N m², series compliance L/(3GJ) against 1/(k_pl h²): 5e-6 relative) and the
  // links' zero preload (Ω = 0: no geometric stiffness): tolerance 1e-3.
  const int N = 4;
  const double ks = 1.3e4;
  CaseSpec c = plateRotor(N, 0.0, false, 0.0, 0.0, 0.0);
  addServos(c, ks);
  const Steady s = steady(c);
  const double L = 1.0 - kHinge, If = (kI22 + kI33) * L, h = kHorn;
  const double rc = std::hypot(kHinge, kHorn);
  const double Ka = 1.5 * ks * kServoRadius * kServoRadius, Kh = 3.0 * ks;
  const double w_tilt = std::sqrt(kLink * h * h * Ka / ((Ka + 0.5 * N * kLink * rc * rc) * If));
  const double w_heave = std::sqrt(kLink * h * h * Kh / ((Kh + N * kLink) * If));
  const double w_free = std::sqrt(kLink * h * h / If);
  auto lin = makeKluSolver();
  const auto modes = modalAnalysis(*s.rotor, *lin, 0.0, s.x, 8);
  std::vector<double> w;
  for (const auto& m : modes) w.push_back(std::abs(m.eigenvalue.imag()));
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end(), [](double a, double b) { return std::abs(a - b) < 1e-9 * b; }),
          w.end());
  REQUIRE(w.size() >= 3);
  std::string list;
  for (double v : w) list += std::to_string(v) + " ";
  INFO("modal |Im s|: " << list << "; hand: heave " << w_heave << ", tilt " << w_tilt << ", reactionless "
                        << w_free);
  // the lowest feathering modes: heave (1), tilt (a pair), reactionless (1)
  int tilt = 0;
  for (const auto& m : modes)
    if (std::abs(std::abs(m.eigenvalue.imag()) / w_tilt - 1.0) < 1e-3) ++tilt;
  CHECK(tilt >= 2);  // α_c and α_s (complex pairs may be listed once or twice)
  CHECK(w[0] == Approx(w_heave).epsilon(1e-3));
  CHECK(w[1] == Approx(w_tilt).epsilon(1e-3));
  CHECK(w[2] == Approx(w_free).epsilon(1e-3));
  WARN("tilt frequency: modal " << w[1] << " rad/s, hand-derived " << w_tilt << " (rel. diff "
                                << w[1] / w_tilt - 1.0 << "); heave " << w[0] << " vs " << w_heave
                                << "; reactionless " << w[2] << " vs " << w_free);
}
