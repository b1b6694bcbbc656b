// The accelerated periodic solver (analysis.periodic.method: anderson, trim/periodic_solver.hpp) against the
// plain march it accelerates (method: march, the 0.1 solver and the reference):
//  - the same periodic state and harmonics within the march's own tolerance, at fixed controls in forward
//    flight with Peters–He inflow;
//  - the same trimmed controls (hover trim), within the trim tolerance;
//  - a vacuum rotor with cyclic pitch, whose flap mode is undamped: the march cannot become periodic
//    (measured: state change still 2e-3 after 40 revolutions), the extrapolation can (the multiplier of the
//    undamped flap mode is e^{i 2π ν}, ν ≈ 1.04/rev, not 1, so I − Φ is regular), and the state it returns is
//    periodic by the march's own test, which the test re-marches one revolution to confirm.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/simulation/rotor_analysis.hpp"

using namespace rotorsim;

namespace {

std::string caseFile(const char* name) { return std::string(ROTORSIM_SOURCE_DIR) + "/cases/" + name; }

AnalysisResult run(const std::string& file, std::vector<std::string> sets, const char* method) {
  sets.push_back(std::string("analysis.periodic.method=") + method);
  const CaseSpec spec = readCase(file, sets);
  return RotorAnalysis(RotorModel::fromCase(spec), AnalysisSettings::fromCase(spec)).run();
}

double harmonicOf(const AnalysisResult& r, const std::string& q, int blade, int n, bool sine) {
  for (const HarmonicRecord& h : r.harmonics)
    if (h.quantity == q && h.blade == blade && h.n == n) return sine ? h.sin : h.cos;
  FAIL("no harmonic " << q << " blade " << blade << " n " << n);
  return 0.0;
}

}  // namespace

TEST_CASE("Anderson periodic solver: the march's periodic state in forward flight, in fewer revolutions",
          "[verification]") {
  // the seed forward flight (Peters–He, 4 blades) at its fixed controls as a periodic analysis
  const std::vector<std::string> sets{
      "analysis={type: periodic, steps_per_rev: 360, initial_state: steady, periodic: {tol_state: 1.0e-6, "
      "tol_CT_over_sigma: 1.0e-8, tol_beta_deg: 1.0e-5}}"};
  const std::string file = caseFile("seed_rotor_forward_flight_peters_he.yaml");
  const AnalysisResult m = run(file, sets, "march");
  const AnalysisResult a = run(file, sets, "anderson");
  INFO(m.reason << " | " << a.reason);
  REQUIRE(m.ok);
  REQUIRE(a.ok);
  INFO("revolutions: march " << m.periodic->revolutions << ", anderson " << a.periodic->revolutions);
  CHECK(a.periodic->revolutions < m.periodic->revolutions);
  CHECK(a.periodic->extrapolations > 0);
  // Both stop when one revolution changes the outputs by less than the tolerance; with the slowest multiplier
  // ρ of the march the distance to the exact periodic state is ≤ tol ρ/(1 − ρ) (ρ ≈ 0.6 measured from the
  // march's successive changes here): 2 tol covers both.
  const double tol_beta = 2 * 1e-5, tol_ct = 2 * 1e-8;
  for (int n = 0; n <= 2; ++n)
    for (bool sine : {false, true}) {
      if (n == 0 && sine) continue;
      const double bm = harmonicOf(m, "beta_deg", 1, n, sine), ba = harmonicOf(a, "beta_deg", 1, n, sine);
      INFO("beta harmonic " << n << (sine ? "s" : "c") << ": march " << bm << ", anderson " << ba);
      CHECK(std::abs(bm - ba) <= tol_beta);
    }
  CHECK(std::abs(m.periodic->CT_over_sigma - a.periodic->CT_over_sigma) <= tol_ct);
  // the 4/rev vertical hub force, the quantity a designer reads: within 1e-4 relative
  const double fm =
      std::hypot(harmonicOf(m, "hub_loads.Fz_N", 0, 4, false), harmonicOf(m, "hub_loads.Fz_N", 0, 4, true));
  const double fa =
      std::hypot(harmonicOf(a, "hub_loads.Fz_N", 0, 4, false), harmonicOf(a, "hub_loads.Fz_N", 0, 4, true));
  INFO("4/rev Fz: march " << fm << " N, anderson " << fa << " N");
  CHECK(std::abs(fm - fa) <= 1e-4 * fm);
}

TEST_CASE("Anderson periodic solver: the same trimmed controls as the march", "[verification]") {
  const std::string file = caseFile("seed_rotor_hover_trim.yaml");
  const AnalysisResult m = run(file, {}, "march");
  const AnalysisResult a = run(file, {}, "anderson");
  INFO(m.reason << " | " << a.reason);
  REQUIRE(m.ok);
  REQUIRE(a.ok);
  REQUIRE(m.trim);
  REQUIRE(a.trim);
  INFO("revolutions: march " << m.trim->revolutions << ", anderson " << a.trim->revolutions);
  // both meet the targets to the trim tolerance; the controls then agree to tol / (∂y/∂c):
  // C_T/σ tol 1e-5 over ∂(C_T/σ)/∂θ0 ≈ 0.6 per rad (trim.csv's Jacobian) ≈ 1.7e-5 rad = 1e-3 deg
  for (std::size_t k = 0; k < m.trim->controls.size(); ++k) {
    INFO(m.trim->controls[k].first << ": march " << m.trim->controls[k].second << ", anderson "
                                   << a.trim->controls[k].second);
    CHECK(std::abs(m.trim->controls[k].second - a.trim->controls[k].second) <= 2e-3);
  }
  for (std::size_t k = 0; k < a.trim->targets.size(); ++k) {
    const auto& t = a.trim->targets[k];
    CHECK(std::abs(t.achieved - t.target) <= t.tol);
  }
}

TEST_CASE("Anderson periodic solver: a vacuum rotor with cyclic pitch and an undamped flap mode",
          "[verification]") {
  const std::string file = caseFile("seed_articulated_rotor_vacuum.yaml");
  const std::vector<std::string> sets{
      "analysis={type: periodic, integrator: bdf2, steps_per_rev: 360, initial_state: steady, periodic: "
      "{max_revolutions: 20}}",
      "rotor.control.controls.cyclic_sin_deg=-2.0", "rotor.control.controls.cyclic_cos_deg=1.0"};
  const AnalysisResult a = run(file, sets, "anderson");
  INFO(a.reason);
  REQUIRE(a.ok);
  INFO("revolutions " << a.periodic->revolutions << ", state change of the last "
                      << a.periodic->change_state);
  CHECK(a.periodic->converged);
  CHECK(a.periodic->change_state <= a.periodic->tol_state);
  // the output pass re-marched the final revolution from its start and found the same outputs bit for bit
  CHECK(a.periodic->output_pass_reproduces);
  // the cyclic feathering is there (not a trivially periodic state): |θ1| ≈ √(1² + 2²)° at the bearing
  const double p1 = std::hypot(harmonicOf(a, "hinges.pitch_deg", 1, 1, false),
                               harmonicOf(a, "hinges.pitch_deg", 1, 1, true));
  INFO("1/rev pitch " << p1 << " deg");
  CHECK(p1 > 1.5);
}
