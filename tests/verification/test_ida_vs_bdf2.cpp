// IDA and BDF2 agree on the seed's beam (Table 1, L = 1 m, N = 10, Ω = 10 rad/s, dead tip force 50 sin(20 t)
// N along a3, steady start, 0–1 s) within the time-integration error measured for each.
//
// Measure: RMS over the 100 samples t = 0.01 k of the difference of tip u3 histories (tip rotation parameter
// 2 and root M2 are reported). Error estimates, each from the integrator's own refinement sequence:
//   BDF2, dt = 1e-3, 5e-4, 2.5e-4: Richardson for order 2, e_B = RMS(b_5e-4 − b_2.5e-4) / 3 (observed order
//     checked to be near 2 first);
//   IDA, rtol = atol = 1e-6, 1e-7, 1e-8: the differences contract by a factor r per decade (tolerance
//     proportionality, checked), so e_I(1e-8) = d(1e-7, 1e-8) / (r − 1) and e_I(1e-6) = d(1e-6, 1e-8) +
//     e_I(1e-8).
// Assertion: RMS(IDA − BDF2) ≤ 2 (e_I + e_B). Why 2: the triangle inequality gives ≤ e_I + e_B for exact
// estimates; Richardson with the assumed order 2 underestimates by (2² − 1)/(2^p − 1) ≈ 1.15 at the observed
// p ≈ 1.85 (pre-asymptotic: the t = 0 start excites the 1100–3500 rad/s torsion/axial modes, which BDF2
// damps at a dt-dependent rate), and IDA's per-decade factor varies by ~±30% between decades.
// Independent check of both estimates against a tight reference, IDA at rtol = atol = 1e-9 (error ≈
// e_I(1e-8)/6). (The Richardson-extrapolated BDF2 history is not tight here: pre-asymptotic, it is off by
// ~1.6e-4 m.)
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>

#include "rotorsim/time/bdf2.hpp"
#include "rotorsim/time/ida_integrator.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

using History = std::vector<Eigen::Vector3d>;  // (tip u3, tip rotation parameter 2, root M2) every 0.01 s

struct Run {
  History h;
  long steps = 0;
  long factorizations = 0;  // BDF2: Newton factorizations; IDA: Jacobian evaluations (= factorizations)
  double wall = 0;
};

BeamSystem seedSystem() {
  PointLoad p = tipLoad({0, 0, 50}, {0, 0, 0});
  p.time_function.type = TimeFunction::Type::Sine;
  p.time_function.omega_rad_s = 20;
  return BeamSystem(buildBeamModel(uniformBlade(1.0, 10, seedSection(0.0))), 10.0, TimeFunction{}, {p}, {});
}

Eigen::Vector3d sample(const BeamSystem& sys, const Eigen::VectorXd& s) {
  return {s(sys.tipDisplacement() + 2), s(sys.tipRotation() + 1), s(BeamSystem::rootMoment() + 1)};
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Run runBdf2(double dt) {
  BeamSystem sys = seedSystem();
  auto lin = makeKluSolver();
  NewtonSolver newton(sys, *lin, NewtonOptions{});
  Eigen::VectorXd x = sys.undeformedState(0.0);
  REQUIRE(solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged);
  newton.options().modified = true;  // the project's default transient Newton (same answer to Newton tol)
  newton.invalidate();
  Bdf2Options bo;
  bo.dt = dt;
  bo.t_end = 1.0;
  const long every = std::lround(0.01 / dt);
  Run run;
  const auto t0 = std::chrono::steady_clock::now();
  const Bdf2Result r = integrateBdf2(sys, newton, x, bo, [&](long n, double, const Eigen::VectorXd& s) {
    if (n % every == 0) run.h.push_back(sample(sys, s));
    return true;
  });
  run.wall = seconds(t0);
  REQUIRE(r.completed);
  run.steps = r.steps;
  run.factorizations = r.factorizations;
  return run;
}

Run runIda(double tol) {
  BeamSystem sys = seedSystem();
  auto lin = makeKluSolver();
  NewtonSolver newton(sys, *lin, NewtonOptions{});
  Eigen::VectorXd x = sys.undeformedState(0.0);
  REQUIRE(solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged);
  IdaOptions o;
  o.rtol = o.atol = tol;
  o.t_end = 1.0;
  o.output_dt = 0.01;
  o.error_mask = Eigen::VectorXd::Zero(sys.size());  // local error control on u, θ (ida_integrator.hpp)
  for (int i = 0; i < sys.elements(); ++i) o.error_mask.segment<6>(BeamSystem::pointState(i, 0)).setOnes();
  Run run;
  const auto t0 = std::chrono::steady_clock::now();
  const IdaResult r = integrateIda(sys, *lin, x, o, [&](long, double, const Eigen::VectorXd& s) {
    run.h.push_back(sample(sys, s));
    return true;
  });
  run.wall = seconds(t0);
  INFO(r.reason);
  REQUIRE(r.completed);
  run.steps = r.stats.steps;
  run.factorizations = r.stats.jacobian_evals;
  return run;
}

double rms(const History& a, const History& b, int k) {
  REQUIRE(a.size() == b.size());
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i](k) - b[i](k)) * (a[i](k) - b[i](k));
  return std::sqrt(s / double(a.size()));
}

}  // namespace

TEST_CASE("IDA and BDF2 agree on the seed's beam within their measured time-integration errors",
          "[verification]") {
  const Run b1 = runBdf2(1e-3), b2 = runBdf2(5e-4), b3 = runBdf2(2.5e-4);
  const Run i6 = runIda(1e-6), i7 = runIda(1e-7), i8 = runIda(1e-8), i9 = runIda(1e-9);
  REQUIRE(b1.h.size() == 100);
  REQUIRE(i8.h.size() == 100);

  const char* name[3] = {"tip u3 [m]", "tip rot2 [-]", "root M2 [Nm]"};
  double e_b[3], p_b[3], e_i8[3], e_i6[3], r_i[3], d8[3], d6[3];
  for (int k = 0; k < 3; ++k) {
    const double d12 = rms(b1.h, b2.h, k), d23 = rms(b2.h, b3.h, k);
    p_b[k] = std::log2(d12 / d23);
    e_b[k] = d23 / 3.0;
    const double d67 = rms(i6.h, i7.h, k), d78 = rms(i7.h, i8.h, k);
    r_i[k] = d67 / d78;
    e_i8[k] = d78 / (r_i[k] - 1.0);
    e_i6[k] = rms(i6.h, i8.h, k) + e_i8[k];
    d8[k] = rms(i8.h, b3.h, k);
    d6[k] = rms(i6.h, b3.h, k);
    WARN(name[k] << ": BDF2 order " << p_b[k] << ", e_B(2.5e-4) = " << e_b[k] << "; IDA factor/decade "
                 << r_i[k] << ", e_I(1e-8) = " << e_i8[k] << ", e_I(1e-6) = " << e_i6[k]
                 << "; |IDA1e-8 - BDF2| = " << d8[k] << " (bound " << 2 * (e_b[k] + e_i8[k])
                 << "), |IDA1e-6 - BDF2| = " << d6[k] << " (bound " << 2 * (e_b[k] + e_i6[k]) << ")");
  }
  WARN("cost: BDF2 (modified Newton) dt 1e-3/5e-4/2.5e-4: "
       << b1.wall << "/" << b2.wall << "/" << b3.wall << " s, " << b3.factorizations
       << " factorizations at 2.5e-4; IDA 1e-6/1e-7/1e-8: " << i6.wall << "/" << i7.wall << "/" << i8.wall
       << " s, steps " << i6.steps << "/" << i7.steps << "/" << i8.steps << ", Jacobians "
       << i6.factorizations << "/" << i7.factorizations << "/" << i8.factorizations);

  // The estimates are meaningful: BDF2 near its order 2, IDA tolerance-proportional.
  CHECK(p_b[0] == Approx(2.0).margin(0.35));
  CHECK(r_i[0] > 3.0);
  CHECK(r_i[0] < 15.0);

  // The comparison on tip u3.
  CHECK(d8[0] <= 2.0 * (e_b[0] + e_i8[0]));
  CHECK(d6[0] <= 2.0 * (e_b[0] + e_i6[0]));
  // Not trivially: the BDF2 error dominates at 2.5e-4, IDA's at 1e-6.
  CHECK(d8[0] >= 0.5 * e_b[0]);
  CHECK(d6[0] >= 0.5 * e_i6[0]);

  // Both estimates against the tight reference.
  const double b3_ref = rms(b3.h, i9.h, 0), i8_ref = rms(i8.h, i9.h, 0), i6_ref = rms(i6.h, i9.h, 0);
  WARN("tip u3 vs IDA rtol 1e-9 (" << i9.steps << " steps, " << i9.wall << " s): BDF2 2.5e-4 " << b3_ref
                                   << " (estimate " << e_b[0] << "), IDA 1e-8 " << i8_ref << " (estimate "
                                   << e_i8[0] << "), IDA 1e-6 " << i6_ref << " (estimate " << e_i6[0] << ")");
  CHECK(b3_ref == Approx(e_b[0]).epsilon(0.5));
  CHECK(i8_ref == Approx(e_i8[0]).epsilon(0.5));
  CHECK(i6_ref == Approx(e_i6[0]).epsilon(0.5));
}
