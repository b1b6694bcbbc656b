// Aerodynamics and inflow as a user describes them: the lifting line (chord, airfoils, cutout, tip loss)
// and the inflow model (aero/lifting_line_section.hpp, inflow/).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "rotorsim/model/airfoil.hpp"

namespace rotorsim {

/// rotor.aero: lifting line.
struct AeroSpec {
  bool enabled = false;
  std::vector<std::pair<double, double>> chord_m;  // (r_m, chord); one entry: constant
  /// Linear: the parameters below; C81, Csv: the table (`airfoil_table`, a station's `table`) that the case
  /// reader read from the file (`airfoil_file`, a station's `file`, kept for the record); Table: the table
  /// filled in code. Nothing below io opens an airfoil file.
  enum class Airfoil { Linear, C81, Csv, Table };
  Airfoil airfoil = Airfoil::Linear;
  double cl_alpha_per_rad = 5.73, alpha0_rad = 0.0, cd0 = 0.01, cm0 = 0.0;
  std::string airfoil_file;
  AirfoilData airfoil_table;
  /// `airfoils:` spanwise distribution (instead of `airfoil:`): coefficients blended linearly in r between
  /// the stations, constant outside.
  struct Station {
    double r_m = 0.0;
    Airfoil airfoil = Airfoil::Linear;
    double cl_alpha_per_rad = 5.73, alpha0_rad = 0.0, cd0 = 0.01, cm0 = 0.0;
    std::string file;
    AirfoilData table;
  };
  std::vector<Station> stations;
  double ac_offset_m = 0.0;       // chordwise, positive toward the leading edge
  double root_cutout_m = 0.0;     // radial station where the lifting surface starts
  bool tip_loss = false;          // Prandtl
  int gauss_points = 2;           // per element
  bool pitch_rate_terms = false;  // quasi-steady pitch-rate lift and moment (aero/lifting_line_section.hpp)
};

/// rotor.inflow
struct InflowSpec {
  enum class Model { None, Uniform, Drees, PittPeters, PetersHe };
  Model model = Model::Uniform;
  int harmonics = 4, radial_shapes = 6;
};

}  // namespace rotorsim
