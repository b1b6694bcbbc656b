// rotorsim_compare_outputs: compares a rotorsim output folder with a stored reference folder
// (tests/data/reference/<case>/, label regression; tests/data/reference/README.md).
//
//   rotorsim_compare_outputs --tolerances FILE [--case NAME] [--quiet] REFERENCE_DIR OUTPUT_DIR
//   rotorsim_compare_outputs --tolerances FILE --extract-scalars RUN_YAML      (CSV on stdout)
//
// Every *.csv of REFERENCE_DIR must exist in OUTPUT_DIR with every reference column (the output may have
// extra files and extra columns: additions are allowed by the output contract). Rows are matched by the key
// columns the tolerance file names for that file (numeric keys to 1e-9 relative), so a decimated reference
// (a "# reference subset" comment with the full file's row count) is compared with the matching rows of a
// full output. Each numeric cell must satisfy |output - reference| <= abs + rel * scale, where scale is the
// largest |reference value| of the cell's column (or of its column group and row group, see the tolerance
// file); other cells must be equal as text. run_scalars.csv (selected scalars of run.yaml, written by
// --extract-scalars) is compared with the output's run.yaml.
//
// Each file's line says "identical" when every compared cell's text is equal (a bit-identical output),
// else how many cells differ and the largest difference/tolerance.
// Exit status: 0 all within tolerance, 1 differences (each failing column reported with its worst row),
// 2 bad arguments, unreadable files or an invalid tolerance file.
//
// Standard library and yaml-cpp only: it must not depend on rotorsim's library, whose redesign it checks.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr const char* kScalarsFile = "run_scalars.csv";
// numeric key columns (time_s, r_m, ...) match to this relative tolerance, plus the absolute one (time 0)
constexpr double kKeyRelTol = 1e-9;
constexpr double kKeyAbsTol = 1e-12;

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool parseNumber(const std::string& text, double& value) {
  const std::string s = trim(text);
  if (s.empty()) return false;
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// '*' matches any run of characters (also '.', '[', ']'), '?' any one character.
bool globMatch(const std::string& pattern, const std::string& text) {
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p, ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++, mark = t;
    } else if (star != std::string::npos) {
      p = star + 1, t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::string formatNumber(double v, int digits = 6) {
  std::ostringstream o;
  o << std::setprecision(digits) << v;
  return o.str();
}

// ---- CSV ------------------------------------------------------------------------------------------------

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"', ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(trim(cell)), cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos && s == trim(s) && !s.empty()) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

struct Table {
  std::string name;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::optional<std::size_t> full_rows;  // a reference subset: the row count of the full file

  int column(const std::string& c) const {
    const auto it = std::find(header.begin(), header.end(), c);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
};

// "# reference subset: ...; full file: 20010 data rows ..." (scripts/update_reference_outputs.sh)
std::optional<std::size_t> parseSubsetComment(const std::string& line) {
  if (line.find("reference subset") == std::string::npos) return std::nullopt;
  const std::string tag = "full file: ";
  const auto p = line.find(tag);
  if (p == std::string::npos) return std::nullopt;
  return static_cast<std::size_t>(std::strtoull(line.c_str() + p + tag.size(), nullptr, 10));
}

Table readCsv(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open " + path.string());
  Table t;
  t.name = path.filename().string();
  std::string line;
  std::size_t lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string s = trim(line);
    if (s.empty()) continue;
    if (s[0] == '#') {
      if (auto n = parseSubsetComment(s)) t.full_rows = n;
      continue;
    }
    auto cells = splitCsvLine(s);
    if (t.header.empty()) {
      t.header = std::move(cells);
      continue;
    }
    if (cells.size() != t.header.size())
      throw Error(path.string() + ":" + std::to_string(lineNo) + ": " + std::to_string(cells.size()) +
                  " cells, the header has " + std::to_string(t.header.size()));
    t.rows.push_back(std::move(cells));
  }
  if (t.header.empty()) throw Error(path.string() + ": no header row");
  return t;
}

// ---- run.yaml scalars -----------------------------------------------------------------------------------

// Every scalar leaf of a YAML document, keyed by its path: "periodic.pitch_link_force_N.mean",
// "trim.jacobian[1][2]".
void flatten(const YAML::Node& n, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      flatten(kv.second, prefix.empty() ? k : prefix + "." + k, out);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) flatten(n[i], prefix + "[" + std::to_string(i) + "]", out);
  } else if (n.IsScalar()) {
    out.emplace_back(prefix, n.Scalar());
  } else {
    out.emplace_back(prefix, "");
  }
}

Table scalarsTable(const fs::path& runYaml) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(runYaml.string());
  } catch (const YAML::Exception& e) {
    throw Error(runYaml.string() + ": " + e.what());
  }
  std::vector<std::pair<std::string, std::string>> leaves;
  flatten(doc, "", leaves);
  Table t;
  t.name = kScalarsFile;
  t.header = {"key", "value"};
  for (auto& [k, v] : leaves) t.rows.push_back({k, v});
  return t;
}

// ---- tolerance file -------------------------------------------------------------------------------------

struct Tolerance {
  double rel = 0.0;
  double abs = 0.0;
  bool skip = false;
};

void checkKeys(const YAML::Node& n, const std::set<std::string>& allowed, const std::string& where) {
  if (!n) return;
  if (!n.IsMap()) throw Error("tolerance file: " + where + ": expected a mapping");
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw Error("tolerance file: " + where + ": unknown key '" + k + "' (expected one of " + list + ")");
    }
  }
}

const std::set<std::string> kToleranceKeys = {"rel", "abs", "skip"};
const std::set<std::string> kLayerKeys = {"rel", "abs", "skip", "columns", "rows"};
const std::set<std::string> kFileKeys = {"rel",  "abs",      "skip",       "columns",       "rows",
                                         "keys", "scale_by", "scale_rows", "scale_columns", "extract"};

// rel, abs, skip of a layer (which may hold other keys too)
void applyOwnTolerance(const YAML::Node& n, Tolerance& t) {
  if (n["rel"]) t.rel = n["rel"].as<double>();
  if (n["abs"]) t.abs = n["abs"].as<double>();
  if (n["skip"]) t.skip = n["skip"].as<bool>();
}

// a tolerance entry: only rel, abs, skip
void applyTolerance(const YAML::Node& n, Tolerance& t, const std::string& where) {
  checkKeys(n, kToleranceKeys, where);
  try {
    applyOwnTolerance(n, t);
  } catch (const YAML::Exception& e) {
    throw Error("tolerance file: " + where + ": " + e.what());
  }
}

std::vector<std::string> stringList(const YAML::Node& n, const std::string& where) {
  std::vector<std::string> v;
  if (!n) return v;
  if (!n.IsSequence()) throw Error("tolerance file: " + where + ": expected a list");
  for (const auto& e : n) v.push_back(e.as<std::string>());
  return v;
}

using NamedGlobs = std::vector<std::pair<std::string, std::vector<std::string>>>;

NamedGlobs namedGlobs(const YAML::Node& n, const std::string& where) {
  NamedGlobs v;
  if (!n) return v;
  if (!n.IsMap()) throw Error("tolerance file: " + where + ": expected a mapping of name: [patterns]");
  for (const auto& kv : n) {
    const std::string name = kv.first.as<std::string>();
    v.emplace_back(name, stringList(kv.second, where + "." + name));
  }
  return v;
}

// The rules for one file of one case: its key columns, how the scales are grouped, and the tolerance
// layers in the order they apply (later wins): default; files.<pattern> matching the file (document
// order); cases.<case>; cases.<case>.files.<pattern>. Within a layer: its own rel/abs/skip, then its
// columns.<pattern> entries matching the column, then its rows.<pattern> entries matching the row label
// (the first key column's text).
struct FileRules {
  std::vector<std::string> keys;
  std::vector<std::string> scale_by;
  NamedGlobs scale_rows;
  NamedGlobs scale_columns;
  std::vector<std::pair<YAML::Node, std::string>> layers;
  bool has_row_rules = false;

  Tolerance tolerance(const std::string& column, const std::string& rowLabel) const {
    Tolerance t;
    for (const auto& [layer, where] : layers) {
      applyOwnTolerance(layer, t);
      if (const auto cols = layer["columns"])
        for (const auto& kv : cols)
          if (globMatch(kv.first.as<std::string>(), column))
            applyTolerance(kv.second, t, where + ".columns." + kv.first.as<std::string>());
      if (const auto rows = layer["rows"])
        for (const auto& kv : rows)
          if (globMatch(kv.first.as<std::string>(), rowLabel))
            applyTolerance(kv.second, t, where + ".rows." + kv.first.as<std::string>());
    }
    return t;
  }
};

class Rules {
public:
  explicit Rules(const fs::path& file) : path_(file.string()) {
    try {
      root_ = YAML::LoadFile(path_);
    } catch (const YAML::Exception& e) {
      throw Error(path_ + ": " + e.what());
    }
    const YAML::Node& r = root_;  // const: operator[] must not insert
    checkKeys(r, {"default", "files", "cases"}, "top level");
    checkKeys(r["default"], kToleranceKeys, "default");
    if (r["files"])
      for (const auto& kv : r["files"])
        checkKeys(kv.second, kFileKeys, "files." + kv.first.as<std::string>());
    if (r["cases"])
      for (const auto& kv : r["cases"]) {
        const std::string c = "cases." + kv.first.as<std::string>();
        auto allowed = kLayerKeys;
        allowed.insert("files");
        checkKeys(kv.second, allowed, c);
        if (kv.second["files"])
          for (const auto& f : kv.second["files"])
            checkKeys(f.second, kLayerKeys, c + ".files." + f.first.as<std::string>());
      }
    // every tolerance value must parse
    if (r["files"])
      for (const auto& kv : r["files"]) validateLayer(kv.second, "files." + kv.first.as<std::string>());
    if (r["cases"])
      for (const auto& kv : r["cases"]) {
        validateLayer(kv.second, "cases." + kv.first.as<std::string>());
        if (kv.second["files"])
          for (const auto& f : kv.second["files"])
            validateLayer(f.second,
                          "cases." + kv.first.as<std::string>() + ".files." + f.first.as<std::string>());
      }
  }

  const YAML::Node& root() const { return root_; }

  FileRules forFile(const std::string& caseName, const std::string& file) const {
    FileRules r;
    if (root_["default"]) r.layers.emplace_back(root_["default"], "default");
    if (const auto files = root_["files"])
      for (const auto& kv : files) {
        const std::string pattern = kv.first.as<std::string>();
        if (!globMatch(pattern, file)) continue;
        const std::string where = "files." + pattern;
        const YAML::Node& f = kv.second;
        if (f["keys"]) r.keys = stringList(f["keys"], where + ".keys");
        if (f["scale_by"]) r.scale_by = stringList(f["scale_by"], where + ".scale_by");
        if (f["scale_rows"]) r.scale_rows = namedGlobs(f["scale_rows"], where + ".scale_rows");
        if (f["scale_columns"]) r.scale_columns = namedGlobs(f["scale_columns"], where + ".scale_columns");
        r.layers.emplace_back(f, where);
      }
    if (!caseName.empty() && root_["cases"] && root_["cases"][caseName]) {
      const YAML::Node c = root_["cases"][caseName];
      r.layers.emplace_back(c, "cases." + caseName);
      if (const auto files = c["files"])
        for (const auto& kv : files)
          if (globMatch(kv.first.as<std::string>(), file))
            r.layers.emplace_back(kv.second, "cases." + caseName + ".files." + kv.first.as<std::string>());
    }
    for (const auto& [layer, where] : r.layers)
      if (layer["rows"]) r.has_row_rules = true;
    return r;
  }

private:
  void validateLayer(const YAML::Node& layer, const std::string& where) const {
    Tolerance t;
    try {
      applyOwnTolerance(layer, t);
    } catch (const YAML::Exception& e) {
      throw Error("tolerance file: " + where + ": " + e.what());
    }
    for (const char* sub : {"columns", "rows"})
      if (layer[sub]) {
        if (!layer[sub].IsMap()) throw Error("tolerance file: " + where + "." + sub + ": expected a mapping");
        for (const auto& kv : layer[sub])
          applyTolerance(kv.second, t, where + "." + sub + "." + kv.first.as<std::string>());
      }
  }

  std::string path_;
  YAML::Node root_;
};

// ---- comparison -----------------------------------------------------------------------------------------

struct Cell {
  bool numeric = false;
  double value = 0.0;
};

Cell cellOf(const std::string& s) {
  Cell c;
  c.numeric = parseNumber(s, c.value);
  return c;
}

bool keyCellsMatch(const std::string& a, const std::string& b) {
  if (a == b) return true;
  double x = 0, y = 0;
  if (!parseNumber(a, x) || !parseNumber(b, y)) return false;
  return std::abs(x - y) <= kKeyAbsTol + kKeyRelTol * std::max(std::abs(x), std::abs(y));
}

// Output rows sorted by their key tuple, for a tolerant search of each reference key.
class KeyIndex {
public:
  KeyIndex(const Table& t, const std::vector<int>& cols) : t_(t), cols_(cols) {
    order_.resize(t.rows.size());
    for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
    first_.resize(t.rows.size());
    firstNumeric_ = !cols.empty();
    for (std::size_t i = 0; i < t.rows.size() && firstNumeric_; ++i)
      firstNumeric_ = parseNumber(t.rows[i][cols[0]], first_[i]);
    std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return lessFirst(a, b); });
  }

  // The row whose key cells match (numerically to 1e-9 relative), or -1.
  long find(const std::vector<std::string>& keyCells) const {
    if (cols_.empty()) return -1;
    auto lo = order_.begin(), hi = order_.end();
    double v = 0;
    if (firstNumeric_ && parseNumber(keyCells[0], v)) {
      const double tol = kKeyAbsTol + kKeyRelTol * std::abs(v);
      lo = std::lower_bound(order_.begin(), order_.end(), v - tol,
                            [&](std::size_t r, double x) { return first_[r] < x; });
      hi =
          std::upper_bound(lo, order_.end(), v + tol, [&](double x, std::size_t r) { return x < first_[r]; });
    } else if (!firstNumeric_) {
      lo = std::lower_bound(order_.begin(), order_.end(), keyCells[0],
                            [&](std::size_t r, const std::string& x) { return t_.rows[r][cols_[0]] < x; });
      hi = std::upper_bound(lo, order_.end(), keyCells[0],
                            [&](const std::string& x, std::size_t r) { return x < t_.rows[r][cols_[0]]; });
    } else {
      return -1;
    }
    for (auto it = lo; it != hi; ++it) {
      bool all = true;
      for (std::size_t k = 0; k < cols_.size() && all; ++k)
        all = keyCellsMatch(t_.rows[*it][cols_[k]], keyCells[k]);
      if (all) return static_cast<long>(*it);
    }
    return -1;
  }

private:
  bool lessFirst(std::size_t a, std::size_t b) const {
    if (firstNumeric_) return first_[a] < first_[b];
    return t_.rows[a][cols_[0]] < t_.rows[b][cols_[0]];
  }
  const Table& t_;
  std::vector<int> cols_;
  std::vector<std::size_t> order_;
  std::vector<double> first_;
  bool firstNumeric_ = false;
};

struct ColumnResult {
  std::size_t compared = 0;
  std::size_t failed = 0;
  double worst_ratio = -1.0;  // |difference| / tolerance of the worst cell (inf for a text mismatch)
  std::size_t worst_row = 0;  // reference row
  std::string worst_ref, worst_out;
  double worst_diff = 0, worst_tol = 0, worst_scale = 0;
  Tolerance worst_spec;
  bool text = false;  // the worst cell was compared as text
};

class Comparison {
public:
  Comparison(const Rules& rules, std::string caseName, bool quiet)
      : rules_(rules), case_(std::move(caseName)), quiet_(quiet) {}

  int run(const fs::path& refDir, const fs::path& outDir) {
    if (!fs::is_directory(refDir)) {
      fail("reference folder " + refDir.string() +
           " does not exist (new case? regenerate: bash scripts/update_reference_outputs.sh)");
      return finish();
    }
    if (!fs::is_directory(outDir)) {
      fail("output folder " + outDir.string() + " does not exist (did the case run?)");
      return finish();
    }
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(refDir))
      if (e.is_regular_file() && e.path().extension() == ".csv") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) fail("reference folder " + refDir.string() + " holds no *.csv");
    for (const auto& f : files) compareFile(f, outDir);
    return finish();
  }

private:
  void fail(const std::string& msg) {
    ++failures_;
    std::cout << "FAIL " << msg << "\n";
  }

  int finish() {
    std::cout << (failures_ ? "FAILED: " : "passed: ") << files_ << " reference files (" << identical_
              << " identical), " << values_ << " values compared";
    if (failures_) std::cout << "; " << failures_ << " failures (above)";
    std::cout << "\n";
    return failures_ ? 1 : 0;
  }

  void compareFile(const fs::path& refPath, const fs::path& outDir) {
    ++files_;
    const std::string name = refPath.filename().string();
    Table ref = readCsv(refPath);
    Table out;
    const fs::path outPath = outDir / name;
    bool fromRunYaml = false;  // run_scalars.csv against run.yaml, which has many more leaves than selected
    if (name == kScalarsFile && !fs::exists(outPath)) {
      fromRunYaml = true;
      const fs::path runYaml = outDir / "run.yaml";
      if (!fs::exists(runYaml)) return fail(name + ": the output has no run.yaml");
      out = scalarsTable(runYaml);
    } else if (!fs::exists(outPath)) {
      return fail(name + ": missing from the output folder");
    } else {
      out = readCsv(outPath);
    }
    const FileRules rules = rules_.forFile(case_, name);

    std::size_t before = failures_;
    // columns
    std::vector<int> outCol(ref.header.size(), -1);
    for (std::size_t c = 0; c < ref.header.size(); ++c) {
      outCol[c] = out.column(ref.header[c]);
      if (outCol[c] < 0) fail(name + ": column " + ref.header[c] + " missing from the output");
    }
    // rows: count, then match by key
    std::vector<int> refKeys, outKeys;
    for (const auto& k : rules.keys) {
      const int rk = ref.column(k), ok = out.column(k);
      if (rk < 0) throw Error("tolerance file: key column " + k + " of " + name + " is not in the reference");
      if (ok < 0) return fail(name + ": key column " + k + " missing from the output");
      refKeys.push_back(rk), outKeys.push_back(ok);
    }
    const std::size_t expectRows = ref.full_rows.value_or(ref.rows.size());
    const bool bothSubsets = ref.full_rows && out.full_rows && *ref.full_rows == *out.full_rows;
    if (!fromRunYaml && out.rows.size() != expectRows && !(bothSubsets && out.rows.size() == ref.rows.size()))
      fail(name + ": " + std::to_string(out.rows.size()) + " data rows, the reference's full file has " +
           std::to_string(expectRows));

    std::vector<long> match(ref.rows.size(), -1);
    std::size_t missing = 0;
    std::string missingKeys;
    if (refKeys.empty()) {
      if (ref.full_rows) throw Error(name + ": a reference subset needs key columns in the tolerance file");
      for (std::size_t r = 0; r < ref.rows.size(); ++r) match[r] = r < out.rows.size() ? long(r) : -1;
    } else {
      const KeyIndex index(out, outKeys);
      std::map<long, std::size_t> used;
      for (std::size_t r = 0; r < ref.rows.size(); ++r) {
        std::vector<std::string> kc;
        for (int k : refKeys) kc.push_back(ref.rows[r][k]);
        match[r] = index.find(kc);
        if (match[r] < 0) {
          if (missing++ < 3) missingKeys += (missingKeys.empty() ? "" : "; ") + rowKey(ref, refKeys, r);
        } else if (auto [it, fresh] = used.emplace(match[r], r); !fresh) {
          throw Error(name + ": reference rows " + rowKey(ref, refKeys, it->second) + " and " +
                      rowKey(ref, refKeys, r) + " match the same output row: the key columns (" +
                      join(rules.keys) + ") do not identify a row");
        }
      }
    }
    if (missing)
      fail(name + ": " + std::to_string(missing) + " reference rows have no output row with the same key (" +
           join(rules.keys) + "), e.g. " + missingKeys);

    // scales: the largest |reference value| over the row group x column group of each cell
    std::vector<std::string> rowGroup(ref.rows.size());
    std::vector<int> scaleByCols;
    for (const auto& c : rules.scale_by) {
      const int i = ref.column(c);
      if (i < 0)
        throw Error("tolerance file: scale_by column " + c + " of " + name + " is not in the reference");
      scaleByCols.push_back(i);
    }
    std::map<std::string, std::string> rowsGroupOf;  // first key text -> its scale_rows group ("" if none)
    for (std::size_t r = 0; r < ref.rows.size(); ++r) {
      const std::string label = refKeys.empty() ? std::string() : ref.rows[r][refKeys[0]];
      auto [it, fresh] = rowsGroupOf.try_emplace(label);
      if (fresh)
        for (const auto& [gname, globs] : rules.scale_rows)
          if (it->second.empty() &&
              std::any_of(globs.begin(), globs.end(), [&](auto& p) { return globMatch(p, label); }))
            it->second = "rows:" + gname;
      std::string g = it->second;
      if (g.empty())
        for (int c : scaleByCols) g += ref.rows[r][c] + "\x1f";
      rowGroup[r] = g;
    }
    std::vector<std::string> colGroup(ref.header.size());
    for (std::size_t c = 0; c < ref.header.size(); ++c) {
      colGroup[c] = "col:" + ref.header[c];
      for (const auto& [gname, globs] : rules.scale_columns)
        if (std::any_of(globs.begin(), globs.end(), [&](auto& p) { return globMatch(p, ref.header[c]); })) {
          colGroup[c] = "group:" + gname;
          break;
        }
    }
    std::map<std::pair<std::string, std::string>, double> scale;
    for (std::size_t r = 0; r < ref.rows.size(); ++r)
      for (std::size_t c = 0; c < ref.header.size(); ++c) {
        const Cell v = cellOf(ref.rows[r][c]);
        double& s = scale[{rowGroup[r], colGroup[c]}];
        if (v.numeric && std::isfinite(v.value)) s = std::max(s, std::abs(v.value));
      }

    // values
    std::size_t compared = 0, changed = 0;  // changed: cells whose text differs
    double fileWorst = 0;
    std::string fileWorstColumn;
    const std::set<int> keySet(refKeys.begin(), refKeys.end());
    for (std::size_t c = 0; c < ref.header.size(); ++c) {
      if (outCol[c] < 0 || keySet.count(static_cast<int>(c))) continue;
      ColumnResult res;
      const Tolerance colTol = rules.tolerance(ref.header[c], "");
      std::map<std::string, Tolerance> rowTol;  // with row rules: the tolerance per first key text
      for (std::size_t r = 0; r < ref.rows.size(); ++r) {
        if (match[r] < 0) continue;
        Tolerance tol = colTol;
        if (rules.has_row_rules) {
          const std::string label = refKeys.empty() ? std::string() : ref.rows[r][refKeys[0]];
          auto [it, fresh] = rowTol.try_emplace(label);
          if (fresh) it->second = rules.tolerance(ref.header[c], label);
          tol = it->second;
        }
        if (tol.skip) continue;
        const std::string& a = ref.rows[r][c];
        const std::string& b =
            out.rows[static_cast<std::size_t>(match[r])][static_cast<std::size_t>(outCol[c])];
        ++res.compared;
        if (a != b) ++changed;
        const Cell x = cellOf(a), y = cellOf(b);
        double ratio = 0, diff = 0, allowed = 0, sc = 0;
        bool text = false;
        if (x.numeric && y.numeric) {
          sc = scale[{rowGroup[r], colGroup[c]}];
          allowed = tol.abs + tol.rel * sc;
          if (std::isnan(x.value) || std::isnan(y.value) || std::isinf(x.value) || std::isinf(y.value)) {
            const bool same = (std::isnan(x.value) && std::isnan(y.value)) || x.value == y.value;
            diff = same ? 0 : std::numeric_limits<double>::infinity();
          } else {
            diff = std::abs(y.value - x.value);
          }
          ratio = diff == 0 ? 0 : (allowed > 0 ? diff / allowed : std::numeric_limits<double>::infinity());
          if (diff > allowed) ++res.failed;
        } else {
          text = true;
          if (a != b) ++res.failed, ratio = std::numeric_limits<double>::infinity();
        }
        if (ratio > res.worst_ratio) {
          res.worst_ratio = ratio, res.worst_row = r, res.worst_ref = a, res.worst_out = b;
          res.worst_diff = diff, res.worst_tol = allowed, res.worst_scale = sc, res.worst_spec = tol;
          res.text = text;
        }
      }
      compared += res.compared;
      if (res.worst_ratio > fileWorst) fileWorst = res.worst_ratio, fileWorstColumn = ref.header[c];
      if (res.failed) report(name, ref, refKeys, ref.header[c], res);
    }
    values_ += compared;
    if (failures_ == before && changed == 0) ++identical_;
    if (!quiet_ && failures_ == before) {
      std::string verdict = "identical";  // every cell's text equal: bit-identical output
      if (changed && fileWorst == 0) verdict = std::to_string(changed) + " differ as text, numerically equal";
      if (changed && fileWorst > 0)
        verdict = std::to_string(changed) + " differ, largest difference/tolerance " +
                  formatNumber(fileWorst, 3) + " (" + fileWorstColumn + ")";
      std::cout << "ok   " << name << ": " << ref.rows.size() << " rows"
                << (ref.full_rows ? " (subset of " + std::to_string(*ref.full_rows) + ")" : std::string())
                << ", " << compared << " values; " << verdict << "\n";
    }
  }

  void report(const std::string& file, const Table& ref, const std::vector<int>& keys,
              const std::string& column, const ColumnResult& r) {
    ++failures_;
    std::ostringstream o;
    o << "FAIL " << file << " column " << column << ": " << r.failed << " of " << r.compared
      << " values outside the tolerance; worst at " << rowKey(ref, keys, r.worst_row) << ": reference "
      << r.worst_ref << ", output " << r.worst_out;
    if (r.text) {
      o << " (compared as text)";
    } else {
      o << ", difference " << formatNumber(r.worst_diff, 3) << ", tolerance " << formatNumber(r.worst_tol, 3)
        << " (abs " << formatNumber(r.worst_spec.abs, 3) << " + rel " << formatNumber(r.worst_spec.rel, 3)
        << " x scale " << formatNumber(r.worst_scale, 6) << ")";
    }
    std::cout << o.str() << "\n";
  }

  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& e : v) s += (s.empty() ? "" : ", ") + e;
    return s;
  }

  static std::string rowKey(const Table& t, const std::vector<int>& keys, std::size_t r) {
    if (keys.empty()) return "data row " + std::to_string(r + 1);
    std::string s;
    for (int k : keys) s += (s.empty() ? "" : ", ") + t.header[k] + "=" + t.rows[r][k];
    return s;
  }

  const Rules& rules_;
  std::string case_;
  bool quiet_;
  std::size_t failures_ = 0, files_ = 0, values_ = 0, identical_ = 0;
};

// --extract-scalars: the run.yaml leaves selected by files."run_scalars.csv".extract.{include, exclude}
int extractScalars(const Rules& rules, const fs::path& runYaml) {
  const YAML::Node f = rules.root()["files"] ? rules.root()["files"][kScalarsFile] : YAML::Node();
  if (!f || !f["extract"]) throw Error("tolerance file: files.\"run_scalars.csv\".extract is missing");
  checkKeys(f["extract"], {"include", "exclude"}, "files.run_scalars.csv.extract");
  const auto include = stringList(f["extract"]["include"], "extract.include");
  const auto exclude = stringList(f["extract"]["exclude"], "extract.exclude");
  const Table all = scalarsTable(runYaml);
  std::cout << "key,value\n";
  for (const auto& row : all.rows) {
    auto matches = [&](const std::vector<std::string>& globs) {
      return std::any_of(globs.begin(), globs.end(),
                         [&](const std::string& p) { return globMatch(p, row[0]); });
    };
    if (matches(include) && !matches(exclude)) std::cout << csvCell(row[0]) << "," << csvCell(row[1]) << "\n";
  }
  return 0;
}

int usage() {
  std::cerr << "usage: rotorsim_compare_outputs --tolerances FILE [--case NAME] [--quiet] REFERENCE_DIR "
               "OUTPUT_DIR\n"
               "       rotorsim_compare_outputs --tolerances FILE --extract-scalars RUN_YAML\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string tolerances, caseName, extract;
  bool quiet = false, caseGiven = false;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw Error(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--tolerances") {
        tolerances = value();
      } else if (a == "--case") {
        caseName = value(), caseGiven = true;
      } else if (a == "--extract-scalars") {
        extract = value();
      } else if (a == "--quiet") {
        quiet = true;
      } else if (a == "-h" || a == "--help") {
        usage();
        return 0;
      } else if (!a.empty() && a[0] == '-') {
        std::cerr << "rotorsim_compare_outputs: unknown option " << a << "\n";
        return usage();
      } else {
        positional.push_back(a);
      }
    } catch (const Error& e) {
      std::cerr << "rotorsim_compare_outputs: " << e.what() << "\n";
      return usage();
    }
  }
  if (tolerances.empty()) return usage();
  try {
    const Rules rules{fs::path(tolerances)};
    if (!extract.empty()) return positional.empty() ? extractScalars(rules, extract) : usage();
    if (positional.size() != 2) return usage();
    const fs::path ref = positional[0], out = positional[1];
    if (!caseGiven) caseName = fs::path(ref).lexically_normal().filename().string();
    if (caseName.empty()) caseName = fs::path(ref).lexically_normal().parent_path().filename().string();
    std::cout << "compare " << out.string() << " against the reference " << ref.string() << " (case "
              << caseName << ", tolerances " << tolerances << ")\n";
    return Comparison(rules, caseName, quiet).run(ref, out);
  } catch (const Error& e) {
    std::cerr << "rotorsim_compare_outputs: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rotorsim_compare_outputs: error: " << e.what() << "\n";
    return 2;
  }
}
