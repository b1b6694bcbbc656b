// Bench: the seed's trimmed forward-flight case (cases/seed_rotor_forward_flight_trim.yaml) from a cold
// start, in memory through RotorAnalysis (no file written): wall time, revolutions, trim iterations, Newton
// iterations and where the time goes (the result's statistics). Baseline in the same run: one revolution of
// the same rotor with fixed controls (the untrimmed case), so the trim cost is also reported as "revolution
// equivalents". `rotorsim_bench_trim ida` trims with IDA instead of BDF2.
#include <chrono>
#include <cstdio>
#include <string>

#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/simulation/rotor_analysis.hpp"

#ifndef ROTORSIM_SOURCE_DIR
#error "ROTORSIM_SOURCE_DIR must name the project's source directory"
#endif

using namespace rotorsim;

int main(int argc, char** argv) {
  const std::string dir = ROTORSIM_SOURCE_DIR;
  const bool ida = argc > 1 && std::string(argv[1]) == "ida";
  const auto now = [] { return std::chrono::steady_clock::now(); };
  // baseline: the marginal cost of a revolution of the untrimmed forward-flight case (same rotor, inflow and
  // steps per revolution): (wall at 6 revolutions − wall at 2) / 4, so the steady start cancels
  const CaseSpec base = readCase(dir + "/cases/seed_rotor_forward_flight_peters_he.yaml");
  RotorAnalysis baseline(RotorModel::fromCase(base), AnalysisSettings::fromCase(base));
  const auto run_for = [&](double revs) {
    const auto s = now();
    const AnalysisResult r = baseline.marchRevolutions(revs);
    if (!r.ok) std::printf("baseline failed: %s\n", r.reason.c_str());
    return std::chrono::duration<double>(now() - s).count();
  };
  const double w2 = run_for(2.0), w6 = run_for(6.0);
  const double per_rev = (w6 - w2) / 4.0;

  const CaseSpec trim = readCase(dir + "/cases/seed_rotor_forward_flight_trim.yaml");
  AnalysisSettings settings = AnalysisSettings::fromCase(trim);
  if (ida) settings.analysis.integrator = AnalysisSpec::Integrator::Ida;
  const auto t0 = now();
  const AnalysisResult r = RotorAnalysis(RotorModel::fromCase(trim), settings).trim();
  const double wall = std::chrono::duration<double>(now() - t0).count();
  const RunStatistics& st = r.statistics;
  std::printf("baseline (fixed controls, bdf2): %.1f ms per revolution (marginal; steady start %.2f s)\n",
              1e3 * per_rev, w2 - 2 * per_rev);
  std::printf(
      "trimmed forward flight from cold start (%s): %s, %.2f s wall, %ld revolutions, %d trim iterations, "
      "%ld Newton iterations (%.2f per step)\n",
      ida ? "ida" : "bdf2", r.ok ? "complete" : r.reason.c_str(), wall, st.revolutions,
      r.trim ? r.trim->iterations : 0, st.newton_iterations,
      st.steps ? double(st.newton_iterations) / double(st.steps) : 0.0);
  std::printf("  = %.1f baseline revolutions of wall time (%.2f per marched revolution)\n", wall / per_rev,
              wall / per_rev / double(st.revolutions));
  std::printf(
      "where the time goes (s): assembly %.2f, factorization %.2f, solve %.2f, airloads %.2f, inflow %.2f\n",
      st.assembly_s, st.factorization_s, st.solve_s, st.airloads_s, st.inflow_s);
  return r.ok ? 0 : 3;
}
