// An airfoil as a user describes it: tabulated coefficients on (alpha, Mach) grids (read from a C81 table or
// a CSV polar by io/airfoil_files.hpp, or filled in code) or the linear model. Plain values: the evaluation
// (bilinear interpolation, flat-plate fallback, derivatives) is aero/airfoil_table.hpp's AirfoilTable, which
// validates these values when it is built from them.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace rotorsim {

/// One coefficient's table: values[ia * nm + im] at (alpha_deg[ia], mach[im]), nm = max(1, mach.size()).
/// mach empty means Mach-independent.
struct AirfoilGrid {
  std::vector<double> mach;       // strictly increasing, >= 0
  std::vector<double> alpha_deg;  // strictly increasing, within [-180, 180], at least 2 values
  std::vector<double> values;
  std::size_t machCount() const { return mach.empty() ? 1 : mach.size(); }
  double at(std::size_t ia, std::size_t im) const { return values[ia * machCount() + im]; }
};

/// The linear model: cl = cl_alpha (alpha - alpha0), cd = cd0, cm = cm0 (aero/airfoil_table.hpp,
/// linearAirfoil).
struct LinearAirfoilModel {
  double cl_alpha_per_rad = 0.0, alpha0_rad = 0.0, cd0 = 0.0, cm0 = 0.0;
};

/// An airfoil's data: where it came from and its grids (or the linear model's parameters).
struct AirfoilData {
  enum class Kind { C81, CsvPolar, Linear, Grids };
  Kind kind = Kind::Grids;
  std::string name;           // C81 title (trimmed), CSV file stem, "linear", or free-form
  std::string source;         // the file path for C81 / CSV, empty or a free-form note otherwise
  AirfoilGrid cl, cd, cm;     // empty for Kind::Linear
  LinearAirfoilModel linear;  // Kind::Linear only
};

}  // namespace rotorsim
