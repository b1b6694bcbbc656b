// RotorModel: everything a user describes about the rotor (blades, hub, control system, aerodynamics,
// inflow, applied loads, flight condition), as plain model values (include/rotorsim/model/). It is built
// from a case file (fromCase) or in code, without any YAML: set the fields, then call resolve().
// AnalysisSettings: what to compute and how (analysis type, time step, Newton, periodic and trim settings,
// outputs).
#pragma once
#include <string>
#include <vector>

#include "rotorsim/model/analysis_settings.hpp"
#include "rotorsim/model/applied_loads.hpp"
#include "rotorsim/model/flight.hpp"
#include "rotorsim/model/rotor.hpp"

namespace rotorsim {

struct CaseSpec;

struct RotorModel {
  std::string name = "rotor";
  RotorSpec rotor;
  FlightSpec flight;
  std::vector<PointLoad> point_loads;
  std::vector<DistributedLoad> distributed_loads;

  /// The model part of a case read from YAML (already resolved by the reader).
  static RotorModel fromCase(const CaseSpec& spec);

  /// Derived values and consistency checks for a model built in code (the case reader does the same with
  /// file positions): with rotor.radius_m set (> 0) the beam length is radius_m − root_radius_m, else
  /// radius_m = root_radius_m + length_m; section stations on the blade and increasing;
  /// structural damping μ ≥ 0, a modal target's ζ in [0, 1) and mode ≥ 1. Throws
  /// std::invalid_argument naming the field and the expected range.
  void resolve();
};

struct AnalysisSettings {
  AnalysisSpec analysis;
  TrimSpec trim;
  OutputSpec output;
  /// Keep every row of a transient march's channels in the result (true), or only those since the last
  /// observer call (false: the observer takes them, e.g. writes them to disk; memory stays constant).
  bool keep_channel_rows = true;

  static AnalysisSettings fromCase(const CaseSpec& spec);
  /// Steps per revolution for periodic and trim analyses: from steps_per_rev, or from dt_s and Ω.
  void resolve(const RotorModel& model);
};

}  // namespace rotorsim
