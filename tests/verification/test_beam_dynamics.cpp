// Transient verification: mesh and time-step convergence orders of the seed's rotating beam (Table 1,
// L = 1 m, Ω = 10 rad/s, tip force 50 sin(20 t) N along a3, dead), energy behaviour of a free vibration,
// and the steady start.
#include <catch2/catch.hpp>
#include <cmath>

#include "rotorsim/time/bdf2.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

/// The seed's beam case integrated to t_end; the tip u3, tip rotation parameter 2 and root M2 sampled
/// every `sample` seconds.
std::vector<Eigen::Vector3d> runSeed(int elements, double dt, double t_end, double sample = 0.01) {
  PointLoad p = tipLoad({0, 0, 50}, {0, 0, 0});
  p.time_function.type = TimeFunction::Type::Sine;
  p.time_function.omega_rad_s = 20;
  BeamSystem sys(buildBeamModel(uniformBlade(1.0, elements, seedSection(0.0))), 10.0, TimeFunction{}, {p},
                 {});
  auto lin = makeKluSolver();
  NewtonSolver newton(sys, *lin, NewtonOptions{});
  Eigen::VectorXd x = sys.undeformedState(0.0);
  std::vector<Eigen::Vector3d> out;
  REQUIRE(solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged);
  Bdf2Options bo;
  bo.dt = dt;
  bo.t_end = t_end;
  const long every = std::lround(sample / dt);
  const auto r = integrateBdf2(sys, newton, x, bo, [&](long n, double, const Eigen::VectorXd& s) {
    if (n % every == 0) out.emplace_back(s(sys.tipDisplacement() + 2), s(sys.tipRotation() + 1), s(4));
    return true;
  });
  REQUIRE(r.completed);
  return out;
}

/// RMS over the samples of the difference of component k of two histories.
double rmsDifference(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b, int k) {
  REQUIRE(a.size() == b.size());
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i](k) - b[i](k)) * (a[i](k) - b[i](k));
  return std::sqrt(s / double(a.size()));
}

}  // namespace

// Convergence studies on the seed's case, 0–1 s, sampled every 0.01 s. The measure is the RMS over
// time of the difference between successive refinements, so order = log2(d_k / d_{k+1}).
// The sudden start of the load rate at t = 0 excites the beam's stiff axial and torsion modes
// (≈ 3500 and 1100 rad/s), which BDF2 damps at a dt-dependent rate: root loads carry that content and
// converge in the pre-asymptotic range, so the orders are asserted on the tip deflection (dominated by
// the resolved bending response) and reported for the rest.
TEST_CASE("Seed beam: observed order of accuracy in space is 2", "[verification]") {
  const double dt = 2.5e-4, t_end = 1.0;
  const auto h10 = runSeed(10, dt, t_end), h20 = runSeed(20, dt, t_end), h40 = runSeed(40, dt, t_end);
  double p[3];
  for (int k = 0; k < 3; ++k) p[k] = std::log2(rmsDifference(h10, h20, k) / rmsDifference(h20, h40, k));
  WARN("observed spatial order, N = 10-20-40 at dt = 2.5e-4: tip u3 " << p[0] << ", tip rot2 " << p[1]
                                                                      << ", root M2 " << p[2]);
  CHECK(p[0] == Approx(2.0).margin(0.2));
  CHECK(p[1] == Approx(2.0).margin(0.4));
}

TEST_CASE("Seed beam: observed order of accuracy in time is 2 (BDF2)", "[verification]") {
  const double t_end = 1.0;
  const auto a = runSeed(10, 2e-3, t_end), b = runSeed(10, 1e-3, t_end), c = runSeed(10, 5e-4, t_end),
             d = runSeed(10, 2.5e-4, t_end);
  double p1[3], p2[3];
  for (int k = 0; k < 3; ++k) {
    p1[k] = std::log2(rmsDifference(a, b, k) / rmsDifference(b, c, k));
    p2[k] = std::log2(rmsDifference(b, c, k) / rmsDifference(c, d, k));
  }
  WARN("observed temporal order, dt = 2e-3..2.5e-4 at N = 10: tip u3 "
       << p1[0] << ", " << p2[0] << "; tip rot2 " << p1[1] << ", " << p2[1] << "; root M2 " << p1[2] << ", "
       << p2[2]);
  CHECK(p1[0] == Approx(2.0).margin(0.25));
  CHECK(p2[0] == Approx(2.0).margin(0.25));
}

TEST_CASE("Free vibration: energy is conserved up to BDF2's numerical dissipation", "[verification]") {
  // Non-rotating cantilever excited by a smooth sin² tip-force pulse over 0–0.2 s, then free.
  // E = Σ h (½[F;M]·[γ;κ] + ½[P;H]·[V;Ω]) is constant in the continuous free motion; BDF2's
  // dissipation of a resolved mode ω per unit time is ∝ ω⁴Δt³, so the loss over 0.25–0.75 s must fall
  // with dt at order 3 (asserted > 2.7) and stay small.
  auto energyLoss = [](double dt) {
    PointLoad p = tipLoad({0, 0, 2.0}, {0, 0, 0});
    p.time_function.type = TimeFunction::Type::Table;
    for (int k = 0; k <= 200; ++k) {
      const double t = 0.2 * k / 200.0;
      p.time_function.t_s.push_back(t);
      p.time_function.g.push_back(std::pow(std::sin(M_PI * t / 0.2), 2));
    }
    BeamSystem sys(buildBeamModel(uniformBlade(1.0, 10, seedSection(0.0))), 0.0, TimeFunction{}, {p}, {});
    auto lin = makeKluSolver();
    NewtonSolver newton(sys, *lin, NewtonOptions{});
    Eigen::VectorXd x = sys.undeformedState(0.0);
    auto energy = [&](const Eigen::VectorXd& s) {
      double e = 0;
      for (int i = 0; i < sys.points(); ++i) {
        const auto& el = sys.model().pt[i];
        Eigen::Matrix<double, 6, 1> fm, ph;
        fm << s.segment<3>(BeamSystem::pointState(i, 2)), s.segment<3>(BeamSystem::pointState(i, 3));
        ph << s.segment<3>(BeamSystem::pointState(i, 4)), s.segment<3>(BeamSystem::pointState(i, 5));
        e += el.length * 0.5 * (fm.dot(el.S * fm) + ph.dot(el.Minv * ph));
      }
      return e;
    };
    Bdf2Options bo;
    bo.dt = dt;
    bo.t_end = 0.75;
    double e1 = 0, e2 = 0;
    const long n1 = std::lround(0.25 / dt);
    const auto r = integrateBdf2(sys, newton, x, bo, [&](long n, double, const Eigen::VectorXd& s) {
      if (n == n1) e1 = energy(s);
      e2 = energy(s);
      return true;
    });
    REQUIRE(r.completed);
    REQUIRE(e1 > 0);
    return (e1 - e2) / e1;
  };
  const double l1 = energyLoss(2e-3), l2 = energyLoss(1e-3), l3 = energyLoss(5e-4);
  WARN("BDF2 relative energy loss over 0.25-0.75 s of free vibration at dt = 2e-3, 1e-3, 5e-4: "
       << l1 << ", " << l2 << ", " << l3);
  CHECK(l1 > 0);
  CHECK(l3 > 0);
  CHECK(std::log2(l1 / l2) > 2.7);  // observed 2.95
  CHECK(std::log2(l2 / l3) > 2.7);  // observed 2.97
  CHECK(l3 < 1e-3);
}

TEST_CASE("Steady start is an equilibrium: the transient stays there without load", "[verification]") {
  // Initial state steady + no load: the BDF2 solution must not drift (Ẋ = 0 exactly satisfies it).
  BeamSystem sys(buildBeamModel(uniformBlade(1.0, 10, seedSection(0.0))), 10.0, TimeFunction{}, {}, {});
  auto lin = makeKluSolver();
  NewtonSolver newton(sys, *lin, NewtonOptions{});
  Eigen::VectorXd x = sys.undeformedState(0.0);
  REQUIRE(solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged);
  const Eigen::VectorXd x0 = x;
  Bdf2Options bo;
  bo.dt = 1e-3;
  bo.t_end = 0.1;
  REQUIRE(integrateBdf2(sys, newton, x, bo, nullptr).completed);
  CHECK((x - x0).cwiseQuotient(sys.colScale()).cwiseAbs().maxCoeff() < 1e-9);
  // steady tension = ∫ μ Ω² (x + u1) dx (midpoint sum over elements with their stretched radius)
  double t = 0;
  for (int i = 0; i < sys.points(); ++i)
    t += sys.model().pt[i].length * 0.2 * 100.0 * (sys.model().pt[i].x + x(BeamSystem::pointState(i, 0)));
  CHECK(x(0) == Approx(t).epsilon(1e-4));
}
