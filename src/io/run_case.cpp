#include "rotorsim/io/run_case.hpp"

#include <chrono>
#include <cstdio>
#include <exception>

#include "rotorsim/io/output_folder.hpp"
#include "rotorsim/simulation/rotor_analysis.hpp"

namespace rotorsim {

RunSummary runCase(const CaseSpec& spec, const std::string& outdir, bool show_progress) {
  const auto t0 = std::chrono::steady_clock::now();
  OutputFolder folder(outdir);
  AnalysisSettings settings = AnalysisSettings::fromCase(spec);
  settings.keep_channel_rows = false;  // the folder takes the rows as they come: constant memory
  RotorAnalysis analysis(RotorModel::fromCase(spec), settings);
  long last_pct = -1;
  const auto observe = [&](const AnalysisProgress& p) {
    if (p.kind == AnalysisProgress::Kind::Step) {
      folder.sync(*p.result);
      if (show_progress) {
        const long pct = static_cast<long>(100.0 * p.fraction);
        if (pct != last_pct)
          std::fprintf(stderr, "\r%s: t = %.4f s (%ld%%)", spec.name.c_str(), p.time_s, pct);
        last_pct = pct;
      }
    } else {
      folder.sync(*p.result);  // revolutions.csv, trim.csv as they grow
      if (show_progress)
        std::fprintf(
            stderr, "\r%s: solution %d, revolution %d: CT/sigma %.6f, beta1c %.4f, beta1s %.4f deg  ",
            spec.name.c_str(), p.solution, p.revolution, p.CT_over_sigma, p.beta1c_deg, p.beta1s_deg);
    }
    return true;
  };
  AnalysisResult res;
  try {
    res = analysis.run(observe);
  } catch (const std::exception& e) {
    res.analysis = "transient";
    res.ok = false;
    res.reason = e.what();
  }
  if (show_progress) std::fprintf(stderr, "\n");
  RunSummary sum;
  try {
    CaseSpec resolved = spec;  // with the structural damping μ a modal target resolved to
    resolved.rotor.blade.structural_damping = analysis.model().rotor.blade.structural_damping;
    folder.finish(resolved, res);
  } catch (const std::exception& e) {
    if (res.ok) {
      res.ok = false;
      res.reason = e.what();
    }
  }
  sum.ok = res.ok;
  sum.exit_code = res.ok ? 0 : 3;
  sum.reason = res.reason;
  sum.steps = res.statistics.steps;
  sum.newton_iterations = res.statistics.newton_iterations;
  sum.revolutions = res.statistics.revolutions;
  if (res.trim) sum.trim_iterations = res.trim->iterations;
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace rotorsim
