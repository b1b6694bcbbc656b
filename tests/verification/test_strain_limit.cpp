// The strain check against a closed form: a uniform linear-elastic bar (EA, μ, L) spinning at Ω about its
// root carries the centrifugal load on its deformed position, F' = −μΩ²(x + u), u' = F/EA, F(L) = 0, u(0) =
// 0: with k² = μΩ²/EA, x + u = sin(kx)/(k cos kL) and γ11(x) = F/EA = cos(kx)/cos(kL) − 1. It diverges at kL
// = π/2 (Ω_d = (π/2L)√(EA/μ)); beyond, the static solution folds back through the axis (kL ∈ (π/2, π):
// compression). The elastica case's bar (EA = 1e9 N, μ = 1 kg/m, L = 1 m, 40 elements) at kL = 1 and at the
// issue's Ω = 1e5 rad/s (kL = √10). The strain check reports the element centre x_c = L/80 of element 1.
// The error converges as h² (kL = 1, relative: 1.4e-3, 3.5e-4, 8.7e-5, 2.2e-5 at 20, 40, 80, 160 elements):
// 1e-3 at the case's 40 elements, and the error at 80 elements a quarter of that at 40 (±15%).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/simulation/rotor_analysis.hpp"

using namespace rotorsim;

namespace {

AnalysisResult spinElastica(double omega, const std::string& checks, int elements = 40) {
  std::vector<std::string> sets{"rotor.omega_rad_s=" + std::to_string(omega), "loads=[]",
                                "rotor.blade.elements=" + std::to_string(elements)};
  if (!checks.empty()) sets.push_back("analysis.checks=" + checks);
  const CaseSpec spec =
      readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/static_tip_load_elastica.yaml", sets);
  RotorModel model = RotorModel::fromCase(spec);
  model.resolve();
  AnalysisSettings s = AnalysisSettings::fromCase(spec);
  s.resolve(model);
  return RotorAnalysis(std::move(model), std::move(s)).run();
}

double reported(const std::string& msg) {
  const std::size_t at = msg.find("gamma11 = ");
  REQUIRE(at != std::string::npos);
  return std::stod(msg.substr(at + 10, 20));
}

}  // namespace

TEST_CASE("Strain check: a spinning bar's root strain is the closed form cos(kx)/cos(kL) - 1",
          "[verification]") {
  const double EA = 1e9, mu = 1.0, L = 1.0, xc = L / 80.0;
  {  // kL = 1: γ(x_c) = 0.85069, a warning (below 100%)
    const double omega = std::sqrt(EA / mu) / L, k = 1.0 / L;
    const AnalysisResult r = spinElastica(omega, "");
    REQUIRE(r.ok);
    REQUIRE(r.warnings.size() == 1);
    const double exact40 = std::cos(k * xc) / std::cos(k * L) - 1.0;
    const double e40 = reported(r.warnings[0]) - exact40;
    CHECK(std::abs(e40) <= 1e-3 * exact40);
    CHECK(r.warnings[0].find("element 1 (r = 0.0125 m)") != std::string::npos);
    // the convergence study: halving h divides the error by 4
    const AnalysisResult r80 = spinElastica(omega, "", 80);
    REQUIRE(r80.warnings.size() == 1);
    const double e80 = reported(r80.warnings[0]) - (std::cos(k * xc / 2) / std::cos(k * L) - 1.0);
    CHECK(e40 / e80 == Approx(4.0).epsilon(0.15));
    // strict: the same answer fails
    const AnalysisResult rs = spinElastica(omega, "{strict: true}");
    CHECK_FALSE(rs.ok);
    CHECK(reported(rs.reason) == Approx(reported(r.warnings[0])));
  }
  {  // kL = √10 (Ω = 1e5 rad/s, beyond the divergence speed 4.97e4 rad/s): γ(x_c) = −1.99926, failed
    const double omega = 1e5, k = omega * std::sqrt(mu / EA);
    const AnalysisResult r = spinElastica(omega, "");
    CHECK_FALSE(r.ok);
    CHECK(reported(r.reason) == Approx(std::cos(k * xc) / std::cos(k * L) - 1.0).epsilon(1e-3));
  }
  {  // kL = 0.1: γ = 5.0e-3, within the default limit: no warning
    const AnalysisResult r = spinElastica(0.1 * std::sqrt(EA / mu) / L, "");
    REQUIRE(r.ok);
    CHECK(r.warnings.empty());
  }
}
