// The fully resolved case (after defaults, unit conversion, interpolation), all in SI: the model (rotor,
// loads, flight) and the analysis settings, with the case file it came from. The case reader
// (io/case_reader.hpp) builds it from YAML; simulation/rotor_model.hpp takes the model from it; run.yaml
// echoes it.
#pragma once
#include <string>
#include <vector>

#include "rotorsim/model/analysis_settings.hpp"
#include "rotorsim/model/applied_loads.hpp"
#include "rotorsim/model/flight.hpp"
#include "rotorsim/model/rotor.hpp"

namespace rotorsim {

struct CaseSpec {
  std::string file;  // path of the case file, as given
  int schema_version = 1;
  std::string name;
  AnalysisSpec analysis;
  RotorSpec rotor;
  std::vector<PointLoad> point_loads;
  std::vector<DistributedLoad> distributed_loads;
  FlightSpec flight;
  TrimSpec trim;
  OutputSpec output;
};

}  // namespace rotorsim
