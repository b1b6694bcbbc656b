// The seed's trimmed cases, run as shipped in cases/ (label regression: Release only, ~20 s):
// forward flight (μ = 0.1142, Peters–He) trims from a cold start to the seed's Table 3 state within 1e-4 in
// C_T/σ and 0.01° in flapping (the acceptance figures), and a second run writes bit-identical files;
// hover trims to C_T/σ = 0.066 with an axisymmetric (constant) pitch-link load.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/csv_table.hpp"
#include "rotorsim/io/run_case.hpp"
#include "support/output_files.hpp"

#ifndef ROTORSIM_SOURCE_DIR
#error "ROTORSIM_SOURCE_DIR must name the project's source directory"
#endif
#ifndef ROTORSIM_TEST_OUTPUT_DIR
#define ROTORSIM_TEST_OUTPUT_DIR "."
#endif

namespace fs = std::filesystem;
using namespace rotorsim;
using rotorsim::test::slurp;

namespace {
double lastValue(const CsvTable& t, const char* column) {
  return t.rows.back()[static_cast<std::size_t>(t.column(column))];
}
fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(ROTORSIM_TEST_OUTPUT_DIR) / "seed_trim" / name;
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST_CASE("seed forward flight: trim from a cold start to Table 3, bit-identical on repeat", "[regression]") {
  const CaseSpec spec =
      readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_rotor_forward_flight_trim.yaml");
  const fs::path a = fresh("ff_a"), b = fresh("ff_b");
  const RunSummary r = runCase(spec, a.string());
  INFO(r.reason);
  REQUIRE(r.exit_code == 0);
  const CsvTable t = readCsvTable((a / "trim.csv").string());
  CHECK(lastValue(t, "iteration") > 0);
  CHECK(lastValue(t, "collective_deg") !=
        t.rows.front()[static_cast<std::size_t>(t.column("collective_deg"))]);
  // the acceptance: 1e-4 in C_T/σ, 0.01° in flapping (the trim tolerances, 1e-5 and 0.005°, are
  // tighter)
  CHECK(std::abs(lastValue(t, "CT_over_sigma") - 0.06633) <= 1e-4);
  CHECK(std::abs(lastValue(t, "beta_1c_deg") - 0.232015) <= 0.01);
  CHECK(std::abs(lastValue(t, "beta_1s_deg") - (-0.497925)) <= 0.01);
  CHECK(lastValue(t, "residual_norm") <= 1.0);
  WARN("seed trim: " << r.revolutions << " revolutions, " << r.trim_iterations << " iterations, "
                     << r.wall_time_s << " s; controls " << lastValue(t, "collective_deg") << ", "
                     << lastValue(t, "cyclic_cos_deg") << ", " << lastValue(t, "cyclic_sin_deg") << " deg");

  const RunSummary r2 = runCase(spec, b.string());
  REQUIRE(r2.exit_code == 0);
  for (const char* f : {"trim.csv", "harmonics.csv", "revolutions.csv", "pitch_link.csv", "stations.csv",
                        "hinges.csv", "airloads.csv", "hub_loads.csv"}) {
    INFO(f);
    CHECK(slurp(a / f) == slurp(b / f));
  }
}

TEST_CASE("seed hover: trim to C_T/sigma = 0.066, constant pitch-link load", "[regression]") {
  const CaseSpec spec = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_rotor_hover_trim.yaml");
  const fs::path d = fresh("hover");
  const RunSummary r = runCase(spec, d.string());
  INFO(r.reason);
  REQUIRE(r.exit_code == 0);
  const CsvTable t = readCsvTable((d / "trim.csv").string());
  CHECK(std::abs(lastValue(t, "CT_over_sigma") - 0.066) <= 1e-5);
  // hover is axisymmetric: no first-harmonic flapping and a pitch-link load constant in ψ, after the
  // control changes' transients have decayed (half peak-to-peak below 0.1% of the mean)
  CHECK(std::abs(lastValue(t, "beta_1c_deg")) < 1e-9);
  CHECK(std::abs(lastValue(t, "beta_1s_deg")) < 1e-9);
  const CsvTable pl = readCsvTable((d / "pitch_link.csv").string());
  const auto col = static_cast<std::size_t>(pl.column("force_N"));
  double lo = 1e300, hi = -1e300;
  for (const auto& row : pl.rows) {
    lo = std::min(lo, row[col]);
    hi = std::max(hi, row[col]);
  }
  CHECK(0.5 * (hi - lo) < 1e-3 * std::abs(0.5 * (hi + lo)));
}
