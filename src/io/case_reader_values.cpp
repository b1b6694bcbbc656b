// The case reader's typed accessors: mappings with their keys checked, scalars, lists, matrices, files and
// CSV tables, and time functions (src/io/case_reader_detail.hpp).
#include "case_reader_detail.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include "rotorsim/core/errors.hpp"
#include "rotorsim/core/text.hpp"

namespace rotorsim::case_reader_detail {

const Tree& MapView::need(const std::string& k, const std::string& expected) const {
  if (const Tree* t = get(k)) return *t;
  r_.fail(t_.pos, at(k), "missing required key '" + k + "'", expected);
}

/// A mapping with its keys checked: unknown keys (with a did-you-mean hint) and keys of later versions are
/// errors. An empty value counts as an empty mapping.
MapView Reader::map(const Tree& t, const std::string& path, const std::vector<std::string>& allowed,
                    const std::vector<Unsupported>& unsupported) const {
  if (t.kind != Tree::Kind::Map && t.kind != Tree::Kind::Null)
    fail(t, path.empty() ? std::string() : path, "wrong type: got " + describe(t),
         "a mapping (key: value lines)");
  for (const auto& key : t.keys) {
    if (std::find(allowed.begin(), allowed.end(), key.name) != allowed.end()) continue;
    const std::string kpath = join(path, key.name);
    for (const auto& u : unsupported)
      if (u.key == key.name)
        fail(key.pos, kpath, quoteText(key.name) + " (" + u.feature + ") is not supported in this version");
    unknownKey(key, kpath, allowed);
  }
  return MapView(*this, t, path);
}

void Reader::unknownKey(const Tree::Key& key, const std::string& kpath,
                        const std::vector<std::string>& allowed, const std::string& context) const {
  const std::string hint = suggest(key.name, allowed);
  std::string msg = "unknown key " + quoteText(key.name) + context;
  if (!hint.empty()) {
    fail(key.pos, kpath, msg + " (did you mean '" + hint + "'?)");
  }
  fail(key.pos, kpath, msg, "one of: " + joinList(allowed));
}

double Reader::number(const Tree& t, const std::string& path, const Check& chk) const {
  if (t.kind != Tree::Kind::Scalar || t.quoted) fail(t, path, "wrong type: got " + describe(t), chk.expected);
  const auto v = parseDouble(t.text);
  if (!v) fail(t, path, "wrong type: got " + describe(t), chk.expected);
  if (!chk.ok(*v)) fail(t, path, "out of range: " + escapeText(t.text, 60), chk.expected);
  return *v;
}

long long Reader::integer(const Tree& t, const std::string& path, const ICheck& chk) const {
  if (t.kind != Tree::Kind::Scalar || t.quoted) fail(t, path, "wrong type: got " + describe(t), chk.expected);
  const auto v = parseInteger(t.text);
  if (!v) fail(t, path, "wrong type: got " + describe(t), chk.expected);
  if (!chk.ok(*v)) fail(t, path, "out of range: " + escapeText(t.text, 60), chk.expected);
  return *v;
}

bool Reader::boolean(const Tree& t, const std::string& path) const {
  if (t.kind == Tree::Kind::Scalar && !t.quoted) {
    if (t.text == "true" || t.text == "True" || t.text == "TRUE") return true;
    if (t.text == "false" || t.text == "False" || t.text == "FALSE") return false;
  }
  fail(t, path, "wrong type: got " + describe(t), "true or false");
}

std::string Reader::string(const Tree& t, const std::string& path, const std::string& expected) const {
  if (t.kind != Tree::Kind::Scalar) fail(t, path, "wrong type: got " + describe(t), expected);
  return t.text;
}

std::string Reader::choice(const Tree& t, const std::string& path,
                           const std::vector<std::string>& options) const {
  const std::string expected = "one of: " + joinList(options);
  if (t.kind != Tree::Kind::Scalar) fail(t, path, "wrong type: got " + describe(t), expected);
  if (std::find(options.begin(), options.end(), t.text) != options.end()) return t.text;
  const std::string hint = suggest(t.text, options);
  fail(t, path,
       "unknown value " + quoteText(t.text) + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
       expected);
}

const Tree& Reader::list(const Tree& t, const std::string& path, const std::string& expected) const {
  static const Tree empty_seq = [] {
    Tree e;
    e.kind = Tree::Kind::Seq;
    return e;
  }();
  if (t.kind == Tree::Kind::Null) return empty_seq;
  if (t.kind != Tree::Kind::Seq) fail(t, path, "wrong type: got " + describe(t), expected);
  return t;
}

std::vector<double> Reader::numbers(const Tree& t, const std::string& path, std::size_t n,
                                    const Check& chk) const {
  const std::string expected = "a list of " + std::to_string(n) + " numbers";
  if (t.kind != Tree::Kind::Seq) fail(t, path, "wrong type: got " + describe(t), expected);
  if (t.items.size() != n)
    fail(t, path, "wrong length: " + std::to_string(t.items.size()) + " items", expected);
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = number(t.items[i], indexed(path, i), chk);
  return v;
}

Matrix6d Reader::matrix6(const Tree& t, const std::string& path) const {
  const std::string expected = "6 rows of 6 numbers: [[a11, ..., a16], ..., [a61, ..., a66]]";
  if (t.kind != Tree::Kind::Seq) fail(t, path, "wrong type: got " + describe(t), expected);
  if (t.items.size() != 6) fail(t, path, "wrong number of rows: " + std::to_string(t.items.size()), expected);
  Matrix6d m;
  for (int i = 0; i < 6; ++i) {
    const auto row =
        numbers(t.items[static_cast<std::size_t>(i)], indexed(path, static_cast<std::size_t>(i)), 6);
    for (int j = 0; j < 6; ++j) m(i, j) = row[static_cast<std::size_t>(j)];
  }
  return m;
}

// Optional / required keys of a mapping.
std::optional<double> Reader::optNumber(const MapView& m, const std::string& k, const Check& chk) const {
  const Tree* t = m.get(k);
  if (!t) return std::nullopt;
  return number(*t, m.at(k), chk);
}

double Reader::numberOr(const MapView& m, const std::string& k, double def, const Check& chk) const {
  return optNumber(m, k, chk).value_or(def);
}

double Reader::needNumber(const MapView& m, const std::string& k, const Check& chk,
                          const std::string& what) const {
  return number(m.need(k, what), m.at(k), chk);
}

std::optional<long long> Reader::optInteger(const MapView& m, const std::string& k, const ICheck& chk) const {
  const Tree* t = m.get(k);
  if (!t) return std::nullopt;
  return integer(*t, m.at(k), chk);
}

std::string Reader::choiceOr(const MapView& m, const std::string& k, const std::vector<std::string>& options,
                             const std::string& def) const {
  const Tree* t = m.get(k);
  return t ? choice(*t, m.at(k), options) : def;
}

/// Resolves a file key relative to the case file's directory; a missing file is an error at the key.
std::string Reader::resolveFile(const Tree& t, const std::string& path, const std::string& what) const {
  const std::string name = string(t, path, "a file name, relative to the case file's directory");
  if (trim(name).empty())
    fail(t, path, "empty file name", "a file name, relative to the case file's directory");
  fs::path p(name);
  if (p.is_relative()) p = base_ / p;
  const std::string resolved = p.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    fail(t, path, "cannot open " + what + " " + quoteText(name) + " (looked for '" + resolved + "')",
         "an existing file, relative to the case file's directory");
  std::ifstream in(p);
  if (!in) fail(t, path, "cannot read " + what + " '" + resolved + "'", "a readable file");
  return resolved;
}

InputError Reader::tableError(const InputError& e, const Tree& t, const std::string& path) const {
  const std::string where = t.pos.from_set ? std::string("--set")
                                           : file_ + ":" + std::to_string(std::max(t.pos.line, 1)) + ":" +
                                                 std::to_string(std::max(t.pos.col, 1));
  return InputError(e.file(), std::max(e.line(), 1), std::max(e.column(), 1), path,
                    (e.key().empty() ? std::string() : e.key() + ": ") + e.message() +
                        " (in the table named at " + where + ")",
                    e.expected());
}

/// Reads a CSV table named by the key `path`, with the allowed and required columns.
CsvTable Reader::table(const Tree& t, const std::string& path, const std::vector<std::string>& allowed,
                       const std::vector<std::string>& required) const {
  const std::string file = resolveFile(t, path, "table file");
  CsvTable tab = readCsvTable(file);
  for (std::size_t j = 0; j < tab.columns.size(); ++j) {
    const std::string& c = tab.columns[j];
    if (std::find(allowed.begin(), allowed.end(), c) != allowed.end()) continue;
    const std::string hint = suggest(c, allowed);
    throw InputError(
        tab.file, tab.header_line, tab.column_cols[j], c,
        "unknown column " + quoteText(c) + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
        "columns among: " + joinList(allowed));
  }
  for (const auto& c : required)
    if (tab.column(c) < 0)
      throw InputError(tab.file, tab.header_line, 1, c, "missing column '" + c + "'",
                       "a header with the columns " + joinList(required));
  if (tab.rows.empty())
    throw InputError(tab.file, tab.header_line, 1, "", "the table has no data rows",
                     "at least one row of numbers after the header");
  return tab;
}

// -------------------------------------------------------------------------------------- time functions --

TimeFunction Reader::timeFunction(const Tree& t, const std::string& path) const {
  const std::vector<std::string> types = {"constant", "sine", "ramp", "table"};
  const std::map<std::string, std::vector<std::string>> keys_of = {
      {"constant", {"type", "value"}},
      {"sine", {"type", "omega_rad_s", "phase_deg"}},
      {"ramp", {"type", "t_start_s", "t_ramp_s"}},
      {"table", {"type", "points", "file"}}};
  if (t.kind != Tree::Kind::Map)
    fail(t, path, "wrong type: got " + describe(t), "a mapping such as {type: ramp, t_ramp_s: 0.5}");
  const MapView pre(*this, t, path);
  const std::string type = choice(pre.need("type", "type: " + joinList(types)), pre.at("type"), types);
  const std::vector<std::string>& allowed = keys_of.at(type);
  for (const auto& key : t.keys) {
    if (std::find(allowed.begin(), allowed.end(), key.name) != allowed.end()) continue;
    for (const auto& [other, other_keys] : keys_of)
      if (std::find(other_keys.begin(), other_keys.end(), key.name) != other_keys.end())
        fail(key.pos, join(path, key.name),
             "key " + quoteText(key.name) + " belongs to time_function type '" + other + "', not '" + type +
                 "'",
             "for type " + type + " only: " + joinList(allowed));
    unknownKey(key, join(path, key.name), allowed, " for time_function type '" + type + "'");
  }
  const MapView m(*this, t, path);
  TimeFunction f;
  if (type == "constant") {
    f.type = TimeFunction::Type::Constant;
    f.value = numberOr(m, "value", 1.0);
  } else if (type == "sine") {
    f.type = TimeFunction::Type::Sine;
    f.omega_rad_s = needNumber(m, "omega_rad_s", kAny, "omega_rad_s (rad/s): g = sin(omega t + phase)");
    f.phase_rad = numberOr(m, "phase_deg", 0.0) * kDegToRad;
  } else if (type == "ramp") {
    f.type = TimeFunction::Type::Ramp;
    f.t_start_s = numberOr(m, "t_start_s", 0.0);
    f.t_ramp_s = needNumber(m, "t_ramp_s", kPositive, "t_ramp_s > 0 (s): g rises linearly from 0 to 1");
  } else {
    f.type = TimeFunction::Type::Table;
    const Tree* points = m.get("points");
    const Tree* file = m.get("file");
    if (points && file)
      fail(m.keyPos("file"), m.at("file"), "give either points or file, not both", "one of points, file");
    if (!points && !file)
      fail(t, m.at("points"), "missing required key 'points' (or 'file')",
           "points: [[t_s, g], ...] or file: a CSV with columns time_s, g");
    if (points) {
      const std::string ppath = m.at("points");
      const Tree& list_node = list(*points, ppath, "a list of [t_s, g] pairs");
      if (list_node.items.empty()) fail(*points, ppath, "empty table", "at least one [t_s, g] pair");
      for (std::size_t i = 0; i < list_node.items.size(); ++i) {
        const std::string ip = indexed(ppath, i);
        const auto tg = numbers(list_node.items[i], ip, 2);
        if (!f.t_s.empty() && !(tg[0] > f.t_s.back()))
          fail(list_node.items[i], ip,
               "time not increasing: t = " + fmt(tg[0]) + " after t = " + fmt(f.t_s.back()),
               "t > " + fmt(f.t_s.back()) + " (times strictly increasing)");
        f.t_s.push_back(tg[0]);
        f.g.push_back(tg[1]);
      }
    } else {
      inTable(*file, m.at("file"), [&] {
        const CsvTable tab = table(*file, m.at("file"), {"time_s", "g"}, {"time_s", "g"});
        const int it = tab.column("time_s"), ig = tab.column("g");
        for (std::size_t i = 0; i < tab.rows.size(); ++i) {
          const double ti = tab.rows[i][static_cast<std::size_t>(it)];
          if (!f.t_s.empty() && !(ti > f.t_s.back()))
            throw InputError(tab.file, tab.row_lines[i], tab.cell_cols[i][static_cast<std::size_t>(it)],
                             "time_s",
                             "time not increasing: t = " + fmt(ti) + " after t = " + fmt(f.t_s.back()),
                             "time_s > " + fmt(f.t_s.back()) + " (times strictly increasing)");
          f.t_s.push_back(ti);
          f.g.push_back(tab.rows[i][static_cast<std::size_t>(ig)]);
        }
      });
    }
  }
  return f;
}

}  // namespace rotorsim::case_reader_detail
