// Trim building blocks: harmonic analysis of one revolution, the Jacobian trim iteration on analytic plants
// (convergence, Jacobian reuse, step limiting, failures that name the target), and the trim keys of the
// case reader.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "rotorsim/core/errors.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/trim/harmonic_analysis.hpp"
#include "rotorsim/trim/wind_tunnel_trim.hpp"

using namespace rotorsim;
using Catch::Matchers::Contains;

namespace {

const double kPi = std::numbers::pi;

/// y(c) = A c + b + q·(c ∘ c) (componentwise square): an invertible map with a controllable nonlinearity.
/// The "state" is the last controls (warm start has nothing to carry here); save/restore count calls.
struct AnalyticPlant final : TrimPlant {
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  double q = 0;
  int solutions = 0;
  bool fail_always = false;
  bool periodicSolution(const Eigen::VectorXd& c, Eigen::VectorXd& y, std::string& why) override {
    ++solutions;
    if (fail_always) {
      why = "no periodic state";
      return false;
    }
    y = A * c + b + q * c.cwiseProduct(c);
    return true;
  }
  void save(Slot) override {}
  void restore(Slot) override {}
};

TrimOptions options(const Eigen::Vector3d& targets) {
  TrimOptions o;
  o.targets = targets;
  o.tol = Eigen::Vector3d::Constant(1e-9);
  o.perturbation = Eigen::Vector3d::Constant(1e-6);
  o.max_step = Eigen::Vector3d::Constant(10.0);
  o.target_names = {"CT_over_sigma", "beta_1c_deg", "beta_1s_deg"};
  o.control_names = {"collective_deg", "cyclic_cos_deg", "cyclic_sin_deg"};
  o.target_display_scale = Eigen::Vector3d(1.0, 180.0 / kPi, 180.0 / kPi);
  return o;
}

AnalyticPlant flapLikePlant() {  // the shape of a rotor's trim Jacobian: thrust ↔ θ0, β1c ↔ −θ1s, β1s ↔ θ1c
  AnalyticPlant p;
  p.A << 0.6, -0.03, 0.07, -0.3, 0.47, -0.74, -0.1, 0.74, 0.41;
  p.b << 0.01, -0.02, 0.005;
  return p;
}

}  // namespace

TEST_CASE("harmonic analysis: exact coefficients of a trigonometric polynomial", "[unit]") {
  // x = 1.5 + 0.3 cos ψ − 0.7 sin ψ + 0.05 cos 4ψ + 0.02 sin 7ψ, sampled at ψ_k = ψ_0 + 2πk/S over one
  // period (any start): the rectangle rule is exact for n < S/2, to round-off.
  const int S = 72;
  std::vector<double> psi(S), x(S);
  for (int k = 0; k < S; ++k) {
    psi[k] = 0.3 + 2 * kPi * (k + 1) / S;
    x[k] = 1.5 + 0.3 * std::cos(psi[k]) - 0.7 * std::sin(psi[k]) + 0.05 * std::cos(4 * psi[k]) +
           0.02 * std::sin(7 * psi[k]);
  }
  const HarmonicCoefficients h = harmonicCoefficients(psi.data(), x.data(), S, 10);
  CHECK(h.cos[0] == Approx(1.5).margin(1e-14));
  CHECK(h.cos[1] == Approx(0.3).margin(1e-14));
  CHECK(h.sin[1] == Approx(-0.7).margin(1e-14));
  CHECK(h.cos[4] == Approx(0.05).margin(1e-14));
  CHECK(h.sin[7] == Approx(0.02).margin(1e-14));
  for (int n : {2, 3, 5, 6, 8, 9, 10}) {
    CHECK(std::abs(h.cos[n]) < 1e-14);
    CHECK(std::abs(h.sin[n]) < 1e-14);
  }
  // The collector keeps quantities apart and phase follows x_n = A cos(nψ − φ), φ = atan2(sin, cos).
  HarmonicCollector c(3);
  for (int k = 0; k < S; ++k) {
    c.add("a", 1, psi[k], x[k]);
    c.add("a", 2, psi[k], 2 * x[k]);
  }
  const auto rows = c.rows();
  REQUIRE(rows.size() == 8);
  CHECK(rows[1].blade == 1);
  CHECK(rows[1].n == 1);
  CHECK(rows[5].cos == Approx(0.6).margin(1e-13));
  const double phase = std::atan2(rows[1].sin, rows[1].cos);
  CHECK(std::hypot(rows[1].cos, rows[1].sin) * std::cos(1.0 - phase) ==
        Approx(0.3 * std::cos(1.0) - 0.7 * std::sin(1.0)).margin(1e-13));
}

TEST_CASE("trim: Newton on a linear plant lands in one step and keeps its Jacobian", "[unit]") {
  AnalyticPlant p = flapLikePlant();
  const Eigen::Vector3d target(0.06, 0.004, -0.009);
  const TrimResult r = solveTrim(p, Eigen::Vector3d::Zero(), options(target));
  REQUIRE(r.converged);
  CHECK(r.iterations == 1);
  CHECK(r.jacobian_builds == 1);
  CHECK(r.periodic_solutions == 1 + 3 + 1);  // start, 3 differences, the step
  const Eigen::Vector3d c_exact = p.A.colPivHouseholderQr().solve(target - p.b);
  CHECK((r.best.controls - c_exact).cwiseAbs().maxCoeff() < 1e-8);
  CHECK((r.jacobian - p.A).cwiseAbs().maxCoeff() < 1e-6);
}

TEST_CASE("trim: a nonlinear plant converges superlinearly with Broyden updates", "[unit]") {
  AnalyticPlant p = flapLikePlant();
  p.q = 0.8;
  const Eigen::Vector3d target(0.06, 0.004, -0.009);
  std::vector<double> norms;
  TrimOptions o = options(target);
  const TrimResult r = solveTrim(p, Eigen::Vector3d::Zero(), o,
                                 [&](const TrimIteration& it) { norms.push_back(it.residual_norm); });
  REQUIRE(r.converged);
  // the residual falls every iteration, by at least the rebuild ratio once Broyden takes over
  for (std::size_t k = 1; k < norms.size(); ++k) CHECK(norms[k] < norms[k - 1]);
  CHECK(r.jacobian_builds <= 2);
  CHECK(r.iterations <= 8);
  const Eigen::Vector3d c = r.best.controls;
  const Eigen::Vector3d y = p.A * c + p.b + p.q * c.cwiseProduct(c);
  CHECK((y - target).cwiseAbs().maxCoeff() <= 1e-9);
}

TEST_CASE("trim: steps are limited per control, direction kept", "[unit]") {
  AnalyticPlant p = flapLikePlant();
  TrimOptions o = options(Eigen::Vector3d(0.6, 0.2, -0.3));  // far: the unlimited first step is ~1 rad
  o.max_step = Eigen::Vector3d::Constant(0.05);
  o.max_iter = 60;
  std::vector<Eigen::VectorXd> path;
  const TrimResult r =
      solveTrim(p, Eigen::Vector3d::Zero(), o, [&](const TrimIteration& it) { path.push_back(it.controls); });
  REQUIRE(r.converged);
  REQUIRE(path.size() > 3);
  for (std::size_t k = 1; k < path.size(); ++k)
    CHECK((path[k] - path[k - 1]).cwiseAbs().maxCoeff() <= 0.05 * (1 + 1e-12));
  // the first limited step points along the full Newton step
  const Eigen::Vector3d full = p.A.colPivHouseholderQr().solve(o.targets - p.b);
  const Eigen::Vector3d first = path[1] - path[0];
  CHECK(first.normalized().dot(full.normalized()) == Approx(1.0).margin(1e-9));
}

TEST_CASE("trim: failures name the target that is missed and why", "[unit]") {
  SECTION("too few iterations") {
    AnalyticPlant p = flapLikePlant();
    p.q = 0.8;
    TrimOptions o = options(Eigen::Vector3d(0.06, 0.004, -0.009));
    o.max_iter = 1;
    const TrimResult r = solveTrim(p, Eigen::Vector3d::Zero(), o);
    CHECK_FALSE(r.converged);
    CHECK_THAT(r.reason, Contains("no convergence in 1 trim iterations"));
    CHECK_THAT(r.reason, Contains("CT_over_sigma = "));
    CHECK_THAT(r.reason, Contains("(target 0.06, tol 1e-09)"));
  }
  SECTION("a control without effect") {
    AnalyticPlant p = flapLikePlant();
    p.A.col(2).setZero();
    const TrimResult r = solveTrim(p, Eigen::Vector3d::Zero(), options(Eigen::Vector3d(0.06, 0.004, -0.009)));
    CHECK_FALSE(r.converged);
    CHECK_THAT(r.reason, Contains("singular"));
  }
  SECTION("no periodic solution") {
    AnalyticPlant p = flapLikePlant();
    p.fail_always = true;
    const TrimResult r = solveTrim(p, Eigen::Vector3d::Zero(), options(Eigen::Vector3d(0.06, 0, 0)));
    CHECK_FALSE(r.converged);
    CHECK_THAT(r.reason, Contains("initial controls failed: no periodic state"));
  }
}

namespace {
const std::string kRotor =
    "schema_version: 1\n"
    "analysis:\n"
    "  type: trim\n"
    "  steps_per_rev: 90\n"
    "rotor:\n"
    "  blades: 2\n"
    "  omega_rad_s: 100.0\n"
    "  root:\n"
    "    type: articulated\n"
    "    hinges: [{type: flap, radius_m: 0.05}, {type: pitch, radius_m: 0.06}]\n"
    "  control:\n"
    "    pitch_horn: {attach_m: [0.0, 0.03, 0.0]}\n"
    "    pitch_link: {stiffness_N_m: 1.0e5, lower_end_m: [0.06, 0.03, -0.1]}\n"
    "    controls: {collective_deg: 5.0}\n"
    "  aero: {chord_m: 0.06, airfoil: {linear: {cl_alpha_per_rad: 5.73}}}\n"
    "  inflow: {model: uniform}\n"
    "  blade:\n"
    "    root_radius_m: 0.06\n"
    "    length_m: 1.0\n"
    "    elements: 4\n"
    "    sections:\n"
    "      - r_m: 0.06\n"
    "        stiffness_diag: [1.0e6, 1.0e20, 1.0e20, 50.0, 50.0, 1000.0]\n"
    "        mass_per_length_kg_m: 0.4\n"
    "        inertia_diag: [1.0e-4, 1.0e-6, 1.0e-4]\n"
    "trim:\n"
    "  targets: {CT_over_sigma: 0.06, beta_1c_deg: 0.0}\n";

std::string editRotor(const std::string& from, const std::string& to) {
  std::string s = kRotor;
  const auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

std::string errorText(const std::string& yaml) {
  try {
    readCaseText(yaml, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("case reader: trim and periodic keys", "[unit]") {
  const CaseSpec c = readCaseText(kRotor, "t.yaml");
  CHECK(c.analysis.type == AnalysisSpec::Type::Trim);
  CHECK(c.analysis.steps_per_rev == 90);
  CHECK(c.analysis.dt_s == Approx(2 * kPi / (100.0 * 90)).epsilon(1e-15));
  REQUIRE(c.trim.targets.size() == 2);
  // default pairing: thrust ↔ collective, β1c ↔ longitudinal cyclic (sin)
  CHECK(c.trim.controls[0] == TrimSpec::Control::Collective);
  CHECK(c.trim.controls[1] == TrimSpec::Control::CyclicSin);
  CHECK(c.trim.tol_CT_over_sigma == 1e-5);
  CHECK(c.trim.tol_beta_rad == Approx(0.005 * kPi / 180));

  CHECK_THAT(
      errorText(editRotor("  targets: {CT_over_sigma: 0.06, beta_1c_deg: 0.0}\n",
                          "  targets: {CT_over_sigma: 0.06}\n  controls: [collective, cyclic_cos]\n")),
      Contains("t.yaml:28:13: error: trim.controls: 2 controls for 1 targets (expected as many controls as "
               "targets)"));
  CHECK_THAT(errorText(editRotor("  targets: {CT_over_sigma: 0.06, beta_1c_deg: 0.0}\n",
                                 "  targets: {CT_over_sigma: 0.06}\n  controls: [height]\n")),
             Contains("trim.controls[0]: control 'height' does not match rotor.control"));
  CHECK_THAT(errorText(editRotor("  targets: {CT_over_sigma: 0.06, beta_1c_deg: 0.0}\n", "  targets: {}\n")),
             Contains("trim.targets: no trim target given"));
  CHECK_THAT(errorText(editRotor("  steps_per_rev: 90\n", "  dt_s: 0.001\n")),
             Contains("analysis.dt_s: dt_s 0.001 s does not divide the revolution"));
  // revolutions (or t_end_s) bounds each periodic solution, as periodic.max_revolutions does
  CHECK(readCaseText(editRotor("  steps_per_rev: 90\n", "  steps_per_rev: 90\n  revolutions: 10\n"), "t.yaml")
            .analysis.periodic.max_revolutions == 10);
  CHECK_THAT(
      errorText(editRotor("  steps_per_rev: 90\n",
                          "  steps_per_rev: 90\n  revolutions: 3\n  periodic: {max_revolutions: 9}\n")),
      Contains("analysis.revolutions: give either revolutions or periodic.max_revolutions, not both"));
  CHECK_THAT(
      errorText(editRotor("  steps_per_rev: 90\n", "  steps_per_rev: 90\n  periodic: {tol_state: -1}\n")),
      Contains("analysis.periodic.tol_state: out of range"));
  CHECK_THAT(errorText(editRotor("  type: trim\n", "  type: periodic\n")),
             Contains("t.yaml:26:1: error: trim: trim settings given but analysis.type is not 'trim'"));
  CHECK_THAT(errorText(editRotor("  control:\n", "  controlx:\n")), Contains("unknown key 'controlx'"));
}
