// Airfoil tables (aero/airfoil_table.hpp): the C81 reader on fixed-width fields that run together, exact grid
// values, bilinear interpolation, Mach clamping, alpha wrapping, the flat-plate fallback of CSV polars, the
// linear model, analytic derivatives against finite differences, spanwise blending, the table writer, and a
// message naming file, line, column and what was expected for every class of bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "input_error_of.hpp"
#include "rotorsim/aero/airfoil_table.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/io/airfoil_files.hpp"

#ifndef ROTORSIM_SOURCE_DIR
#error "ROTORSIM_SOURCE_DIR must name the project's source directory"
#endif
#ifndef ROTORSIM_TEST_OUTPUT_DIR
#define ROTORSIM_TEST_OUTPUT_DIR "."
#endif

namespace fs = std::filesystem;
using namespace rotorsim;
using Catch::Matchers::Contains;
using Coefficients = AirfoilTable::Coefficients;

namespace {

const double kPi = std::numbers::pi;
double deg(double d) { return d * kPi / 180.0; }

std::string fixture(const std::string& name) {
  return std::string(ROTORSIM_SOURCE_DIR) + "/tests/data/airfoils/" + name;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Writes `text` to a scratch file of this test and returns its path.
std::string scratchFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(ROTORSIM_TEST_OUTPUT_DIR) / "airfoil_table";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

/// The InputError thrown by f (the test fails if none is thrown): tests/support/input_error_of.hpp.
InputError inputError(const std::function<void()>& f) { return rotorsim::test::errorOf(f); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
std::string joinLines(const std::vector<std::string>& ls) {
  std::string s;
  for (const auto& l : ls) s += l + "\n";
  return s;
}

std::size_t indexOf(const std::vector<double>& v, double x) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] == x) return i;
  FAIL("value " << x << " not in the grid");
  return 0;
}

void requireClose(const Coefficients& a, const Coefficients& b, double tol) {
  CHECK(a.cl == Approx(b.cl).margin(tol));
  CHECK(a.cd == Approx(b.cd).margin(tol));
  CHECK(a.cm == Approx(b.cm).margin(tol));
}

/// Central finite differences of eval in alpha and Mach against the analytic derivatives.
void checkDerivatives(const AirfoilTable& t, double alpha, double mach, double tol) {
  const double h = 1e-7;
  const AirfoilTable::Sample s = t.sample(alpha, mach);
  const Coefficients p = t.eval(alpha + h, mach), m = t.eval(alpha - h, mach);
  const Coefficients pm = t.eval(alpha, mach + h), mm = t.eval(alpha, mach - h);
  INFO("alpha = " << alpha * 180.0 / kPi << " deg, Mach = " << mach);
  CHECK(s.d_dalpha.cl == Approx((p.cl - m.cl) / (2 * h)).margin(tol));
  CHECK(s.d_dalpha.cd == Approx((p.cd - m.cd) / (2 * h)).margin(tol));
  CHECK(s.d_dalpha.cm == Approx((p.cm - m.cm) / (2 * h)).margin(tol));
  CHECK(s.d_dmach.cl == Approx((pm.cl - mm.cl) / (2 * h)).margin(tol));
  CHECK(s.d_dmach.cd == Approx((pm.cd - mm.cd) / (2 * h)).margin(tol));
  CHECK(s.d_dmach.cm == Approx((pm.cm - mm.cm) / (2 * h)).margin(tol));
  // The single-purpose accessors agree with sample().
  const Coefficients da = t.derivative_alpha(alpha, mach), dm = t.derivative_mach(alpha, mach);
  CHECK(da.cl == s.d_dalpha.cl);
  CHECK(dm.cd == s.d_dmach.cd);
}

}  // namespace

// ------------------------------------------------------------------------------------------------- C81 --

TEST_CASE("C81 reader: fixed-width fields that run together, exact grid values", "[unit]") {
  const std::string path = fixture("synthetic_0012.c81");
  // The fixture really has touching fields (no blank between two values) and run-together counts.
  const std::string text = readText(path);
  REQUIRE_THAT(text, Contains("-0.8800-0.8860-0.9047"));
  REQUIRE_THAT(text, Contains("-1.6800-2.4330"));

  const AirfoilTable t = readC81(path);
  CHECK(t.kind() == AirfoilTable::Kind::C81);
  CHECK(t.name() == "SYNTHETIC 0012-LIKE (rotorsim)");
  CHECK(t.source() == path);
  CHECK_FALSE(t.usesFlatPlateFallback());

  // Separate grids for CL (11 Mach numbers: the Mach row and every alpha row continue on a second line),
  // CD (3) and CM (2).
  const auto& cl = t.cl_grid();
  REQUIRE(cl.mach == std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.9});
  REQUIRE(cl.alpha_deg == std::vector<double>{-180, -170, -20, -10, 0, 10, 20, 170, 180});
  REQUIRE(t.cd_grid().mach == std::vector<double>{0.0, 0.5, 0.9});
  REQUIRE(t.cd_grid().alpha_deg == std::vector<double>{-180, -90, -10, 0, 10, 90, 180});
  REQUIRE(t.cm_grid().mach == std::vector<double>{0.0, 0.8});
  REQUIRE(t.cm_grid().alpha_deg == std::vector<double>{-180, -90, 0, 90, 180});

  // Values as written in the file, including run-together fields and continuation lines.
  CHECK(cl.at(indexOf(cl.alpha_deg, -20), 0) == -0.8800);
  CHECK(cl.at(indexOf(cl.alpha_deg, -20), 1) == -0.8860);
  CHECK(cl.at(indexOf(cl.alpha_deg, -20), 8) == -1.4942);
  CHECK(cl.at(indexOf(cl.alpha_deg, -20), 9) == -1.6800);   // continuation line
  CHECK(cl.at(indexOf(cl.alpha_deg, -20), 10) == -2.4330);  // touching its neighbour
  CHECK(cl.at(indexOf(cl.alpha_deg, 170), 10) == -0.3078);
  CHECK(t.cd_grid().at(3, 2) == 0.0170);
  CHECK(t.cm_grid().at(3, 1) == -0.4516);

  // eval returns every grid value exactly (alpha = 180 deg wraps to -180, checked separately).
  for (int k = 0; k < 3; ++k) {
    const AirfoilTable::Grid& g = k == 0 ? t.cl_grid() : k == 1 ? t.cd_grid() : t.cm_grid();
    for (std::size_t ia = 0; ia + 1 < g.alpha_deg.size(); ++ia)
      for (std::size_t im = 0; im < g.mach.size(); ++im) {
        const Coefficients c = t.eval(deg(g.alpha_deg[ia]), g.mach[im]);
        const double v = k == 0 ? c.cl : k == 1 ? c.cd : c.cm;
        INFO("coefficient " << k << " alpha " << g.alpha_deg[ia] << " Mach " << g.mach[im]);
        CHECK(v == g.at(ia, im));
      }
  }
}

TEST_CASE("C81 table: bilinear interpolation on each coefficient's own grid", "[unit]") {
  const AirfoilTable t = readC81(fixture("synthetic_0012.c81"));

  // Midpoint alpha = 5 deg (between 0 and 10), Mach 0.65 (CL: midway between 0.6 and 0.7).
  const Coefficients c = t.eval(deg(5.0), 0.65);
  CHECK(c.cl == Approx(0.5 * (0.0 + 0.5 * (1.2500 + 1.4003))).epsilon(1e-14));  // 0.662575
  // CD: Mach 0.65 lies 0.375 of the way from 0.5 to 0.9; alpha 5 midway between 0 and 10.
  CHECK(c.cd == Approx(0.5 * ((0.0130 + 0.375 * (0.0170 - 0.0130)) + (0.0703 + 0.375 * (0.0743 - 0.0703))))
                    .epsilon(1e-14));
  // CM: Mach 0.65 is 0.8125 of 0..0.8; alpha 5 is 5/90 of 0..90 (values 0 at alpha 0).
  CHECK(c.cm == Approx((5.0 / 90.0) * (-0.4500 + 0.8125 * (-0.4516 + 0.4500))).epsilon(1e-14));

  // Unequal weights: alpha 12.5 deg = 1/4 of 10..20, Mach 0.85 = 1/2 of 0.8..0.9.
  const double at10 = 0.5 * (1.6667 + 2.2942), at20 = 0.5 * (1.6800 + 2.4330);
  CHECK(t.eval(deg(12.5), 0.85).cl == Approx(0.75 * at10 + 0.25 * at20).epsilon(1e-14));
}

TEST_CASE("C81 table: Mach clamped to the table range, alpha wrapped to -180..180 deg", "[unit]") {
  const AirfoilTable t = readC81(fixture("synthetic_0012.c81"));
  for (double a : {-175.0, -15.0, 5.0, 12.5, 95.0}) {
    // Above the last Mach number of each grid: its last column; below the first: the first.
    const Coefficients hi = t.eval(deg(a), 1.4), top = t.eval(deg(a), 0.9);
    CHECK(hi.cl == top.cl);
    CHECK(hi.cd == top.cd);
    CHECK(hi.cm == t.eval(deg(a), 0.8).cm);  // the CM grid ends at Mach 0.8
    const Coefficients lo = t.eval(deg(a), -0.2), zero = t.eval(deg(a), 0.0);
    CHECK(lo.cl == zero.cl);
    CHECK(lo.cd == zero.cd);
    CHECK(lo.cm == zero.cm);
    // d/dMach is zero where Mach is clamped.
    CHECK(t.derivative_mach(deg(a), 1.4).cl == 0.0);
    CHECK(t.derivative_mach(deg(a), -0.2).cd == 0.0);
    // alpha and alpha + 2 pi k give the same coefficients.
    requireClose(t.eval(deg(a) + 2 * kPi, 0.5), t.eval(deg(a), 0.5), 1e-12);
    requireClose(t.eval(deg(a) - 4 * kPi, 0.5), t.eval(deg(a), 0.5), 1e-12);
  }
  // +180 deg is -180 deg.
  requireClose(t.eval(kPi, 0.3), t.eval(-kPi, 0.3), 0.0);
  const Coefficients n = t.eval(std::nan(""), 0.3);
  CHECK(std::isnan(n.cl));
  CHECK(std::isnan(t.eval(0.1, std::nan("")).cd));
}

TEST_CASE("C81 table: analytic derivatives match finite differences", "[unit]") {
  const AirfoilTable t = readC81(fixture("synthetic_0012.c81"));
  for (double a : {-175.0, -95.0, -15.0, -3.0, 5.0, 12.5, 95.0, 175.0})
    for (double m : {0.05, 0.33, 0.65, 0.77, 0.85, 1.2}) checkDerivatives(t, deg(a), m, 1e-6);
  // Inside a cell the interpolant is bilinear: d cl/d alpha is the slope of the alpha interval.
  const double slope = (0.5 * (1.2500 + 1.4003) - 0.0) / deg(10.0);
  CHECK(t.derivative_alpha(deg(5.0), 0.65).cl == Approx(slope).epsilon(1e-13));
}

TEST_CASE("C81 reader: too few Mach numbers", "[unit]") {
  const std::string path = fixture("bad_too_few_mach.c81");
  const InputError e = inputError([&] { readC81(path); });
  INFO(e.what());
  CHECK(e.file() == path);
  CHECK(e.line() == 3);     // the Mach row's continuation line
  CHECK(e.column() == 22);  // where the 12th value should be
  CHECK(e.key() == "CL table");
  CHECK_THAT(e.what(), Contains(path + ":3:22: error: CL table: expected 12 Mach numbers, found 11"));
  CHECK_THAT(e.expected(), Contains("NML = 12"));
}

TEST_CASE("C81 reader: too few alpha rows", "[unit]") {
  const std::string path = fixture("bad_too_few_alpha.c81");
  const InputError e = inputError([&] { readC81(path); });
  INFO(e.what());
  CHECK(e.file() == path);
  CHECK(e.line() == 22);  // the CD Mach row, read where the 10th CL row should be
  CHECK(e.column() == 1);
  CHECK_THAT(e.what(), Contains(":22:1: error: CL table: expected 10 alpha rows, found 9"));
  CHECK_THAT(e.what(), Contains("it may be the CD Mach row"));
  CHECK_THAT(e.expected(), Contains("NAL = 10"));
}

TEST_CASE("C81 reader: non-numeric field", "[unit]") {
  const std::string path = fixture("bad_non_numeric.c81");
  const InputError e = inputError([&] { readC81(path); });
  INFO(e.what());
  CHECK(e.line() == 26);
  CHECK(e.column() == 15);
  CHECK(e.key() == "CD table");
  CHECK_THAT(
      e.what(),
      Contains(":26:15: error: CD table: alpha = 0 deg row: '0.0x3' in columns 15-21 is not a number"));
}

TEST_CASE("C81 reader: alpha range not covering -180..180", "[unit]") {
  const std::string path = fixture("bad_alpha_range.c81");
  const InputError e = inputError([&] { readC81(path); });
  INFO(e.what());
  CHECK(e.line() == 31);  // the first CM row
  CHECK(e.key() == "CM table");
  CHECK_THAT(e.what(), Contains("angles of attack cover -20..20 deg; a C81 table must cover -180..180 deg"));
}

TEST_CASE("C81 reader: other malformed files", "[unit]") {
  const std::vector<std::string> good = lines(readText(fixture("synthetic_0012.c81")));
  const auto errorFor = [&](const std::string& name, std::vector<std::string> ls) {
    const std::string path = scratchFile(name, joinLines(ls));
    return inputError([&] { readC81(path); });
  };
  SECTION("a count that is not an integer") {
    auto ls = good;
    ls[0].replace(34, 2, " x");  // NMD
    const InputError e = errorFor("bad_count.c81", ls);
    CHECK(e.line() == 1);
    CHECK(e.column() == 35);
    CHECK(e.key() == "NMD");
    CHECK_THAT(e.what(), Contains("NMD (number of CD Mach numbers, columns 35-36) is not an integer: 'x'"));
  }
  SECTION("counts missing from the first record") {
    auto ls = good;
    ls[0].resize(38);
    const InputError e = errorFor("short_header.c81", ls);
    CHECK(e.column() == 39);
    CHECK_THAT(e.what(), Contains("NMM (number of CM Mach numbers, columns 39-40) is missing"));
  }
  SECTION("one Mach number too many") {
    auto ls = good;
    ls[2] += "  0.950";
    const InputError e = errorFor("extra_mach.c81", ls);
    CHECK(e.line() == 3);
    CHECK(e.column() == 22);
    CHECK_THAT(e.what(),
               Contains("CL table: expected 11 Mach numbers, found more: '0.950' in columns 22-28"));
  }
  SECTION("an alpha row with a value missing") {
    auto ls = good;
    ls[12].resize(14);  // alpha = 0 row, continuation line: only the Mach 0.8 value left
    const InputError e = errorFor("short_row.c81", ls);
    CHECK(e.line() == 13);
    CHECK(e.column() == 15);
    CHECK_THAT(e.what(),
               Contains("CL table: alpha = 0 deg row: expected 11 values (one per Mach number), found 10"));
  }
  SECTION("one CL row more than NAL") {
    auto ls = good;
    ls[0].replace(32, 2, " 8");  // NAL = 8: the 180 deg row is left over where the CD Mach row should be
    const InputError e = errorFor("extra_row.c81", ls);
    CHECK(e.line() == 20);
    CHECK(e.column() == 1);
    CHECK_THAT(e.what(),
               Contains("CD table: the Mach row must leave columns 1-7 blank, found '180.0'; does the CL "
                        "table have more than NAL = 8 alpha rows?"));
  }
  SECTION("a tab character") {
    auto ls = good;
    ls[5][3] = '\t';
    const InputError e = errorFor("tab.c81", ls);
    CHECK(e.line() == 6);
    CHECK(e.column() == 4);
    CHECK_THAT(e.what(), Contains("tab character"));
  }
  SECTION("text after the CM table") {
    auto ls = good;
    ls.push_back("");
    ls.push_back("  extra");
    const InputError e = errorFor("trailing.c81", ls);
    CHECK(e.line() == 37);
    CHECK(e.column() == 3);
    CHECK_THAT(e.what(), Contains("unexpected text after the CM table"));
  }
  SECTION("alpha not increasing") {
    auto ls = good;
    std::swap(ls[7], ls[9]);  // -10 before -20 (first lines of the two rows)
    std::swap(ls[8], ls[10]);
    const InputError e = errorFor("alpha_order.c81", ls);
    CHECK(e.line() == 10);
    CHECK_THAT(e.what(), Contains("angles of attack must increase: -20 after -10"));
  }
  SECTION("a missing file") {
    const InputError e = inputError([&] { readC81(fixture("no_such_table.c81")); });
    CHECK_THAT(e.what(), Contains("cannot open the C81 file"));
  }
}

TEST_CASE("C81 reader: Fortran number forms in 7-character fields", "[unit]") {
  auto ls = lines(readText(fixture("synthetic_0012.c81")));
  // CD alpha = 0 row: the same values written as 8.0D-3, .013 and 1.7-2 (exponent without a letter).
  ls[25] = "    0.0 8.0D-3   .013  1.7-2";
  const AirfoilTable t = readC81(scratchFile("fortran_forms.c81", joinLines(ls)));
  CHECK(t.cd_grid().at(3, 0) == Approx(0.008).epsilon(1e-15));
  CHECK(t.cd_grid().at(3, 1) == Approx(0.013).epsilon(1e-15));
  CHECK(t.cd_grid().at(3, 2) == Approx(0.017).epsilon(1e-15));
}

// ------------------------------------------------------------------------------------------- CSV polar --

TEST_CASE("CSV polar: values, narrow range and the flat-plate fallback", "[unit]") {
  const AirfoilTable t = readCsvPolar(fixture("polar_narrow.csv"));
  CHECK(t.kind() == AirfoilTable::Kind::CsvPolar);
  CHECK(t.name() == "polar_narrow");
  CHECK(t.cl_grid().mach.empty());  // Mach-independent
  CHECK(t.usesFlatPlateFallback());

  // Grid values exactly, and the same at any Mach number.
  const Coefficients c10 = t.eval(deg(10.0), 0.0);
  CHECK(c10.cl == 1.05);
  CHECK(c10.cd == 0.02);
  CHECK(c10.cm == -0.005);
  requireClose(t.eval(deg(10.0), 0.7), c10, 0.0);
  CHECK(t.eval(deg(7.5), 0.3).cl == Approx(0.5 * (0.55 + 1.05)).epsilon(1e-14));

  const double cd_min = 0.008;
  // Pure flat plate beyond the 10 deg blend bands: cl = sin 2a, cd = cd_min + 2 sin^2 a, cm = -0.5 sin a.
  for (double a : {30.0, 90.0, 135.0, 180.0, -150.0, -90.0, -30.0}) {
    const double r = deg(a);
    const Coefficients c = t.eval(r, 0.4);
    INFO("alpha = " << a);
    CHECK(c.cl == Approx(std::sin(2 * r)).margin(1e-14));
    CHECK(c.cd == Approx(cd_min + 2 * std::sin(r) * std::sin(r)).margin(1e-14));
    CHECK(c.cm == Approx(-0.5 * std::sin(r)).margin(1e-14));
  }
  // In a band: linear blend from the table's edge value to the flat plate, weight = distance / 10 deg.
  const Coefficients b = t.eval(deg(25.0), 0.0);
  CHECK(b.cl == Approx(0.5 * 1.0 + 0.5 * std::sin(deg(50.0))).epsilon(1e-14));
  CHECK(b.cd == Approx(0.5 * 0.12 + 0.5 * (cd_min + 2 * std::pow(std::sin(deg(25.0)), 2))).epsilon(1e-14));
  CHECK(b.cm == Approx(0.5 * -0.02 + 0.5 * -0.5 * std::sin(deg(25.0))).epsilon(1e-14));
  const Coefficients bl = t.eval(deg(-22.0), 0.0);
  CHECK(bl.cl == Approx(0.8 * -1.0 + 0.2 * std::sin(deg(-44.0))).epsilon(1e-14));
  // Continuous at the table edges and at the band ends.
  for (double a : {20.0, -20.0, 30.0, -30.0}) {
    requireClose(t.eval(deg(a) + 1e-10, 0.0), t.eval(deg(a), 0.0), 1e-8);
    requireClose(t.eval(deg(a) - 1e-10, 0.0), t.eval(deg(a), 0.0), 1e-8);
  }
  // Derivatives in the table, in both bands and on the flat plate.
  for (double a : {-120.0, -27.0, -21.0, -12.0, 2.5, 17.0, 21.0, 25.0, 29.0, 60.0, 170.0})
    checkDerivatives(t, deg(a), 0.3, 1e-6);
  // d/dalpha in the band: (cl_fp - cl_edge) / 10 deg + w d cl_fp/d alpha.
  CHECK(t.derivative_alpha(deg(25.0), 0.0).cl ==
        Approx((std::sin(deg(50.0)) - 1.0) / deg(10.0) + 0.5 * 2.0 * std::cos(deg(50.0))).epsilon(1e-13));
}

TEST_CASE("CSV polar with a mach column: 2D grid, rows in any order", "[unit]") {
  const AirfoilTable t = readCsvPolar(fixture("polar_mach.csv"));
  CHECK_FALSE(t.usesFlatPlateFallback());
  CHECK(t.cl_grid().mach == std::vector<double>{0.3, 0.6});
  CHECK(t.cl_grid().alpha_deg == std::vector<double>{-180, -10, 0, 10, 180});
  CHECK(t.eval(deg(10.0), 0.6).cl == 1.25);
  CHECK(t.eval(deg(-10.0), 0.3).cm == 0.004);
  CHECK(t.eval(deg(5.0), 0.45).cl == Approx(0.5 * 0.5 * (1.0 + 1.25)).epsilon(1e-14));
  CHECK(t.eval(deg(0.0), 0.45).cd == Approx(0.009).epsilon(1e-14));
  CHECK(t.eval(deg(10.0), 0.9).cl == 1.25);  // clamped
  CHECK(t.eval(deg(10.0), 0.1).cl == 1.0);
  for (double a : {-100.0, -5.0, 3.0, 77.0})
    for (double m : {0.2, 0.4, 0.55, 0.7}) checkDerivatives(t, deg(a), m, 1e-6);
}

TEST_CASE("CSV polar: errors name file, line, column and the table column", "[unit]") {
  const auto errorFor = [](const std::string& name, const std::string& text) {
    const std::string path = scratchFile(name, text);
    const InputError e = inputError([&] { readCsvPolar(path); });
    CHECK(e.file() == path);
    return e;
  };
  SECTION("missing column") {
    const InputError e = errorFor("no_cm.csv", "# polar\nalpha_deg,cl,cd\n0,0,0.01\n5,0.5,0.01\n");
    CHECK(e.line() == 2);
    CHECK(e.key() == "cm");
    CHECK_THAT(e.what(), Contains("missing column 'cm'"));
    CHECK_THAT(e.expected(), Contains("alpha_deg, cl, cd, cm and optionally mach"));
  }
  SECTION("unknown column") {
    const InputError e = errorFor("alpha_col.csv", "alpha,cl,cd,cm\n0,0,0.01,0\n");
    CHECK(e.line() == 1);
    CHECK(e.column() == 1);
    CHECK_THAT(e.what(), Contains("alpha: unknown column 'alpha'"));
  }
  SECTION("duplicate angle of attack") {
    const InputError e = errorFor("dup.csv", "alpha_deg,cl,cd,cm\n0,0,0.01,0\n5,0.5,0.01,0\n5,0.6,0.01,0\n");
    CHECK(e.line() == 4);
    CHECK(e.column() == 1);
    CHECK_THAT(e.what(), Contains("duplicate row: alpha_deg = 5 is also on line 3"));
  }
  SECTION("a Mach number without every angle of attack") {
    const InputError e = errorFor("ragged.csv",
                                  "mach,alpha_deg,cl,cd,cm\n0.3,0,0,0.01,0\n0.3,10,1,0.02,0\n"
                                  "0.6,0,0,0.01,0\n");
    CHECK(e.line() == 4);
    CHECK(e.key() == "mach");
    CHECK_THAT(e.what(),
               Contains("mach = 0.6 has no row for alpha_deg = 10 (given for mach = 0.3 on line 3)"));
  }
  SECTION("angle of attack out of range") {
    const InputError e = errorFor("range.csv", "alpha_deg,cl,cd,cm\n0,0,0.01,0\n190,0,0.01,0\n");
    CHECK(e.line() == 3);
    CHECK_THAT(e.what(), Contains("alpha_deg: angle of attack 190 deg is outside -180..180"));
  }
  SECTION("a single angle of attack") {
    const InputError e = errorFor("single.csv", "alpha_deg,cl,cd,cm\n3,0.3,0.01,0\n");
    CHECK(e.line() == 2);
    CHECK_THAT(e.what(), Contains("only one angle of attack"));
  }
  SECTION("negative Mach number") {
    const InputError e =
        errorFor("neg_mach.csv", "alpha_deg,mach,cl,cd,cm\n0,-0.1,0,0.01,0\n5,-0.1,0.5,0.01,0\n");
    CHECK(e.line() == 2);
    CHECK(e.column() == 3);
    CHECK_THAT(e.what(), Contains("Mach number -0.1 is negative"));
  }
  SECTION("not a number (the CSV reader's check)") {
    const InputError e = errorFor("nan.csv", "alpha_deg,cl,cd,cm\n0,0,0.01,0\n5,abc,0.01,0\n");
    CHECK(e.line() == 3);
    CHECK(e.column() == 3);
    CHECK(e.key() == "cl");
  }
}

// --------------------------------------------------------------------------------------------- linear --

TEST_CASE("Linear airfoil: cl = a (alpha - alpha0) exactly, constant cd and cm", "[unit]") {
  const double a = 5.73, a0 = deg(-1.5);
  const AirfoilTable t = linearAirfoil(a, a0, 0.011, -0.013);
  CHECK(t.kind() == AirfoilTable::Kind::Linear);
  CHECK_FALSE(t.usesFlatPlateFallback());
  for (double alpha : {-0.3, -0.05, 0.0, 0.02, 0.17, 0.4}) {
    const Coefficients c = t.eval(alpha, 0.5);
    CHECK(c.cl == a * (alpha - a0));
    CHECK(c.cd == 0.011);
    CHECK(c.cm == -0.013);
    const Coefficients d = t.derivative_alpha(alpha, 0.5);
    CHECK(d.cl == a);
    CHECK(d.cd == 0.0);
    CHECK(t.derivative_mach(alpha, 0.5).cl == 0.0);
    checkDerivatives(t, alpha, 0.5, 1e-6);
  }
  CHECK(t.eval(0.1, 0.0).cl == t.eval(0.1, 0.9).cl);                              // Mach-independent
  CHECK(t.eval(0.1 + 2 * kPi, 0.0).cl == Approx(a * (0.1 - a0)).epsilon(1e-12));  // wrapped
  // reverse flow: linear in the angle to the reversed chord, camber mirrored (zero lift at π − α0)
  CHECK(t.eval(kPi - 0.1, 0.3).cl == Approx(a * (-0.1 + a0)).epsilon(1e-12));
  CHECK(t.eval(-kPi + 0.2, 0.3).cl == Approx(a * (0.2 + a0)).epsilon(1e-12));
  CHECK(std::abs(t.eval(kPi - a0, 0.3).cl) < 1e-12);
  CHECK(t.derivative_alpha(kPi - 0.1, 0.3).cl == a);
  CHECK_THROWS_AS(linearAirfoil(std::nan(""), 0.0, 0.01, 0.0), std::invalid_argument);
}

// ------------------------------------------------------------------------------------------- blending --

TEST_CASE("Airfoil distribution: linear blending between stations, constant outside", "[unit]") {
  auto inner = std::make_shared<const AirfoilTable>(linearAirfoil(6.0, 0.0, 0.010, -0.01));
  auto outer = std::make_shared<const AirfoilTable>(linearAirfoil(5.0, deg(-2.0), 0.020, 0.01));
  auto tip = std::make_shared<const AirfoilTable>(readCsvPolar(fixture("polar_narrow.csv")));
  AirfoilDistribution d;
  CHECK_THROWS_AS(d.eval(1.0, 0.1, 0.3), std::logic_error);
  d.add(3.0, outer);  // any order
  d.add(1.0, inner);
  d.add(5.0, tip);
  REQUIRE(d.size() == 3);
  CHECK(d.radius(0) == 1.0);
  CHECK(d.radius(2) == 5.0);
  CHECK_THROWS_AS(d.add(3.0, inner), std::invalid_argument);
  CHECK_THROWS_AS(d.add(2.0, nullptr), std::invalid_argument);

  const double al = 0.1;
  const Coefficients ci = inner->eval(al, 0.3), co = outer->eval(al, 0.3), ct = tip->eval(al, 0.3);
  // Inside the first station and beyond the last: that station's coefficients.
  requireClose(d.eval(0.2, al, 0.3), ci, 0.0);
  requireClose(d.eval(1.0, al, 0.3), ci, 0.0);
  requireClose(d.eval(7.0, al, 0.3), ct, 0.0);
  // Between: linear in r.
  const Coefficients mid = d.eval(2.0, al, 0.3);
  CHECK(mid.cl == Approx(0.5 * (ci.cl + co.cl)).epsilon(1e-14));
  CHECK(mid.cd == Approx(0.015).epsilon(1e-14));
  CHECK(mid.cm == Approx(0.0).margin(1e-15));
  const Coefficients q = d.eval(3.5, al, 0.3);
  CHECK(q.cl == Approx(0.75 * co.cl + 0.25 * ct.cl).epsilon(1e-14));
  CHECK(q.cd == Approx(0.75 * co.cd + 0.25 * ct.cd).epsilon(1e-14));
  // Derivatives blend the same way.
  CHECK(d.derivative_alpha(2.0, al, 0.3).cl == Approx(5.5).epsilon(1e-14));
  const Coefficients dq = d.derivative_alpha(3.5, al, 0.3);
  CHECK(dq.cl == Approx(0.75 * 5.0 + 0.25 * tip->derivative_alpha(al, 0.3).cl).epsilon(1e-14));
  CHECK(d.derivative_mach(3.5, al, 0.3).cl == 0.0);
}

// --------------------------------------------------------------------------------------------- writer --

TEST_CASE("writeTable: the table actually used reads back as the same interpolant", "[unit]") {
  SECTION("C81: union of the three grids, exact everywhere") {
    const AirfoilTable t = readC81(fixture("synthetic_0012.c81"));
    std::ostringstream os;
    writeTable(os, t);
    const std::string text = os.str();
    CHECK_THAT(text, Contains("# source: C81 file"));
    CHECK_THAT(text,
               Contains("CL: 9 angles of attack -180..180 deg, 11 Mach numbers, Mach clamped to [0, 0.9]"));
    CHECK_THAT(text, Contains("\nmach,alpha_deg,cl,cd,cm\n"));
    const AirfoilTable back = readCsvPolar(scratchFile("c81_written.csv", text));
    CHECK_FALSE(back.usesFlatPlateFallback());
    for (double a = -180.0; a < 180.0; a += 3.7)
      for (double m : {-0.1, 0.0, 0.05, 0.33, 0.65, 0.77, 0.85, 0.9, 1.3}) {
        INFO("alpha " << a << " Mach " << m);
        requireClose(back.eval(deg(a), m), t.eval(deg(a), m), 1e-12);
      }
  }
  SECTION("CSV polar with fallback: grid points exact, fallback sampled") {
    const AirfoilTable t = readCsvPolar(fixture("polar_narrow.csv"));
    std::ostringstream os;
    writeTable(os, t);
    const std::string text = os.str();
    CHECK_THAT(text, Contains("blended linearly over 10 deg into the flat plate"));
    CHECK_THAT(text, Contains("\nalpha_deg,cl,cd,cm\n"));  // Mach-independent: no mach column
    const AirfoilTable back = readCsvPolar(scratchFile("polar_written.csv", text));
    CHECK_FALSE(back.usesFlatPlateFallback());  // the written table covers the full circle
    for (double a : {-20.0, -10.0, -5.0, 0.0, 5.0, 10.0, 20.0, 30.0, -30.0, -180.0})
      requireClose(back.eval(deg(a), 0.2), t.eval(deg(a), 0.2), 1e-12);
    for (double a = -180.0; a < 180.0; a += 0.7)
      requireClose(back.eval(deg(a), 0.2), t.eval(deg(a), 0.2), 1e-3);
  }
  SECTION("linear model") {
    const AirfoilTable t = linearAirfoil(6.2, deg(1.0), 0.009, -0.004);
    std::ostringstream os;
    writeTable(os, t);
    CHECK_THAT(os.str(), Contains("reverse flow (|alpha| > 90 deg)"));
    const AirfoilTable back = readCsvPolar(scratchFile("linear_written.csv", os.str()));
    for (double a : {-170.0, -10.0, 0.0, 3.0, 12.0, 179.0})
      requireClose(back.eval(deg(a), 0.5), t.eval(deg(a), 0.5), 1e-12);
  }
}

// ------------------------------------------------------------------------------------------ fromGrids --

TEST_CASE("AirfoilTable::fromGrids validates its grids", "[unit]") {
  AirfoilTable::Grid g;
  g.alpha_deg = {-180.0, 0.0, 180.0};
  g.values = {0.0, 0.0, 0.0};
  const AirfoilTable t = AirfoilTable::fromGrids("flat", g, g, g);
  CHECK(t.kind() == AirfoilTable::Kind::Grids);
  CHECK(t.eval(0.3, 0.2).cl == 0.0);
  AirfoilTable::Grid bad = g;
  bad.values.pop_back();
  CHECK_THROWS_AS(AirfoilTable::fromGrids("bad", bad, g, g), std::invalid_argument);
  bad = g;
  bad.alpha_deg = {0.0, -10.0, 10.0};
  CHECK_THROWS_AS(AirfoilTable::fromGrids("bad", g, bad, g), std::invalid_argument);
  bad = g;
  bad.mach = {0.5, 0.2};
  bad.values = {0, 0, 0, 0, 0, 0};
  CHECK_THROWS_AS(AirfoilTable::fromGrids("bad", g, g, bad), std::invalid_argument);
}

TEST_CASE("AirfoilTable::fromData: the model's airfoil values, read from a file or filled in code",
          "[unit]") {
  // A table read by io carries its data; built again from that value (as RotorAerodynamics does from the
  // AeroSpec), it is the same interpolant.
  const AirfoilTable c81 = readC81(fixture("synthetic_0012.c81"));
  const AirfoilTable again = AirfoilTable::fromData(c81.data());
  CHECK(again.kind() == AirfoilTable::Kind::C81);
  CHECK(again.name() == c81.name());
  CHECK(again.source() == c81.source());
  for (double a = -179.5; a < 180.0; a += 7.25) {
    const auto x = c81.sample(deg(a), 0.45), y = again.sample(deg(a), 0.45);
    CHECK(x.value.cl == y.value.cl);
    CHECK(x.value.cd == y.value.cd);
    CHECK(x.d_dalpha.cm == y.d_dalpha.cm);
  }
  // Filled in code, without any file: a Mach-independent polar and the linear model.
  AirfoilData d;
  d.name = "in code";
  d.cl.alpha_deg = d.cd.alpha_deg = d.cm.alpha_deg = {-10.0, 0.0, 10.0};
  d.cl.values = {-1.0, 0.0, 1.0};
  d.cd.values = {0.02, 0.01, 0.02};
  d.cm.values = {0.0, 0.0, 0.0};
  const AirfoilTable t = AirfoilTable::fromData(d);
  CHECK(t.kind() == AirfoilTable::Kind::Grids);
  CHECK(t.usesFlatPlateFallback());
  CHECK(t.eval(deg(5.0), 0.3).cl == Approx(0.5).epsilon(1e-14));
  AirfoilData lin;
  lin.kind = AirfoilData::Kind::Linear;
  lin.linear = {5.73, 0.0, 0.01, 0.0};
  CHECK(AirfoilTable::fromData(lin).eval(0.1, 0.0).cl == Approx(0.573).epsilon(1e-14));
  d.cd.values.pop_back();
  CHECK_THROWS_AS(AirfoilTable::fromData(d), std::invalid_argument);
}
