// The periodic march and the trim run path: a march resumed from a snapshot is bit-identical to an
// uninterrupted one; a trimmed case run twice writes bit-identical files; a trim that cannot converge and a
// march that is not periodic exit 3 naming the target / the change that is too large, with the best
// revolution written. (The physics of the periodic response and of trim is checked against the rigid-blade
// closed form in test_rigid_blade_trim.cpp.)
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/csv_table.hpp"
#include "rotorsim/io/run_case.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/solve/steady_solver.hpp"
#include "rotorsim/time/bdf2.hpp"
#include "rotorsim/time/ida_integrator.hpp"
#include "rotorsim/time/sdirk.hpp"
#include "rotorsim/trim/rotor_march.hpp"
#include "support/output_files.hpp"

#ifndef ROTORSIM_TEST_OUTPUT_DIR
#define ROTORSIM_TEST_OUTPUT_DIR "."
#endif

namespace fs = std::filesystem;
using namespace rotorsim;
using Catch::Matchers::Contains;
using rotorsim::test::harmonic;
using rotorsim::test::readHarmonics;
using rotorsim::test::slurp;

namespace {

/// A small 2-bladed articulated rotor in forward flight (μ = 0.15, uniform inflow), trimmed to C_T/σ and β1c.
std::string smallRotor(const std::string& type, const std::string& extra_analysis = "",
                       const std::string& trim = "  targets: {CT_over_sigma: 0.06, beta_1c_deg: 0.0}\n") {
  std::string s =
      "schema_version: 1\n"
      "name: small\n"
      "analysis:\n"
      "  type: " +
      type +
      "\n"
      "  steps_per_rev: 72\n" +
      extra_analysis +
      "flight: {advance_ratio: 0.15}\n"
      "rotor:\n"
      "  blades: 2\n"
      "  omega_rad_s: 100.0\n"
      "  root:\n"
      "    type: articulated\n"
      "    hinges: [{type: flap, radius_m: 0.05}, {type: lag, radius_m: 0.05, damper_Nms_per_rad: 5.0},"
      " {type: pitch, radius_m: 0.06}]\n"
      "  control:\n"
      "    pitch_horn: {attach_m: [0.0, 0.03, 0.0]}\n"
      "    pitch_link: {stiffness_N_m: 1.0e5, damping_Ns_m: 40.0, lower_end_m: [0.06, 0.03, -0.1]}\n"
      "    controls: {collective_deg: 6.0}\n"
      "  aero: {chord_m: 0.06, airfoil: {linear: {cl_alpha_per_rad: 5.73}}, root_cutout_m: 0.2}\n"
      "  inflow: {model: uniform}\n"
      "  blade:\n"
      "    root_radius_m: 0.06\n"
      "    length_m: 1.0\n"
      "    elements: 4\n"
      "    sections:\n"
      "      - r_m: 0.06\n"
      "        stiffness_diag: [3.0e6, 1.0e20, 1.0e20, 60.0, 20.0, 400.0]\n"
      "        mass_per_length_kg_m: 0.4\n"
      "        inertia_diag: [5.76e-5, 3.6e-6, 5.4e-5]\n"
      "output: {stations_r_over_R: [0.7]}\n";
  if (type == "trim") s += "trim:\n" + trim;
  return s;
}

fs::path outDir(const std::string& name) {
  const fs::path d = fs::path(ROTORSIM_TEST_OUTPUT_DIR) / "periodic_trim" / name;
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST_CASE("periodic march: a resumed march is bit-identical to an uninterrupted one", "[verification]") {
  CaseSpec spec = readCaseText(smallRotor("periodic"), "small.yaml");
  spec.rotor.blade.order = GENERATE(1, 3);  // the seed's element and a higher order (aero on the fields)
  INFO("element order " << spec.rotor.blade.order);
  const auto rotor = makeRotor(RotorModel::fromCase(spec), spec.rotor.omega_rad_s);
  auto lin = makeKluSolver();
  NewtonOptions no;
  NewtonSolver newton(*rotor, *lin, no);
  RotorAerodynamics aero(spec.rotor, spec.flight, *rotor);
  Eigen::VectorXd x0 = rotor->undeformedState(0.0, true);
  REQUIRE(solveCoupledSteady(*rotor, aero, newton, x0, SteadyOptions{}).converged);
  // both integrators of the one interface: BDF2 (Newton's factorization dropped at every revolution) and
  // IDA (re-initialised at every revolution from the snapshot's X, Ẋ)
  Bdf2Stepper bdf2(*rotor, newton, spec.analysis.dt_s, true);
  IdaOptions io;
  io.error_mask = rotor->errorControlMask();
  io.output_dt = io.max_step = spec.analysis.dt_s;
  IdaStepper ida(*rotor, *lin, io, spec.analysis.dt_s);
  // and the one-step ESDIRK3 (restarts from the snapshot's X and Ẋ, its first stage explicit)
  SdirkStepper esdirk3(*rotor, newton, spec.analysis.dt_s, SdirkScheme::Esdirk3, true);
  for (TimeIntegrator* integ : {static_cast<TimeIntegrator*>(&bdf2), static_cast<TimeIntegrator*>(&ida),
                                static_cast<TimeIntegrator*>(&esdirk3)}) {
    INFO("integrator " << integ->name());
    RotorMarch march(*rotor, *integ, &aero, spec.analysis.steps_per_rev);
    march.start(x0);
    RevolutionOutputs o1, o2, o2b;
    REQUIRE(march.revolution(o1));
    const MarchSnapshot s1 = march.snapshot();
    REQUIRE(march.revolution(o2));
    const Eigen::VectorXd x2 = march.state();
    REQUIRE(march.revolution(o1));  // move on, then come back
    march.restore(s1);
    REQUIRE(march.revolution(o2b));
    CHECK(march.step() == 2 * spec.analysis.steps_per_rev);
    CHECK((march.state() - x2).cwiseAbs().maxCoeff() == 0.0);
    CHECK(o2b.CT_over_sigma == o2.CT_over_sigma);
    CHECK(o2b.beta1c == o2.beta1c);
    CHECK(o2b.beta1s == o2.beta1s);
  }
}

TEST_CASE("trim run: converges, and a repeat run writes bit-identical files", "[verification]") {
  const CaseSpec spec = readCaseText(smallRotor("trim"), "small.yaml");
  const fs::path a = outDir("repeat_a"), b = outDir("repeat_b");
  const RunSummary ra = runCase(spec, a.string());
  const RunSummary rb = runCase(spec, b.string());
  INFO(ra.reason);
  REQUIRE(ra.exit_code == 0);
  REQUIRE(rb.exit_code == 0);
  CHECK(ra.trim_iterations >= 1);
  for (const char* f :
       {"trim.csv", "harmonics.csv", "revolutions.csv", "tip.csv", "span.csv", "root_loads.csv", "hinges.csv",
        "pitch_link.csv", "hub_loads.csv", "airloads.csv", "rotor.csv", "stations.csv"}) {
    INFO(f);
    const std::string ta = slurp(a / f);
    CHECK(!ta.empty());
    CHECK(ta == slurp(b / f));
  }
  // the achieved targets, from the trimmed revolution's own outputs
  const CsvTable t = readCsvTable((a / "trim.csv").string());
  const auto& last = t.rows.back();
  CHECK(std::abs(last[static_cast<std::size_t>(t.column("CT_over_sigma"))] - 0.06) <= 1e-5);
  CHECK(std::abs(last[static_cast<std::size_t>(t.column("beta_1c_deg"))]) <= 0.005);
  CHECK(last[static_cast<std::size_t>(t.column("residual_norm"))] <= 1.0);
  const CsvTable r = readCsvTable((a / "rotor.csv").string());
  double mean = 0;
  for (const auto& row : r.rows) mean += row[static_cast<std::size_t>(r.column("CT_over_sigma"))];
  mean /= static_cast<double>(r.rows.size());  // output.every = 1: one row per step of the revolution
  CHECK(r.rows.size() == 72);
  CHECK(mean == Approx(last[static_cast<std::size_t>(t.column("CT_over_sigma"))]).epsilon(1e-12));
  CHECK_THAT(slurp(a / "run.yaml"), Contains("output_pass_reproduces: true"));
  // Identical blades in a periodic state load the fixed hub only at multiples of N = 2 per revolution: the
  // odd harmonics of the vertical hub force are the leftover transient, below 1e-3 of the 2/rev harmonic
  // (the march stops at a configuration change of 1e-4 per revolution; observed 2.4e-4).
  const auto hh = readHarmonics((a / "harmonics.csv").string());
  double amp[4] = {0, 0, 0, 0};
  for (int n = 1; n <= 3; ++n)
    amp[n] =
        std::hypot(harmonic(hh, "hub_loads.Fz_N", 0, n, false), harmonic(hh, "hub_loads.Fz_N", 0, n, true));
  CHECK(amp[2] > 1.0);  // a 2/rev vertical hub force of a few N
  CHECK(amp[1] < 1e-3 * amp[2]);
  CHECK(amp[3] < 1e-3 * amp[2]);
}

TEST_CASE("trim run: failures exit 3 with the reason and the best revolution written", "[verification]") {
  SECTION("trim iterations exhausted") {
    const CaseSpec spec = readCaseText(
        smallRotor("trim", "", "  targets: {CT_over_sigma: 0.06, beta_1c_deg: 0.0}\n  max_iter: 1\n"),
        "s.yaml");
    const fs::path d = outDir("trim_fail");
    const RunSummary r = runCase(spec, d.string());
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.reason, Contains("trim failed: no convergence in 1 trim iterations"));
    CHECK_THAT(r.reason, Contains("CT_over_sigma = "));
    const std::string y = slurp(d / "run.yaml");
    CHECK_THAT(y, Contains("status: failed"));
    CHECK_THAT(y, Contains("converged: false"));
    CHECK(readCsvTable((d / "trim.csv").string()).rows.size() == 2);
    CHECK(readCsvTable((d / "tip.csv").string()).rows.size() == 2 * 72);
  }
  SECTION("not periodic within max_revolutions") {
    const CaseSpec spec = readCaseText(
        smallRotor("periodic", "  periodic: {max_revolutions: 2, tol_state: 1.0e-12}\n"), "p.yaml");
    const fs::path d = outDir("periodic_fail");
    const RunSummary r = runCase(spec, d.string());
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.reason, Contains("not periodic after 2 revolutions"));
    CHECK_THAT(r.reason, Contains("largest state change: blade"));
    CHECK(readCsvTable((d / "tip.csv").string()).rows.size() == 2 * 72);
    CHECK(fs::exists(d / "harmonics.csv"));
  }
}

TEST_CASE("trim run: the swashplate form trims its height and tilts", "[verification]") {
  std::string yaml = smallRotor("trim", "",
                                "  targets: {CT_over_sigma: 0.06, beta_1c_deg: 0.0}\n"
                                "  controls: [height, tilt_sin]\n");
  const std::string from = "    controls: {collective_deg: 6.0}\n";
  const auto p = yaml.find(from);
  REQUIRE(p != std::string::npos);
  yaml.replace(p, from.size(), "    swashplate: {height_m: 0.003}\n");
  const fs::path d = outDir("swashplate");
  const RunSummary r = runCase(readCaseText(yaml, "sw.yaml"), d.string());
  INFO(r.reason);
  REQUIRE(r.exit_code == 0);
  const CsvTable t = readCsvTable((d / "trim.csv").string());
  REQUIRE(t.column("height_m") >= 0);
  const auto& last = t.rows.back();
  CHECK(std::abs(last[static_cast<std::size_t>(t.column("CT_over_sigma"))] - 0.06) <= 1e-5);
  CHECK(std::abs(last[static_cast<std::size_t>(t.column("beta_1c_deg"))]) <= 0.005);
  CHECK(last[static_cast<std::size_t>(t.column("height_m"))] != 0.003);  // the height moved
  CHECK(last[static_cast<std::size_t>(t.column("tilt_sin_deg"))] != 0.0);
}

TEST_CASE("periodic run: a blade without a flap hinge flaps by its tip-equivalent angle", "[verification]") {
  // Hingeless: only a pitch bearing at the root. β = atan2(u3_tip, r_tip) (r_tip the tip's distance from the
  // shaft axis in the rotor plane) is recomputed here from tip.csv
  // (written every step) and analysed independently: it must equal harmonics.csv's beta_deg to round-off.
  std::string yaml = smallRotor("periodic");
  const std::string from =
      "    hinges: [{type: flap, radius_m: 0.05}, {type: lag, radius_m: 0.05, damper_Nms_per_rad: 5.0}, "
      "{type: "
      "pitch, radius_m: 0.06}]\n";
  const auto p = yaml.find(from);
  REQUIRE(p != std::string::npos);
  yaml.replace(p, from.size(), "    hinges: [{type: pitch, radius_m: 0.06}]\n");
  const fs::path d = outDir("hingeless");
  const RunSummary r = runCase(readCaseText(yaml, "h.yaml"), d.string());
  INFO(r.reason);
  REQUIRE(r.exit_code == 0);
  const CsvTable tip = readCsvTable((d / "tip.csv").string());
  const auto col = [&](const char* c) { return static_cast<std::size_t>(tip.column(c)); };
  double b0 = 0, b1c = 0, b1s = 0;
  int n = 0;
  for (const auto& row : tip.rows) {
    if (row[col("blade")] != 1.0) continue;
    const double psi = row[col("psi_deg")] * M_PI / 180.0;
    const double beta =
        std::atan2(row[col("u3_m")], std::hypot(1.06 + row[col("u1_m")], row[col("u2_m")])) * 180.0 / M_PI;
    b0 += beta;
    b1c += beta * std::cos(psi);
    b1s += beta * std::sin(psi);
    ++n;
  }
  REQUIRE(n == 72);
  const auto hh = readHarmonics((d / "harmonics.csv").string());
  const double hb[3] = {harmonic(hh, "beta_deg", 1, 0, false), harmonic(hh, "beta_deg", 1, 1, false),
                        harmonic(hh, "beta_deg", 1, 1, true)};
  CHECK(std::abs(b0 / n) > 0.1);  // the blade cones: the comparison is not vacuous
  // tip.csv carries 12 significant digits: agreement to 1e-9 deg
  CHECK(hb[0] == Approx(b0 / n).margin(1e-9));
  CHECK(hb[1] == Approx(2 * b1c / n).margin(1e-9));
  CHECK(hb[2] == Approx(2 * b1s / n).margin(1e-9));
}
