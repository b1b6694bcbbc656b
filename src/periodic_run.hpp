// Internal: the periodic and trim run paths of runCase (src/periodic_simulation.cpp).
#pragma once
#include <string>

#include "rotorsim/io/case_spec.hpp"
#include "rotorsim/simulation/simulation.hpp"

namespace rotorsim::detail {

/// analysis.type periodic | trim: periodic march (and wind-tunnel trim), the final revolution's outputs,
/// harmonics.csv, revolutions.csv, trim.csv and run.yaml.
RunSummary runPeriodic(const CaseSpec& spec, const std::string& outdir, bool show_progress);

}  // namespace rotorsim::detail
