// runCase: what the CLI's `run` does — the analysis the case names (simulation/rotor_analysis.hpp), its
// results streamed into the output folder of CASE_FORMAT.md as they are computed (io/output_folder.hpp),
// then run.yaml; progress on stderr when asked.
#pragma once
#include <string>

#include "rotorsim/io/case_spec.hpp"

namespace rotorsim {

struct RunSummary {
  bool ok = false;
  int exit_code = 0;  // 0 complete, 3 solve failed
  std::string reason;
  long steps = 0;
  long newton_iterations = 0;
  double wall_time_s = 0.0;
  long revolutions = 0;     // periodic | trim: revolutions marched in all
  int trim_iterations = 0;  // trim: accepted Newton iterations
};

/// Runs the case and writes everything to outdir (created if needed). Never throws for a failed solve:
/// the outputs written so far stay on disk and run.yaml says status: failed with step, time and residual.
RunSummary runCase(const CaseSpec& spec, const std::string& outdir, bool show_progress = false);

}  // namespace rotorsim
