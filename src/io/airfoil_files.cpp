// Airfoil table files: the C81 and CSV polar readers and the table writer (airfoil_used.csv). Formats and
// choices: include/rotorsim/io/airfoil_files.hpp; the tables' evaluation: src/aero/airfoil_table.cpp.
#include "rotorsim/io/airfoil_files.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <ostream>
#include <string_view>
#include <vector>

#include "rotorsim/core/errors.hpp"
#include "rotorsim/core/text.hpp"
#include "rotorsim/io/csv_table.hpp"

namespace rotorsim {

namespace {

constexpr double kPi = std::numbers::pi;
const char* const kCoefName[3] = {"CL", "CD", "CM"};
constexpr double kFallbackSampleDeg = 1.0;  // writeTable: spacing of the fallback samples

// deg / 180 * pi maps +-180 to +-pi exactly (as the tables' own conversion, src/aero/airfoil_table.cpp).
double degToRad(double d) { return d / 180.0 * kPi; }

// Shortest text that reads back to the same double.
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string trimmed(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && s[b] == ' ') ++b;
  while (e > b && s[e - 1] == ' ') --e;
  return std::string(s.substr(b, e - b));
}

bool coversCircle(const AirfoilTable::Grid& g) {
  return g.alpha_deg.front() <= -180.0 && g.alpha_deg.back() >= 180.0;
}

}  // namespace

// ------------------------------------------------------------------------------------------- C81 reader --

namespace {

// A number in one Fortran F7.0 field: blanks around it, optional sign, digits with or without a decimal
// point, optional exponent E/e/D/d or a bare signed exponent (1.5-3 = 1.5E-3).
std::optional<double> parseFortranNumber(std::string_view field) {
  std::string t = trimmed(field);
  if (t.empty() || t.find(' ') != std::string::npos) return std::nullopt;
  if (t[0] == '+') t.erase(0, 1);
  for (char& c : t)
    if (c == 'D' || c == 'd') c = 'E';
  for (std::size_t i = 1; i < t.size(); ++i) {
    if ((t[i] == '+' || t[i] == '-') && t[i - 1] != 'E' && t[i - 1] != 'e') {
      if (std::isdigit(static_cast<unsigned char>(t[i - 1])) || t[i - 1] == '.') t.insert(i, 1, 'E');
      break;
    }
  }
  if (t.empty() || t[0] == '+') return std::nullopt;
  double v = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

class C81Reader {
public:
  explicit C81Reader(std::string file) : file_(std::move(file)) {}

  AirfoilTable read() {
    readLines();
    readHeader();
    AirfoilTable::Grid g[3];
    for (int k = 0; k < 3; ++k) g[k] = readTable(k);
    for (std::size_t i = next_; i < lines_.size(); ++i) {
      const std::size_t c = lines_[i].find_first_not_of(' ');
      if (c != std::string::npos)
        fail(static_cast<int>(i) + 1, static_cast<int>(c) + 1, "",
             "unexpected text after the CM table (NAM = " + std::to_string(count_[5]) + " alpha rows)",
             "the end of the file after the CM table");
    }
    // The file's structure is sound; now each table's alpha range (a short range is checked last so that a
    // count error, which also shifts rows between tables, is reported as such).
    for (int k = 0; k < 3; ++k) {
      const AirfoilTable::Grid& gk = g[k];
      if (gk.alpha_deg.front() > -180.0 || gk.alpha_deg.back() < 180.0) {
        const bool low = gk.alpha_deg.front() > -180.0;
        fail(low ? first_row_line_[k] : last_row_line_[k], 1, std::string(kCoefName[k]) + " table",
             "angles of attack cover " + num(gk.alpha_deg.front()) + ".." + num(gk.alpha_deg.back()) +
                 " deg; a C81 table must cover -180..180 deg",
             "a first row at alpha = -180 and a last row at alpha = 180 (a CSV polar may cover less)");
      }
    }
    return AirfoilTable::fromGrids(title_, std::move(g[0]), std::move(g[1]), std::move(g[2]),
                                   AirfoilTable::Kind::C81, file_);
  }

private:
  static constexpr int kW = 7;        // field width
  static constexpr int kPerLine = 9;  // values per line after the 7-column lead
  static constexpr int kMinCounts[6] = {1, 2, 1, 2, 1, 2};
  static constexpr const char* kCountName[6] = {"NML", "NAL", "NMD", "NAD", "NMM", "NAM"};
  static constexpr const char* kCountWhat[6] = {"number of CL Mach numbers", "number of CL angles of attack",
                                                "number of CD Mach numbers", "number of CD angles of attack",
                                                "number of CM Mach numbers", "number of CM angles of attack"};

  [[noreturn]] void fail(int line, int col, const std::string& key, const std::string& msg,
                         const std::string& expected) const {
    throw InputError(file_, line, col, key, msg, expected);
  }

  void readLines() {
    // Size limit, binary bytes and line ends (CR, CRLF) as every table file (io/csv_table.hpp).
    const std::string text = readTableText(file_, "C81 file");
    std::size_t pos = 0;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      std::string s = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
      pos = nl == std::string::npos ? text.size() : nl + 1;
      const std::size_t tab = s.find('\t');
      if (tab != std::string::npos)
        fail(static_cast<int>(lines_.size()) + 1, static_cast<int>(tab) + 1, "",
             "tab character: C81 fields are fixed-width columns", "spaces, never tabs");
      lines_.push_back(std::move(s));
    }
    if (lines_.empty()) fail(1, 1, "", "the C81 file is empty", "a title and six counts in the first record");
  }

  // Characters [col0, col0 + n) of line (0-based), padded with blanks past its end.
  static std::string_view cols(const std::string& line, std::size_t col0, std::size_t n) {
    if (col0 >= line.size()) return {};
    return std::string_view(line).substr(col0, n);
  }
  static bool blank(std::string_view s) { return s.find_first_not_of(' ') == std::string_view::npos; }
  // Field `slot` (0 = columns 1-7, 1 = columns 8-14, ...).
  static std::string_view field(const std::string& line, int slot) {
    return cols(line, static_cast<std::size_t>(slot) * kW, kW);
  }
  static int fieldCol(int slot) { return slot * kW + 1; }
  static std::string colRange(int slot) {
    return "columns " + std::to_string(fieldCol(slot)) + "-" + std::to_string(fieldCol(slot) + kW - 1);
  }
  static int slotsIn(const std::string& line) { return static_cast<int>((line.size() + kW - 1) / kW); }
  static int nonBlankValueSlots(const std::string& line) {
    int n = 0;
    for (int s = 1; s < slotsIn(line); ++s)
      if (!blank(field(line, s))) ++n;
    return n;
  }
  static std::string quoted(std::string_view s) { return quoteText(trimmed(s)); }

  void readHeader() {
    const std::string& h = lines_[0];
    title_ = trimmed(cols(h, 0, 30));
    const std::string expected =
        "a 30-character title, then NML NAL NMD NAD NMM NAM as 2-digit integers in columns 31-42";
    for (int i = 0; i < 6; ++i) {
      const int col = 31 + 2 * i;
      const std::string key = kCountName[i];
      const std::string what = std::string(kCountName[i]) + " (" + kCountWhat[i] + ", columns " +
                               std::to_string(col) + "-" + std::to_string(col + 1) + ")";
      const std::string f = trimmed(cols(h, static_cast<std::size_t>(col) - 1, 2));
      if (f.empty()) fail(1, col, key, what + " is missing", expected);
      int v = 0;
      const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
      if (r.ec != std::errc() || r.ptr != f.data() + f.size())
        fail(1, col, key, what + " is not an integer: " + quoteText(f), expected);
      if (v < kMinCounts[i])
        fail(1, col, key, what + " is " + std::to_string(v), "at least " + std::to_string(kMinCounts[i]));
      count_[i] = v;
    }
    if (!blank(cols(h, 42, std::string::npos)))
      fail(1, 43, "", "unexpected text after the six counts: " + quoted(cols(h, 42, std::string::npos)),
           "nothing after column 42 (title A30, then six I2 counts)");
  }

  // Reads `want` values from consecutive lines: the first line's values start in slot first_slot (1) after
  // an alpha (first line of an alpha row) or a blank lead (Mach row), continuation lines have a blank lead.
  // `what` names the values in messages ("Mach numbers", "values (one per Mach number)").
  struct Value {
    double v;
    int line, col;
  };
  std::vector<Value> readValues(const std::string& key, int want, const std::string& what,
                                const std::string& context, const std::string& expected, bool first_is_row) {
    std::vector<Value> out;
    bool first = true;
    while (static_cast<int>(out.size()) < want) {
      const std::string found_prefix =
          context + "expected " + std::to_string(want) + " " + what + ", found " + std::to_string(out.size());
      if (next_ >= lines_.size())
        fail(static_cast<int>(lines_.size()), 1, key, found_prefix + " (the file ends)", expected);
      const std::string& line = lines_[next_];
      const int lineno = static_cast<int>(next_) + 1;
      if (!(first && first_is_row) && !blank(field(line, 0))) {
        if (first)  // a Mach row that starts with something in columns 1-7
          fail(lineno, 1, key,
               "the Mach row must leave columns 1-7 blank, found " + quoted(field(line, 0)) +
                   previousTableHint(),
               expected);
        fail(lineno, 1, key,
             found_prefix + " (line " + std::to_string(lineno) + " has " + quoted(field(line, 0)) +
                 " in columns 1-7, so it does not continue the previous line)",
             expected);
      }
      const int on_line = std::min(kPerLine, want - static_cast<int>(out.size()));
      for (int s = 1; s <= on_line; ++s) {
        const std::string_view f = field(line, s);
        if (blank(f)) {
          const int found = static_cast<int>(out.size()) - (s - 1) + nonBlankValueSlots(line);
          if (found >= want)
            fail(lineno, fieldCol(s), key,
                 context + "blank field in " + colRange(s) +
                     " (fields are 7 characters wide; is a value out of its columns?)",
                 expected);
          fail(lineno, fieldCol(s), key,
               context + "expected " + std::to_string(want) + " " + what + ", found " + std::to_string(found),
               expected);
        }
        const auto v = parseFortranNumber(f);
        if (!v)
          fail(lineno, fieldCol(s), key, context + quoted(f) + " in " + colRange(s) + " is not a number",
               "a number in a 7-character field, e.g. ' 0.1234' or '-0.1234'");
        out.push_back({*v, lineno, fieldCol(s)});
      }
      for (int s = on_line + 1; s < slotsIn(line); ++s) {
        if (blank(field(line, s))) continue;
        if (static_cast<int>(out.size()) == want)
          fail(lineno, fieldCol(s), key,
               context + "expected " + std::to_string(want) + " " + what +
                   ", found more: " + quoted(field(line, s)) + " in " + colRange(s),
               expected);
        fail(lineno, fieldCol(s), key,
             context + quoted(field(line, s)) + " in " + colRange(s) +
                 " is beyond column 70 (at most 9 values per line; continue on the next line, indented 7 "
                 "columns)",
             expected);
      }
      ++next_;
      first = false;
    }
    return out;
  }

  std::string previousTableHint() const {
    if (current_ == 0) return "";
    return "; does the " + std::string(kCoefName[current_ - 1]) + " table have more than " +
           std::string(kCountName[2 * current_ - 1]) + " = " + std::to_string(count_[2 * current_ - 1]) +
           " alpha rows?";
  }

  AirfoilTable::Grid readTable(int k) {
    current_ = k;
    const int nm = count_[2 * k], na = count_[2 * k + 1];
    const std::string key = std::string(kCoefName[k]) + " table";
    const std::string nm_name = kCountName[2 * k], na_name = kCountName[2 * k + 1];
    AirfoilTable::Grid g;

    // Mach row.
    const std::string mach_expected = nm_name + " = " + std::to_string(nm) +
                                      " Mach numbers (first record): 7 blank columns, then 9 fields of 7 "
                                      "characters per line, continued on lines indented 7 columns";
    const std::vector<Value> mach = readValues(key, nm, "Mach numbers", "", mach_expected, false);
    for (std::size_t i = 0; i < mach.size(); ++i) {
      if (mach[i].v < 0.0)
        fail(mach[i].line, mach[i].col, key, "Mach number " + num(mach[i].v) + " is negative", "Mach >= 0");
      if (i > 0 && !(mach[i].v > mach[i - 1].v))
        fail(mach[i].line, mach[i].col, key,
             "Mach numbers must increase: " + num(mach[i].v) + " after " + num(mach[i - 1].v),
             "strictly increasing Mach numbers");
      g.mach.push_back(mach[i].v);
    }

    // One row per angle of attack.
    const std::string row_expected = na_name + " = " + std::to_string(na) +
                                     " rows (first record), each: alpha in columns 1-7, then one value per "
                                     "Mach number, 9 per line, continued on lines indented 7 columns";
    std::vector<int> row_line;
    for (int i = 0; i < na; ++i) {
      const std::string found = "expected " + std::to_string(na) + " alpha rows, found " + std::to_string(i);
      if (next_ >= lines_.size())
        fail(static_cast<int>(lines_.size()), 1, key, found + " (the file ends)", row_expected);
      const std::string& line = lines_[next_];
      const int lineno = static_cast<int>(next_) + 1;
      const std::string_view af = field(line, 0);
      if (blank(af)) {
        std::string hint = " (line " + std::to_string(lineno) + " has no angle of attack in columns 1-7";
        if (k < 2) hint += "; it may be the " + std::string(kCoefName[k + 1]) + " Mach row";
        fail(lineno, 1, key, found + hint + ")", row_expected);
      }
      const auto alpha = parseFortranNumber(af);
      if (!alpha)
        fail(lineno, 1, key, "angle of attack " + quoted(af) + " in columns 1-7 is not a number",
             "alpha in degrees in a 7-character field, e.g. ' -180.0'");
      if (*alpha < -180.0 || *alpha > 180.0)
        fail(lineno, 1, key, "angle of attack " + num(*alpha) + " deg is outside -180..180",
             "-180 <= alpha <= 180 deg");
      if (!g.alpha_deg.empty() && !(*alpha > g.alpha_deg.back()))
        fail(lineno, 1, key,
             "angles of attack must increase: " + num(*alpha) + " after " + num(g.alpha_deg.back()),
             "strictly increasing alpha");
      const std::string context = "alpha = " + num(*alpha) + " deg row: ";
      const std::vector<Value> vals =
          readValues(key, nm, "values (one per Mach number)", context, row_expected, true);
      g.alpha_deg.push_back(*alpha);
      row_line.push_back(lineno);
      for (const Value& v : vals) g.values.push_back(v.v);
    }
    first_row_line_[k] = row_line.front();
    last_row_line_[k] = row_line.back();
    return g;
  }

  std::string file_;
  std::vector<std::string> lines_;
  std::size_t next_ = 1;  // index of the next line to read (line 0 is the header)
  std::string title_;
  int count_[6] = {0, 0, 0, 0, 0, 0};
  int current_ = 0;
  int first_row_line_[3] = {0, 0, 0}, last_row_line_[3] = {0, 0, 0};  // 1-based lines of each table's rows
};

}  // namespace

AirfoilTable readC81(const std::string& path) { return C81Reader(path).read(); }

// ------------------------------------------------------------------------------------------- CSV polar --

AirfoilTable readCsvPolar(const std::string& path) {
  const CsvTable t = readCsvTable(path);
  const std::string expected = "columns alpha_deg, cl, cd, cm and optionally mach";
  const auto fail = [&](int line, int col, const std::string& key, const std::string& msg,
                        const std::string& exp) { throw InputError(path, line, col, key, msg, exp); };
  const char* const allowed[] = {"alpha_deg", "cl", "cd", "cm", "mach"};
  for (std::size_t j = 0; j < t.columns.size(); ++j)
    if (std::find(std::begin(allowed), std::end(allowed), t.columns[j]) == std::end(allowed))
      fail(t.header_line, t.column_cols[j], t.columns[j], "unknown column " + quoteText(t.columns[j]),
           expected);
  for (const char* req : {"alpha_deg", "cl", "cd", "cm"})
    if (t.column(req) < 0) fail(t.header_line, 1, req, std::string("missing column '") + req + "'", expected);
  const std::size_t ia = static_cast<std::size_t>(t.column("alpha_deg"));
  const std::size_t ic[3] = {static_cast<std::size_t>(t.column("cl")),
                             static_cast<std::size_t>(t.column("cd")),
                             static_cast<std::size_t>(t.column("cm"))};
  const int im = t.column("mach");
  if (t.rows.empty()) fail(t.header_line, 1, "", "the polar has no rows", "at least 2 angles of attack");

  std::vector<double> alphas, machs;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double a = t.rows[r][ia];
    if (a < -180.0 || a > 180.0)
      fail(t.row_lines[r], t.cell_cols[r][ia], "alpha_deg",
           "angle of attack " + num(a) + " deg is outside -180..180", "-180 <= alpha_deg <= 180");
    alphas.push_back(a);
    if (im >= 0) {
      const double m = t.rows[r][static_cast<std::size_t>(im)];
      if (m < 0.0)
        fail(t.row_lines[r], t.cell_cols[r][static_cast<std::size_t>(im)], "mach",
             "Mach number " + num(m) + " is negative", "mach >= 0");
      machs.push_back(m);
    }
  }
  const auto sortUnique = [](std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  sortUnique(alphas);
  sortUnique(machs);
  if (alphas.size() < 2)
    fail(t.row_lines[0], t.cell_cols[0][ia], "alpha_deg",
         "only one angle of attack (" + num(alphas[0]) + " deg)", "at least 2 distinct alpha_deg values");

  const std::size_t nm = std::max<std::size_t>(1, machs.size());
  std::vector<int> row_of(alphas.size() * nm, -1);  // which row filled each grid point
  AirfoilTable::Grid g[3];
  for (auto& gk : g) gk.values.assign(row_of.size(), 0.0);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double a = t.rows[r][ia];
    const std::size_t ka =
        static_cast<std::size_t>(std::lower_bound(alphas.begin(), alphas.end(), a) - alphas.begin());
    std::size_t km = 0;
    if (im >= 0) {
      const double m = t.rows[r][static_cast<std::size_t>(im)];
      km = static_cast<std::size_t>(std::lower_bound(machs.begin(), machs.end(), m) - machs.begin());
    }
    const std::size_t slot = ka * nm + km;
    if (row_of[slot] >= 0)
      fail(t.row_lines[r], t.cell_cols[r][ia], "alpha_deg",
           "duplicate row: alpha_deg = " + num(a) +
               (im >= 0 ? " at mach = " + num(machs[km]) : std::string()) + " is also on line " +
               std::to_string(t.row_lines[static_cast<std::size_t>(row_of[slot])]),
           im >= 0 ? "each (mach, alpha_deg) pair once" : "each alpha_deg once");
    row_of[slot] = static_cast<int>(r);
    for (int k = 0; k < 3; ++k) g[k].values[slot] = t.rows[r][ic[k]];
  }
  if (im >= 0) {
    for (std::size_t km = 0; km < nm; ++km)
      for (std::size_t ka = 0; ka < alphas.size(); ++ka) {
        if (row_of[ka * nm + km] >= 0) continue;
        // Point at the first row of this Mach number and at a row that has the missing alpha.
        int first_row = -1, other_row = -1;
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
          if (first_row < 0 && t.rows[r][static_cast<std::size_t>(im)] == machs[km])
            first_row = static_cast<int>(r);
          if (other_row < 0 && t.rows[r][ia] == alphas[ka]) other_row = static_cast<int>(r);
        }
        const std::size_t fr = static_cast<std::size_t>(first_row),
                          orow = static_cast<std::size_t>(other_row);
        fail(t.row_lines[fr], t.cell_cols[fr][static_cast<std::size_t>(im)], "mach",
             "mach = " + num(machs[km]) + " has no row for alpha_deg = " + num(alphas[ka]) +
                 " (given for mach = " + num(t.rows[orow][static_cast<std::size_t>(im)]) + " on line " +
                 std::to_string(t.row_lines[orow]) + ")",
             "the same angles of attack for every Mach number (a rectangular grid)");
      }
  }
  for (auto& gk : g) {
    gk.mach = machs;
    gk.alpha_deg = alphas;
  }
  return AirfoilTable::fromGrids(std::filesystem::path(path).stem().string(), std::move(g[0]),
                                 std::move(g[1]), std::move(g[2]), AirfoilTable::Kind::CsvPolar, path);
}

// ------------------------------------------------------------------------------------------------ writer --

void writeTable(std::ostream& out, const AirfoilTable& t) {
  using Kind = AirfoilTable::Kind;
  out << "# rotorsim airfoil table: the table actually used (reads back as a CSV polar)\n";
  out << "# name: " << t.name() << "\n";
  switch (t.kind()) {
    case Kind::C81: out << "# source: C81 file " << t.source() << "\n"; break;
    case Kind::CsvPolar: out << "# source: CSV polar " << t.source() << "\n"; break;
    case Kind::Grids:
      out << "# source: tabulated grids" << (t.source().empty() ? "" : " " + t.source()) << "\n";
      break;
    case Kind::Linear: out << "# source: linear model\n"; break;
  }
  out << "# alpha is wrapped to [-180, 180) deg before lookup; cm is about the quarter chord, positive nose "
         "up\n";
  if (t.kind() == Kind::Linear) {
    const auto& l = t.linear();
    out << "# cl = cl_alpha_per_rad * (alpha - alpha0), cd = cd0, cm = cm0, with cl_alpha_per_rad = "
        << num(l.cl_alpha_per_rad) << ", alpha0_deg = " << num(l.alpha0_rad * 180.0 / kPi)
        << ", cd0 = " << num(l.cd0) << ", cm0 = " << num(l.cm0) << "\n";
    out << "# reverse flow (|alpha| > 90 deg): cl = cl_alpha_per_rad * (alpha -+ 180 deg + alpha0); no "
           "stall; "
           "rows: the formula at -180, 0, 180 deg and on both sides of +-90 deg (1e-4 deg apart)\n";
    out << "alpha_deg,cl,cd,cm\n";
    const double a = l.cl_alpha_per_rad, a0 = l.alpha0_rad;
    const auto cl = [&](double deg_) {
      const double x = degToRad(deg_);
      return std::abs(deg_) > 90.0 ? a * (x - std::copysign(kPi, x) + a0) : a * (x - a0);
    };
    for (double d : {-180.0, -90.0001, -89.9999, 0.0, 89.9999, 90.0001, 180.0})
      out << num(d) << "," << num(d == 180.0 ? cl(-180.0) : cl(d)) << "," << num(l.cd0) << "," << num(l.cm0)
          << "\n";
    return;
  }

  const AirfoilTable::Grid* g[3] = {&t.cl_grid(), &t.cd_grid(), &t.cm_grid()};
  std::vector<double> machs, alphas;
  for (int k = 0; k < 3; ++k) {
    const auto& gk = *g[k];
    out << "# " << kCoefName[k] << ": " << gk.alpha_deg.size() << " angles of attack "
        << num(gk.alpha_deg.front()) << ".." << num(gk.alpha_deg.back()) << " deg, ";
    if (gk.mach.size() > 1)
      out << gk.mach.size() << " Mach numbers, Mach clamped to [" << num(gk.mach.front()) << ", "
          << num(gk.mach.back()) << "]\n";
    else if (gk.mach.size() == 1)
      out << "one Mach number (" << num(gk.mach.front()) << "), Mach-independent\n";
    else
      out << "Mach-independent\n";
    machs.insert(machs.end(), gk.mach.begin(), gk.mach.end());
    alphas.insert(alphas.end(), gk.alpha_deg.begin(), gk.alpha_deg.end());
  }
  std::sort(machs.begin(), machs.end());
  machs.erase(std::unique(machs.begin(), machs.end()), machs.end());
  std::sort(alphas.begin(), alphas.end());
  alphas.erase(std::unique(alphas.begin(), alphas.end()), alphas.end());

  // Samples of the flat-plate fallback: band edges and at most every kFallbackSampleDeg across each gap, plus
  // +-180.
  std::vector<double> extra;
  for (int k = 0; k < 3; ++k) {
    const auto& gk = *g[k];
    if (coversCircle(gk)) continue;
    const double lo = gk.alpha_deg.front(), hi = gk.alpha_deg.back();
    const double gap = lo + 360.0 - hi;
    const double width = std::min(AirfoilTable::kFlatPlateBlendDeg, 0.5 * gap);  // blendWidth, in deg
    out << "# " << kCoefName[k] << ": outside " << num(lo) << ".." << num(hi)
        << " deg, blended linearly over " << num(width) << " deg into the flat plate ";
    if (k == 0) out << "cl = sin(2 alpha)\n";
    if (k == 1)
      out << "cd = cd_min + 2 sin(alpha)^2, cd_min = "
          << num(*std::min_element(gk.values.begin(), gk.values.end())) << "\n";
    if (k == 2) out << "cm = -0.5 sin(alpha)\n";
    const auto put = [&](double a) { extra.push_back(a > 180.0 ? a - 360.0 : a); };
    put(hi + width);
    put(lo + 360.0 - width);
    const int n = static_cast<int>(std::ceil(gap / kFallbackSampleDeg));
    for (int i = 1; i < n; ++i) put(hi + gap * i / n);
    extra.push_back(-180.0);
    extra.push_back(180.0);
  }
  if (!extra.empty()) {
    out << "# rows outside the tabulated range sample the fallback (linear interpolation between them)\n";
    for (double a : extra) {
      const bool near =
          std::any_of(alphas.begin(), alphas.end(), [&](double b) { return std::abs(a - b) < 1e-6; });
      if (!near) alphas.push_back(a);
    }
    std::sort(alphas.begin(), alphas.end());
  }

  const bool with_mach = !machs.empty();
  out << (with_mach ? "mach,alpha_deg,cl,cd,cm\n" : "alpha_deg,cl,cd,cm\n");
  const std::vector<double> mach_rows = with_mach ? machs : std::vector<double>{0.0};
  for (double m : mach_rows)
    for (double a : alphas) {
      const AirfoilTable::Coefficients c = t.sampleUnwrapped(degToRad(a), m).value;
      if (with_mach) out << num(m) << ",";
      out << num(a) << "," << num(c.cl) << "," << num(c.cd) << "," << num(c.cm) << "\n";
    }
}

void writeAirfoils(std::ostream& out, const AirfoilDistribution& airfoils) {
  for (std::size_t k = 0; k < airfoils.size(); ++k) {
    if (airfoils.size() > 1) out << "# station r_m = " << airfoils.radius(k) << "\n";
    writeTable(out, airfoils.table(k));
  }
}

}  // namespace rotorsim
