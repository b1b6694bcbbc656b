// Airfoil section coefficients (ARCHITECTURE.md layer 1, module `aero`; CONVENTIONS.md "Airfoil tables"):
// tables (from C81 files or CSV polars, read by io/airfoil_files.hpp, or filled in code: model/airfoil.hpp)
// and the linear model, evaluated as cl, cd, cm(alpha, Mach) with the analytic derivatives of the
// interpolant, and their spanwise blending. This module opens no file.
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
#include <memory>
#include <string>
#include <vector>

#include "rotorsim/model/airfoil.hpp"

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

  /// One coefficient's table (model/airfoil.hpp): values[ia * nm + im] at (alpha_deg[ia], mach[im]).
  using Grid = AirfoilGrid;
  using Kind = AirfoilData::Kind;
  /// Parameters of linearAirfoil().
  using LinearModel = LinearAirfoilModel;

  /// Blend width between a table's edge and the flat plate (see the file comment).
  static constexpr double kFlatPlateBlendDeg = 10.0;

  /// A table from grids (validated; throws std::invalid_argument naming the coefficient and the problem).
  /// Grids that do not cover -180..180 deg use the flat-plate fallback. `source` is a free-form note (file).
  static AirfoilTable fromGrids(std::string name, Grid cl, Grid cd, Grid cm, Kind kind = Kind::Grids,
                                std::string source = {});
  /// From an airfoil's data (model/airfoil.hpp): Kind::Linear gives linearAirfoil(data.linear ...), any other
  /// kind fromGrids(data.name, data.cl, data.cd, data.cm, data.kind, data.source).
  static AirfoilTable fromData(const AirfoilData& data);

  /// cl, cd, cm at angle of attack alpha_rad (any value; wrapped to [-pi, pi)) and Mach number `mach`.
  Coefficients eval(double alpha_rad, double mach) const;
  /// d(cl, cd, cm)/d alpha (per radian) of the interpolant.
  Coefficients derivative_alpha(double alpha_rad, double mach) const;
  /// d(cl, cd, cm)/d Mach of the interpolant (0 where Mach is clamped).
  Coefficients derivative_mach(double alpha_rad, double mach) const;
  /// eval, derivative_alpha and derivative_mach together.
  Sample sample(double alpha_rad, double mach) const;
  /// As sample, for a in [-pi, pi] without wrapping: at a = pi the table's own +180 deg values (the limit
  /// from below), which sample() would wrap to -180 deg (the table writer, io/airfoil_files.hpp, uses it).
  Sample sampleUnwrapped(double a, double mach) const;

  Kind kind() const { return data_.kind; }
  /// C81 title (trimmed), CSV file stem, or "linear".
  const std::string& name() const { return data_.name; }
  /// Where it came from: the file path for C81 / CSV, empty otherwise.
  const std::string& source() const { return data_.source; }
  /// The grids (empty for Kind::Linear).
  const Grid& cl_grid() const { return data_.cl; }
  const Grid& cd_grid() const { return data_.cd; }
  const Grid& cm_grid() const { return data_.cm; }
  /// For Kind::Linear.
  const LinearModel& linear() const { return data_.linear; }
  /// All of the above as one value.
  const AirfoilData& data() const { return data_; }
  /// True if some coefficient falls back to the flat plate somewhere in -180..180 deg.
  bool usesFlatPlateFallback() const;

private:
  friend AirfoilTable linearAirfoil(double, double, double, double);
  AirfoilTable() = default;
  const Grid& grid(int k) const { return k == 0 ? data_.cl : k == 1 ? data_.cd : data_.cm; }
  // Value, d/dalpha, d/dMach of coefficient k (0 cl, 1 cd, 2 cm) at a in [-pi, pi] (no wrapping).
  void evalCoefficient(int k, double a, double mach, double out[3]) const;

  AirfoilData data_;
  std::vector<double> alpha_rad_[3];  // each grid's alpha_deg in radians
  double cd_min_ = 0.0;               // friction floor of the flat-plate cd
};

/// The linear model: cl = cl_alpha (alpha - alpha0), cd = cd0, cm = cm0, exactly, with alpha wrapped to
/// [-pi, pi) first; in reverse flow (|alpha| > pi/2, trailing edge first) cl = cl_alpha (alpha -+ pi +
/// alpha0), linear in the angle to the reversed chord (cl jumps at +-90 deg). No stall. Throws
/// std::invalid_argument for non-finite parameters.
AirfoilTable linearAirfoil(double cl_alpha_per_rad, double alpha0_rad, double cd0, double cm0);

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
