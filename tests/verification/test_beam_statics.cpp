// Static verification of the intrinsic beam against closed forms and published tables.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "support/newton_quadratic.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {
const double kRigid = 1e20;
}

TEST_CASE("Small tip loads: Euler-Bernoulli plus shear (Timoshenko) deflections and root loads",
          "[verification]") {
  // L = 1 m; EA = 1e7 N, GA2 = 3e4 N, GA3 = 2e4 N, GJ = 40, EI_flap = 50, EI_lag = 1000 N m².
  // Closed forms for a cantilever under tip loads: w = PL³/(3EI) + PL/GA, slope PL²/(2EI), u1 = PL/EA,
  // twist ML/GJ. The midpoint-rule mixed element under-predicts the bending part by 1/(4N²), so
  // N = 40 is held to 2e-4 (the discretisation error 1.6e-4 plus margin); second order is checked too.
  const double L = 1.0, EA = 1e7, GA2 = 3e4, GA3 = 2e4, GJ = 40, EIf = 50, EIl = 1000, P = 1e-3;
  auto solve = [&](int n, const Eigen::Vector3d& f, const Eigen::Vector3d& m) {
    BeamSystem sys(buildBeamModel(uniformBlade(L, n,
                                               diagonalSection(0, diag6(EA, GA2, GA3, GJ, EIf, EIl), 0.1,
                                                               Eigen::Vector3d(1e-4, 1e-5, 1e-4)))),
                   0.0, TimeFunction{}, {tipLoad(f, m)}, {});
    auto s = solveStatic(sys);
    REQUIRE(s.result.converged);
    struct Out {
      Eigen::Vector3d u, rot, F, M;
    } o{s.x.segment<3>(sys.tipDisplacement()), s.x.segment<3>(sys.tipRotation()), s.x.segment<3>(0),
        s.x.segment<3>(3)};
    return o;
  };
  const auto flap = solve(40, {0, 0, P}, {0, 0, 0});
  const double w_exact = P * L * L * L / (3 * EIf) + P * L / GA3;
  CHECK(flap.u(2) == Approx(w_exact).epsilon(2e-4));
  CHECK(flap.rot(1) == Approx(-P * L * L / (2 * EIf)).epsilon(2e-4));  // tip up = rotation about −a2
  CHECK(flap.F(2) == Approx(P).epsilon(1e-9));                         // root loads: exact equilibrium
  CHECK(flap.M(1) == Approx(-P * L).epsilon(1e-6));
  const auto lag = solve(40, {0, P, 0}, {0, 0, 0});
  CHECK(lag.u(1) == Approx(P * L * L * L / (3 * EIl) + P * L / GA2).epsilon(2e-4));
  CHECK(lag.M(2) == Approx(P * L).epsilon(1e-6));
  const auto axial = solve(10, {P * 1e3, 0, 0}, {0, 0, 0});
  CHECK(axial.u(0) == Approx(P * 1e3 * L / EA).epsilon(1e-9));
  CHECK(axial.F(0) == Approx(P * 1e3).epsilon(1e-12));
  const auto torsion = solve(10, {0, 0, 0}, {P, 0, 0});
  CHECK(torsion.rot(0) == Approx(2 * std::tan(P * L / GJ / 2)).epsilon(1e-9));  // uniform twist: exact
  // mesh convergence of the flap deflection: order 2
  const double w10 = solve(10, {0, 0, P}, {0, 0, 0}).u(2), w20 = solve(20, {0, 0, P}, {0, 0, 0}).u(2);
  const double p = std::log2(std::abs(w10 - w_exact) / std::abs(w20 - w_exact));
  CHECK(p == Approx(2.0).margin(0.1));
}

TEST_CASE("Elastica under a dead tip load matches Mattiasson's table within 0.5%", "[verification]") {
  // Reference: ../shared/reference §2 (Mattiasson 1981). Inextensible, unshearable: EA = 1e9 EI/L²,
  // shear stiffness 1e20. 40 elements leave a discretisation error near 1e-4, well inside 0.5%.
  struct Row {
    double k, w, u, th, m;
  };
  const Row table[] = {{1, 0.30172, 0.05643, 26.4335, 0.94357},
                       {2, 0.49346, 0.16064, 44.7910, 0.83936},
                       {4, 0.66996, 0.32894, 64.2423, 0.67106},
                       {8, 0.78498, 0.50483, 78.7491, 0.49517},
                       {16, 0.85275, 0.64677, 86.5208, 0.35323}};
  const double L = 1.0, EI = 1.0;
  for (const auto& row : table) {
    const double P = row.k * EI / (L * L);
    BeamSystem sys(buildBeamModel(uniformBlade(L, 40,
                                               diagonalSection(0, diag6(1e9, kRigid, kRigid, 1.0, EI, 10.0),
                                                               1.0, Eigen::Vector3d(1, 1, 1)))),
                   0.0, TimeFunction{}, {tipLoad({0, 0, P}, {0, 0, 0})}, {});
    const auto s = solveStatic(sys);
    INFO("k = " << row.k);
    REQUIRE(s.result.converged);
    const Eigen::Vector3d u = s.x.segment<3>(sys.tipDisplacement());
    const Eigen::AngleAxisd aa(sys.tipRotationMatrix(s.x));
    CHECK(u(2) / L == Approx(row.w).epsilon(5e-3));
    CHECK(-u(0) / L == Approx(row.u).epsilon(5e-3));
    CHECK(aa.angle() * 180 / M_PI == Approx(row.th).epsilon(5e-3));
    CHECK(-s.x(4) / (P * L) == Approx(row.m).epsilon(5e-3));
    CHECK(s.x(2) == Approx(P).epsilon(1e-9));
  }
}

TEST_CASE("Tip-moment roll-up to 72 degrees, a half and a full circle", "[verification]") {
  // Reference: ../shared/reference §1. EI = 100 N m², L = 10 m; every station lies on the arc of
  // radius ρ = EI/M. The half circle puts the tip exactly at 180° (Rodrigues singular) and the full
  // circle takes every station through it: handled by per-element rotation references.
  // Tolerance: positions to 0.5% of L as the issue asks (observed ~1e-4 at 40 elements).
  const double EI = 100, L = 10;
  for (double frac : {0.2, 0.5, 1.0}) {
    const double M = frac * 2 * M_PI * EI / L, rho = EI / M;
    BeamSystem sys(buildBeamModel(uniformBlade(L, 40,
                                               diagonalSection(0, diag6(1e10, kRigid, kRigid, 100, EI, 100),
                                                               1.0, Eigen::Vector3d(1, 1, 1)))),
                   0.0, TimeFunction{}, {tipLoad({0, 0, 0}, {0, -M, 0})}, {});
    const auto s = solveStatic(sys);
    INFO("fraction of a full circle " << frac);
    REQUIRE(s.result.converged);
    const double phi = M * L / EI;
    const Eigen::Vector3d u = s.x.segment<3>(sys.tipDisplacement());
    CHECK(std::abs(u(0) - (rho * std::sin(phi) - L)) < 5e-3 * L);
    CHECK(std::abs(u(2) - rho * (1 - std::cos(phi))) < 5e-3 * L);
    CHECK(std::abs(u(1)) < 1e-12);
    const Eigen::Matrix3d Rexact = Eigen::AngleAxisd(phi, -Eigen::Vector3d::UnitY()).toRotationMatrix();
    CHECK((sys.tipRotationMatrix(s.x) - Rexact).norm() < 5e-3);
    for (int i = 0; i < sys.points(); ++i) {
      const double xc = sys.model().pt[i].x;
      const Eigen::Vector3d ui = s.x.segment<3>(BeamSystem::pointState(i, 0));
      CHECK(std::abs(ui(0) - (rho * std::sin(xc / rho) - xc)) < 5e-3 * L);
      CHECK(std::abs(ui(2) - rho * (1 - std::cos(xc / rho))) < 5e-3 * L);
    }
    CHECK(s.x(4) == Approx(-M).epsilon(1e-9));  // root moment equals the applied moment
    if (frac == 0.2) {                          // the reference's worked example
      CHECK(u(2) == Approx(5.49866805).epsilon(2e-4));
      CHECK(u(0) == Approx(-2.43173271).epsilon(2e-4));
    }
  }
}

TEST_CASE("Spinning extensible bar: stretched-radius tension against the closed form", "[verification]") {
  // EA u'' + μΩ²(x + u) = 0, u(0) = 0, u'(L) = 0 ⇒ u = sin(kx)/(k cos kL) − x, T(0) = EA(1/cos kL − 1),
  // k² = μΩ²/EA. With kL = 0.5 stretching raises the tension 11.6% above μΩ²L²/2: a test that the
  // centrifugal load acts at the deformed radius. Error is second order in the mesh: 40 elements, 2e-4.
  const double L = 1.0, mu = 1.0, Om = 10.0, kL = 0.5, EA = mu * Om * Om * L * L / (kL * kL);
  auto solve = [&](int n) {
    BeamSystem sys(buildBeamModel(uniformBlade(L, n,
                                               diagonalSection(0, diag6(EA, kRigid, kRigid, 10, 10, 10), mu,
                                                               Eigen::Vector3d(1e-4, 1e-5, 1e-4)))),
                   Om, TimeFunction{}, {}, {});
    auto s = solveStatic(sys);
    REQUIRE(s.result.converged);
    return std::pair<double, double>{s.x(0), s.x(sys.tipDisplacement())};
  };
  const double k = kL / L;
  const double T_exact = EA * (1 / std::cos(kL) - 1), u_exact = std::sin(kL) / (k * std::cos(kL)) - L;
  const auto [T40, u40] = solve(40);
  CHECK(T40 == Approx(T_exact).epsilon(2e-4));
  CHECK(u40 == Approx(u_exact).epsilon(2e-4));
  const auto [T10, u10] = solve(10);
  const auto [T20, u20] = solve(20);
  CHECK(observedOrder(T10, T20, T40) == Approx(2.0).margin(0.15));
  (void)u10;
  (void)u20;
}

TEST_CASE("Newton converges quadratically on a large-deflection case", "[verification]") {
  // Elastica k = 2 (45° tip rotation) solved by one Newton solve from the undeformed state. Quadratic
  // convergence: in the terminal phase r_{k+1} ≤ C r_k² with a modest C, i.e. the digits double.
  const double P = 2.0;
  BeamSystem sys(
      buildBeamModel(uniformBlade(
          1.0, 20, diagonalSection(0, diag6(1e9, kRigid, kRigid, 1, 1, 10), 1.0, Eigen::Vector3d(1, 1, 1)))),
      0.0, TimeFunction{}, {tipLoad({0, 0, P}, {0, 0, 0})}, {});
  rotorsim::test::checkNewtonQuadraticFromUndeformed(sys);
}

TEST_CASE("UMFPACK and KLU give the same static solution", "[verification]") {
  BeamSystem a(buildBeamModel(uniformBlade(1.0, 20, seedSection(0.0))), 10.0, TimeFunction{},
               {tipLoad({0, 2, 50}, {0.1, 0, 0})}, {});
  BeamSystem b(buildBeamModel(uniformBlade(1.0, 20, seedSection(0.0))), 10.0, TimeFunction{},
               {tipLoad({0, 2, 50}, {0.1, 0, 0})}, {});
  const auto sa = solveStatic(a, false), sb = solveStatic(b, true);
  REQUIRE(sa.result.converged);
  REQUIRE(sb.result.converged);
  CHECK((sa.x.segment<3>(a.tipDisplacement()) - sb.x.segment<3>(b.tipDisplacement())).norm() < 1e-10);
}

TEST_CASE("A very stiff blade still carries a small load exactly (residual scale from the loads)",
          "[verification]") {
  // EI = 1e12 N m², tip force 0.01 N: the root shear and moment must be the load's, F3 = P, M2 = −PL. A force
  // scale from the stiffness (EI/L² = 1e12 N) would put this load at 1e-14 of the scale, below Newton's
  // tolerance, and Newton would stop at the undeformed state.
  const double P = 0.01, EI = 1e12, L = 1.0;
  BeamSystem sys(
      buildBeamModel(uniformBlade(
          L, 10, diagonalSection(0, diag6(1e15, kRigid, kRigid, EI, EI, EI), 1.0, Eigen::Vector3d(1, 1, 1)))),
      0.0, TimeFunction{}, {tipLoad({0, 0, P}, {0, 0, 0})}, {});
  const StaticSolution s = solveStatic(sys);
  REQUIRE(s.result.converged);
  CHECK(s.x(BeamSystem::rootForce() + 2) == Approx(P).epsilon(1e-9));
  CHECK(s.x(BeamSystem::rootMoment() + 1) == Approx(-P * L).epsilon(1e-9));  // (its deflection, 3e-15 m, is
                                                                             // below the position tolerance)
}
