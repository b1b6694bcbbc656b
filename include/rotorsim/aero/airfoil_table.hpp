// Airfoil section coefficients (ARCHITECTURE.md layer 1, module `aero`; CONVENTIONS.md "Airfoil tables"):
// C81 tables, CSV polars and the linear model, evaluated as cl, cd, cm(alpha, Mach) with the analytic
// derivatives of the interpolant, and their spanwise blending.
//
// Conventions. alpha is the section angle of attack in radians (degrees only in files), wrapped to [-pi, pi)
// before every evaluation. cl, cd, cm are the rotorcraft section coefficients; cm is about the quarter chord,
// positive nose up.
//
// Tables. Each coefficient has its own (alpha, Mach) grid, as in C81 (a CSV polar gives all three the same
// grid). Values are interpolated bilinearly in (alpha, Mach) on that grid, i.e. piecewise linearly in each
// variable; within 1e-12 of a cell's width from a grid angle the grid value is returned exactly (so degree /
// radian round-off never perturbs a tabulated value). Mach is CLAMPED to each coefficient's own Mach range:
// below the first Mach number the first column is used, above the last the last column (no extrapolation;
// d/dMach is then 0). A grid with a single Mach number, or none (a CSV polar without a `mach` column), is
// Mach-independent.
//
// Flat-plate fallback (CSV polars, or any grid whose alpha range does not reach -180..180 deg). With
// a = alpha (wrapped) the flat plate has normal force cn = 2 sin a acting at mid-chord:
//     cl_fp = cn cos a = 2 sin a cos a = sin 2a
//     cd_fp = cd_min + cn sin a = cd_min + 2 sin^2 a      (cd_min: the smallest cd of the table, a friction
//                                                          floor so reverse flow at 180 deg is not drag-free)
//     cm_fp = -(1/2 - 1/4) cn = -0.5 sin a                (mid-chord load about c/4)
// Outside the tabulated range [a_min, a_max] the coefficient is blended LINEARLY from the table's edge value
// (at the same, clamped, Mach) to the flat plate over kFlatPlateBlendDeg (10 deg) on each side of the gap,
// reduced to half the gap when the gap (a_min + 360 deg - a_max) is narrower than 20 deg; beyond the bands it
// is pure flat plate. The result is continuous (C0, like the table) and periodic. C81 tables must cover
// -180..180 deg, so they never use the fallback.
//
// Derivatives. derivative_alpha / derivative_mach are the exact derivatives of this piecewise function
// (piecewise-bilinear table, linear blend, flat-plate formulas). At a breakpoint (grid alpha, grid Mach, band
// edge) the derivative of the piece to the right is returned, except at the last point of a range, where it
// is that of the piece to the left (alpha) or zero (Mach: clamped beyond it).
//
// Evaluation does not allocate and does not throw; a non-finite alpha or Mach gives NaN coefficients.
#pragma once
#include <cstddef>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace rotorsim {

class AirfoilTable {
public:
  struct Coefficients {
    double cl = 0.0, cd = 0.0, cm = 0.0;
  };
  /// Values and both partial derivatives from one lookup.
  struct Sample {
    Coefficients value, d_dalpha, d_dmach;  // d_dalpha per radian
  };

  /// One coefficient's table: values[ia * nm + im] at (alpha_deg[ia], mach[im]), nm = max(1, mach.size()).
  /// mach empty means Mach-independent. alpha_rad is alpha_deg converted (filled in by the constructor).
  struct Grid {
    std::vector<double> mach;       // strictly increasing, >= 0
    std::vector<double> alpha_deg;  // strictly increasing, within [-180, 180], at least 2 values
    std::vector<double> values;
    std::vector<double> alpha_rad;  // derived
    std::size_t machCount() const { return mach.empty() ? 1 : mach.size(); }
    double at(std::size_t ia, std::size_t im) const { return values[ia * machCount() + im]; }
  };

  enum class Kind { C81, CsvPolar, Linear, Grids };

  /// Parameters of linearAirfoil().
  struct LinearModel {
    double cl_alpha_per_rad = 0.0, alpha0_rad = 0.0, cd0 = 0.0, cm0 = 0.0;
  };

  /// Blend width between a table's edge and the flat plate (see the file comment).
  static constexpr double kFlatPlateBlendDeg = 10.0;

  /// A table from grids (validated; throws std::invalid_argument naming the coefficient and the problem).
  /// Grids that do not cover -180..180 deg use the flat-plate fallback. `source` is a free-form note (file).
  static AirfoilTable fromGrids(std::string name, Grid cl, Grid cd, Grid cm, Kind kind = Kind::Grids,
                                std::string source = {});

  /// cl, cd, cm at angle of attack alpha_rad (any value; wrapped to [-pi, pi)) and Mach number `mach`.
  Coefficients eval(double alpha_rad, double mach) const;
  /// d(cl, cd, cm)/d alpha (per radian) of the interpolant.
  Coefficients derivative_alpha(double alpha_rad, double mach) const;
  /// d(cl, cd, cm)/d Mach of the interpolant (0 where Mach is clamped).
  Coefficients derivative_mach(double alpha_rad, double mach) const;
  /// eval, derivative_alpha and derivative_mach together.
  Sample sample(double alpha_rad, double mach) const;

  Kind kind() const { return kind_; }
  /// C81 title (trimmed), CSV file stem, or "linear".
  const std::string& name() const { return name_; }
  /// Where it came from: the file path for C81 / CSV, empty otherwise.
  const std::string& source() const { return source_; }
  /// The grids (empty for Kind::Linear).
  const Grid& cl_grid() const { return grid_[0]; }
  const Grid& cd_grid() const { return grid_[1]; }
  const Grid& cm_grid() const { return grid_[2]; }
  /// For Kind::Linear.
  const LinearModel& linear() const { return linear_; }
  /// True if some coefficient falls back to the flat plate somewhere in -180..180 deg.
  bool usesFlatPlateFallback() const;

private:
  friend AirfoilTable linearAirfoil(double, double, double, double);
  AirfoilTable() = default;
  // Value, d/dalpha, d/dMach of coefficient k (0 cl, 1 cd, 2 cm) at a in [-pi, pi] (no wrapping).
  void evalCoefficient(int k, double a, double mach, double out[3]) const;
  Sample sampleUnwrapped(double a, double mach) const;
  friend void writeTable(std::ostream&, const AirfoilTable&);

  Kind kind_ = Kind::Grids;
  std::string name_, source_;
  Grid grid_[3];
  double cd_min_ = 0.0;  // friction floor of the flat-plate cd
  LinearModel linear_;
};

/// Reads a C81 table (CONVENTIONS.md). Layout, all fields fixed-width (never split on white space):
///   record 1: title A30, then NML NAL NMD NAD NMM NAM as six I2 fields (columns 31-42), nothing after;
///   for CL, then CD, then CM: the Mach row, 7 blank columns then 9 fields of 7 characters per line,
///   continued on further lines indented 7 columns; then one row per alpha: alpha (deg) in columns 1-7 and
///   the coefficient at each Mach number, 9 per line, continuation lines indented 7 (Fortran
///   10F7.0/(7X,9F7.0)).
/// Fields may run together ("-0.1234-0.5678"). A field is a number such as 0.5, -.25, 12, 1.5E-3, 1.5D-3 (a
/// Fortran exponent without a letter, 1.5-3, is also accepted). Mach numbers must increase strictly and be
/// >= 0; alpha must increase strictly within -180..180 and cover -180..180 (first row -180, last row 180).
/// Trailing blank lines are allowed. Throws InputError "FILE:LINE:COL: error: CL table: expected 12 Mach
/// numbers, found 11 (...)" naming the table, the count or the field that is wrong.
AirfoilTable readC81(const std::string& path);

/// Reads a CSV polar: columns alpha_deg, cl, cd, cm and optionally mach (CSV rules of readCsvTable: '#'
/// comments, a header line). Without `mach` the table is Mach-independent; with it, every Mach number must
/// have the same set of angles of attack (a rectangular grid; rows in any order). alpha_deg within -180..180,
/// at least 2 distinct values, no (mach, alpha) pair twice; mach >= 0. Outside its alpha range the flat-plate
/// fallback applies. Throws InputError naming the file, line, column and the table column.
AirfoilTable readCsvPolar(const std::string& path);

/// The linear model: cl = cl_alpha (alpha - alpha0), cd = cd0, cm = cm0, exactly, with alpha wrapped to
/// [-pi, pi) first; in reverse flow (|alpha| > pi/2, trailing edge first) cl = cl_alpha (alpha -+ pi +
/// alpha0), linear in the angle to the reversed chord (cl jumps at +-90 deg). No stall. Throws
/// std::invalid_argument for non-finite parameters.
AirfoilTable linearAirfoil(double cl_alpha_per_rad, double alpha0_rad, double cd0, double cm0);

/// Writes the table actually used as a CSV that readCsvPolar reads back: '#' comment lines (name, source,
/// Mach clamping, fallback or linear parameters), then `mach,alpha_deg,cl,cd,cm` (no `mach` column when every
/// grid is Mach-independent) on the union of the three coefficients' Mach and alpha grids. Read back, it
/// gives the same interpolant exactly inside the tabulated range (every union cell lies inside one cell of
/// each grid, where bilinear interpolation is exact). Where the flat-plate fallback applies, it is sampled at
/// the band edges and at most every 1 deg. The +180 deg row holds the table's own +180 values (the limit from
/// below). The linear model is written as rows at -180, 0 and 180 deg of the unwrapped linear formula.
void writeTable(std::ostream& out, const AirfoilTable& table);

/// Airfoils along the span: stations (r, table); coefficients are blended linearly in r between the two
/// stations bracketing r, and held constant (the nearest station's) inside the first / beyond the last.
class AirfoilDistribution {
public:
  using Coefficients = AirfoilTable::Coefficients;
  using Sample = AirfoilTable::Sample;

  /// Adds a station; stations may be added in any order. Throws std::invalid_argument for a null table, a
  /// non-finite radius or a radius already present.
  void add(double r_m, std::shared_ptr<const AirfoilTable> table);

  /// Throws std::logic_error when there is no station.
  Coefficients eval(double r_m, double alpha_rad, double mach) const;
  Coefficients derivative_alpha(double r_m, double alpha_rad, double mach) const;
  Coefficients derivative_mach(double r_m, double alpha_rad, double mach) const;
  Sample sample(double r_m, double alpha_rad, double mach) const;

  std::size_t size() const { return r_.size(); }
  double radius(std::size_t i) const { return r_[i]; }
  const AirfoilTable& table(std::size_t i) const { return *tables_[i]; }

private:
  std::vector<double> r_;  // increasing
  std::vector<std::shared_ptr<const AirfoilTable>> tables_;
};

}  // namespace rotorsim
