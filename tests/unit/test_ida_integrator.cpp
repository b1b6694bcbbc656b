// IDA integrator (time/ida_integrator.hpp): a linear DAE with a closed-form solution, both linear-solver
// paths, statistics, IDACalcIC, the failure paths (too much work, output stop, the 120° rotation limit), and
// a beam under a slowly applied tip load against its static solution.
#include <catch2/catch.hpp>
#include <cmath>

#include "rotorsim/time/ida_integrator.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

// Three uncoupled damped oscillators as a semi-explicit index-1 DAE, groups of 3 unknowns:
//   x' − v = 0,   v' + 2ζω v + ω² x = 0,   z − (x + v) = 0   (z algebraic).
// x(0) = 1, v(0) = 0: x = e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t), v = x'.
class Oscillators final : public DaeSystem {
public:
  Oscillators() {
    jac_.reset(3);
    const int blocks[7][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}, {2, 0}, {2, 1}, {2, 2}};
    for (const auto& b : blocks) jac_.declare(b[0], b[1]);
    jac_.finalize();
    for (const auto& b : blocks) h_[b[0]][b[1]] = jac_.handle(b[0], b[1]);
    ones_.setOnes(9);
    mask_.setZero(9);
    mask_.head<6>().setOnes();
  }
  int size() const override { return 9; }
  BlockSparseMatrix& jacobian() override { return jac_; }
  void evaluate(double, const Eigen::VectorXd& x, const Eigen::VectorXd& xd, double c, Eigen::VectorXd& r,
                bool want_jacobian) override {
    const auto X = x.segment<3>(0), V = x.segment<3>(3), Z = x.segment<3>(6);
    r.segment<3>(0) = xd.segment<3>(0) - V;
    r.segment<3>(3) = xd.segment<3>(3) + (2 * zeta * w).cwiseProduct(V) + w.cwiseAbs2().cwiseProduct(X);
    r.segment<3>(6) = Z - X - V;
    if (!want_jacobian) return;
    jac_.setZero();
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    jac_.add(h_[0][0], c * I);
    jac_.add(h_[0][1], -I);
    jac_.add(h_[1][0], Eigen::Matrix3d(w.cwiseAbs2().asDiagonal()));
    jac_.add(h_[1][1], Eigen::Matrix3d((c + 2 * zeta * w.array()).matrix().asDiagonal()));
    jac_.add(h_[2][0], -I);
    jac_.add(h_[2][1], -I);
    jac_.add(h_[2][2], I);
  }
  const Eigen::VectorXd& rowScale() const override { return ones_; }
  const Eigen::VectorXd& colScale() const override { return ones_; }
  const Eigen::VectorXd& differentialMask() const override { return mask_; }

  Eigen::VectorXd exact(double t) const {
    Eigen::VectorXd s(9);
    for (int k = 0; k < 3; ++k) {
      const double a = zeta * w(k), wd = w(k) * std::sqrt(1 - zeta * zeta), e = std::exp(-a * t);
      const double cs = std::cos(wd * t), sn = std::sin(wd * t);
      s(k) = e * (cs + a / wd * sn);
      s(3 + k) = -e * (a * a / wd + wd) * sn;
      s(6 + k) = s(k) + s(3 + k);
    }
    return s;
  }

  const Eigen::Vector3d w{1.0, 2.0, 3.0};
  const double zeta = 0.1;

private:
  BlockSparseMatrix jac_;
  BlockHandle h_[3][3];
  Eigen::VectorXd ones_, mask_;
};

struct OscRun {
  IdaResult r;
  double max_error = 0;  // over the outputs, all unknowns
  std::vector<Eigen::VectorXd> states;
};

OscRun runOscillators(IdaOptions o, bool umfpack = false, Eigen::VectorXd x0 = {}) {
  Oscillators sys;
  auto lin = umfpack ? makeUmfpackSolver() : makeKluSolver();
  Eigen::VectorXd x = x0.size() ? x0 : sys.exact(0.0);
  OscRun run;
  run.r = integrateIda(sys, *lin, x, o, [&](long k, double t, const Eigen::VectorXd& s) {
    CHECK(t == Approx(std::min(k * o.output_dt, o.t_end)).epsilon(1e-12));
    run.max_error = std::max(run.max_error, (s - sys.exact(t)).cwiseAbs().maxCoeff());
    run.states.push_back(s);
    return true;
  });
  return run;
}

IdaOptions oscOptions(double tol) {
  IdaOptions o;
  o.rtol = o.atol = tol;
  o.t_end = 5.0;
  o.output_dt = 0.1;
  return o;
}

}  // namespace

TEST_CASE("IDA: damped oscillators DAE follow the closed-form solution", "[unit]") {
  // Orders ≤ 2: global error ∝ tol^(2/3) (measured 9.2e-4 at 1e-6, 3.9e-5 at 1e-8); orders ≤ 5 reach
  // 8e-7 at 1e-8 with ~20x fewer steps (this problem has no undamped stiff modes).
  IdaOptions o2 = oscOptions(1e-8), o5 = o2;
  o5.max_order = 5;
  const OscRun a = runOscillators(o2), b = runOscillators(o5);
  REQUIRE(a.r.completed);
  REQUIRE(b.r.completed);
  CHECK(a.r.outputs == 50);
  CHECK(a.r.t_reached == Approx(5.0));
  CHECK(a.max_error < 1e-4);
  CHECK(b.max_error < 3e-6);
  CHECK(b.r.stats.steps < a.r.stats.steps / 5);
  CHECK(a.r.stats.last_order <= 2);
  // Tolerance proportionality: 100x tighter tolerance, error down by ~100^(2/3) = 21.5.
  const OscRun loose = runOscillators(oscOptions(1e-6));
  REQUIRE(loose.r.completed);
  CHECK(loose.max_error > 10 * a.max_error);
  WARN("oscillators, max error over outputs: tol 1e-6 order 2: "
       << loose.max_error << "; tol 1e-8 order 2: " << a.max_error << " (" << a.r.stats.steps
       << " steps); order 5: " << b.max_error << " (" << b.r.stats.steps << " steps)");
}

TEST_CASE("IDA: statistics are filled", "[unit]") {
  const OscRun a = runOscillators(oscOptions(1e-7));
  REQUIRE(a.r.completed);
  const IdaStats& s = a.r.stats;
  CHECK(s.steps > 10);
  CHECK(s.residual_evals >= s.steps);
  CHECK(s.nonlinear_iterations >= s.steps);
  CHECK(s.jacobian_evals > 0);
  CHECK(s.linear_setups == s.jacobian_evals);  // matrix-based: every setup evaluates the Jacobian
  CHECK(s.jacobian_evals < s.steps);           // and IDA reuses it across steps
  CHECK(s.error_test_failures >= 0);
  CHECK(s.nonlinear_failures >= 0);
  CHECK(s.last_order >= 1);
  CHECK(s.last_order <= 2);
  CHECK(s.last_step > 0);
  CHECK(a.r.reason.empty());
}

TEST_CASE("IDA: Project (KLU, UMFPACK) and SUNDIALS' KLU linear paths give the same answer", "[unit]") {
  IdaOptions o = oscOptions(1e-8);
  const OscRun klu = runOscillators(o), umf = runOscillators(o, true);
  o.linear = IdaOptions::Linear::SundialsKlu;
  const OscRun sklu = runOscillators(o);
  REQUIRE(klu.r.completed);
  REQUIRE(umf.r.completed);
  REQUIRE(sklu.r.completed);
  REQUIRE(klu.states.size() == sklu.states.size());
  REQUIRE(klu.states.size() == umf.states.size());
  double d_sklu = 0, d_umf = 0;
  for (std::size_t i = 0; i < klu.states.size(); ++i) {
    d_sklu = std::max(d_sklu, (klu.states[i] - sklu.states[i]).cwiseAbs().maxCoeff());
    d_umf = std::max(d_umf, (klu.states[i] - umf.states[i]).cwiseAbs().maxCoeff());
  }
  // Same IDA decisions up to round-off in the factorizations: far below the integration error.
  CHECK(d_sklu < 1e-3 * klu.max_error + 1e-12);
  CHECK(d_umf < 1e-3 * klu.max_error + 1e-12);
}

TEST_CASE("IDA: IDACalcIC repairs inconsistent algebraic unknowns", "[unit]") {
  Oscillators ref;
  Eigen::VectorXd x0 = ref.exact(0.0);
  x0.segment<3>(6).setConstant(5.0);  // z inconsistent with z = x + v
  IdaOptions o = oscOptions(1e-8);
  o.calc_ic = true;
  const OscRun a = runOscillators(o, false, x0);
  REQUIRE(a.r.completed);
  CHECK(a.max_error < 1e-4);  // as from the consistent start (3.9e-5)
}

TEST_CASE("IDA: failures report IDA's flag and the time reached; outputs so far are kept", "[unit]") {
  IdaOptions o = oscOptions(1e-8);
  o.max_num_steps = 5;  // per output interval: the first interval needs more
  OscRun a = runOscillators(o);
  CHECK_FALSE(a.r.completed);
  CHECK_THAT(a.r.reason, Catch::Contains("IDA_TOO_MUCH_WORK") && Catch::Contains("t reached"));
  CHECK(a.r.t_reached < o.output_dt);
  CHECK(a.r.outputs == 0);
  CHECK(a.r.stats.steps == 5);

  // A stop requested by the output callback after 3 outputs.
  Oscillators sys;
  auto lin = makeKluSolver();
  Eigen::VectorXd x = sys.exact(0.0);
  const IdaResult r = integrateIda(sys, *lin, x, oscOptions(1e-6),
                                   [](long k, double, const Eigen::VectorXd&) { return k < 3; });
  CHECK_FALSE(r.completed);
  CHECK(r.outputs == 3);
  CHECK(r.reason == "output failed");
  CHECK(r.t_reached == Approx(0.3));

  // Invalid options are refused without calling IDA.
  IdaOptions bad = oscOptions(1e-6);
  bad.error_mask = Eigen::VectorXd::Ones(4);
  const IdaResult rb = integrateIda(sys, *lin, x, bad, nullptr);
  CHECK_FALSE(rb.completed);
  CHECK_THAT(rb.reason, Catch::Contains("invalid options"));
}

TEST_CASE("IDA: t_end off the output grid gets a last output at t_end", "[unit]") {
  IdaOptions o = oscOptions(1e-7);
  o.t_end = 0.25;
  const OscRun a = runOscillators(o);
  REQUIRE(a.r.completed);
  CHECK(a.r.outputs == 3);  // 0.1, 0.2, 0.25
  CHECK(a.r.t_reached == Approx(0.25));
}

namespace {

/// Error control on the element u, θ unknowns only (ida_integrator.hpp: the shear-rigid beam's momenta and
/// forces behave as index-2/3 variables).
Eigen::VectorXd kinematicMask(const BeamSystem& sys) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(sys.size());
  for (int i = 0; i < sys.elements(); ++i) m.segment<6>(BeamSystem::pointState(i, 0)).setOnes();
  return m;
}

}  // namespace

TEST_CASE("IDA: a slowly applied tip load ends at the static solution", "[unit]") {
  // Non-rotating seed-section cantilever; tip force 2 N along a3 applied by a sin² ramp over 0–1 s (first
  // bending mode 55.6 rad/s, so the ramp is quasi-static: residual vibration ≲ 3e-3 of the deflection), held
  // to 1.2 s. Reference: the steady solve of the same discrete beam under the full load.
  PointLoad p = tipLoad({0, 0, 2.0}, {0, 0, 0});
  p.time_function.type = TimeFunction::Type::Table;
  for (int k = 0; k <= 100; ++k) {
    p.time_function.t_s.push_back(0.01 * k);
    p.time_function.g.push_back(std::pow(std::sin(0.5 * M_PI * 0.01 * k), 2));
  }
  p.time_function.t_s.push_back(10.0);
  p.time_function.g.push_back(1.0);
  BeamSystem sys(buildBeamModel(uniformBlade(1.0, 10, seedSection(0.0))), 0.0, TimeFunction{}, {p}, {});
  const StaticSolution st = [&] {
    PointLoad q = tipLoad({0, 0, 2.0}, {0, 0, 0});
    BeamSystem s(buildBeamModel(uniformBlade(1.0, 10, seedSection(0.0))), 0.0, TimeFunction{}, {q}, {});
    return solveStatic(s);
  }();
  REQUIRE(st.result.converged);
  const double u3_static = st.x(sys.tipDisplacement() + 2);

  for (auto linear : {IdaOptions::Linear::Project, IdaOptions::Linear::SundialsKlu}) {
    auto lin = makeKluSolver();
    Eigen::VectorXd x = sys.undeformedState(0.0);  // consistent: no load, no motion at t = 0
    IdaOptions o;
    o.t_end = 1.2;
    o.output_dt = 0.01;
    o.error_mask = kinematicMask(sys);
    o.linear = linear;
    double u3_min = 1e9, u3_max = -1e9;
    const IdaResult r = integrateIda(sys, *lin, x, o, [&](long, double t, const Eigen::VectorXd& s) {
      if (t > 1.0 - 1e-9) {
        u3_min = std::min(u3_min, s(sys.tipDisplacement() + 2));
        u3_max = std::max(u3_max, s(sys.tipDisplacement() + 2));
      }
      return true;
    });
    REQUIRE(r.completed);
    CHECK(r.outputs == 120);
    const double u3_mean = 0.5 * (u3_min + u3_max);
    CHECK(u3_mean == Approx(u3_static).epsilon(2e-3));
    CHECK(u3_max - u3_min < 1.5e-2 * std::abs(u3_static));
    CHECK((x.segment<3>(0) - st.x.segment<3>(0)).norm() < 1e-3 * 2.0);  // root force settles to the tip load
    WARN("slow ramp: u3 static " << u3_static << ", dynamic mean " << u3_mean << ", peak-to-peak "
                                 << u3_max - u3_min << "; root force " << x.segment<3>(0).transpose()
                                 << " vs static " << st.x.segment<3>(0).transpose() << "; steps "
                                 << r.stats.steps);
  }
}

TEST_CASE("IDA: a relative rotation beyond 120 degrees stops the run with a clear reason", "[unit]") {
  // Non-rotating cantilever rolled up by a dead tip moment about a2 ramped to 2.4 EI/L over 0.3 s: the tip
  // section passes 120° (the 2.4 rad static tip rotation is 137°). IDA cannot rebase, so it must stop there.
  PointLoad p = tipLoad({0, 0, 0}, {0, -2.4 * 50.0, 0});
  p.time_function.type = TimeFunction::Type::Table;
  p.time_function.t_s = {0.0, 0.3, 10.0};
  p.time_function.g = {0.0, 1.0, 1.0};
  BeamSystem sys(buildBeamModel(uniformBlade(1.0, 10, seedSection(0.0))), 0.0, TimeFunction{}, {p}, {});
  auto lin = makeKluSolver();
  Eigen::VectorXd x = sys.undeformedState(0.0);
  IdaOptions o;
  o.rtol = o.atol = 1e-4;
  o.t_end = 0.6;
  o.output_dt = 0.01;
  o.error_mask = kinematicMask(sys);
  long last_k = 0;
  const IdaResult r = integrateIda(sys, *lin, x, o, [&](long k, double, const Eigen::VectorXd&) {
    last_k = k;
    return true;
  });
  CHECK_FALSE(r.completed);
  CHECK_THAT(r.reason, Catch::Contains("120 degrees"));
  CHECK(r.outputs == last_k);
  CHECK(r.t_reached < o.t_end);
  CHECK_FALSE(sys.stateAcceptable(x));  // x is the state that failed the check
}
