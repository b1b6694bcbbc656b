// Hover of a very stiff rotor with uniform momentum inflow against blade-element/momentum theory
// (../shared/reference §6), through the whole path: beam states → section velocities → lifting line →
// consistent nodal loads → steady aeroelastic solve → thrust → inflow.
#include <catch2/catch.hpp>
#include <cmath>

#include "rotorsim/coupling/rotor_aerodynamics.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

constexpr double kA = 5.73, kSigma = 0.1, kR = 1.0, kOmega = 100.0;

struct Hover {
  RotorTotals totals;
  double lambda = 0, sectional_power = 0;
};

/// 4 blades, R = 1 m, constant chord σ = 0.1, linear lift a = 5.73, no drag, pitch θ(r) from `twist`.
Hover hover(const std::function<double(double)>& pitch, bool tip_loss, double cutout, int elements = 40,
            const std::vector<AeroSpec::Station>& airfoils = {}) {
  CaseSpec c;
  c.rotor.blades = 4;
  c.rotor.omega_rad_s = kOmega;
  c.rotor.radius_m = kR;
  c.rotor.blade = uniformBlade(
      kR, elements,
      diagonalSection(0, diag6(1e10, 1e20, 1e20, 1e7, 1e7, 1e8), 1.0, Eigen::Vector3d(2e-4, 1e-4, 1e-4)));
  for (int k = 0; k <= 400; ++k) {
    const double r = std::max(1e-4, kR * k / 400.0);
    c.rotor.blade.twist.push_back({r, pitch(r / kR)});
  }
  AeroSpec& a = c.rotor.aero;
  a.enabled = true;
  a.chord_m = {{0.0, kSigma * M_PI * kR / 4}};
  a.cl_alpha_per_rad = kA;
  a.cd0 = 0.0;
  a.root_cutout_m = cutout;
  a.tip_loss = tip_loss;
  a.gauss_points = 3;
  a.stations = airfoils;
  c.rotor.inflow.model = InflowSpec::Model::Uniform;
  const auto rotor = makeRotor(RotorModel::fromCase(c), kOmega);
  RotorAerodynamics aero(c.rotor, c.flight, *rotor);
  auto lin = makeKluSolver();
  NewtonSolver newton(*rotor, *lin, NewtonOptions{});
  Eigen::VectorXd x = rotor->undeformedState(0.0, true);
  const auto r = solveCoupledSteady(*rotor, aero, newton, x, SteadyOptions{}, 1e-12);
  INFO("coupling: " << r.reason << " after " << r.coupling_iterations << " exchanges, last dCT "
                    << r.thrust_change);
  REQUIRE(r.converged);
  return {aero.totals(), aero.lambda0(), aero.totals().sectional_power_W};
}

}  // namespace

TEST_CASE("Hover, linear twist: C_T and inflow match BEM + momentum", "[verification]") {
  // θ = θ0 + θ_tw r̄; C_T = (σa/2)(θ75/3 − λ/2), λ = (σa/16)[√(1 + 64 θ75/(3σa)) − 1]. The closed form takes
  // small angles (U ≈ U_T, lift normal to the disk); the code uses the exact inflow angle, whose effect on
  // C_T is O(λ²) ≈ 1e-3 at θ75 = 3° — tolerance 0.5%. The 40-element, 3-point quadrature error is far
  // smaller.
  const double th0 = 9.0 * M_PI / 180, thtw = -8.0 * M_PI / 180, th75 = th0 + 0.75 * thtw;
  const Hover h = hover([&](double rb) { return th0 + thtw * rb; }, false, 0.0);
  const double lam = kSigma * kA / 16 * (std::sqrt(1 + 64 * th75 / (3 * kSigma * kA)) - 1);
  const double ct = kSigma * kA / 2 * (th75 / 3 - lam / 2);
  INFO("C_T " << h.totals.CT << " vs " << ct << "; lambda " << h.lambda << " vs " << lam);
  CHECK(h.totals.CT == Approx(ct).epsilon(5e-3));
  CHECK(h.lambda == Approx(lam).epsilon(5e-3));
  CHECK(h.lambda == Approx(std::sqrt(h.totals.CT / 2)).epsilon(1e-9));  // momentum: λ = √(C_T/2)
  // power balance: Q Ω equals the integrated sectional power −Σ(f·V + m·Ω)
  CHECK(h.totals.power_W == Approx(h.sectional_power).epsilon(1e-9));
}

TEST_CASE("Hover, ideal twist: the reference example", "[verification]") {
  // θ = θ_tip / r̄ gives uniform inflow exactly: λ = (σa/16)[√(1 + 32 θ_tip/(σa)) − 1], C_T = 2λ²;
  // example σ = 0.1, a = 5.73, θ_tip = 8°: λ = 0.070410, C_T = 0.009915. With a root cutout r̄_c the
  // blade-element thrust is C_T = (σa/4)(θ_tip − λ)(1 − r̄_c²) (derived the same way); the cutout 0.2 keeps
  // the pitch below 40°. Exact inflow angles near the cutout (φ = λ/r̄ up to 0.35 rad) make the small-angle
  // closed form about 1% off (observed 0.5% in λ, 0.9% in C_T): tolerances 1% and 1.5%.
  const double thtip = 8.0 * M_PI / 180, rc = 0.2;
  const Hover h = hover([&](double rb) { return thtip / std::max(rb, rc); }, false, rc * kR);
  // closed form with cutout: C_T = (σa/4)(θ_tip − λ)(1 − r̄c²) and C_T = 2λ²
  const double k = kSigma * kA / 4 * (1 - rc * rc);
  const double lam_c = (-k + std::sqrt(k * k + 8 * k * thtip)) / 4;  // 2λ² + kλ − kθ = 0
  INFO("C_T " << h.totals.CT << ", lambda " << h.lambda << "; closed form with cutout lambda " << lam_c);
  CHECK(h.lambda == Approx(lam_c).epsilon(1e-2));
  CHECK(h.totals.CT == Approx(2 * lam_c * lam_c).epsilon(1.5e-2));
  // without the cutout the reference's numbers: λ = 0.070410, C_T = 0.009915
  const double lam0 = kSigma * kA / 16 * (std::sqrt(1 + 32 * thtip / (kSigma * kA)) - 1);
  CHECK(lam0 == Approx(0.070410).epsilon(1e-5));
  CHECK(2 * lam0 * lam0 == Approx(0.009915).epsilon(1e-4));
}

TEST_CASE("Hover with Prandtl tip loss against the BEM integral with the same loss", "[verification]") {
  // F = (2/π) arccos(exp(−(N/2)(1 − r̄)/φ)), φ = λ/r̄ (small angles): C_T = (σa/2) ∫ F (θ r̄² − λ r̄) dr̄ with
  // λ = √(C_T/2), evaluated by 4000-point midpoint quadrature and fixed-point iteration (independent of the
  // code path). Tolerance 1% (exact vs small inflow angles, and F evaluated with the exact angle).
  const double th0 = 8.0 * M_PI / 180;
  const Hover h = hover([&](double) { return th0; }, true, 0.0);
  double lam = 0.05, ct = 0;
  for (int it = 0; it < 200; ++it) {
    ct = 0;
    const int n = 4000;
    for (int k = 0; k < n; ++k) {
      const double rb = (k + 0.5) / n;
      const double F = (2 / M_PI) * std::acos(std::exp(-2.0 * (1 - rb) / (lam / rb)));
      ct += kSigma * kA / 2 * F * (th0 * rb * rb - lam * rb) / n;
    }
    lam = 0.5 * lam + 0.5 * std::sqrt(ct / 2);
  }
  const Hover h0 = hover([&](double) { return th0; }, false, 0.0);
  INFO("C_T with tip loss " << h.totals.CT << " vs BEM " << ct << "; without " << h0.totals.CT);
  CHECK(h.totals.CT == Approx(ct).epsilon(1e-2));
  CHECK(h.totals.CT < h0.totals.CT);
}

TEST_CASE("Hover with a spanwise airfoil distribution blended between two stations", "[verification]") {
  // Linear airfoils a = 5.0 at the axis and 6.5 at the tip, blended linearly: a(r̄) = a0 + Δa r̄. Constant
  // pitch θ0, uniform inflow, small angles: C_T = (σ/2)[θ0(a0/3 + Δa/4) − λ(a0/2 + Δa/3)] = 2λ².
  // Tolerance 0.5% as for the linear-twist case (exact vs small inflow angles).
  const double th0 = 6.0 * M_PI / 180, a0 = 5.0, a1 = 6.5;
  AeroSpec::Station s0, s1;
  s0.r_m = 0.0;
  s0.cl_alpha_per_rad = a0;
  s0.cd0 = 0.0;
  s1.r_m = kR;
  s1.cl_alpha_per_rad = a1;
  s1.cd0 = 0.0;
  const Hover h = hover([&](double) { return th0; }, false, 0.0, 40, {s0, s1});
  const double A = kSigma / 2 * th0 * (a0 / 3 + (a1 - a0) / 4), B = kSigma / 2 * (a0 / 2 + (a1 - a0) / 3);
  const double lam = (-B + std::sqrt(B * B + 8 * A)) / 4;
  INFO("C_T " << h.totals.CT << " vs " << 2 * lam * lam);
  CHECK(h.totals.CT == Approx(2 * lam * lam).epsilon(5e-3));
}
