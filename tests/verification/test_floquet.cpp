// Floquet stability (analysis.floquet, trim/floquet_analysis.hpp) against independent references:
//  1. a rigid flapping blade in forward flight (the rig of test_rigid_blade_trim.cpp: 1 blade, flap hinge and
//     pitch bearing on the axis, very stiff blade, linear airfoil, no inflow model, root cutout 0.125 R):
//     - the monodromy matrix of the reference's own large-angle flap equation (F3) with the rig's pitch link
//       (tests/support/rigid_flap_reference.hpp), integrated by RK4 at 720 steps/rev and differentiated by
//       central differences: its two multipliers;
//     - Liouville's formula for the linear flap equation (F1) (Peters & Hohenemser 1971): the product of the
//       multipliers is exp(−∮ c dψ), c(ψ) = (γ/2)∫ r² u_T dr the flap damping, so for a complex pair
//       Re s = −(γ/16)(1 − r_c⁴) Ω whatever μ is;
//  2. hover: the Floquet exponents of a steady state equal the eigenvalues of the constant-coefficient modal
//     analysis (analysis.type: modes) of the same blade.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "rigid_flap_reference.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/run_case.hpp"
#include "rotorsim/simulation/rotor_analysis.hpp"

using namespace rotorsim;
namespace rf = rotorsim::test::rigid_flap;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kR = 1.0, kOmega = 100.0, kChord = 0.05, kRho = 1.225, kA = 5.73, kMass = 0.35;
constexpr double kLambda = 0.015, kCutout = 0.125, kHorn = 0.05, kLink = 0.5;
constexpr int kElements = 8, kGauss = 3;

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

std::string rigCase(double mu, int steps_per_rev, double theta0) {
  std::ostringstream y;
  y << "schema_version: 1\nname: rigid_floquet\nanalysis:\n  type: periodic\n  steps_per_rev: "
    << steps_per_rev << "\n  initial_state: steady\n"
    << "  periodic: {tol_state: 1.0e-9, tol_CT_over_sigma: 1.0e-11, tol_beta_deg: 1.0e-8, max_revolutions: "
       "60}\n"
    << "  floquet: {modes: 4}\n"
    << "flight: {air_density_kg_m3: " << num(kRho) << ", advance_ratio: " << num(mu)
    << ", shaft_angle_deg: 0.0, climb_speed_m_s: " << num(kLambda * kOmega * kR) << "}\n"
    << "rotor:\n  blades: 1\n  radius_m: " << num(kR) << "\n  omega_rad_s: " << num(kOmega) << "\n"
    << "  root:\n    type: articulated\n    hinges:\n      - {type: flap, radius_m: 0.0}\n"
    << "      - {type: pitch, radius_m: 0.0}\n"
    << "  control:\n    pitch_horn: {attach_m: [0.0, " << num(kHorn) << ", 0.0]}\n"
    << "    pitch_link: {stiffness_N_m: 1.0e9, lower_end_m: [0.0, " << num(kHorn) << ", " << num(-kLink)
    << "]}\n    controls: {collective_deg: " << num(theta0 / kDeg)
    << ", cyclic_cos_deg: 0.0, cyclic_sin_deg: 0.0}\n"
    << "  aero:\n    chord_m: " << num(kChord) << "\n"
    << "    airfoil: {linear: {cl_alpha_per_rad: " << num(kA) << ", alpha0_deg: 0.0, cd0: 0.0, cm0: 0.0}}\n"
    << "    root_cutout_m: " << num(kCutout) << "\n    tip_loss: none\n    gauss_points: " << kGauss << "\n"
    << "  inflow: {model: none}\n  blade:\n    root_radius_m: 0.0\n    elements: " << kElements << "\n"
    << "    sections:\n      - r_m: 0.0\n        stiffness_diag: [1.0e9, 1.0e20, 1.0e20, 1.0e7, 1.0e7, "
       "1.0e8]\n"
    << "        mass_per_length_kg_m: " << num(kMass) << "\n        inertia_diag: [2.0e-8, 1.0e-8, 1.0e-8]\n";
  return y.str();
}

rf::Rotor referenceRotor(double mu) {
  const double inertia = kMass * std::pow(kR, 3) * (1.0 / 3.0 - 1.0 / (12.0 * kElements * kElements));  // I_h
  rf::Rotor p;
  p.gamma = kRho * kA * kChord * std::pow(kR, 4) / inertia;
  p.mu = mu;
  p.lambda = kLambda;
  p.a = kA;
  p.root_cutout = kCutout / kR;
  return p;
}

/// The two multipliers of the reference's (F3) with the rig's link, RK4 at `steps` per revolution, about its
/// periodic state, by central differences of one revolution.
Eigen::Vector2cd referenceMultipliers(const rf::Rotor& p, const rf::Controls& c, int steps) {
  rf::MarchOptions o;
  o.model = rf::Model::LargeAngle;
  o.scheme = rf::Scheme::Rk4;
  o.steps_per_rev = steps;
  o.quadrature = rf::gaussElements(static_cast<int>(std::lround(kElements * (1.0 - kCutout / kR))), kGauss,
                                   kCutout / kR, 1.0);
  o.link = {kHorn / kR, kLink / kR};
  const rf::MarchResult periodic = rf::marchToPeriodic(p, c, o);
  REQUIRE(periodic.converged);
  o.max_revolutions = 1;
  o.tol = 0.0;
  Eigen::Matrix2d phi;
  const double e = 1e-6;
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector2d d = e * Eigen::Vector2d::Unit(j);
    phi.col(j) = (rf::marchToPeriodic(p, c, o, periodic.end_state + d).end_state -
                  rf::marchToPeriodic(p, c, o, periodic.end_state - d).end_state) /
                 (2 * e);
  }
  return Eigen::EigenSolver<Eigen::Matrix2d>(phi).eigenvalues();
}

AnalysisResult runPeriodic(const std::string& text) {
  const CaseSpec spec = readCaseText(text, "floquet.yaml");
  RotorAnalysis a(RotorModel::fromCase(spec), AnalysisSettings::fromCase(spec));
  return a.run();
}

}  // namespace

TEST_CASE("Floquet: rigid flapping blade in forward flight against the flap equation's monodromy matrix",
          "[verification]") {
  const double mu = GENERATE(0.1, 0.3);
  const rf::Controls c{6.0 * kDeg, 0.0, 0.0};
  const AnalysisResult r = runPeriodic(rigCase(mu, 360, c.theta0));
  INFO("mu " << mu << ": " << r.reason);
  REQUIRE(r.ok);
  REQUIRE(!r.floquet.empty());
  const FloquetRecord& f = r.floquet.front();  // the flap mode: the only one that survives a revolution
  CHECK(f.kind == "flap");
  CHECK(f.mbc == "blade");
  const rf::Rotor p = referenceRotor(mu);
  const Eigen::Vector2cd ref = referenceMultipliers(p, c, 720);
  REQUIRE(std::abs(ref(0).imag()) > 0);  // a complex pair
  const std::complex<double> lr = ref(0).imag() * f.multiplier.imag() >= 0 ? ref(0) : ref(1);
  // BDF2 at 360 steps/rev against RK4 (exact to ~1e-10 here): its time error on a 1/rev mode with
  // ζ ≈ 0.19, ~1e-4 of |λ|; the central differences of both sides ~1e-9.
  INFO("rotorsim multiplier " << f.multiplier << ", reference " << lr << ", |difference| "
                              << std::abs(f.multiplier - lr));
  CHECK(std::abs(f.multiplier - lr) < 2e-3 * std::abs(lr));
  // the time step's share: at 720 steps/rev the difference falls (measured: 2.6× at μ = 0.1; 1.9× at
  // μ = 0.3, where the reverse-flow region r < μ crosses the cutout and the lift's kink at u_T = 0 lowers the
  // order)
  const AnalysisResult r720 = runPeriodic(rigCase(mu, 720, c.theta0));
  REQUIRE(r720.ok);
  REQUIRE(!r720.floquet.empty());
  const double d360 = std::abs(f.multiplier - lr), d720 = std::abs(r720.floquet.front().multiplier - lr);
  INFO("difference at 360 steps/rev " << d360 << ", at 720 " << d720);
  CHECK(d720 < 0.7 * d360);
  // Liouville on the linear equation (F1): Re s = −(γ/16)(1 − r_c⁴) Ω for every μ; rotorsim's lifting line
  // is the large-angle model, whose damping differs by O(φ α) ≈ 0.5% here.
  const double re_liouville = -p.gamma / 16.0 * (1.0 - std::pow(kCutout / kR, 4)) * kOmega;
  INFO("Re s " << f.exponent.real() << " 1/s, Liouville " << re_liouville);
  CHECK(std::abs(f.exponent.real() - re_liouville) < 0.01 * std::abs(re_liouville));
  // frequency: the damped flap frequency of the linear equation at μ = 0, √(1 − ζ²) per rev with
  // ζ = γ(1 − r_c⁴)/16 (the rotating frame; branch k resolved from the mode's time history); μ moves it
  // by O(μ²) (~1% at μ = 0.3)
  const double zeta = p.gamma * (1.0 - std::pow(kCutout / kR, 4)) / 16.0;
  INFO("frequency " << f.frequency_per_rev << " per rev, damping " << f.damping_ratio << "; linear hover "
                    << std::sqrt(1 - zeta * zeta) << ", " << zeta);
  CHECK(std::abs(f.frequency_per_rev - std::sqrt(1 - zeta * zeta)) < 0.02);
  CHECK(std::abs(f.damping_ratio - zeta) < 0.02 * zeta);
}

TEST_CASE("Floquet: in hover the exponents equal the modes of the constant-coefficient system",
          "[verification]") {
  // The articulated vacuum rotor's blade (cases/seed_articulated_rotor_vacuum.yaml: flap, lag with damper,
  // pitch link), one blade at collective pitch: the periodic state is steady, Φ = exp(A T) exactly, and the
  // Floquet exponents must be the modal eigenvalues, up to BDF2's time error (period ~ (ωΔt)²/12, damping
  // ~ (ωΔt)³: below 1e-3 relative for ω ≤ 3/rev at 720 steps/rev).
  const std::string file = std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_articulated_rotor_vacuum.yaml";
  const CaseSpec mspec = readCase(file, {"rotor.blades=1", "analysis={type: modes}"});
  const AnalysisResult modes =
      RotorAnalysis(RotorModel::fromCase(mspec), AnalysisSettings::fromCase(mspec)).modes();
  REQUIRE(modes.ok);
  const CaseSpec pspec = readCase(file, {"rotor.blades=1",
                                         "analysis={type: periodic, integrator: bdf2, "
                                         "steps_per_rev: 720, initial_state: steady, floquet: {modes: 3}}"});
  const AnalysisResult fl =
      RotorAnalysis(RotorModel::fromCase(pspec), AnalysisSettings::fromCase(pspec)).periodic();
  INFO(fl.reason);
  REQUIRE(fl.ok);
  REQUIRE(fl.floquet.size() >= 2);
  for (const FloquetRecord& f : fl.floquet) {
    // the mode of the modal analysis nearest in s
    const ModeRecord* best = nullptr;
    for (const ModeRecord& m : modes.modes)
      if (!m.fan_plot &&
          (!best || std::abs(m.eigenvalue - f.exponent) < std::abs(best->eigenvalue - f.exponent)))
        best = &m;
    REQUIRE(best);
    INFO("Floquet " << f.kind << " s = " << f.exponent << " (" << f.frequency_per_rev << "/rev, zeta "
                    << f.damping_ratio << "); modes " << best->kind << " s = " << best->eigenvalue);
    CHECK(f.kind == best->kind);
    CHECK(std::abs(f.exponent - best->eigenvalue) < 2e-3 * std::abs(best->eigenvalue));
  }
}
