// The issue-12 speed figures through the public API (in memory, no files), so that the same source builds
// against the previous release for a same-run baseline:
//   vacuum rotor and forward flight (Peters–He): marginal cost of a revolution, (wall(6) − wall(2)) / 4;
//   cold-start trim of cases/seed_rotor_forward_flight_trim.yaml; the vacuum rotor with cyclic pitch as a
//   periodic analysis; the fan plot and the 4-blade rotor's modes; cost growth per revolution in the number
//   of blades (1, 2, 4, 8) and of beam elements (5, 10, 20, 40), with the exponent of a log–log fit. usage:
//   rotorsim_bench_rotor_speed [quick]   (quick: skip the trim and the scaling)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/simulation/rotor_analysis.hpp"

#ifndef ROTORSIM_SOURCE_DIR
#error "ROTORSIM_SOURCE_DIR must name the project's source directory"
#endif

using namespace rotorsim;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string caseFile(const char* n) { return std::string(ROTORSIM_SOURCE_DIR) + "/cases/" + n; }

/// Marginal wall time of a revolution (best of 2 pairs).
double perRevolution(const CaseSpec& spec) {
  RotorAnalysis a(RotorModel::fromCase(spec), AnalysisSettings::fromCase(spec));
  double best = 1e30;
  for (int k = 0; k < 2; ++k) {
    double t0 = now();
    AnalysisResult r2 = a.marchRevolutions(2.0);
    const double w2 = now() - t0;
    t0 = now();
    AnalysisResult r6 = a.marchRevolutions(6.0);
    const double w6 = now() - t0;
    if (!r2.ok || !r6.ok) std::printf("  (failed: %s)\n", r6.reason.c_str());
    best = std::min(best, (w6 - w2) / 4.0);
  }
  return best;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += std::log(x[i]) / x.size();
    my += std::log(y[i]) / y.size();
  }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxy / sxx;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "quick";
  const std::string vac = caseFile("seed_articulated_rotor_vacuum.yaml");
  const CaseSpec vacuum = readCase(vac, {"rotor.control.controls.cyclic_sin_deg=-1.0"});
  std::printf(
      "vacuum rotor (4 blades, 10 elements, 1 deg cyclic, bdf2, 360 steps/rev): %.1f ms per revolution\n",
      1e3 * perRevolution(vacuum));
  const CaseSpec ff = readCase(caseFile("seed_rotor_forward_flight_peters_he.yaml"));
  std::printf("forward flight, Peters-He (fixed controls): %.1f ms per revolution\n",
              1e3 * perRevolution(ff));

  {
    const CaseSpec s = readCase(
        vac, {"analysis={type: periodic, integrator: bdf2, steps_per_rev: 360, "
              "initial_state: steady}",
              "rotor.control.controls.cyclic_sin_deg=-2.0", "rotor.control.controls.cyclic_cos_deg=1.0"});
    const double t0 = now();
    const AnalysisResult r = RotorAnalysis(RotorModel::fromCase(s), AnalysisSettings::fromCase(s)).periodic();
    const double w = now() - t0;
    std::printf("vacuum rotor with cyclic pitch, periodic: %s, %.2f s wall, %d revolutions%s\n",
                r.ok ? "periodic" : "NOT periodic", w, r.periodic ? r.periodic->revolutions : 0,
                r.ok ? "" : (" (" + r.reason.substr(0, 60) + "...)").c_str());
  }
  {
    const CaseSpec s = readCase(caseFile("fan_plot_uniform_blade.yaml"));
    const double t0 = now();
    const AnalysisResult r = RotorAnalysis(RotorModel::fromCase(s), AnalysisSettings::fromCase(s)).modes();
    std::printf("fan plot (40 elements, 5 spin rates, 12 modes): %.3f s%s\n", now() - t0,
                r.ok ? "" : " FAILED");
  }
  {
    const CaseSpec s = readCase(vac, {"analysis={type: modes}"});
    const double t0 = now();
    const AnalysisResult r = RotorAnalysis(RotorModel::fromCase(s), AnalysisSettings::fromCase(s)).modes();
    std::printf("modes of the 4-blade vacuum rotor (20 modes): %.3f s%s\n", now() - t0,
                r.ok ? "" : " FAILED");
  }
  if (quick) return 0;
  {
    const CaseSpec s = readCase(caseFile("seed_rotor_forward_flight_trim.yaml"));
    const double t0 = now();
    const AnalysisResult r = RotorAnalysis(RotorModel::fromCase(s), AnalysisSettings::fromCase(s)).trim();
    const RunStatistics& st = r.statistics;
    std::printf(
        "cold-start trim, forward flight: %s, %.2f s wall, %ld revolutions, %d iterations; assembly %.2f s, "
        "factorization %.2f, solve %.2f, airloads %.2f, inflow %.2f\n",
        r.ok ? "complete" : r.reason.c_str(), now() - t0, st.revolutions, r.trim ? r.trim->iterations : 0,
        st.assembly_s, st.factorization_s, st.solve_s, st.airloads_s, st.inflow_s);
  }
  {
    std::vector<double> n, t;
    for (int b : {1, 2, 4, 8}) {
      const CaseSpec s =
          readCase(vac, {"rotor.blades=" + std::to_string(b), "rotor.control.controls.cyclic_sin_deg=-1.0"});
      n.push_back(b);
      t.push_back(perRevolution(s));
      std::printf("  %d blades: %.1f ms per revolution\n", b, 1e3 * t.back());
    }
    std::printf("cost growth in the number of blades: exponent %.3f\n", slope(n, t));
  }
  {
    std::vector<double> n, t;
    for (int e : {5, 10, 20, 40}) {
      const CaseSpec s = readCase(
          vac, {"rotor.blade.elements=" + std::to_string(e), "rotor.control.controls.cyclic_sin_deg=-1.0"});
      n.push_back(e);
      t.push_back(perRevolution(s));
      std::printf("  %d elements: %.1f ms per revolution\n", e, 1e3 * t.back());
    }
    std::printf("cost growth in the beam unknowns: exponent %.3f\n", slope(n, t));
  }
  return 0;
}
