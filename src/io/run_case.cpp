#include "rotorsim/io/run_case.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>

#include "rotorsim/core/interrupt.hpp"
#include "rotorsim/io/output_folder.hpp"
#include "rotorsim/simulation/rotor_analysis.hpp"

namespace rotorsim {

RunSummary runCase(const CaseSpec& spec, const std::string& outdir, bool show_progress) {
  RunOptions o;
  o.show_progress = show_progress;
  return runCase(spec, outdir, o);
}

RunSummary runCase(const CaseSpec& spec, const std::string& outdir, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool show_progress = options.show_progress;
  // Before any work: the folder locked and checked, the staging folder made, run.yaml `running` written.
  OutputTransaction tx(outdir, options.previous);
  OutputFolder folder(tx.stagingDir());
  try {
    folder.start(spec);
  } catch (const std::exception& e) {
    throw OutputFolderError("output folder " + outdir + ": " + e.what());
  }
  AnalysisSettings settings = AnalysisSettings::fromCase(spec);
  settings.keep_channel_rows = false;  // the folder takes the rows as they come: constant memory
  std::string write_error;             // the first failed write (or non-finite output) during the run
  long last_pct = -1;
  const auto observe = [&](const AnalysisProgress& p) {
    try {
      folder.sync(*p.result);
    } catch (const std::exception& e) {
      if (write_error.empty()) write_error = e.what();
      return false;  // stop the analysis: its results can no longer be written
    }
    if (p.kind == AnalysisProgress::Kind::Step) {
      if (show_progress) {
        const long pct = static_cast<long>(100.0 * p.fraction);
        if (pct != last_pct)
          std::fprintf(stderr, "\r%s: t = %.4f s (%ld%%)", spec.name.c_str(), p.time_s, pct);
        last_pct = pct;
      }
    } else if (show_progress && p.kind == AnalysisProgress::Kind::Revolution) {
      // one line, rewritten: the revolution and its residual against the periodic tolerance
      std::fprintf(stderr,
                   "\r%s: revolution %d (periodic solution %d): state change %.2e (tol %.1e), CT/sigma %.6f, "
                   "beta1c %.4f, beta1s %.4f deg  ",
                   spec.name.c_str(), p.revolution, p.solution, p.state_change, p.tol_state, p.CT_over_sigma,
                   p.beta1c_deg, p.beta1s_deg);
    } else if (show_progress) {
      // a line of its own per trim iteration: the target errors that remain
      std::fprintf(stderr, "\r%s: trim iteration %d after %d revolutions: max |error|/tol %.3g (errors",
                   spec.name.c_str(), p.trim_iteration, p.revolution, p.trim_residual);
      for (std::size_t i = 0; i < p.trim_errors.size() && i < p.trim_targets.size(); ++i)
        std::fprintf(stderr, " %s %+.3g", p.trim_targets[i].c_str(), p.trim_errors[i]);
      std::fprintf(stderr, ")%40s\n", "");
    }
    return !interruptRequested();
  };
  AnalysisResult res;
  std::optional<RotorAnalysis> analysis;
  try {
    analysis.emplace(RotorModel::fromCase(spec), settings);
    res = analysis->run(observe);
  } catch (const std::exception& e) {  // std::bad_alloc included: run.yaml still tells the truth
    res.analysis = spec.analysis.type == AnalysisSpec::Type::Modes ? "modes" : "transient";
    res.ok = false;
    res.reason = e.what();
  }
  if (show_progress) std::fprintf(stderr, "\n");
  if (!write_error.empty()) {
    res.ok = false;
    res.reason = write_error;
  } else if (interruptRequested() && !res.ok) {
    res.interrupted = true;
    const int sig = interruptSignal();
    const std::string name = sig == SIGINT    ? "SIGINT"
                             : sig == SIGTERM ? "SIGTERM"
                                              : "signal " + std::to_string(sig);
    res.reason =
        "interrupted by " + name + " (" + res.reason + "); the results stop at the last completed step";
  }
  CaseSpec resolved = spec;  // with the structural damping μ a modal target resolved to
  if (analysis) resolved.rotor.blade.structural_damping = analysis->model().rotor.blade.structural_damping;
  // Messages name the folder the results end in, not the staging folder they are written in.
  const auto nameFinalFolder = [&](std::string& text) {
    for (std::size_t at; (at = text.find(tx.stagingDir())) != std::string::npos;)
      text.replace(at, tx.stagingDir().size(), tx.finalDir());
  };
  nameFinalFolder(res.reason);
  try {
    folder.finish(resolved, res);
  } catch (const std::exception& e) {  // a full disk: say so, and keep run.yaml truthful if it can be written
    if (write_error.empty())           // else the first failed write is the reason already
      res.reason = std::string(e.what()) + (res.reason.empty() ? "" : " (after: " + res.reason + ")");
    res.ok = false;
    res.interrupted = false;
    nameFinalFolder(res.reason);
    try {
      folder.writeRunYamlOnly(resolved, res);
    } catch (const std::exception&) {
      // run.yaml stays `running`: the next run into this folder marks the staging folder interrupted
    }
  }
  RunSummary sum;
  sum.results_dir = tx.stagingDir();
  try {
    const CommitOutcome c = tx.commit();
    sum.results_dir = c.dir;
    sum.previous_moved_to = c.previous_moved_to;
  } catch (const std::exception& e) {
    res.ok = false;
    res.reason = std::string(e.what()) + "; the results are in " + tx.stagingDir() +
                 (res.reason.empty() ? std::string() : " (" + res.reason + ")");
  }
  sum.notes = tx.notes();
  sum.ok = res.ok;
  sum.status = statusWord(res);
  sum.exit_code = res.ok ? 0 : res.interrupted ? 128 + interruptSignal() : 3;
  sum.reason = res.reason;
  sum.warnings = res.warnings;
  sum.steps = res.statistics.steps;
  sum.newton_iterations = res.statistics.newton_iterations;
  sum.revolutions = res.statistics.revolutions;
  if (res.trim) sum.trim_iterations = res.trim->iterations;
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace rotorsim
