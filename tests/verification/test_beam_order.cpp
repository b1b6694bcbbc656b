// Elements of any order (structure/beam_element_basis.hpp): convergence in the order p and in h for a large
// static deflection (the elastica, against an independent shooting solution), the rotating frequencies of
// Wright's blade (against the published table and a converged run), the full-circle roll-up at high order,
// and Newton's quadratic convergence at order 6.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <sstream>

#include "rotorsim/assembly/beam_mode_kind.hpp"
#include "rotorsim/solve/modal_analysis.hpp"
#include "support/elastica_reference.hpp"
#include "support/newton_quadratic.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

const double kRigid = 1e20;  // shear stiffness of an unshearable beam

struct Tip {
  double w = 0, shortening = 0, angle = 0;
  int unknowns = 0;
};

/// Tip of the elastica k = P L²/EI (L = EI = 1) on n elements of order p: inextensible (EA = 1e9 EI/L²
/// leaves strains of k·1e-9) and shear rigid, as the reference assumes.
Tip elastica(double k, int n, int p) {
  BladeSpec b = uniformBlade(
      1.0, n, diagonalSection(0, diag6(1e9, kRigid, kRigid, 1.0, 1.0, 10.0), 1.0, Eigen::Vector3d(1, 1, 1)));
  b.order = p;
  BeamSystem sys(buildBeamModel(b), 0.0, TimeFunction{}, {tipLoad({0, 0, k}, {0, 0, 0})}, {});
  const auto s = solveStatic(sys);
  REQUIRE(s.result.converged);
  Tip t;
  const Eigen::Vector3d u = s.x.segment<3>(sys.tipDisplacement());
  t.w = u(2);
  t.shortening = -u(0);
  t.angle = Eigen::AngleAxisd(sys.tipRotationMatrix(s.x)).angle();
  t.unknowns = sys.size();
  return t;
}

const double kL = 31.623, kMu = 100.0;

/// Flap and lag frequencies (rad/s), lowest first, of Wright's blade (../shared/reference §3).
std::map<std::string, std::vector<double>> wright(int n, int p, double omega, int* unknowns = nullptr) {
  // Euler–Bernoulli as the table assumes: rigid in shear and extension, section inertia 1e-4 kg m (radius of
  // gyration 1 mm: the rotary-inertia correction of flap 3 is then ~1e-8 instead of 4e-4 with 1 kg m)
  BladeSpec b = uniformBlade(
      kL, n,
      diagonalSection(0, diag6(1e12, 1e20, 1e20, 1e5, 1e8, 1e9), kMu, Eigen::Vector3d(2e-4, 1e-4, 1e-4)));
  b.order = p;
  BeamSystem sys(buildBeamModel(b), omega, TimeFunction{}, {}, {});
  if (unknowns) *unknowns = sys.size();
  auto st = solveStatic(sys);
  REQUIRE(st.result.converged);
  auto lin = makeKluSolver();
  const auto modes = modalAnalysis(sys, *lin, 0.0, st.x, 16);
  std::map<std::string, std::vector<double>> out;
  for (const auto& m : modes) out[beamModeKind(sys, st.x, m.shape)].push_back(std::abs(m.eigenvalue));
  return out;
}

}  // namespace

TEST_CASE("Elastica k = 16: exponential convergence in the order, within 1e-5 on 4 elements",
          "[verification]") {
  // Reference: the shooting solution of support/elastica_reference.hpp (truncation ~1e-15); it agrees
  // with Mattiasson's 5-digit table (checked first). Target of issue 11: 1e-5 with at most 4 elements.
  const auto ref = rotorsim::test::elasticaReference(16.0);
  CHECK(ref.w_over_L == Approx(0.85275).margin(5e-6));
  CHECK(ref.shortening_over_L == Approx(0.64677).margin(5e-6));
  CHECK(ref.angle_rad * 180 / M_PI == Approx(86.5208).margin(5e-5));
  std::ostringstream table;
  table << "order unknowns |w - w_ref|/L\n";
  std::vector<double> err;
  for (int p = 1; p <= 8; ++p) {
    const Tip t = elastica(16.0, 2, p);
    err.push_back(std::abs(t.w - ref.w_over_L));
    table << p << " " << t.unknowns << " " << err.back() << "\n";
  }
  WARN(table.str());
  // exponential in p: every two orders the error drops at least 20-fold until round-off (1e-10)
  for (std::size_t p = 0; p + 2 < err.size(); ++p)
    if (err[p] > 1e-10) CHECK(err[p + 2] < err[p] / 20.0);
  const Tip t = elastica(16.0, 4, 4);
  CHECK(std::abs(t.w - ref.w_over_L) < 1e-5);
  CHECK(std::abs(t.shortening - ref.shortening_over_L) < 1e-5);
  CHECK(std::abs(t.angle - ref.angle_rad) < 1e-5);
}

TEST_CASE("Elastica k = 4: the tip converges as h^(2p) (Gauss collocation along the span)",
          "[verification]") {
  // The weak form with these spaces is Gauss–Legendre collocation of the beam ODEs along x, of order 2p at
  // the element ends. Observed order from three meshes: at least 2p − 0.4 (measured 2.0, 4.0 and, still
  // pre-asymptotic and rising, 5.2 → 6.8 for p = 3).
  const auto ref = rotorsim::test::elasticaReference(4.0);
  for (int p = 1; p <= 3; ++p) {
    const int n0 = p == 3 ? 1 : 2;  // order 3 reaches round-off (1e-9) at 8 elements: 1/2/4 instead
    const double e1 = std::abs(elastica(4.0, n0, p).w - ref.w_over_L);
    const double e2 = std::abs(elastica(4.0, 2 * n0, p).w - ref.w_over_L);
    const double e3 = std::abs(elastica(4.0, 4 * n0, p).w - ref.w_over_L);
    const double o1 = std::log2(e1 / e2), o2 = std::log2(e2 / e3);
    INFO("order " << p << ": errors " << e1 << " " << e2 << " " << e3 << ", observed " << o1 << " " << o2);
    CHECK(o2 >= 2.0 * p - 0.4);
    CHECK(o2 <= 2.0 * p + 1.0);
  }
}

TEST_CASE("Wright's rotating blade: flap and lag 1-3 at high order", "[verification]") {
  // Against the published flap table (tolerance its rounding, 5e-4, plus 2e-5 relative: L = 31.623 m makes
  // √(EI/(mL⁴)) = 0.999986, not exactly 1) and against a
  // converged run (2 elements of order 10; 2 x 6 is within 4e-6 of 8 x 10), to 1e-4 relative with one element
  // of order 8 (156 unknowns; measured 2.8e-5 at Ω = 12) for flap and lag 1-3. Order 1 needs 80 elements
  // (1452 unknowns) for 1.6e-3.
  const double omegas[3] = {0, 4, 12};
  const double ref[3][3] = {{3.516, 22.035, 61.697}, {5.585, 24.273, 63.967}, {13.170, 37.603, 79.615}};
  for (int k = 0; k < 3; ++k) {
    auto conv = wright(2, 10, omegas[k]);
    int unknowns = 0;
    auto coarse = wright(1, 8, omegas[k], &unknowns);
    REQUIRE(conv["flap"].size() >= 3);
    REQUIRE(conv["lag"].size() >= 3);
    for (int j = 0; j < 3; ++j) {
      INFO("Omega " << omegas[k] << " mode " << j + 1 << ": converged flap " << conv["flap"][j] << " lag "
                    << conv["lag"][j] << "; 1 x order 8 (" << unknowns << " unknowns): flap "
                    << coarse["flap"][j] << " lag " << coarse["lag"][j]);
      CHECK(conv["flap"][j] == Approx(ref[k][j]).margin(5e-4 + 2e-5 * ref[k][j]));
      CHECK(coarse["flap"][j] == Approx(conv["flap"][j]).epsilon(1e-4));
      CHECK(coarse["lag"][j] == Approx(conv["lag"][j]).epsilon(1e-4));
    }
  }
}

TEST_CASE("Full-circle roll-up at order 6: every section through 180 degrees", "[verification]") {
  // ../shared/reference §1: M = 2π EI/L closes a circle; each station x lies on the arc of radius L/(2π)
  // at angle 2πx/L. Four elements of order 6; the load is stepped by the steady solver's continuation and
  // the element references move past 90° (rebasing). Tip and positions to 1e-6 L; the section rotations at
  // the interior Gauss points, which converge at the lower stage order (p) rather than the ends' 2p, to 1e-4.
  const double EI = 100, L = 10, M = 2 * M_PI * EI / L, rho = EI / M;
  BladeSpec b = uniformBlade(
      L, 4, diagonalSection(0, diag6(1e10, kRigid, kRigid, 100, EI, 100), 1.0, Eigen::Vector3d(1, 1, 1)));
  b.order = 6;
  BeamSystem sys(buildBeamModel(b), 0.0, TimeFunction{}, {tipLoad({0, 0, 0}, {0, -M, 0})}, {});
  const auto s = solveStatic(sys);
  REQUIRE(s.result.converged);
  const Eigen::Vector3d u = s.x.segment<3>(sys.tipDisplacement());
  CHECK(std::abs(u(0) + L) < 1e-6 * L);
  CHECK(std::abs(u(2)) < 1e-6 * L);
  CHECK((sys.tipRotationMatrix(s.x) - Eigen::Matrix3d::Identity()).norm() < 1e-6);
  for (int i = 0; i < sys.points(); ++i) {
    const double x = sys.model().pt[i].x, phi = x / rho;
    const Eigen::Vector3d ui = s.x.segment<3>(BeamSystem::pointState(i, 0));
    INFO("point " << i << " at x = " << x);
    CHECK(std::abs(ui(0) - (rho * std::sin(phi) - x)) < 1e-6 * L);
    CHECK(std::abs(ui(2) - rho * (1 - std::cos(phi))) < 1e-6 * L);
    const Eigen::Matrix3d Rexact = Eigen::AngleAxisd(phi, -Eigen::Vector3d::UnitY()).toRotationMatrix();
    CHECK((sys.pointRotation(s.x, i) - Rexact).norm() < 1e-4);
  }
  // every element's reference moved (the sections beyond 90° are in rebased charts)
  int moved = 0;
  for (const auto& r : sys.references()) moved += r.isApprox(Eigen::Matrix3d::Identity()) ? 0 : 1;
  CHECK(moved >= 3);
}

TEST_CASE("Newton converges quadratically at order 6 on a large deflection", "[verification]") {
  // Elastica k = 2 on 2 elements of order 6, one Newton solve from the undeformed state: in the terminal
  // phase r_{k+1} ≤ C r_k² with a modest C.
  BladeSpec b = uniformBlade(
      1.0, 2, diagonalSection(0, diag6(1e9, kRigid, kRigid, 1, 1, 10), 1.0, Eigen::Vector3d(1, 1, 1)));
  b.order = 6;
  BeamSystem sys(buildBeamModel(b), 0.0, TimeFunction{}, {tipLoad({0, 0, 2.0}, {0, 0, 0})}, {});
  rotorsim::test::checkNewtonQuadraticFromUndeformed(sys);
}
