// runCase: what the CLI's `run` does — the analysis the case names (simulation/rotor_analysis.hpp), its
// results streamed into a new staging folder as they are computed (io/output_folder.hpp), run.yaml saying
// `running`, then `complete`, `failed` or `interrupted`, and the folder renamed into place as one
// transaction (io/output_transaction.hpp); progress on stderr when asked.
#pragma once
#include <string>
#include <vector>

#include "rotorsim/io/case_spec.hpp"
#include "rotorsim/io/output_transaction.hpp"

namespace rotorsim {

struct RunOptions {
  bool show_progress = false;
  PreviousResults previous = PreviousResults::Keep;  // an earlier run's results in the folder
};

struct RunSummary {
  bool ok = false;
  std::string status;  // complete | failed | interrupted
  int exit_code =
      0;  // 0 complete, 3 solve or write failed, 128 + signal interrupted (130 SIGINT, 143 SIGTERM)
  std::string reason;
  std::string results_dir;            // where the results are (the requested folder, or the staging folder if
                                      // the final rename failed)
  std::string previous_moved_to;      // a previous complete result moved there (PreviousResults::Keep)
  std::vector<std::string> warnings;  // of the analysis (also in run.yaml)
  std::vector<std::string> notes;     // of the output folder (stale folders of killed runs marked)
  long steps = 0;
  long newton_iterations = 0;
  double wall_time_s = 0.0;
  long revolutions = 0;     // periodic | trim: revolutions marched in all
  int trim_iterations = 0;  // trim: accepted Newton iterations
};

/// Runs the case and writes everything to outdir. Throws OutputFolderError before any work if the folder
/// cannot be used (exit 2: not creatable, busy with another run, not a rotorsim folder, refused by
/// options.previous). Never throws for a failed solve or a failed write: the outputs written so far stay
/// on disk and run.yaml says failed (or interrupted) with the reason.
RunSummary runCase(const CaseSpec& spec, const std::string& outdir, const RunOptions& options);
RunSummary runCase(const CaseSpec& spec, const std::string& outdir, bool show_progress = false);

}  // namespace rotorsim
