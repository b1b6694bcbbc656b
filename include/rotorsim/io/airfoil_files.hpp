// Airfoil table files (CONVENTIONS.md "Airfoil tables"): the C81 and CSV polar readers, which the case reader
// calls while it resolves a case (io/case_reader.hpp), and the writer of the table actually used
// (airfoil_used.csv). The tables themselves and their evaluation: aero/airfoil_table.hpp.
#pragma once
#include <iosfwd>
#include <string>

#include "rotorsim/aero/airfoil_table.hpp"

namespace rotorsim {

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

/// Writes the table actually used as a CSV that readCsvPolar reads back: '#' comment lines (name, source,
/// Mach clamping, fallback or linear parameters), then `mach,alpha_deg,cl,cd,cm` (no `mach` column when every
/// grid is Mach-independent) on the union of the three coefficients' Mach and alpha grids. Read back, it
/// gives the same interpolant exactly inside the tabulated range (every union cell lies inside one cell of
/// each grid, where bilinear interpolation is exact). Where the flat-plate fallback applies, it is sampled at
/// the band edges and at most every 1 deg. The +180 deg row holds the table's own +180 values (the limit from
/// below). The linear model is written as rows at -180, 0 and 180 deg of the unwrapped linear formula.
void writeTable(std::ostream& out, const AirfoilTable& table);

/// Every station's table with writeTable, each after a "# station r_m = R" line when there are several
/// (airfoil_used.csv).
void writeAirfoils(std::ostream& out, const AirfoilDistribution& airfoils);

}  // namespace rotorsim
