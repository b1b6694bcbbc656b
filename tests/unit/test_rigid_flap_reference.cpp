// Self-checks of the rigid-blade flapping reference (tests/support/rigid_flap_reference.hpp) that the
// rigid-blade periodic-response and trim verification relies on. Each check compares two independent routes:
// the hand-derived first-harmonic closed form, the harmonic-balance solution of the periodic-coefficient ODE
// and a direct time integration of the ODE.
#include <catch2/catch.hpp>
#include <cmath>

#include "rigid_flap_reference.hpp"

using namespace rotorsim::test::rigid_flap;

namespace {

constexpr double kDeg = M_PI / 180.0;

double maxDiff(const FlapResponse& a, const FlapResponse& b) {
  return std::max({std::abs(a.beta0 - b.beta0), std::abs(a.beta1c - b.beta1c), std::abs(a.beta1s - b.beta1s),
                   std::abs(a.ct_over_sigma - b.ct_over_sigma)});
}

Rotor rotor(double mu, double cutout = 0.0, double twist = 0.0) {
  Rotor p;
  p.gamma = 3.0;
  p.mu = mu;
  p.lambda = 0.015;
  p.theta_tw = twist;
  p.root_cutout = cutout;
  return p;
}

const Controls kFixed{6.0 * kDeg, 1.5 * kDeg, -1.0 * kDeg};  // collective and both cyclics non-zero

/// kFixed with the collective raised so that the pitch at r = 0.5 stays 6° on a twisted blade.
Controls fixedControls(double twist) { return {kFixed.theta0 - 0.5 * twist, kFixed.theta1c, kFixed.theta1s}; }

}  // namespace

TEST_CASE("Rigid flap reference: at mu = 0 the first-harmonic solution is exact", "[unit]") {
  // In hover the coefficients of the flap ODE are constant and the forcing is 1/rev: the first-harmonic
  // balance is the exact periodic solution. Round-off of a 33×33 solve: 1e-12.
  for (double cutout : {0.0, 0.125})
    for (double twist : {0.0, -8.0 * kDeg})
      for (const Controls& c : {fixedControls(twist), Controls{0.1, -0.03, 0.05}}) {
        const Rotor p = rotor(0.0, cutout, twist);
        const FlapResponse f = firstHarmonic(p, c);
        const PeriodicFlap e = periodicSolution(p, c);
        INFO("cutout " << cutout << ", twist " << twist << ": beta0 " << f.beta0 << " vs " << e.b(0));
        CHECK(maxDiff(f, e.firstHarmonics()) < 1e-12);
        CHECK(e.b.tail(e.b.size() - 3).lpNorm<Eigen::Infinity>() < 1e-12);  // no higher harmonics
        // hover closed form: β1c = −θ1s, β1s = θ1c (the 90° phase lag of a resonant, damped flap)
        CHECK(std::abs(f.beta1c + c.theta1s) < 1e-15);
        CHECK(std::abs(f.beta1s - c.theta1c) < 1e-15);
      }
}

TEST_CASE("Rigid flap reference: harmonic balance is converged and matches RK4 time integration", "[unit]") {
  // Harmonic balance: K = 12 and 24 agree to round-off (the harmonics fall off roughly like μ^n). RK4 at 720
  // steps per revolution, started at rest and marched until periodic to 1e-13, with the airload integrated
  // pointwise (20 elements × 4 Gauss points, exact for these polynomials): RK4's error is ~1e-11 here
  // (observed ≤ 6e-12 in β1c), so harmonics 0…3 and C_T/σ must agree to 1e-10.
  for (double mu : {0.1, 0.3})
    for (double cutout : {0.0, 0.125}) {
      const Rotor p = rotor(mu, cutout, -8.0 * kDeg);
      const Controls c = fixedControls(p.theta_tw);
      const PeriodicFlap e = periodicSolution(p, c, 24), e12 = periodicSolution(p, c, 12);
      CHECK((e.b.head(25) - e12.b).lpNorm<Eigen::Infinity>() < 1e-15);
      CHECK(std::abs(e.ct_over_sigma - e12.ct_over_sigma) < 1e-15);
      MarchOptions o;
      o.steps_per_rev = 720;
      o.harmonics = 3;
      const MarchResult m = marchToPeriodic(p, c, o, Eigen::Vector2d::Zero());
      REQUIRE(m.converged);
      INFO("mu " << mu << ", cutout " << cutout << ": " << m.revolutions << " revolutions; beta1c "
                 << m.cos[1] << " vs " << e.cosCoefficient(1) << ", beta2s " << m.sin[2] << " vs "
                 << e.sinCoefficient(2));
      for (int n = 0; n <= 3; ++n) {
        CHECK(std::abs(m.cos[n] - e.cosCoefficient(n)) < 1e-10);
        CHECK(std::abs(m.sin[n] - e.sinCoefficient(n)) < 1e-10);
      }
      CHECK(std::abs(m.ct_over_sigma - e.ct_over_sigma) < 1e-10);
      // the 2/rev content being compared is not negligible (|β2| = 1.5e-4 at μ = 0.1, 1.3e-3 at μ = 0.3)
      CHECK(std::hypot(e.cosCoefficient(2), e.sinCoefficient(2)) > 1e-5);
    }
}

TEST_CASE("Rigid flap reference: the exact mean balances differ from the closed form by mu^2 beta2s",
          "[unit]") {
  // The mean of (F1) and (F2) over ψ for ANY periodic β: the β-terms reduce to ⟨β cos ψ sin ψ⟩ = β2s/4, so
  //   β0 = (H0) − (γ/2) μ² I1 β2s/4,  C_T/σ = (HT) − (a/2) μ² I0 β2s/4            (E0 in the header)
  // with I0 = 1 − r_c, I1 = (1 − r_c²)/2. This checks the harmonic balance, its C_T/σ quadrature and the
  // hand-derived (H0), (HT) against each other: round-off, 1e-14.
  for (double mu : {0.05, 0.2, 0.4})
    for (double cutout : {0.0, 0.125}) {
      const Rotor p = rotor(mu, cutout, -6.0 * kDeg);
      const PeriodicFlap e = periodicSolution(p, fixedControls(p.theta_tw));
      const FlapResponse f = firstHarmonic(p, fixedControls(p.theta_tw));
      const double I0 = 1 - cutout, I1 = (1 - cutout * cutout) / 2, b2s = e.sinCoefficient(2);
      INFO("mu " << mu << ", cutout " << cutout << ", beta2s " << b2s);
      CHECK(std::abs(e.b(0) - (f.beta0 - p.gamma / 2 * mu * mu * I1 * b2s / 4)) < 1e-14);
      CHECK(std::abs(e.ct_over_sigma - (f.ct_over_sigma - p.a / 2 * mu * mu * I0 * b2s / 4)) < 1e-14);
    }
}

TEST_CASE("Rigid flap reference: first-harmonic truncation error falls off as a power of mu", "[unit]") {
  // Exact − first harmonic at μ = 0.05, 0.1, 0.2 (γ = 3, λ = 0.015, fixed controls 6°, 1.5°, −1°). The
  // neglected β2 ∝ μ β1 feeds back into the 1/rev balances through terms ∝ μ β2, and into the mean balances
  // only through μ² β2s (E0): expected absolute orders μ³ for β1c, β1s (the 1/rev flapping itself is O(θ),
  // 1.3°–2.1° here, so μ³ relative too) and μ⁴ for β0 and C_T/σ. Observed (cutout 0): β1s −2.27e-6,
  // −1.80e-5, −1.41e-4 rad (orders 2.99, 2.97); β1c −3.14e-7, −2.51e-6, −2.02e-5 (3.00, 3.01); β0 −4.4e-9,
  // −7.0e-8, −1.13e-6 (4.00, 4.01); C_T/σ −1.7e-8, −2.7e-7, −4.3e-6 (4.00, 4.01); the same to 2% with the
  // cutout 0.125. At μ = 0.1 the truncation is ≤ 1.1e-3° in flapping and 4e-6 relative in C_T/σ. Checked:
  // orders within ±0.15 of 3 and 4. The closed-form trim controls (C_T/σ = 0.06, β1c = β1s = 0) differ from
  // the exact-model trim likewise: θ1c by 1.8e-6, 1.43e-5, 1.13e-4 rad (order 3.0); θ0 by 3e-8, 5e-7, 9e-6
  // and θ1s by −2.5e-7, −2.1e-6, −2.0e-5 rad.
  for (double cutout : {0.0, 0.125}) {
    std::array<FlapResponse, 3> err{};
    std::array<Controls, 3> trim_err{};
    const std::array<double, 3> mus{0.05, 0.1, 0.2};
    for (int k = 0; k < 3; ++k) {
      const Rotor p = rotor(mus[k], cutout);
      const FlapResponse f = firstHarmonic(p, kFixed), e = periodicSolution(p, kFixed).firstHarmonics();
      err[k] = {e.beta0 - f.beta0, e.beta1c - f.beta1c, e.beta1s - f.beta1s,
                e.ct_over_sigma - f.ct_over_sigma};
      const Controls cf = firstHarmonicTrim(p, {0.06, 0.0, 0.0}), ce = exactTrim(p, {0.06, 0.0, 0.0});
      trim_err[k] = {ce.theta0 - cf.theta0, ce.theta1c - cf.theta1c, ce.theta1s - cf.theta1s};
    }
    auto order = [](double e1, double e2) { return std::log2(std::abs(e2 / e1)); };
    for (int k = 0; k < 2; ++k) {
      INFO("cutout " << cutout << ", mu " << mus[k] << " -> " << mus[k + 1] << ": errors beta0 "
                     << err[k].beta0 << ", beta1c " << err[k].beta1c << ", beta1s " << err[k].beta1s
                     << ", CT/sigma " << err[k].ct_over_sigma << "; trim theta1c " << trim_err[k].theta1c);
      CHECK(order(err[k].beta1c, err[k + 1].beta1c) == Approx(3.0).margin(0.15));
      CHECK(order(err[k].beta1s, err[k + 1].beta1s) == Approx(3.0).margin(0.15));
      CHECK(order(err[k].beta0, err[k + 1].beta0) == Approx(4.0).margin(0.15));
      CHECK(order(err[k].ct_over_sigma, err[k + 1].ct_over_sigma) == Approx(4.0).margin(0.15));
      CHECK(order(trim_err[k].theta1c, trim_err[k + 1].theta1c) == Approx(3.0).margin(0.15));
    }
    // magnitudes at μ = 0.1 (the verification's condition), as stated above with a factor 1.2
    CHECK(std::abs(err[1].beta1s) < 1.2 * 1.80e-5);
    CHECK(std::abs(err[1].beta1c) < 1.2 * 2.51e-6);
    CHECK(std::abs(err[1].ct_over_sigma) < 1.2 * 2.7e-7);
  }
}

TEST_CASE("Rigid flap reference: trim controls reproduce their targets", "[unit]") {
  // Closed-form trim fed back into the closed form, exact-model trim into the harmonic balance: both are
  // linear solves, so the targets come back to round-off (1e-14; C_T/σ ~ 0.06, β in rad).
  for (double mu : {0.1, 0.3})
    for (double cutout : {0.0, 0.125})
      for (const TrimTargets& t : {TrimTargets{0.06, 0.0, 0.0}, TrimTargets{0.08, 1.0 * kDeg, -0.5 * kDeg}}) {
        const Rotor p = rotor(mu, cutout, -6.0 * kDeg);
        const Controls cf = firstHarmonicTrim(p, t), ce = exactTrim(p, t);
        const FlapResponse f = firstHarmonic(p, cf), e = periodicSolution(p, ce).firstHarmonics();
        INFO("mu " << mu << ", cutout " << cutout << ": closed form " << cf.theta0 << ", " << cf.theta1c
                   << ", " << cf.theta1s << "; exact " << ce.theta0 << ", " << ce.theta1c << ", "
                   << ce.theta1s);
        CHECK(std::abs(f.ct_over_sigma - t.ct_over_sigma) < 1e-14);
        CHECK(std::abs(f.beta1c - t.beta1c) < 1e-14);
        CHECK(std::abs(f.beta1s - t.beta1s) < 1e-14);
        CHECK(std::abs(e.ct_over_sigma - t.ct_over_sigma) < 1e-14);
        CHECK(std::abs(e.beta1c - t.beta1c) < 1e-14);
        CHECK(std::abs(e.beta1s - t.beta1s) < 1e-14);
        // the two trims are close (truncation, see above): within 2e-3 rad even at μ = 0.3
        CHECK(std::abs(ce.theta0 - cf.theta0) < 2e-3);
        CHECK(std::abs(ce.theta1c - cf.theta1c) < 2e-3);
        CHECK(std::abs(ce.theta1s - cf.theta1s) < 2e-3);
      }
}

TEST_CASE("Rigid flap reference: the large-angle model tends to the linear one as the angles shrink",
          "[unit]") {
  // (F3) vs (F1) with every angle (θ0, θ1c, θ1s, θ_tw, λ) scaled by ε = 1, 1/2, 1/4, at μ = 0.1 with the
  // root cutout 0.125 > μ (no reverse flow): the flapping scales with ε and the model difference (φ² terms
  // of the inflow angle, sin β cos β and cos β) with ε³, so the difference divided by ε falls as ε². At ε = 1
  // (θ0 = 9°, θ_tw = −6°, cyclic 1.5°, −1°: β0 = 1.11°, β1c = −0.01°, β1s = 1.35°, C_T/σ = 0.052) the
  // differences are β0 1.7e-5 rad (1.5e-3 relative), β1c −2.3e-5, β1s 3.7e-5 rad (2e-3°), C_T/σ −8.3e-6
  // (1.6e-4 relative). Observed orders 2.00–2.01. Checked: order 2 ± 0.2.
  const Rotor base = rotor(0.1, 0.125, -6.0 * kDeg);
  MarchOptions o;
  o.model = Model::LargeAngle;
  o.steps_per_rev = 360;  // RK4 error ~1e-10 at 360 steps: far below the differences (≥ 1e-7 at ε = 1/4)
  o.quadrature = gaussElements(10, 4, 0.125, 1.0);
  std::array<FlapResponse, 3> d{};
  for (int k = 0; k < 3; ++k) {
    const double eps = std::pow(0.5, k);
    Rotor p = base;
    p.lambda *= eps;
    p.theta_tw *= eps;
    const Controls c0 = fixedControls(base.theta_tw), c{c0.theta0 * eps, c0.theta1c * eps, c0.theta1s * eps};
    const FlapResponse large = marchToPeriodic(p, c, o).firstHarmonics();
    const FlapResponse small = periodicSolution(p, c).firstHarmonics();
    d[k] = {(large.beta0 - small.beta0) / eps, (large.beta1c - small.beta1c) / eps,
            (large.beta1s - small.beta1s) / eps, (large.ct_over_sigma - small.ct_over_sigma) / eps};
  }
  for (int k = 0; k < 2; ++k) {
    auto order = [](double e1, double e2) { return std::log2(std::abs(e1 / e2)); };
    INFO("eps " << std::pow(0.5, k) << ": differences / eps: beta0 " << d[k].beta0 << ", beta1c "
                << d[k].beta1c << ", beta1s " << d[k].beta1s << ", CT/sigma " << d[k].ct_over_sigma);
    CHECK(order(d[k].beta0, d[k + 1].beta0) == Approx(2.0).margin(0.2));
    CHECK(order(d[k].beta1c, d[k + 1].beta1c) == Approx(2.0).margin(0.2));
    CHECK(order(d[k].beta1s, d[k + 1].beta1s) == Approx(2.0).margin(0.2));
    CHECK(order(d[k].ct_over_sigma, d[k + 1].ct_over_sigma) == Approx(2.0).margin(0.2));
  }
}

TEST_CASE("Rigid flap reference: BDF2 with predicted airloads converges at second order", "[unit]") {
  // rotorsim's time scheme (airloads at the predicted state and pitch) on the linear model (F1) against its
  // exact periodic solution at 180, 360 and 720 steps per revolution (μ = 0.1, θ0 = 9°, θ_tw = −6°, cyclic
  // 1.5°, −1°): second order, observed 1.99–2.07; at 360 steps the error is −7.3e-6 rad in β1c, −1.8e-6 rad
  // in β1s, −2.6e-7 in β0 and −4e-9 in C_T/σ. Checked: order 2 ± 0.15 for β1c, β1s.
  const Rotor p = rotor(0.1, 0.125, -6.0 * kDeg);
  const Controls c = fixedControls(p.theta_tw);
  const FlapResponse e = periodicSolution(p, c).firstHarmonics();
  MarchOptions o;
  o.scheme = Scheme::Bdf2Predicted;
  o.quadrature = gaussElements(1, 4, 0.125, 1.0);  // exact for (F1)
  std::array<FlapResponse, 3> err{};
  for (int k = 0; k < 3; ++k) {
    o.steps_per_rev = 180 << k;
    const MarchResult m = marchToPeriodic(p, c, o);
    REQUIRE(m.converged);
    const FlapResponse r = m.firstHarmonics();
    err[k] = {r.beta0 - e.beta0, r.beta1c - e.beta1c, r.beta1s - e.beta1s, r.ct_over_sigma - e.ct_over_sigma};
  }
  for (int k = 0; k < 2; ++k) {
    INFO((180 << k) << " steps/rev: errors beta1c " << err[k].beta1c << ", beta1s " << err[k].beta1s
                    << ", beta0 " << err[k].beta0 << ", CT/sigma " << err[k].ct_over_sigma);
    CHECK(std::log2(err[k].beta1c / err[k + 1].beta1c) == Approx(2.0).margin(0.15));
    CHECK(std::log2(err[k].beta1s / err[k + 1].beta1s) == Approx(2.0).margin(0.15));
  }
}

TEST_CASE("Rigid flap reference: the pitch link's second-order pitch-flap coupling", "[unit]") {
  // (L1) solved by Newton keeps the link length to round-off. Expanding (L1) for h ≪ L:
  //   θ = asin(sin θ_c / cos β) − [(h sin θ sin β)² + h² (1 − cos θ)²] / (2 L h cos θ cos β) + O(h²/L²)
  // (the horn's lift h sin θ cos β must equal h sin θ_c, less the link's tilt); with L = 50 h the remainder
  // is observed ≤ 6e-7 of the tilt term (θ_c ≤ 0.2): checked to 1e-4 of it.
  for (double tc : {0.02, 0.1, 0.2})
    for (double be : {0.0, 0.03, -0.05}) {
      const PitchLink link{0.05, 0.5};
      const double th = linkPitch(link, tc, be), h = link.horn, L = link.length;
      const Eigen::Vector3d P(-h * std::sin(th) * std::sin(be), h * std::cos(th),
                              h * std::sin(th) * std::cos(be));
      const Eigen::Vector3d C(0.0, h, h * std::sin(tc) - L);
      INFO("theta_c " << tc << ", beta " << be << ": theta " << th);
      CHECK(std::abs((P - C).norm() - L) < 1e-15);
      const PitchLink longer{0.05, 2.5};
      const double tl = linkPitch(longer, tc, be), base = std::asin(std::sin(tc) / std::cos(be));
      const double tilt =
          -(std::pow(h * std::sin(tl) * std::sin(be), 2) + std::pow(h * (1 - std::cos(tl)), 2)) /
          (2 * longer.length * h * std::cos(tl) * std::cos(be));
      INFO("long link: theta " << tl << ", asin(sin theta_c / cos beta) " << base << ", tilt term " << tilt);
      CHECK(std::abs(tl - base - tilt) < 1e-4 * std::abs(tilt) + 1e-15);
    }
  CHECK(linkPitch({}, 0.1, 0.05) == 0.1);  // no link: the commanded pitch
}
