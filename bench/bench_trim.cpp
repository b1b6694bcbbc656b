// Bench: the seed's trimmed forward-flight case (cases/seed_rotor_forward_flight_trim.yaml) from a cold
// start: wall time, revolutions, trim iterations, Newton iterations, and where the time goes (run.yaml
// timings). Baseline in the same run: one revolution of the same rotor with fixed controls (the untrimmed
// case), so the trim cost is also reported as "revolution equivalents".
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/run_case.hpp"

#ifndef ROTORSIM_SOURCE_DIR
#error "ROTORSIM_SOURCE_DIR must name the project's source directory"
#endif

using namespace rotorsim;

int main() {
  const std::string dir = ROTORSIM_SOURCE_DIR;
  const auto now = [] { return std::chrono::steady_clock::now(); };
  // baseline: the marginal cost of a revolution of the untrimmed forward-flight case (same rotor, inflow and
  // steps per revolution): (wall at 6 revolutions − wall at 2) / 4, so the steady start cancels
  CaseSpec base = readCase(dir + "/cases/seed_rotor_forward_flight_peters_he.yaml");
  const double T = 2.0 * 3.14159265358979323846 / base.rotor.omega_rad_s;
  const auto run_for = [&](double revs) {
    base.analysis.t_end_s = revs * T;
    const auto s = now();
    const RunSummary r = runCase(base, "bench_out/trim_baseline");
    if (r.exit_code != 0) std::printf("baseline failed: %s\n", r.reason.c_str());
    return std::chrono::duration<double>(now() - s).count();
  };
  const double w2 = run_for(2.0), w6 = run_for(6.0);
  const double per_rev = (w6 - w2) / 4.0;

  const CaseSpec trim = readCase(dir + "/cases/seed_rotor_forward_flight_trim.yaml");
  const auto t0 = now();
  const RunSummary rt = runCase(trim, "bench_out/trim");
  const double wall = std::chrono::duration<double>(now() - t0).count();
  std::printf("baseline (fixed controls): %.1f ms per revolution (marginal; steady start %.2f s)\n",
              1e3 * per_rev, w2 - 2 * per_rev);
  std::printf(
      "trimmed forward flight from cold start: exit %d, %.2f s wall, %ld revolutions, %d trim iterations, "
      "%ld Newton iterations (%.2f per step)\n",
      rt.exit_code, wall, rt.revolutions, rt.trim_iterations, rt.newton_iterations,
      rt.steps ? double(rt.newton_iterations) / double(rt.steps) : 0.0);
  std::printf("  = %.1f baseline revolutions of wall time (%.2f per marched revolution)\n", wall / per_rev,
              wall / per_rev / double(rt.revolutions));
  std::ifstream y("bench_out/trim/run.yaml");
  std::string line;
  bool in = false;
  std::printf("where the time goes (run.yaml statistics.timings_s):\n");
  while (std::getline(y, line)) {
    if (line.rfind("  timings_s:", 0) == 0) {
      in = true;
      continue;
    }
    if (in && line.rfind("    ", 0) != 0) break;
    if (in) std::printf("  %s\n", line.c_str() + 4);
  }
  return rt.exit_code;
}
