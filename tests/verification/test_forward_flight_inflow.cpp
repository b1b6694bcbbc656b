// Loosely coupled forward flight (μ = 0.15) with dynamic inflow, stiff blades flapping about a hinge on the
// axis: the 1/rev aerodynamic flap moment about a zero-offset hinge must vanish (I_β(β̈ + Ω²β) = 0 for 1/rev
// motion), so the disk's aerodynamic roll and pitch moments are ≈ 0 and the skewed-wake coupling drops out of
// the mean inflow: after the start-up transient the mean inflow state must equal Glauert's momentum inflow
// for the mean thrust, λ0 = C_T / (2 √(μ² + λ0²)) (Pitt–Peters and momentum-consistent Peters–He reproduce
// it, inflow/ tests). Tolerances: Pitt–Peters 1% (observed 0.2%: the thrust's N/rev part and the inflow lag);
// Peters–He 4% (observed 3%): with 4 radial powers it is ~0.3% above momentum in hover (inflow/ tests), and
// the small residual pitch moment (|C_M| ≈ 3% of C_T) acts through its richer skewed-wake coupling.
#include <catch2/catch.hpp>
#include <cmath>

#include "rotorsim/coupling/rotor_aerodynamics.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/time/bdf2.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

TEST_CASE("Forward flight: dynamic inflow settles on Glauert momentum for the mean thrust",
          "[verification]") {
  for (auto model : {InflowSpec::Model::PittPeters, InflowSpec::Model::PetersHe}) {
    CaseSpec c;
    c.rotor.blades = 3;
    c.rotor.omega_rad_s = 100.0;
    c.rotor.radius_m = 1.0;
    c.rotor.root = RotorSpec::Root::Articulated;
    HingeSpec flap;
    flap.type = HingeSpec::Type::Flap;
    flap.radius_m = 0.0;
    c.rotor.hinges = {flap};
    c.rotor.blade = uniformBlade(
        1.0, 6,
        diagonalSection(0, diag6(1e10, 1e20, 1e20, 1e7, 1e7, 1e8), 1.0, Eigen::Vector3d(2e-4, 1e-4, 1e-4)));
    c.rotor.blade.twist = {{0.0, 8.0 * M_PI / 180}, {1.0, 8.0 * M_PI / 180}};
    AeroSpec& a = c.rotor.aero;
    a.enabled = true;
    a.chord_m = {{0.0, 0.1 * M_PI / 3}};
    a.cd0 = 0.0;
    a.root_cutout_m = 0.15;
    c.rotor.inflow.model = model;
    c.rotor.inflow.harmonics = 2;
    c.rotor.inflow.radial_shapes = 4;
    c.flight.advance_ratio = 0.15;
    const auto rotor = makeRotor(RotorModel::fromCase(c), c.rotor.omega_rad_s);
    RotorAerodynamics aero(c.rotor, c.flight, *rotor);
    auto lin = makeKluSolver();
    NewtonSolver newton(*rotor, *lin, NewtonOptions{});
    Eigen::VectorXd x = rotor->undeformedState(0.0, true);
    REQUIRE(solveCoupledSteady(*rotor, aero, newton, x, SteadyOptions{}, 1e-10, 200).converged);
    const int spr = 120;
    Bdf2Options bo;
    bo.dt = 2 * M_PI / c.rotor.omega_rad_s / spr;
    bo.t_end = 14 * spr * bo.dt;
    bo.before_step = [&](double t, const Eigen::VectorXd& xp) {
      aero.advanceInflow(bo.dt);
      aero.computeLoads(t, xp);
    };
    double ct_sum = 0, lam_sum = 0, p_sum = 0, psec_sum = 0;
    int n = 0;
    newton.options().modified = true;
    REQUIRE(integrateBdf2(*rotor, newton, x, bo, [&](long k, double, const Eigen::VectorXd&) {
              if (k > 12 * spr) {
                ct_sum += aero.totals().CT;
                p_sum += aero.totals().power_W;
                psec_sum += aero.totals().sectional_power_W;
                lam_sum += aero.lambda0();
                ++n;
              }
              return true;
            }).completed);
    const double ct = ct_sum / n, lam = lam_sum / n, mu = c.flight.advance_ratio;
    const double glauert = ct / (2 * std::sqrt(mu * mu + lam * lam));
    INFO("model " << int(model) << ": C_T " << ct << ", mean inflow " << lam << ", Glauert " << glauert
                  << "; C_L " << aero.totals().CL << ", C_M " << aero.totals().CM);
    CHECK(ct > 1e-3);
    CHECK(lam == Approx(glauert).epsilon(model == InflowSpec::Model::PittPeters ? 1e-2 : 4e-2));
    CHECK(std::abs(aero.totals().CL) < 0.05 * ct);
    // Power balance over a revolution of the periodic response: Q Ω = −Σ(f·V + m·Ω) on average (the
    // airloads' work on the periodic flapping averages out); 0.5%, the last 2 of 14 revolutions being
    // periodic to ~1e-3.
    CHECK(p_sum / n == Approx(psec_sum / n).epsilon(5e-3));  // observed 6e-4
  }
}
