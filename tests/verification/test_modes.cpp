// Modal analysis of rotating uniform cantilevers against closed forms and the published table
// (../shared/reference §3), and the transient solver's free decay against the modal result.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "rotorsim/assembly/beam_mode_kind.hpp"
#include "rotorsim/solve/modal_analysis.hpp"
#include "rotorsim/time/bdf2.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

const double kL = 31.623, kMu = 100.0;

/// Natural frequencies (rad/s) by kind, lowest first, of the Wright blade with the given stiffnesses.
std::map<std::string, std::vector<double>> frequencies(int n, double omega, double ei_flap = 1e8,
                                                       double ei_lag = 1e9, double gj = 1e5,
                                                       Eigen::Vector3d inertia = {2.0, 1.0, 1.0}) {
  BeamSystem sys(buildBeamModel(uniformBlade(
                     kL, n, diagonalSection(0, diag6(1e12, 1e20, 1e20, gj, ei_flap, ei_lag), kMu, inertia))),
                 omega, TimeFunction{}, {}, {});
  auto st = solveStatic(sys);
  REQUIRE(st.result.converged);
  auto lin = makeKluSolver();
  const auto modes = modalAnalysis(sys, *lin, 0.0, st.x, 16);
  std::map<std::string, std::vector<double>> out;
  for (const auto& m : modes) out[beamModeKind(sys, st.x, m.shape)].push_back(std::abs(m.eigenvalue));
  return out;
}

double richardson(double coarse, double fine) { return (4.0 * fine - coarse) / 3.0; }  // order 2

}  // namespace

TEST_CASE("Rotating uniform cantilever: flap frequencies of Wright et al. (Bir 2009 Table 3a)",
          "[verification]") {
  // Tolerance 0.5% as the issue asks, at 40 elements for flap 1–2 (flap 3 is 0.6% off at 40 elements) and
  // for the Richardson extrapolation of 20/40 elements (the scheme is second order, verified below); the
  // extrapolated values are held to 0.05% for flap 1–2 and 0.1% for flap 3, whose 20-element value is not
  // yet in the asymptotic range (observed order 2.1).
  const double omegas[5] = {0, 2, 4, 8, 12};
  const double ref[5][3] = {{3.516, 22.035, 61.697},
                            {4.137, 22.615, 62.273},
                            {5.585, 24.273, 63.967},
                            {9.257, 29.995, 70.293},
                            {13.170, 37.603, 79.615}};
  for (int k = 0; k < 5; ++k) {
    const auto f20 = frequencies(20, omegas[k])["flap"], f40 = frequencies(40, omegas[k])["flap"];
    REQUIRE(f40.size() >= 3);
    for (int j = 0; j < 3; ++j) {
      INFO("Omega = " << omegas[k] << " flap " << j + 1 << ": N=20 " << f20[j] << ", N=40 " << f40[j]
                      << ", ref " << ref[k][j]);
      if (j < 2) CHECK(f40[j] == Approx(ref[k][j]).epsilon(5e-3));
      CHECK(richardson(f20[j], f40[j]) == Approx(ref[k][j]).epsilon(j < 2 ? 5e-4 : 1e-3));
    }
  }
}

TEST_CASE("Mesh convergence of the modal frequencies is second order", "[verification]") {
  const auto a = frequencies(10, 4.0)["flap"], b = frequencies(20, 4.0)["flap"],
             c = frequencies(40, 4.0)["flap"];
  for (int j = 0; j < 3; ++j) {
    const double p = observedOrder(a[j], b[j], c[j]);
    WARN("flap " << j + 1 << " at Omega = 4: N=10/20/40 " << a[j] << " " << b[j] << " " << c[j] << ", order "
                 << p);
    CHECK(p == Approx(2.0).margin(0.2));
  }
}

TEST_CASE("Southwell coefficients and non-rotating Euler-Bernoulli frequencies", "[verification]") {
  // ω² = ω0² + K Ω² as Ω → 0: K from Ω = 0.5 (the Ω⁴ term is then < 1e-4 of K). Reference K1..K3.
  // Non-rotating: ω_n = (β_n L)² √(EI/(m L⁴)), β_n L = 1.87510407, 4.69409113, 7.85475744, 10.99554073.
  const double bl[4] = {1.87510407, 4.69409113, 7.85475744, 10.99554073};
  const double kref[3] = {1.1933, 6.4782, 17.8595};
  const auto z20 = frequencies(20, 0.0), z40 = frequencies(40, 0.0);
  const auto h20 = frequencies(20, 0.5)["flap"], h40 = frequencies(40, 0.5)["flap"];
  for (int j = 0; j < 4; ++j) {
    const double flap = bl[j] * bl[j] * std::sqrt(1e8 / (kMu * std::pow(kL, 4)));
    const double lag = bl[j] * bl[j] * std::sqrt(1e9 / (kMu * std::pow(kL, 4)));
    if (j < 3)
      CHECK(richardson(z20.at("flap")[j], z40.at("flap")[j]) == Approx(flap).epsilon(j < 2 ? 5e-4 : 1e-3));
    if (j < 2) CHECK(richardson(z20.at("lag")[j], z40.at("lag")[j]) == Approx(lag).epsilon(5e-4));
  }
  for (int j = 0; j < 3; ++j) {
    const double w0 = richardson(z20.at("flap")[j], z40.at("flap")[j]), w = richardson(h20[j], h40[j]);
    const double K = (w * w - w0 * w0) / 0.25;
    INFO("Southwell K" << j + 1 << " = " << K);
    CHECK(K == Approx(kref[j]).epsilon(5e-3));
  }
}

TEST_CASE("Rotating torsion frequencies include the propeller moment", "[verification]") {
  // Uniform blade, no offsets: i11 φ̈ − GJ φ'' + Ω² (i33 − i22) φ = 0 (the linearised propeller moment
  // −Ω²(i33 − i22) sinφ cosφ per length, ../shared/reference §5), clamped-free:
  // ω_n² = ((2n−1)π/(2L))² GJ/i11 + Ω² (i33 − i22)/i11. With i22 = 0.2, i33 = 1.8 the centrifugal term is
  // 80% of Ω²: at Ω = 12 it raises torsion 1 from 11.1 to 15.5 rad/s.
  const Eigen::Vector3d in(2.0, 0.2, 1.8);
  for (double om : {0.0, 12.0}) {
    const auto a = frequencies(20, om, 1e8, 1e9, 1e5, in)["torsion"],
               b = frequencies(40, om, 1e8, 1e9, 1e5, in)["torsion"];
    REQUIRE(b.size() >= 2);
    for (int j = 0; j < 2; ++j) {
      const double k = (2 * j + 1) * M_PI / (2 * kL);
      const double exact = std::sqrt(k * k * 1e5 / in(0) + om * om * (in(2) - in(1)) / in(0));
      INFO("Omega " << om << " torsion " << j + 1 << ": " << b[j] << " vs " << exact);
      CHECK(b[j] == Approx(exact).epsilon(5e-3));
      CHECK(richardson(a[j], b[j]) == Approx(exact).epsilon(5e-4));
    }
  }
}

TEST_CASE("Lag frequencies: centrifugal softening ω_lag² = ω_flap-like² − Ω²", "[verification]") {
  // In-plane bending of a rotating beam: EI v'''' − (T v')' − μΩ² v + μ v̈ = 0, i.e. the flap operator
  // minus μΩ²v. So a lag mode with stiffness EI satisfies ω_lag² + Ω² = ω_flap² of the same blade with that
  // stiffness moved to flap. Same mesh on both sides: agreement to 1e-4 (the Coriolis coupling with the
  // inextensible axial motion, EA = 1e12, is far smaller).
  for (double om : {4.0, 12.0}) {
    const auto lag = frequencies(20, om, 1e8, 1e9)["lag"];
    const auto flap_like = frequencies(20, om, 1e9, 1e8)["flap"];
    REQUIRE(lag.size() >= 2);
    for (int j = 0; j < 2; ++j) {
      INFO("Omega " << om << " lag " << j + 1 << ": " << lag[j] << ", flap-like " << flap_like[j]);
      CHECK(lag[j] * lag[j] + om * om == Approx(flap_like[j] * flap_like[j]).epsilon(1e-4));
    }
    CHECK(lag[0] < flap_like[0]);
  }
}

TEST_CASE("Free decay of the transient solver matches the modal frequency and damping", "[verification]") {
  // Wright blade at Ω = 4 rad/s, started on its first flap mode (1 cm at the tip). The tip flap history's
  // zero crossings give the period, successive peaks the decay. BDF2 with 200 steps per
  // period has a relative phase error of order (ω dt)²/12 ≈ 1e-4 and numerical damping of order
  // (ω dt)³ ≈ 3e-5: tolerance 0.1% in frequency (observed 0.03%), damping ratio within 1e-4 of the modal 0
  // (observed 1e-5).
  const double om = 4.0;
  const int n = 20;
  BeamSystem ref(
      buildBeamModel(uniformBlade(
          kL, n, diagonalSection(0, diag6(1e12, 1e20, 1e20, 1e5, 1e8, 1e9), kMu, Eigen::Vector3d(2, 1, 1)))),
      om, TimeFunction{}, {}, {});
  auto st0 = solveStatic(ref);
  auto lin0 = makeKluSolver();
  const auto modes = modalAnalysis(ref, *lin0, 0.0, st0.x, 4);
  const double w_modal = std::abs(modes[0].eigenvalue), zeta_modal = modes[0].damping_ratio;
  const double u_eq = st0.x(ref.tipDisplacement() + 2);

  // Start on the mode: x(0) = x_steady + ε Re(x̂) (displacements and forces in phase, momenta in
  // quadrature, so this is a consistent state at maximum displacement).
  BeamSystem& sys = ref;
  auto lin = makeKluSolver();
  NewtonSolver newton(sys, *lin, NewtonOptions{});
  const Eigen::VectorXd shape = modes[0].shape.real();
  double umax = 0;
  for (int i = 0; i < n; ++i) umax = std::max(umax, std::abs(shape(BeamSystem::pointState(i, 0) + 2)));
  Eigen::VectorXd x = st0.x + (0.01 / umax) * shape;
  const double period = 2 * M_PI / w_modal;
  Bdf2Options bo;
  bo.dt = period / 200;
  bo.t_end = 6 * period;
  std::vector<double> t, w;
  REQUIRE(integrateBdf2(sys, newton, x, bo, [&](long, double tt, const Eigen::VectorXd& s) {
            t.push_back(tt);
            w.push_back(s(sys.tipDisplacement() + 2) - u_eq);
            return true;
          }).completed);
  std::vector<double> up;  // upward zero crossings (linear interpolation)
  std::vector<double> peaks;
  for (std::size_t k = 1; k < w.size(); ++k) {
    if (w[k - 1] < 0 && w[k] >= 0)
      up.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-w[k - 1]) / (w[k] - w[k - 1]));
    if (k + 1 < w.size() && w[k] > w[k - 1] && w[k] > w[k + 1] && w[k] > 0) peaks.push_back(w[k]);
  }
  REQUIRE(up.size() >= 4);
  REQUIRE(peaks.size() >= 4);
  const double t_meas = (up.back() - up.front()) / double(up.size() - 1);
  const double w_meas = 2 * M_PI / t_meas;
  const double delta = std::log(peaks[1] / peaks.back()) / double(peaks.size() - 2);
  const double zeta_meas = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
  WARN("free decay: omega " << w_meas << " rad/s vs modal " << w_modal << "; damping ratio " << zeta_meas
                            << " vs modal " << zeta_modal);
  CHECK(w_meas == Approx(w_modal).epsilon(1e-3));
  CHECK(std::abs(zeta_meas - zeta_modal) < 1e-4);
}
