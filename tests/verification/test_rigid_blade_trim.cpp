// Rigid-blade limit of the periodic response (analysis.type: periodic) and of the wind-tunnel trim
// (analysis.type: trim) against the flapping reference tests/support/rigid_flap_reference.hpp (closed-form
// first-harmonic solution, exact harmonic-balance solution of the linear flap equation, and marches of the
// large-angle model), through the whole path: case text → case reader → runCase → harmonics.csv, trim.csv.
//
// The rig: 1 blade, R = 1 m, Ω = 100 rad/s, chord 0.05 m, ρ = 1.225, linear airfoil a = 5.73 without drag or
// moment, m = 0.35 kg/m (γ ≈ 3), flap hinge and pitch bearing on the axis (flap inboard), no lag hinge, very
// stiff untwisted blade (8 elements, 3 Gauss points; EI ≥ 1e7: elastic flap frequency ~8e4 rad/s, so elastic
// effects ~(Ω/ω)² ≈ 2e-6 relative; EA = 1e9: centrifugal stretch ~2e-6), section inertias 1e-8 with i22 = i33
// (no propeller moment), no inflow model: the uniform inflow λ = 0.015 is the climb speed λΩR, μ = 0.1,
// shaft vertical. Root cutout 0.125 R ≥ μR on an element boundary: no reverse flow, which the linear theory's
// signed-u_T lift and rotorsim's reverse-flow airfoil (lift linear in the angle to the reversed chord) treat
// differently. The reference uses the same cutout (its closed form has the cutout moments I_k; at r_c = 0 it
// reduces to Johnson's formulas).
//
// Known model differences between rotorsim's rig and the linear theory, each modelled in the "rotorsim-limit"
// reference (large-angle model (F3) + pitch link (L1) + BDF2 with predicted airloads, same radial
// quadrature):
//  - Lock number: rotorsim's element-centred momenta give the midpoint-rule flap inertia
//    I_h = m R³ (1/3 − 1/(12 n²)), 0.39% below m R³/3 at n = 8; the reference uses γ = ρacR⁴/I_h (with
//    m R³/3 instead, β0 would be 0.39% = 7e-3° off).
//  - pitch link: the horn's lift is h sin θ cos β, so a rigid link gives θ ≈ asin(sin θ_c / cos β) (+3e-3° on
//    θ0 here), less the link's tilt.
//  - exact inflow angle, sin β cos β and cos β (φ², β² ~ 1e-3 relative); BDF2's time error at 360 steps/rev.
// A linearly twisted blade (θ_tw = −8°) checks that every Gauss point carries its own pretwist
// (element-centre twist, as rotorsim first had, put C_T/σ 0.73% and β0 1% high at −6° on 8 elements).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <tuple>

#include "output_files.hpp"
#include "rigid_flap_reference.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/csv_table.hpp"
#include "rotorsim/io/run_case.hpp"

using namespace rotorsim;
namespace rf = rotorsim::test::rigid_flap;
using rotorsim::test::harmonic;
using rotorsim::test::Harmonics;
using rotorsim::test::readHarmonics;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kR = 1.0, kOmega = 100.0, kChord = 0.05, kRho = 1.225, kA = 5.73, kMass = 0.35;
constexpr double kMu = 0.1, kLambda = 0.015, kCutout = 0.125, kHorn = 0.05, kLink = 0.5;
constexpr int kElements = 8, kGauss = 3, kStepsPerRev = 360;

// Tolerances of rotorsim against the rotorsim-limit reference (which models everything listed above):
// elastic deflection and stretch ~2e-6 relative (C_T/σ ~ 0.06–0.08: ~1.5e-7; flapping ~0.03 rad: ~6e-8
// rad), periodicity tolerance 1e-6° = 1.7e-8 rad, and a difference between rotorsim's time discretisation
// and the reference's plain BDF2 with predicted airloads of up to 4.5e-7 rad in β1c at 360 steps/rev
// (measured at the trim condition; it halves with the step: 2.6e-5°, 1.4e-5°, 7.0e-6° at 360, 720, 1440).
// Observed at the two conditions: β within 4.5e-7 rad, C_T/σ within 2.5e-7, pitch within 1e-9 rad.
constexpr double kTolBeta = 1.5e-6;   // rad (8.6e-5°)
constexpr double kTolCT = 1.0e-6;     // C_T/σ (1.7e-5 relative)
constexpr double kTolPitch = 1.0e-7;  // rad, pitch harmonics (the link kinematics are exact in both)

// Trim tolerances asked of rotorsim (trim.tol), tight enough not to dominate the comparison.
constexpr double kTrimTolCT = 1.0e-6, kTrimTolBetaDeg = 1.0e-4;

rf::Rotor referenceRotor(double theta_tw = 0.0) {
  const double inertia = kMass * std::pow(kR, 3) * (1.0 / 3.0 - 1.0 / (12.0 * kElements * kElements));  // I_h
  rf::Rotor p;
  p.gamma = kRho * kA * kChord * std::pow(kR, 4) / inertia;
  p.mu = kMu;
  p.lambda = kLambda;
  p.theta_tw = theta_tw;
  p.a = kA;
  p.root_cutout = kCutout / kR;
  return p;
}

/// The rotorsim-limit reference: large-angle model, the rig's pitch link, BDF2 with predicted airloads at
/// rotorsim's step and on rotorsim's radial quadrature (Gauss points of the elements outboard of the cutout).
rf::MarchOptions rotorsimLimit() {
  rf::MarchOptions o;
  o.model = rf::Model::LargeAngle;
  o.scheme = rf::Scheme::Bdf2Predicted;
  o.steps_per_rev = kStepsPerRev;
  o.quadrature = rf::gaussElements(static_cast<int>(std::lround(kElements * (1.0 - kCutout / kR))), kGauss,
                                   kCutout / kR, 1.0);
  o.link = {kHorn / kR, kLink / kR};
  return o;
}

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

/// The rig as a case file; `analysis_type` periodic or trim, `trim` the trim block (or empty).
std::string rigCase(const std::string& name, const std::string& analysis_type, const rf::Controls& c,
                    const std::string& trim = "", double theta_tw = 0.0) {
  std::ostringstream y;
  y << "schema_version: 1\n"
    << "name: " << name << "\n"
    << "analysis:\n"
    << "  type: " << analysis_type << "\n"
    << "  steps_per_rev: " << kStepsPerRev << "\n"
    << "  initial_state: steady\n"
    << "  periodic: {tol_state: 1.0e-6, tol_CT_over_sigma: 1.0e-9, tol_beta_deg: 1.0e-6, max_revolutions: "
       "60}\n"
    << "flight: {air_density_kg_m3: " << num(kRho) << ", advance_ratio: " << num(kMu)
    << ", shaft_angle_deg: 0.0, climb_speed_m_s: " << num(kLambda * kOmega * kR) << "}\n"
    << "rotor:\n"
    << "  blades: 1\n"
    << "  radius_m: " << num(kR) << "\n"
    << "  omega_rad_s: " << num(kOmega) << "\n"
    << "  root:\n"
    << "    type: articulated\n"
    << "    hinges:\n"
    << "      - {type: flap, radius_m: 0.0}\n"
    << "      - {type: pitch, radius_m: 0.0}\n"
    << "  control:\n"
    << "    pitch_horn: {attach_m: [0.0, " << num(kHorn) << ", 0.0]}\n"
    << "    pitch_link: {stiffness_N_m: 1.0e9, lower_end_m: [0.0, " << num(kHorn) << ", " << num(-kLink)
    << "]}\n"
    << "    controls: {collective_deg: " << num(c.theta0 / kDeg)
    << ", cyclic_cos_deg: " << num(c.theta1c / kDeg) << ", cyclic_sin_deg: " << num(c.theta1s / kDeg) << "}\n"
    << "  aero:\n"
    << "    chord_m: " << num(kChord) << "\n"
    << "    airfoil: {linear: {cl_alpha_per_rad: " << num(kA) << ", alpha0_deg: 0.0, cd0: 0.0, cm0: 0.0}}\n"
    << "    root_cutout_m: " << num(kCutout) << "\n"
    << "    tip_loss: none\n"
    << "    gauss_points: " << kGauss << "\n"
    << "  inflow: {model: none}\n"
    << "  blade:\n"
    << "    root_radius_m: 0.0\n"
    << "    elements: " << kElements << "\n"
    << "    twist: [{r_m: 0.0, twist_deg: 0.0}, {r_m: " << num(kR) << ", twist_deg: " << num(theta_tw / kDeg)
    << "}]\n"
    << "    sections:\n"
    << "      - r_m: 0.0\n"
    << "        stiffness_diag: [1.0e9, 1.0e20, 1.0e20, 1.0e7, 1.0e7, 1.0e8]\n"
    << "        mass_per_length_kg_m: " << num(kMass) << "\n"
    << "        inertia_diag: [2.0e-8, 1.0e-8, 1.0e-8]\n"
    << "output:\n"
    << "  every: 10\n"
    << trim;
  return y.str();
}

/// β0, β1c, β1s (rad) of blade 1 and the mean C_T/σ of the final revolution.
rf::FlapResponse rotorsimResponse(const Harmonics& h) {
  return {harmonic(h, "beta_deg", 1, 0, false) * kDeg, harmonic(h, "beta_deg", 1, 1, false) * kDeg,
          harmonic(h, "beta_deg", 1, 1, true) * kDeg, harmonic(h, "CT_over_sigma", 0, 0, false)};
}

void requireComplete(const RunSummary& s, const std::string& dir) {
  INFO("runCase: exit code " << s.exit_code << ", reason '" << s.reason << "'");
  REQUIRE(s.exit_code == 0);
  std::ifstream in(dir + "/run.yaml");
  std::string first;
  std::getline(in, first);
  REQUIRE(first == "status: complete");
}

std::string describe(const char* what, const rf::FlapResponse& r) {
  std::ostringstream s;
  s << std::setprecision(9) << what << ": beta0 " << r.beta0 / kDeg << " deg, beta1c " << r.beta1c / kDeg
    << " deg, beta1s " << r.beta1s / kDeg << " deg, CT/sigma " << r.ct_over_sigma;
  return s.str();
}

std::string describe(const char* what, const rf::Controls& c) {
  std::ostringstream s;
  s << std::setprecision(9) << what << ": theta0 " << c.theta0 / kDeg << " deg, theta1c " << c.theta1c / kDeg
    << " deg, theta1s " << c.theta1s / kDeg << " deg";
  return s.str();
}

rf::FlapResponse absDiff(const rf::FlapResponse& a, const rf::FlapResponse& b) {
  return {std::abs(a.beta0 - b.beta0), std::abs(a.beta1c - b.beta1c), std::abs(a.beta1s - b.beta1s),
          std::abs(a.ct_over_sigma - b.ct_over_sigma)};
}

/// |a − b| ≤ tol, component by component.
void checkWithin(const rf::FlapResponse& a, const rf::FlapResponse& b, const rf::FlapResponse& tol) {
  const rf::FlapResponse d = absDiff(a, b);
  CHECK(d.beta0 <= tol.beta0);
  CHECK(d.beta1c <= tol.beta1c);
  CHECK(d.beta1s <= tol.beta1s);
  CHECK(d.ct_over_sigma <= tol.ct_over_sigma);
}

rf::FlapResponse plus(const rf::FlapResponse& a, const rf::FlapResponse& b) {
  return {a.beta0 + b.beta0, a.beta1c + b.beta1c, a.beta1s + b.beta1s, a.ct_over_sigma + b.ct_over_sigma};
}

}  // namespace

TEST_CASE("Rigid blade: periodic flapping at fixed controls vs the exact and first-harmonic solutions",
          "[verification]") {
  // Collective 6°, cyclic θ1c = 1.5°, θ1s = −1°: β0 ≈ 1.8°, β1c ≈ −0.42°, β1s ≈ 1.26°, C_T/σ ≈ 0.077.
  const rf::Controls controls{6.0 * kDeg, 1.5 * kDeg, -1.0 * kDeg};
  const std::string dir = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/rigid_blade_periodic";
  std::filesystem::remove_all(dir);
  const RunSummary run =
      runCase(readCaseText(rigCase("rigid_blade_periodic", "periodic", controls), "rigid.yaml"), dir, false);
  requireComplete(run, dir);
  const Harmonics h = readHarmonics(dir + "/harmonics.csv");
  const rf::FlapResponse rs = rotorsimResponse(h);

  const rf::Rotor p = referenceRotor();
  const rf::FlapResponse exact = rf::periodicSolution(p, controls).firstHarmonics();
  const rf::FlapResponse closed = rf::firstHarmonic(p, controls);
  const rf::MarchResult limit_run = rf::marchToPeriodic(p, controls, rotorsimLimit());
  REQUIRE(limit_run.converged);
  const rf::FlapResponse limit = limit_run.firstHarmonics();
  // the model differences, one at a time (RK4 at 720 steps/rev is exact in time to ~1e-11)
  rf::MarchOptions o = rotorsimLimit();
  o.scheme = rf::Scheme::Rk4;
  o.steps_per_rev = 720;
  o.link = {};
  const rf::FlapResponse large = rf::marchToPeriodic(p, controls, o).firstHarmonics();
  o.link = rotorsimLimit().link;
  const rf::FlapResponse linked = rf::marchToPeriodic(p, controls, o).firstHarmonics();
  INFO(describe("rotorsim", rs));
  INFO(describe("rotorsim-limit reference", limit));
  INFO(describe("exact (linear)", exact));
  INFO(describe("first harmonic", closed));
  INFO(describe("large-angle - exact (phi^2, cos beta)", absDiff(large, exact)));
  INFO(describe("pitch link effect", absDiff(linked, large)));
  INFO(describe("BDF2 at 360 steps/rev", absDiff(limit, linked)));
  INFO(describe("truncation |exact - first harmonic|", absDiff(exact, closed)));
  // Measured at this condition: large-angle − exact: β0 9.7e-4°, β1c 2.4e-3°, β1s 2.0e-3°, C_T/σ 9.4e-5;
  // pitch link: β0 1.4e-3°, β1c 4.5e-3°, β1s 7e-4°, C_T/σ 6e-5; BDF2: ≤ 3e-4°; truncation: β1s 1.0e-3°,
  // β1c 1.4e-4°, β0 4e-6°, C_T/σ 2.4e-7; rotorsim − limit: β0 1.4e-8, β1c 6e-8, β1s 6e-8 rad, C_T/σ 2.5e-7.

  const rf::FlapResponse tol{kTolBeta, kTolBeta, kTolBeta, kTolCT};
  // (1) rotorsim against the reference that models its rig: the tolerances above.
  checkWithin(rs, limit, tol);
  // the feathering produced by rotorsim's link equals the reference's (L1)
  CHECK(std::abs(harmonic(h, "hinges.pitch_deg", 1, 0, false) * kDeg - limit_run.pitch_cos[0]) < kTolPitch);
  CHECK(std::abs(harmonic(h, "hinges.pitch_deg", 1, 1, false) * kDeg - limit_run.pitch_cos[1]) < kTolPitch);
  CHECK(std::abs(harmonic(h, "hinges.pitch_deg", 1, 1, true) * kDeg - limit_run.pitch_sin[1]) < kTolPitch);
  // (2) against the EXACT periodic solution of the linear flap equation: within the measured model difference
  // |limit − exact| (φ², cos β, the link's pitch–flap coupling, BDF2; computed above, ≤ 7.1e-3° and 4e-4
  // relative in C_T/σ) plus the tolerances of (1).
  const rf::FlapResponse tol_exact = plus(absDiff(limit, exact), tol);
  checkWithin(rs, exact, tol_exact);
  // (3) against the closed-form first-harmonic solution: plus its truncation |exact − first harmonic|.
  checkWithin(rs, closed, plus(tol_exact, absDiff(exact, closed)));
  // the comparisons are not vacuous: the flapping is ~100× the model difference
  CHECK(std::abs(exact.beta1c) > 50 * tol_exact.beta1c);
  CHECK(std::abs(exact.beta1s) > 50 * tol_exact.beta1s);
  CHECK(std::abs(exact.beta0) > 50 * tol_exact.beta0);
}

TEST_CASE("Rigid blade: wind-tunnel trim to C_T/sigma and zero tip-path tilt lands on the reference controls",
          "[verification]") {
  // Targets C_T/σ = 0.06, β1c = β1s = 0, from the controls of the periodic test (6°, 1.5°, −1°).
  const rf::TrimTargets targets{0.06, 0.0, 0.0};
  const rf::Controls start{6.0 * kDeg, 1.5 * kDeg, -1.0 * kDeg};
  std::ostringstream trim;
  trim << "trim:\n"
       << "  targets: {CT_over_sigma: " << num(targets.ct_over_sigma)
       << ", beta_1c_deg: 0.0, beta_1s_deg: 0.0}\n"
       << "  controls: [collective, cyclic_cos, cyclic_sin]\n"
       << "  tol: {CT_over_sigma: " << num(kTrimTolCT) << ", beta_deg: " << num(kTrimTolBetaDeg) << "}\n"
       << "  max_iter: 20\n";
  const std::string dir = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/rigid_blade_trim";
  std::filesystem::remove_all(dir);
  const RunSummary run =
      runCase(readCaseText(rigCase("rigid_blade_trim", "trim", start, trim.str()), "rigid.yaml"), dir, false);
  requireComplete(run, dir);
  const CsvTable t = readCsvTable(dir + "/trim.csv");
  REQUIRE(!t.rows.empty());
  auto last = [&](const char* col) {
    INFO("trim.csv column " << col);
    REQUIRE(t.column(col) >= 0);
    return t.rows.back()[static_cast<std::size_t>(t.column(col))];
  };
  const rf::Controls rs{last("collective_deg") * kDeg, last("cyclic_cos_deg") * kDeg,
                        last("cyclic_sin_deg") * kDeg};
  const rf::FlapResponse achieved{last("beta_0_deg") * kDeg, last("beta_1c_deg") * kDeg,
                                  last("beta_1s_deg") * kDeg, last("CT_over_sigma")};
  const Harmonics h = readHarmonics(dir + "/harmonics.csv");
  const rf::FlapResponse final_rev = rotorsimResponse(h);

  const rf::Rotor p = referenceRotor();
  const rf::MarchTrim limit = rf::marchTrim(p, targets, rotorsimLimit());
  REQUIRE(limit.converged);
  const rf::Controls exact = rf::exactTrim(p, targets), closed = rf::firstHarmonicTrim(p, targets);
  INFO(describe("rotorsim trim", rs) << " after " << t.rows.size() << " rows of trim.csv");
  INFO(describe("rotorsim achieved", achieved));
  INFO(describe("rotorsim-limit trim", limit.controls));
  INFO(describe("exact-model trim", exact));
  INFO(describe("first-harmonic trim", closed));
  // Measured: rotorsim − limit: θ0 −1.7e-5°, θ1c −1.6e-5°, θ1s 3.2e-5°; limit − exact: θ0 5.9e-4°, θ1c
  // 3.0e-4°, θ1s 8e-6°; exact − first harmonic: θ0 2.9e-5°, θ1c 8.3e-4°, θ1s 1.2e-4°.

  // The achieved targets, in trim.csv's final row and in the final revolution's harmonics, within trim.tol.
  CHECK(std::abs(achieved.ct_over_sigma - targets.ct_over_sigma) <= kTrimTolCT);
  CHECK(std::abs(achieved.beta1c - targets.beta1c) <= kTrimTolBetaDeg * kDeg);
  CHECK(std::abs(achieved.beta1s - targets.beta1s) <= kTrimTolBetaDeg * kDeg);
  CHECK(std::abs(final_rev.ct_over_sigma - targets.ct_over_sigma) <= kTrimTolCT);
  CHECK(std::abs(final_rev.beta1c - targets.beta1c) <= kTrimTolBetaDeg * kDeg);
  CHECK(std::abs(final_rev.beta1s - targets.beta1s) <= kTrimTolBetaDeg * kDeg);

  // Control tolerance against the rotorsim-limit trim: an output error δy moves the trimmed controls by
  // J⁻¹ δy (J the exact model's trim Jacobian), so |δc_i| ≤ Σ_j |J⁻¹_ij| (trim.tol_j + model tol_j), with the
  // model tolerances of the periodic comparison (kTolCT, kTolBeta): ≈ 2.9e-6, 3.3e-6, 3.4e-6 rad.
  const Eigen::Matrix3d Jinv = rf::trimLinearisation(p).J.inverse().cwiseAbs();
  const Eigen::Vector3d dy(kTrimTolCT + kTolCT, kTrimTolBetaDeg * kDeg + kTolBeta,
                           kTrimTolBetaDeg * kDeg + kTolBeta);
  const Eigen::Vector3d tol_c = Jinv * dy;
  auto vec = [](const rf::Controls& c) { return Eigen::Vector3d(c.theta0, c.theta1c, c.theta1s); };
  INFO("control tolerance against the rotorsim-limit trim (rad): " << tol_c.transpose());
  const Eigen::Vector3d d_limit = (vec(rs) - vec(limit.controls)).cwiseAbs();
  for (int i = 0; i < 3; ++i) CHECK(d_limit(i) <= tol_c(i));
  // against the exact-model trim: plus the measured |limit − exact| (≤ 5.9e-4°), and against the closed-form
  // trim: plus its truncation |exact − first harmonic| (≤ 8.3e-4°)
  const Eigen::Vector3d tol_exact = tol_c + (vec(limit.controls) - vec(exact)).cwiseAbs();
  const Eigen::Vector3d tol_closed = tol_exact + (vec(exact) - vec(closed)).cwiseAbs();
  const Eigen::Vector3d d_exact = (vec(rs) - vec(exact)).cwiseAbs(),
                        d_closed = (vec(rs) - vec(closed)).cwiseAbs();
  for (int i = 0; i < 3; ++i) {
    CHECK(d_exact(i) <= tol_exact(i));
    CHECK(d_closed(i) <= tol_closed(i));
  }
  // not vacuous: the trim moved the controls by ≫ the tolerances (θ0 by −1°, θ1c by −1.3°, θ1s by −0.14°)
  CHECK((vec(rs) - vec(start)).cwiseAbs().minCoeff() > 20 * tol_closed.maxCoeff());
}

TEST_CASE("Rigid blade, linear twist: periodic flapping vs the reference models", "[verification]") {
  // θ_tw = −8° (θ(r) = θ_bearing + θ_tw r/R), collective 8°, cyclic θ1c = 1°, θ1s = −1.5°.
  const double tw = -8.0 * kDeg;
  const rf::Controls controls{8.0 * kDeg, 1.0 * kDeg, -1.5 * kDeg};
  const std::string dir = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/rigid_blade_twisted";
  std::filesystem::remove_all(dir);
  const RunSummary run = runCase(
      readCaseText(rigCase("rigid_blade_twisted", "periodic", controls, "", tw), "rigid.yaml"), dir, false);
  requireComplete(run, dir);
  const rf::FlapResponse rs = rotorsimResponse(readHarmonics(dir + "/harmonics.csv"));
  const rf::Rotor p = referenceRotor(tw);
  const rf::MarchResult limit_run = rf::marchToPeriodic(p, controls, rotorsimLimit());
  REQUIRE(limit_run.converged);
  const rf::FlapResponse limit = limit_run.firstHarmonics();
  const rf::FlapResponse exact = rf::periodicSolution(p, controls).firstHarmonics();
  INFO(describe("rotorsim", rs));
  INFO(describe("rotorsim-limit reference", limit));
  INFO(describe("exact (linear)", exact));
  // the same tolerances as the untwisted periodic case: twist enters only through the section pitch, which
  // the 3-point Gauss rule per element integrates exactly for the linear-lift polynomial terms
  const rf::FlapResponse tol{kTolBeta, kTolBeta, kTolBeta, kTolCT};
  checkWithin(rs, limit, tol);
  checkWithin(rs, exact, plus(absDiff(limit, exact), tol));
  // not vacuous: the twist changes C_T/σ and β0 by far more than the tolerance
  const rf::FlapResponse untwisted = rf::periodicSolution(referenceRotor(), controls).firstHarmonics();
  CHECK(std::abs(untwisted.ct_over_sigma - exact.ct_over_sigma) > 100 * kTolCT);
  CHECK(std::abs(untwisted.beta0 - exact.beta0) > 100 * kTolBeta);
}
