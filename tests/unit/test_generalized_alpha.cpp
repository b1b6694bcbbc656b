// Generalized-α for first-order systems (time/generalized_alpha.hpp): second order on a nonlinear index-1
// oscillator DAE, the spectral radius ρ∞ at large steps, and a resumed march repeating bit for bit.
#include <catch2/catch.hpp>
#include <cmath>

#include "rotorsim/time/generalized_alpha.hpp"
#include "support/oscillator_dae.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

struct Run {
  double err_x = 0, err_z = 0;
};

Run runOscillator(double rho, int steps) {
  const double w = 2.0 * M_PI, T = 1.0, h = T / steps;
  OscillatorDae sys(w);
  auto lin = makeKluSolver();
  NewtonOptions no;
  no.tol = 1e-13;  // scaled residual (rowScale ~ the terms' sizes)
  NewtonSolver newton(sys, *lin, no);
  GeneralizedAlphaStepper st(sys, newton, h, rho, false);
  st.init(0, sys.exact(0), sys.exact(0), sys.exactRate(0));
  Run r;
  for (int n = 1; n <= steps; ++n) {
    INFO(st.failure().reason);
    REQUIRE(st.step());
    const Eigen::VectorXd e = st.state() - sys.exact(n * h);
    r.err_x = std::max(r.err_x, std::abs(e(0)));
    r.err_z = std::max(r.err_z, std::abs(e(2)));
  }
  return r;
}

}  // namespace

TEST_CASE("Generalized-alpha: parameters of Jansen, Whiting & Hulbert", "[unit]") {
  const auto p = GeneralizedAlphaParameters::fromRhoInf(0.5);
  CHECK(p.alpha_m == Approx(5.0 / 6.0));
  CHECK(p.alpha_f == Approx(2.0 / 3.0));
  CHECK(p.gamma == Approx(2.0 / 3.0));
  const auto q = GeneralizedAlphaParameters::fromRhoInf(1.0);  // trapezoidal rule
  CHECK(q.alpha_m == Approx(0.5));
  CHECK(q.alpha_f == Approx(0.5));
  CHECK(q.gamma == Approx(0.5));
}

TEST_CASE("Generalized-alpha: second order on a nonlinear index-1 oscillator DAE", "[unit]") {
  for (double rho : {0.0, 0.5, 1.0}) {
    INFO("rho_inf " << rho);
    const Run r1 = runOscillator(rho, 80), r2 = runOscillator(rho, 160);
    CHECK(std::log2(r1.err_x / r2.err_x) == Approx(2.0).margin(0.3));
    CHECK(std::log2(r1.err_z / r2.err_z) == Approx(2.0).margin(0.3));
  }
}

TEST_CASE("Generalized-alpha: a stiff mode is damped by rho_inf per step", "[unit]") {
  // y' = λy, λh → −∞: the amplification of (y, ẏ h) has spectral radius ρ∞ (JWH 2000, §3).
  for (double rho : {0.0, 0.5, 0.8}) {
    INFO("rho_inf " << rho);
    const double lambda = -1e6, h = 1.0;
    DecayDae sys(lambda);
    auto lin = makeKluSolver();
    NewtonSolver newton(sys, *lin, NewtonOptions{});
    GeneralizedAlphaStepper st(sys, newton, h, rho, false);
    const Eigen::VectorXd y0 = Eigen::VectorXd::Constant(1, 1.0), r0 = Eigen::VectorXd::Constant(1, lambda);
    st.init(0, y0, y0, r0);
    const int steps = 12;
    for (int i = 0; i < steps; ++i) REQUIRE(st.step());
    const double rate = std::pow(std::abs(st.rate()(0) / lambda), 1.0 / steps);  // ẏ decays like ρ∞^n
    if (rho == 0.0)
      CHECK(rate < 0.1);  // ρ = 0 is reached only at λh = −∞ (0.03 per step at λh = −1e6)
    else
      CHECK(rate == Approx(rho).epsilon(0.02));
  }
}

TEST_CASE("Generalized-alpha: a march resumed from a snapshot repeats bit for bit", "[unit]") {
  for (bool modified : {false, true}) {
    const double w = 2.0 * M_PI, h = 0.02;
    const int k = 17, n = 40;
    OscillatorDae sys(w);
    auto lin = makeKluSolver();
    NewtonSolver newton(sys, *lin, NewtonOptions{});
    GeneralizedAlphaStepper a(sys, newton, h, 0.5, modified);
    a.init(0, sys.exact(0), sys.exact(0), sys.exactRate(0));
    for (int i = 0; i < k; ++i) REQUIRE(a.step());
    const Eigen::VectorXd xs = a.state(), xps = a.previous(), vs = a.rate();
    a.init(k, xs, xps, vs);
    for (int i = k; i < n; ++i) REQUIRE(a.step());
    OscillatorDae sys2(w);
    auto lin2 = makeKluSolver();
    NewtonSolver newton2(sys2, *lin2, NewtonOptions{});
    GeneralizedAlphaStepper b(sys2, newton2, h, 0.5, modified);
    b.init(k, xs, xps, vs);
    for (int i = k; i < n; ++i) REQUIRE(b.step());
    CHECK((a.state().array() == b.state().array()).all());
    CHECK((a.rate().array() == b.rate().array()).all());
  }
}
