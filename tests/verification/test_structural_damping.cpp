// Structural damping (docs/theory.md, "Structural damping"): damped modes of a uniform cantilever against
// ζ_n = μ ω_n / 2, no growing eigenvalue (scalar and 6-vector μ, non-rotating and rotating), the modal
// target's secant on a rotating blade, and the free decay of a released tip deflection with ESDIRK3 against
// the prescribed damping ratio (logarithmic decrement).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotorsim/simulation/rotor_analysis.hpp"
#include "rotorsim/solve/modal_analysis.hpp"
#include "rotorsim/time/sdirk.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
const double kPi = std::numbers::pi;

/// The seed section with a stiff lag direction, so that the lowest modes are flap 1–3 (torsion at 1110
/// rad/s), and a finite shear stiffness GA = 1e7 N (EI/(GA L²) = 5e-6).
SectionStation flapSection() {
  return diagonalSection(0.0, diag6(1e6, 1e7, 1e7, 50, 50, 1e6), 0.2, {1e-4, 1e-6, 1e-4});
}

BladeSpec cantilever(const Vec6& mu, int elements = 4, int order = 6) {
  BladeSpec b = uniformBlade(1.0, elements, flapSection());
  b.order = order;
  b.structural_damping.mu_s = mu;
  return b;
}

struct ModalSolution {
  std::vector<Mode> modes;
  Eigen::VectorXd x;
};

ModalSolution modesOf(const BladeSpec& b, double omega) {
  BeamSystem sys(buildBeamModel(b), omega, TimeFunction{}, {}, {});
  StaticSolution st = solveStatic(sys);
  REQUIRE(st.result.converged);
  auto lin = makeKluSolver();
  return {modalAnalysis(sys, *lin, 0.0, st.x, 0), st.x};
}

/// The oscillatory modes, lowest first (the cluster of real roots at s = −1/μ of a damped beam comes back
/// with round-off imaginary parts: ζ ≥ 0.99 is not counted).
std::vector<const Mode*> oscillatory(const std::vector<Mode>& modes) {
  std::vector<const Mode*> v;
  for (const auto& m : modes)
    if (m.eigenvalue.imag() > 0.0 && m.damping_ratio < 0.99) v.push_back(&m);
  return v;
}

/// Largest Re s / |s| over the finite eigenvalues with |s| < 1e7 rad/s (≤ 0: nothing grows). Beyond ~1e8
/// rad/s
/// (|1/(σ − s)| below 1e-7 of the largest) the double-precision shift-invert no longer resolves eigenvalues:
/// the pencil's infinite eigenvalues come back there as round-off of either sign (undamped with shear-rigid
/// sections, damped with any). 1e7 rad/s is above every mesh-resolved mode and the new roots near −1/μ.
double maxGrowth(const std::vector<Mode>& modes, double s_max = 1e7) {
  double g = -1.0;
  for (const auto& m : modes)
    if (std::abs(m.eigenvalue) < s_max) g = std::max(g, m.eigenvalue.real() / std::abs(m.eigenvalue));
  return g;
}

}  // namespace

TEST_CASE("Damped uniform cantilever: zeta_n = mu omega_n / 2, no growing eigenvalue", "[verification]") {
  // With a scalar μ the linearised equations about the unloaded state are those of the undamped beam with
  // the stiffness K(1 + μ s), so every discrete mode obeys s² + μ ω_n² s + ω_n² = 0 with ω_n the undamped
  // discrete frequency: ζ_n = μ ω_n / 2 and |s_n| = ω_n to the eigensolver's round-off (held to 1e-7), for
  // every mode below ω = 1.8/μ (ζ < 0.9; beyond 2/μ they are overdamped). Against the Euler–Bernoulli
  // frequencies (β_n L)² √(EI/(m L⁴)) the figures hold to ω_n's difference from them: the mesh (4 elements of
  // order 6: < 1e-6 for flap 1–3), rotary inertia (i22 = 1e-6 kg m) and shear (EI/GA = 5e-6 m²), together
  // 0.4e-3 at flap 3, so flap 1–3 are held to 1e-3 relative.
  const double mu = 2e-4;
  const ModalSolution undamped = modesOf(cantilever(Vec6::Zero()), 0.0);
  const ModalSolution damped = modesOf(cantilever(Vec6::Constant(mu)), 0.0);
  const auto u = oscillatory(undamped.modes), d = oscillatory(damped.modes);
  REQUIRE(u.size() >= 8);
  CHECK(maxGrowth(undamped.modes) <= 1e-8);
  CHECK(maxGrowth(damped.modes) <= 1e-8);
  const double omega_eb = std::sqrt(50.0 / 0.2);
  const double beta[3] = {1.8751040687, 4.6940911330, 7.8547574382};
  int compared = 0;
  for (int n = 0; n < 8; ++n) {
    const double wn = std::abs(u[n]->eigenvalue);
    if (0.5 * mu * wn >= 0.9) break;
    REQUIRE(static_cast<int>(d.size()) > n);
    ++compared;
    const double zeta = d[n]->damping_ratio;
    INFO("mode " << n + 1 << ": omega_n " << wn << " rad/s, damped |s| " << std::abs(d[n]->eigenvalue)
                 << ", zeta " << zeta << ", mu omega_n / 2 " << 0.5 * mu * wn);
    CHECK(std::abs(std::abs(d[n]->eigenvalue) - wn) <= 1e-7 * wn);
    CHECK(std::abs(zeta - 0.5 * mu * wn) <= 1e-7 * zeta);
    if (n < 3) {
      const double w_eb = beta[n] * beta[n] * omega_eb;
      CHECK(std::abs(wn - w_eb) <= 1e-3 * w_eb);
      CHECK(std::abs(zeta - 0.5 * mu * w_eb) <= 1e-3 * zeta);
    }
  }
  CHECK(compared >= 6);
}

TEST_CASE("Damped beam: no spurious growing eigenvalue (6-vector mu, rotating blade)", "[verification]") {
  const Vec6 vec_mu = (Vec6() << 1e-4, 0.0, 2e-4, 5e-4, 1e-3, 3e-4).finished();
  SECTION("non-rotating, 6-vector mu") {
    const ModalSolution s = modesOf(cantilever(vec_mu), 0.0);
    CHECK(maxGrowth(s.modes) <= 1e-8);
    // ζ = Σ_j μ_j ω/2 × (the mode's strain energy fraction in j): flap 1 by μ_bend2, up to its shear strain
    // energy (EI β²/(GA L²) ~ 2e-5 of it, damped by μ_shear3 = μ_bend2 / 5)
    const auto d = oscillatory(s.modes);
    REQUIRE(!d.empty());
    CHECK(std::abs(d[0]->damping_ratio - 0.5 * vec_mu(4) * std::abs(d[0]->eigenvalue)) <=
          1e-4 * d[0]->damping_ratio);
  }
  SECTION("rotating (Omega = 30 rad/s), scalar and 6-vector mu, seed section, order 1 and the default") {
    for (const Vec6& mu : {Vec6(Vec6::Constant(1e-3)), vec_mu})
      for (int order : {1, 4}) {
        BladeSpec b = uniformBlade(1.0, order == 1 ? 12 : 3, seedSection(0.0), 0.1);
        b.order = order;
        b.structural_damping.mu_s = mu;
        const ModalSolution s = modesOf(b, 30.0);
        INFO("order " << order << " mu " << mu.transpose());
        REQUIRE(oscillatory(s.modes).size() >= 4);
        CHECK(maxGrowth(s.modes) <= 1e-8);
        // damped: every oscillatory mode below 1/μ_max has ζ > 0
        for (const Mode* m : oscillatory(s.modes))
          if (std::abs(m->eigenvalue) < 1e3) CHECK(m->damping_ratio > 1e-4);
      }
  }
}

TEST_CASE("Modal damping target: the secant gives zeta_1 of the rotating blade to 1e-6", "[verification]") {
  CaseSpec c;
  c.name = "damped";
  c.analysis.type = AnalysisSpec::Type::Modes;
  c.analysis.modes.count = 6;
  c.rotor.omega_rad_s = 30.0;
  c.rotor.blade = uniformBlade(1.0, 3, seedSection(0.0), 0.1);
  c.rotor.blade.order = 4;
  StructuralDampingSpec& d = c.rotor.blade.structural_damping;
  d.target = StructuralDampingSpec::Target::Mode;
  d.damping_ratio = 0.02;
  d.mode = 1;
  d.resolved = false;
  RotorModel model = RotorModel::fromCase(c);
  AnalysisSettings settings = AnalysisSettings::fromCase(c);
  RotorModel resolved = model;
  const DampingTargetResolution r = resolveStructuralDamping(resolved, settings);
  const double w1 = 2.0 * kPi * r.natural_frequency_hz;
  std::printf(
      "modal target (Omega = 30 rad/s): omega_1 = %.6f rad/s, 2 zeta / omega_1 = %.9g s, mu = %.9g s, "
      "zeta_1 = %.12g, %d modal analyses\n",
      w1, 2 * 0.02 / w1, r.mu_s, r.damping_ratio, r.iterations);
  CHECK(resolved.rotor.blade.structural_damping.resolved);
  CHECK(resolved.rotor.blade.structural_damping.mu_s == Vec6::Constant(r.mu_s));
  CHECK(std::abs(r.damping_ratio - 0.02) <= 1e-6 * 0.02);
  // centrifugal stiffening: ζ_1 < μ ω_1 / 2, so μ must exceed 2ζ/ω_1 and the secant takes more than one step
  CHECK(r.mu_s > 2.0 * 0.02 / w1 * 1.01);
  CHECK(r.iterations >= 2);
  // the modes analysis of the case resolves the same μ and shows ζ_1 on its first mode
  RotorAnalysis analysis(model, settings);
  const AnalysisResult res = analysis.modes();
  REQUIRE(res.ok);
  CHECK(analysis.model().rotor.blade.structural_damping.mu_s(0) == r.mu_s);
  REQUIRE(!res.modes.empty());
  CHECK(std::abs(res.modes[0].damping_ratio - 0.02) <= 1e-6 * 0.02);
}

namespace {

/// Damping ratio from the logarithmic decrement of the tip flap displacement after releasing a static tip
/// deflection, marched with ESDIRK3 at dt = T_1 / steps_per_period over `periods` periods; the first period
/// (where the higher modes, damped ∝ ω_n, die out) is skipped. Peaks by parabolic interpolation.
/// With `mode1_start` the march starts instead from the undamped mode 1, x = Re(φ₁) scaled to a 1 mm tip
/// deflection (φ₁ phased so that the tip u3 is real: the displacements, no momenta), and no period is
/// skipped.
double decayDampingRatio(const BladeSpec& blade, double T1, int steps_per_period, int periods,
                         bool mode1_start = false) {
  BeamSystem loaded(buildBeamModel(blade), 0.0, TimeFunction{}, {tipLoad({0, 0, 0.5}, {0, 0, 0})}, {});
  StaticSolution st = solveStatic(loaded);
  REQUIRE(st.result.converged);
  BeamSystem sys(buildBeamModel(blade), 0.0, TimeFunction{}, {}, {});
  const int iu = sys.tipDisplacement() + 2;
  int skip = steps_per_period;
  if (mode1_start) {
    auto l = makeKluSolver();
    const Eigen::VectorXd x0 = sys.undeformedState(0.0);
    const auto modes = modalAnalysis(sys, *l, 0.0, x0, 1);
    REQUIRE(!modes.empty());
    const Eigen::VectorXcd phi = modes[0].shape / modes[0].shape(iu);
    st.x = x0 + 1e-3 * phi.real();
    skip = 1;
  }
  auto lin = makeKluSolver();
  NewtonOptions no;
  no.tol = 1e-12;
  NewtonSolver newton(sys, *lin, no);
  const double dt = T1 / steps_per_period;
  SdirkStepper step(sys, newton, dt, SdirkScheme::Esdirk3, false);
  step.init(0, st.x, st.x, Eigen::VectorXd());  // released at t = 0: no consistent rate known
  std::vector<double> w{st.x(iu)};
  const int n = steps_per_period * periods;
  for (int k = 0; k < n; ++k) {
    REQUIRE(step.step());
    w.push_back(step.state()(iu));
  }
  std::vector<double> peaks;
  for (int k = skip; k + 1 < static_cast<int>(w.size()); ++k)
    if (w[k] > w[k - 1] && w[k] >= w[k + 1]) {
      const double a = w[k - 1], b = w[k], c = w[k + 1];
      const double den = a - 2 * b + c;
      const double off = den != 0 ? 0.5 * (a - c) / den : 0.0;
      peaks.push_back(b - 0.25 * (a - c) * off);
    }
  REQUIRE(peaks.size() >= 3);
  const double delta = std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1);
  return delta / std::sqrt(4 * kPi * kPi + delta * delta);
}

}  // namespace

TEST_CASE("Free decay of a released tip deflection: log decrement gives the prescribed zeta (ESDIRK3)",
          "[verification]") {
  // Non-rotating seed cantilever (default discretization), ζ = 0.02 on mode 1 by the modal target; the
  // static deflection under a tip load is mostly mode 1, and the higher modes (ζ_n = ζ ω_n/ω_1) are gone
  // after the first period. The measured ζ must be within 1% of 0.02. ESDIRK3's own numerical damping of
  // mode 1 (measured on the undamped beam) is ≤ 2e-5 at T_1/200 (≤ 0.1% of ζ), and halving dt changes the
  // measured ζ by less than 0.1% of ζ.
  CaseSpec c;
  c.rotor.blade = uniformBlade(1.0, 3, seedSection(0.0));
  c.rotor.blade.order = 4;
  StructuralDampingSpec& d = c.rotor.blade.structural_damping;
  d.target = StructuralDampingSpec::Target::Mode;
  d.damping_ratio = 0.02;
  d.mode = 1;
  d.resolved = false;
  RotorModel model = RotorModel::fromCase(c);
  const DampingTargetResolution r = resolveStructuralDamping(model, AnalysisSettings::fromCase(c));
  REQUIRE(std::abs(r.damping_ratio - 0.02) <= 1e-6 * 0.02);
  const double T1 = 1.0 / r.natural_frequency_hz;
  BladeSpec plain = model.rotor.blade;
  plain.structural_damping = StructuralDampingSpec{};
  const double zeta_num = decayDampingRatio(plain, T1, 200, 6, true);
  const double zeta200 = decayDampingRatio(model.rotor.blade, T1, 200, 6);
  const double zeta400 = decayDampingRatio(model.rotor.blade, T1, 400, 6);
  std::printf(
      "free decay: mu = %.9g s, T_1 = %.6f s; ESDIRK3 numerical zeta (undamped, T/200) = %.3g; measured "
      "zeta at T/200 = %.7f, at T/400 = %.7f (target 0.02)\n",
      r.mu_s, T1, zeta_num, zeta200, zeta400);
  CHECK(std::abs(zeta_num) <= 2e-5);
  CHECK(std::abs(zeta200 - 0.02) <= 0.01 * 0.02);
  CHECK(std::abs(zeta400 - 0.02) <= 0.01 * 0.02);
  CHECK(std::abs(zeta200 - zeta400) <= 1e-3 * 0.02);
}
