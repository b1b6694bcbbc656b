// SDIRK / ESDIRK stepper (time/sdirk.hpp, time/sdirk_tableau.hpp): the tableaux' order conditions and
// stability functions, the observed order on a nonlinear index-1 DAE with a closed-form solution, the stiff
// mode's amplification, and a resumed march repeating the uninterrupted one bit for bit.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "rotorsim/time/sdirk.hpp"
#include "support/oscillator_dae.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

const SdirkScheme kSchemes[] = {SdirkScheme::Sdirk3, SdirkScheme::Esdirk3, SdirkScheme::Sdirk4,
                                SdirkScheme::Esdirk4};

// R(z) = 1 + z bᵀ (I − zA)⁻¹ 1 by forward substitution (A lower triangular, b = last row of A).
std::complex<double> stability(const SdirkTableau& t, std::complex<double> z) {
  std::complex<double> k[SdirkTableau::kMaxStages];
  for (int i = 0; i < t.stages; ++i) {
    std::complex<double> s = 1.0;  // stage value Y_i = 1 + z Σ_j a_ij Y_j (K_j = z Y_j)
    for (int j = 0; j < i; ++j) s += z * t.a[i][j] * k[j];
    k[i] = s / (1.0 - z * t.a[i][i]);
  }
  return k[t.stages - 1];  // stiffly accurate: y_1 = Y_s
}

struct Run {
  double err_x = 0, err_v = 0, err_z = 0;  // max over the steps
  long iterations = 0, factorizations = 0;
};

Run runOscillator(SdirkScheme s, int steps, bool with_rate, bool modified = false) {
  const double w = 2.0 * M_PI, T = 1.0, h = T / steps;
  OscillatorDae sys(w);
  auto lin = makeKluSolver();
  NewtonOptions no;
  no.tol = 1e-13;  // scaled residual (rowScale ~ the terms' sizes)
  NewtonSolver newton(sys, *lin, no);
  SdirkStepper st(sys, newton, h, s, modified);
  st.init(0, sys.exact(0), sys.exact(0), with_rate ? sys.exactRate(0) : Eigen::VectorXd());
  Run r;
  for (int n = 1; n <= steps; ++n) {
    INFO(st.failure().reason);
    REQUIRE(st.step());
    const Eigen::VectorXd e = st.state() - sys.exact(n * h);
    r.err_x = std::max(r.err_x, std::abs(e(0)));
    r.err_v = std::max(r.err_v, std::abs(e(1)) / w);
    r.err_z = std::max(r.err_z, std::abs(e(2)));
  }
  r.iterations = st.statistics().newton_iterations;
  r.factorizations = st.statistics().factorizations;
  return r;
}

}  // namespace

TEST_CASE("SDIRK tableaux: order conditions, stiff accuracy, L-stability", "[unit]") {
  for (SdirkScheme s : kSchemes) {
    const SdirkTableau& t = sdirkTableau(s);
    INFO(t.name);
    const int n = t.stages;
    const auto& a = t.a;
    const auto& c = t.c;
    const double* b = a[n - 1].data();  // stiffly accurate
    CHECK(c[n - 1] == Approx(1.0).margin(1e-12));
    for (int i = 0; i < n; ++i) CHECK(a[i][i] == (i == 0 && t.explicit_first ? 0.0 : t.gamma));
    auto sum = [&](auto f) {
      double v = 0;
      for (int i = 0; i < n; ++i) v += f(i);
      return v;
    };
    auto ac = [&](int i, auto g) {  // Σ_j a_ij g(j)
      double v = 0;
      for (int j = 0; j < n; ++j) v += a[i][j] * g(j);
      return v;
    };
    // Order conditions (Butcher trees) up to order 4.
    CHECK(sum([&](int i) { return b[i]; }) == Approx(1.0).margin(1e-12));
    CHECK(sum([&](int i) { return b[i] * c[i]; }) == Approx(1.0 / 2).margin(1e-12));
    CHECK(sum([&](int i) { return b[i] * c[i] * c[i]; }) == Approx(1.0 / 3).margin(1e-12));
    CHECK(sum([&](int i) { return b[i] * ac(i, [&](int j) { return c[j]; }); }) ==
          Approx(1.0 / 6).margin(1e-12));
    if (t.order >= 4) {
      CHECK(sum([&](int i) { return b[i] * c[i] * c[i] * c[i]; }) == Approx(1.0 / 4).margin(1e-12));
      CHECK(sum([&](int i) { return b[i] * c[i] * ac(i, [&](int j) { return c[j]; }); }) ==
            Approx(1.0 / 8).margin(1e-12));
      CHECK(sum([&](int i) { return b[i] * ac(i, [&](int j) { return c[j] * c[j]; }); }) ==
            Approx(1.0 / 12).margin(1e-12));
      CHECK(sum([&](int i) {
              return b[i] * ac(i, [&](int j) { return ac(j, [&](int k) { return c[k]; }); });
            }) == Approx(1.0 / 24).margin(1e-12));
    } else {  // a 3rd-order scheme must fail some 4th-order condition (the test can tell)
      CHECK(std::abs(sum([&](int i) { return b[i] * c[i] * c[i] * c[i]; }) - 0.25) +
                std::abs(sum([&](int i) { return b[i] * ac(i, [&](int j) { return c[j] * c[j]; }); }) -
                         1.0 / 12) >
            1e-6);
    }
    // Stage order 2: Σ_j a_ij c_j = c_i²/2 for every stage.
    if (t.stage_order >= 2)
      for (int i = 0; i < n; ++i)
        CHECK(ac(i, [&](int j) { return c[j]; }) == Approx(c[i] * c[i] / 2).margin(1e-12));
    // L-stable: |R(iy)| ≤ 1 on the imaginary axis (A-stable: R has no poles in the left half plane,
    // 1/γ > 0) and R(z) → 0 as z → −∞.
    for (double y = 1e-3; y < 1e6; y *= 1.2) CHECK(std::abs(stability(t, {0.0, y})) <= 1.0 + 1e-12);
    CHECK(std::abs(stability(t, -1e8)) < 1e-6);
    CHECK(std::abs(stability(t, -1e4)) < 1e-2);
    // The starter of an ESDIRK has its γ (the same Newton matrix).
    CHECK(sdirkTableau(t.starter).gamma == t.gamma);
    CHECK_FALSE(sdirkTableau(t.starter).explicit_first);
  }
}

TEST_CASE("SDIRK: observed order on a nonlinear index-1 oscillator DAE", "[unit]") {
  for (SdirkScheme s : kSchemes) {
    const SdirkTableau& t = sdirkTableau(s);
    for (bool with_rate : {true, false}) {
      INFO(t.name << (with_rate ? " with the exact initial rate" : " started without a rate"));
      const Run r1 = runOscillator(s, 40, with_rate), r2 = runOscillator(s, 80, with_rate);
      const double px = std::log2(r1.err_x / r2.err_x), pz = std::log2(r1.err_z / r2.err_z),
                   pv = std::log2(r1.err_v / r2.err_v);
      CHECK(px == Approx(t.order).margin(0.3));
      CHECK(pv == Approx(t.order).margin(0.3));
      CHECK(pz == Approx(t.order).margin(0.3));  // stiffly accurate: full order on the algebraic unknown
    }
  }
}

TEST_CASE("SDIRK: the stepper's amplification of a stiff mode is the tableau's R(λh)", "[unit]") {
  const double lambda = -1e4, h = 1.0;
  for (SdirkScheme s : kSchemes) {
    const SdirkTableau& t = sdirkTableau(s);
    INFO(t.name);
    DecayDae sys(lambda);
    auto lin = makeKluSolver();
    NewtonSolver newton(sys, *lin, NewtonOptions{});
    SdirkStepper st(sys, newton, h, s, false);
    const Eigen::VectorXd y0 = Eigen::VectorXd::Constant(1, 1.0), r0 = Eigen::VectorXd::Constant(1, lambda);
    st.init(0, y0, y0, r0);
    REQUIRE(st.step());
    const double R = stability(t, lambda * h).real();
    CHECK(st.state()(0) == Approx(R).margin(1e-12));
    CHECK(std::abs(st.state()(0)) < 1e-3);  // L-stable: the stiff mode is gone in one step
    CHECK(st.rate()(0) == Approx(lambda * st.state()(0)).margin(1e-9));
  }
}

TEST_CASE("SDIRK: modified Newton keeps one factorization across stages and steps", "[unit]") {
  const Run full = runOscillator(SdirkScheme::Esdirk4, 80, true, false);
  const Run mod = runOscillator(SdirkScheme::Esdirk4, 80, true, true);
  CHECK(mod.err_x == Approx(full.err_x).epsilon(1e-3));
  CHECK(mod.factorizations < full.factorizations / 10);
}

TEST_CASE("SDIRK: a march resumed from a snapshot (state and rate) repeats bit for bit", "[unit]") {
  for (SdirkScheme s : kSchemes) {
    for (bool modified : {false, true}) {
      INFO(sdirkTableau(s).name << (modified ? " modified Newton" : " full Newton"));
      const double w = 2.0 * M_PI, h = 0.02;
      const int k = 17, n = 40;
      OscillatorDae sys(w);
      auto lin = makeKluSolver();
      NewtonSolver newton(sys, *lin, NewtonOptions{});
      // The uninterrupted march (restarted at step k as a periodic march restarts at every revolution).
      SdirkStepper a(sys, newton, h, s, modified);
      a.init(0, sys.exact(0), sys.exact(0), Eigen::VectorXd());
      for (int i = 0; i < k; ++i) REQUIRE(a.step());
      const Eigen::VectorXd xs = a.state(), xps = a.previous(), vs = a.rate();
      a.init(k, xs, xps, vs);
      for (int i = k; i < n; ++i) REQUIRE(a.step());
      // A new stepper (and Newton) from the snapshot.
      OscillatorDae sys2(w);
      auto lin2 = makeKluSolver();
      NewtonSolver newton2(sys2, *lin2, NewtonOptions{});
      SdirkStepper b(sys2, newton2, h, s, modified);
      b.init(k, xs, xps, vs);
      for (int i = k; i < n; ++i) REQUIRE(b.step());
      CHECK(b.stepIndex() == n);
      CHECK((a.state().array() == b.state().array()).all());
      CHECK((a.rate().array() == b.rate().array()).all());
      if (!modified) {  // full Newton: the restart at k changes nothing
        SdirkStepper c(sys, newton, h, s, modified);
        c.init(0, sys.exact(0), sys.exact(0), Eigen::VectorXd());
        for (int i = 0; i < n; ++i) REQUIRE(c.step());
        CHECK((a.state().array() == c.state().array()).all());
      }
    }
  }
}
