// The case reader: YAML (yaml-cpp, only here) -> a plain tree with source positions -> --set overrides ->
// validation and resolution into CaseSpec (SI). Every problem is an InputError with file, 1-based
// line:column, the key path and what was expected. docs/case-format.md documents every key handled here.
#include "rotorsim/io/case_reader.hpp"

#include "rotorsim/core/text.hpp"

#include "rotorsim/aero/airfoil_table.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

namespace rotorsim {
namespace {

namespace fs = std::filesystem;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRpmToRadS = 2.0 * std::numbers::pi / 60.0;
constexpr double kRigidShear = 1.0e20;  // default GA: effectively shear-rigid (its compliance is 1e-20)
constexpr int kMaxElements = 100000;
constexpr double kPositionTol = 1.0e-9;  // relative (to max(1 m, tip radius)) tolerance on radial stations

// ------------------------------------------------------------------------------------------ small helpers --

std::optional<long long> parseInteger(std::string_view text) {
  std::string s = trim(text);
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  if (v.empty()) return std::nullopt;
  long long x = 0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || p != v.data() + v.size()) return std::nullopt;
  return x;
}

/// Shortest text that reads back as the same double (for messages).
std::string fmt(double v) {
  char buf[64];
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) return "?";
  return std::string(buf, p);
}

std::size_t levenshtein(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// The closest candidate to `word`, if close enough to be a likely typo; empty otherwise.
std::string suggest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (const auto& c : candidates) {
    std::string lw = word, lc = c;
    std::transform(lw.begin(), lw.end(), lw.begin(), [](unsigned char ch) { return std::tolower(ch); });
    std::transform(lc.begin(), lc.end(), lc.begin(), [](unsigned char ch) { return std::tolower(ch); });
    const std::size_t d = (lw == lc) ? 0 : std::min(levenshtein(word, c), levenshtein(lw, lc) + 1);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  if (best_d <= limit) return best;
  for (const auto& c : candidates)  // the unit suffix left out: 'length' for 'length_m'
    if (!word.empty() && c.rfind(word + "_", 0) == 0) return c;
  return {};
}

std::string joinList(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

[[noreturn]] void badOverridePath(const std::string& path, const std::string& why) {
  throw InputError("--set", 0, 0, path, "malformed key path: " + why,
                   "key.path=value, e.g. rotor.blade.sections[2].r_m=0.5");
}

// ------------------------------------------------------------------------ the tree, with source positions --

struct Pos {
  int line = 0;  // 1-based; 0 = unknown
  int col = 0;
  bool from_set = false;  // the node (or key) came from a --set override
};

struct Tree {
  enum class Kind { Null, Scalar, Seq, Map };
  struct Key {
    std::string name;
    Pos pos;
  };
  Kind kind = Kind::Null;
  Pos pos;
  std::string text;         // Scalar
  bool quoted = false;      // Scalar written in quotes: a string, never a number
  std::vector<Tree> items;  // Seq items, or Map values (parallel to keys)
  std::vector<Key> keys;    // Map keys, in file order

  const Tree* find(std::string_view k) const {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i].name == k) return &items[i];
    return nullptr;
  }
  const Key* findKey(std::string_view k) const {
    for (const auto& key : keys)
      if (key.name == k) return &key;
    return nullptr;
  }
};

std::string describe(const Tree& t) {
  switch (t.kind) {
    case Tree::Kind::Null: return "an empty value";
    case Tree::Kind::Seq: return "a list";
    case Tree::Kind::Map: return "a mapping";
    case Tree::Kind::Scalar: return t.quoted ? "the string \"" + t.text + "\"" : "'" + t.text + "'";
  }
  return "?";
}

// A range check on a number: predicate and what the message says was expected.
struct Check {
  std::function<bool(double)> ok;
  std::string expected;
};
const Check kAny{[](double) { return true; }, "a number"};
const Check kPositive{[](double v) { return v > 0.0; }, "a number > 0"};
const Check kNonNegative{[](double v) { return v >= 0.0; }, "a number >= 0"};

struct ICheck {
  std::function<bool(long long)> ok;
  std::string expected;
};
const ICheck kAtLeast1{[](long long v) { return v >= 1; }, "an integer >= 1"};

struct Unsupported {
  std::string key;
  std::string feature;
};

class Reader;

/// A mapping node being read: key lookup plus its key path.
class MapView {
public:
  MapView(const Reader& r, const Tree& t, std::string path) : r_(r), t_(t), path_(std::move(path)) {}
  const Tree* get(std::string_view k) const { return t_.kind == Tree::Kind::Map ? t_.find(k) : nullptr; }
  const Tree& need(const std::string& k, const std::string& expected) const;
  std::string at(const std::string& k) const { return join(path_, k); }
  const std::string& path() const { return path_; }
  const Tree& node() const { return t_; }
  Pos keyPos(const std::string& k) const {
    const Tree::Key* key = t_.kind == Tree::Kind::Map ? t_.findKey(k) : nullptr;
    return key ? key->pos : t_.pos;
  }

private:
  const Reader& r_;
  const Tree& t_;
  std::string path_;
};

struct BeamRange {
  double r0 = 0.0, r1 = 1.0;
  double tol = kPositionTol;
  bool contains(double r) const { return r >= r0 - tol && r <= r1 + tol; }
  std::string text() const { return "[" + fmt(r0) + ", " + fmt(r1) + "] (the beam, from the rotation axis)"; }
};

class Reader {
public:
  Reader(std::string file, fs::path base_dir) : file_(std::move(file)), base_(std::move(base_dir)) {}

  // ---------------------------------------------------------------------------------------------- errors --
  [[noreturn]] void fail(const Pos& p, const std::string& key, const std::string& msg,
                         const std::string& expected = {}) const {
    if (p.from_set) throw InputError("--set", 0, 0, key, msg, expected);
    throw InputError(file_, p.line, p.col, key, msg, expected);
  }
  [[noreturn]] void fail(const Tree& t, const std::string& key, const std::string& msg,
                         const std::string& expected = {}) const {
    fail(t.pos, key, msg, expected);
  }

  // ------------------------------------------------------------------------------------- yaml -> tree --
  Tree fromYaml(const YAML::Node& n, bool from_set, const std::string& path) const {
    Tree t;
    const YAML::Mark m = n.Mark();
    if (!from_set && m.line >= 0) t.pos = Pos{m.line + 1, m.column + 1, false};
    t.pos.from_set = from_set;
    switch (n.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null: t.kind = Tree::Kind::Null; break;
      case YAML::NodeType::Scalar:
        t.kind = Tree::Kind::Scalar;
        t.text = n.Scalar();
        t.quoted = n.Tag() == "!";
        break;
      case YAML::NodeType::Sequence: {
        t.kind = Tree::Kind::Seq;
        std::size_t i = 0;
        for (const auto& item : n) t.items.push_back(fromYaml(item, from_set, indexed(path, i++)));
        break;
      }
      case YAML::NodeType::Map:
        t.kind = Tree::Kind::Map;
        for (const auto& kv : n) {
          Tree::Key key;
          const YAML::Mark km = kv.first.Mark();
          if (!from_set && km.line >= 0) key.pos = Pos{km.line + 1, km.column + 1, false};
          key.pos.from_set = from_set;
          if (!kv.first.IsScalar()) fail(key.pos, path, "a key must be a plain name", "key: value");
          key.name = kv.first.Scalar();
          const std::string kpath = join(path, key.name);
          if (const Tree::Key* prev = t.findKey(key.name))
            fail(key.pos, kpath,
                 "duplicate key '" + key.name + "' (first given at line " + std::to_string(prev->pos.line) +
                     ")",
                 "each key once per mapping");
          Tree value = fromYaml(kv.second, from_set, kpath);
          if (value.kind == Tree::Kind::Null) value.pos = key.pos;  // yaml-cpp marks an empty value oddly
          t.keys.push_back(std::move(key));
          t.items.push_back(std::move(value));
        }
        break;
    }
    return t;
  }

  Tree parseText(const std::string& text) const {
    try {
      const YAML::Node root = YAML::Load(text);
      return fromYaml(root, false, "");
    } catch (const YAML::Exception& e) {
      const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
      const int col = e.mark.column >= 0 ? e.mark.column + 1 : 0;
      throw InputError(file_, line, col, "", "YAML syntax error: " + e.msg,
                       "valid YAML (indent with spaces)");
    }
  }

  // --------------------------------------------------------------------------------- --set overrides --
  void applyOverride(Tree& root, const std::string& spec) const {
    const std::size_t eq = spec.find('=');
    if (eq == std::string::npos || trim(spec.substr(0, eq)).empty())
      throw InputError("--set", 0, 0, spec, "an override must be key.path=value",
                       "e.g. --set analysis.dt_s=5e-4");
    const std::string path = trim(spec.substr(0, eq));
    const std::string value = spec.substr(eq + 1);

    // Parse the path into steps: a key, or an index.
    struct Step {
      std::string key;
      long long index = -1;
    };
    std::vector<Step> steps;
    std::size_t i = 0;
    while (i < path.size()) {
      std::size_t j = i;
      while (j < path.size() && path[j] != '.' && path[j] != '[') ++j;
      if (j == i) badOverridePath(path, "empty key name");
      steps.push_back(Step{path.substr(i, j - i), -1});
      while (j < path.size() && path[j] == '[') {
        const std::size_t close = path.find(']', j);
        if (close == std::string::npos) badOverridePath(path, "missing ']'");
        const auto idx = parseInteger(path.substr(j + 1, close - j - 1));
        if (!idx || *idx < 0) badOverridePath(path, "list index must be an integer >= 0");
        steps.push_back(Step{{}, *idx});
        j = close + 1;
      }
      if (j < path.size()) {
        if (path[j] != '.') badOverridePath(path, "expected '.' or '[' after ']'");
        ++j;
        if (j == path.size()) badOverridePath(path, "trailing '.'");
      }
      i = j;
    }

    Tree value_tree;
    try {
      value_tree = fromYaml(YAML::Load(value), true, path);
    } catch (const YAML::Exception& e) {
      throw InputError("--set", 0, 0, path, "cannot parse the value '" + value + "': " + e.msg,
                       "a YAML scalar or flow collection, e.g. 5e-4, tip, [0, 0, 1]");
    }

    Tree* cur = &root;
    std::string sofar;
    for (const Step& s : steps) {
      if (s.index < 0) {
        if (cur->kind == Tree::Kind::Null) {
          cur->kind = Tree::Kind::Map;
          cur->text.clear();
        }
        if (cur->kind != Tree::Kind::Map)
          throw InputError("--set", 0, 0, path,
                           "cannot set '" + s.key + "': '" + (sofar.empty() ? "(top level)" : sofar) +
                               "' is " + describe(*cur) + ", not a mapping");
        sofar = join(sofar, s.key);
        std::size_t k = 0;
        while (k < cur->keys.size() && cur->keys[k].name != s.key) ++k;
        if (k == cur->keys.size()) {
          Tree::Key key;
          key.name = s.key;
          key.pos.from_set = true;
          Tree fresh;
          fresh.pos.from_set = true;
          cur->keys.push_back(key);
          cur->items.push_back(fresh);
        }
        cur = &cur->items[k];
      } else {
        if (cur->kind != Tree::Kind::Seq)
          throw InputError("--set", 0, 0, path, "'" + sofar + "' is " + describe(*cur) + ", not a list",
                           "an index only after a list key");
        if (static_cast<std::size_t>(s.index) >= cur->items.size())
          throw InputError("--set", 0, 0, path,
                           "index " + std::to_string(s.index) + " is out of range: '" + sofar + "' has " +
                               std::to_string(cur->items.size()) + " items",
                           "an index in [0, " + std::to_string(cur->items.size()) + ")");
        sofar = indexed(sofar, static_cast<std::size_t>(s.index));
        cur = &cur->items[static_cast<std::size_t>(s.index)];
      }
    }
    *cur = std::move(value_tree);
  }

  // ------------------------------------------------------------------------------------ mappings, keys --
  /// A mapping with its keys checked: unknown keys (with a did-you-mean hint) and keys of later versions are
  /// errors. An empty value counts as an empty mapping.
  MapView map(const Tree& t, const std::string& path, const std::vector<std::string>& allowed,
              const std::vector<Unsupported>& unsupported = {}) const {
    if (t.kind != Tree::Kind::Map && t.kind != Tree::Kind::Null)
      fail(t, path.empty() ? std::string() : path, "wrong type: got " + describe(t),
           "a mapping (key: value lines)");
    for (const auto& key : t.keys) {
      if (std::find(allowed.begin(), allowed.end(), key.name) != allowed.end()) continue;
      const std::string kpath = join(path, key.name);
      for (const auto& u : unsupported)
        if (u.key == key.name)
          fail(key.pos, kpath, "'" + key.name + "' (" + u.feature + ") is not supported in this version");
      unknownKey(key, kpath, allowed);
    }
    return MapView(*this, t, path);
  }

  [[noreturn]] void unknownKey(const Tree::Key& key, const std::string& kpath,
                               const std::vector<std::string>& allowed,
                               const std::string& context = {}) const {
    const std::string hint = suggest(key.name, allowed);
    std::string msg = "unknown key '" + key.name + "'" + context;
    if (!hint.empty()) {
      fail(key.pos, kpath, msg + " (did you mean '" + hint + "'?)");
    }
    fail(key.pos, kpath, msg, "one of: " + joinList(allowed));
  }

  // --------------------------------------------------------------------------------------- scalars --
  double number(const Tree& t, const std::string& path, const Check& chk = kAny) const {
    if (t.kind != Tree::Kind::Scalar || t.quoted)
      fail(t, path, "wrong type: got " + describe(t), chk.expected);
    const auto v = parseDouble(t.text);
    if (!v) fail(t, path, "wrong type: got " + describe(t), chk.expected);
    if (!chk.ok(*v)) fail(t, path, "out of range: " + t.text, chk.expected);
    return *v;
  }

  long long integer(const Tree& t, const std::string& path, const ICheck& chk = kAtLeast1) const {
    if (t.kind != Tree::Kind::Scalar || t.quoted)
      fail(t, path, "wrong type: got " + describe(t), chk.expected);
    const auto v = parseInteger(t.text);
    if (!v) fail(t, path, "wrong type: got " + describe(t), chk.expected);
    if (!chk.ok(*v)) fail(t, path, "out of range: " + t.text, chk.expected);
    return *v;
  }

  bool boolean(const Tree& t, const std::string& path) const {
    if (t.kind == Tree::Kind::Scalar && !t.quoted) {
      if (t.text == "true" || t.text == "True" || t.text == "TRUE") return true;
      if (t.text == "false" || t.text == "False" || t.text == "FALSE") return false;
    }
    fail(t, path, "wrong type: got " + describe(t), "true or false");
  }

  std::string string(const Tree& t, const std::string& path, const std::string& expected) const {
    if (t.kind != Tree::Kind::Scalar) fail(t, path, "wrong type: got " + describe(t), expected);
    return t.text;
  }

  std::string choice(const Tree& t, const std::string& path, const std::vector<std::string>& options) const {
    const std::string expected = "one of: " + joinList(options);
    if (t.kind != Tree::Kind::Scalar) fail(t, path, "wrong type: got " + describe(t), expected);
    if (std::find(options.begin(), options.end(), t.text) != options.end()) return t.text;
    const std::string hint = suggest(t.text, options);
    fail(t, path, "unknown value '" + t.text + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
         expected);
  }

  const Tree& list(const Tree& t, const std::string& path, const std::string& expected) const {
    static const Tree empty_seq = [] {
      Tree e;
      e.kind = Tree::Kind::Seq;
      return e;
    }();
    if (t.kind == Tree::Kind::Null) return empty_seq;
    if (t.kind != Tree::Kind::Seq) fail(t, path, "wrong type: got " + describe(t), expected);
    return t;
  }

  std::vector<double> numbers(const Tree& t, const std::string& path, std::size_t n,
                              const Check& chk = kAny) const {
    const std::string expected = "a list of " + std::to_string(n) + " numbers";
    if (t.kind != Tree::Kind::Seq) fail(t, path, "wrong type: got " + describe(t), expected);
    if (t.items.size() != n)
      fail(t, path, "wrong length: " + std::to_string(t.items.size()) + " items", expected);
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = number(t.items[i], indexed(path, i), chk);
    return v;
  }

  Matrix6d matrix6(const Tree& t, const std::string& path) const {
    const std::string expected = "6 rows of 6 numbers: [[a11, ..., a16], ..., [a61, ..., a66]]";
    if (t.kind != Tree::Kind::Seq) fail(t, path, "wrong type: got " + describe(t), expected);
    if (t.items.size() != 6)
      fail(t, path, "wrong number of rows: " + std::to_string(t.items.size()), expected);
    Matrix6d m;
    for (int i = 0; i < 6; ++i) {
      const auto row =
          numbers(t.items[static_cast<std::size_t>(i)], indexed(path, static_cast<std::size_t>(i)), 6);
      for (int j = 0; j < 6; ++j) m(i, j) = row[static_cast<std::size_t>(j)];
    }
    return m;
  }

  // Optional / required keys of a mapping.
  std::optional<double> optNumber(const MapView& m, const std::string& k, const Check& chk = kAny) const {
    const Tree* t = m.get(k);
    if (!t) return std::nullopt;
    return number(*t, m.at(k), chk);
  }
  double numberOr(const MapView& m, const std::string& k, double def, const Check& chk = kAny) const {
    return optNumber(m, k, chk).value_or(def);
  }
  double needNumber(const MapView& m, const std::string& k, const Check& chk, const std::string& what) const {
    return number(m.need(k, what), m.at(k), chk);
  }
  std::optional<long long> optInteger(const MapView& m, const std::string& k, const ICheck& chk) const {
    const Tree* t = m.get(k);
    if (!t) return std::nullopt;
    return integer(*t, m.at(k), chk);
  }
  std::string choiceOr(const MapView& m, const std::string& k, const std::vector<std::string>& options,
                       const std::string& def) const {
    const Tree* t = m.get(k);
    return t ? choice(*t, m.at(k), options) : def;
  }

  // ---------------------------------------------------------------------------------------- files --
  /// Resolves a file key relative to the case file's directory; a missing file is an error at the key.
  std::string resolveFile(const Tree& t, const std::string& path, const std::string& what) const {
    const std::string name = string(t, path, "a file name, relative to the case file's directory");
    if (trim(name).empty())
      fail(t, path, "empty file name", "a file name, relative to the case file's directory");
    fs::path p(name);
    if (p.is_relative()) p = base_ / p;
    const std::string resolved = p.lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      fail(t, path, "cannot open " + what + " '" + name + "' (looked for '" + resolved + "')",
           "an existing file, relative to the case file's directory");
    std::ifstream in(p);
    if (!in) fail(t, path, "cannot read " + what + " '" + resolved + "'", "a readable file");
    return resolved;
  }

  /// Reads a CSV table named by the key `path`, with the allowed and required columns.
  CsvTable table(const Tree& t, const std::string& path, const std::vector<std::string>& allowed,
                 const std::vector<std::string>& required) const {
    const std::string file = resolveFile(t, path, "table file");
    CsvTable tab = readCsvTable(file);
    for (std::size_t j = 0; j < tab.columns.size(); ++j) {
      const std::string& c = tab.columns[j];
      if (std::find(allowed.begin(), allowed.end(), c) != allowed.end()) continue;
      const std::string hint = suggest(c, allowed);
      throw InputError(tab.file, tab.header_line, tab.column_cols[j], c,
                       "unknown column '" + c + "'" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                           " in the table named by " + path,
                       "columns among: " + joinList(allowed));
    }
    for (const auto& c : required)
      if (tab.column(c) < 0)
        throw InputError(tab.file, tab.header_line, 1, c,
                         "missing column '" + c + "' in the table named by " + path,
                         "a header with the columns " + joinList(required));
    if (tab.rows.empty())
      throw InputError(tab.file, tab.header_line, 1, "", "the table named by " + path + " has no data rows",
                       "at least one row of numbers after the header");
    return tab;
  }

  // ----------------------------------------------------------------------------------- the case --
  CaseSpec resolve(const Tree& root);

private:
  TimeFunction timeFunction(const Tree& t, const std::string& path) const;
  void readRotor(const MapView& top, CaseSpec& c) const;
  void readServos(const Tree& t, const MapView& sw, ControlSpec& ctl) const;
  void readBlade(const Tree& t, const std::string& path, const Tree* radius_node, double radius,
                 BladeSpec& b) const;
  SectionStation readStation(const Tree& t, const std::string& path, const BeamRange& beam) const;
  void readAnalysis(const MapView& top, CaseSpec& c) const;
  void readTrim(const MapView& top, CaseSpec& c) const;
  void readLoads(const Tree& t, const std::string& path, const BeamRange& beam, CaseSpec& c) const;
  PointLoad readPointLoad(const MapView& m, const BeamRange& beam) const;
  DistributedLoad readDistributed(const Tree& t, const std::string& path, const BeamRange& beam) const;
  LoadFrame frame(const MapView& m) const {
    return choiceOr(m, "frame", {"a", "B"}, "a") == "a" ? LoadFrame::A : LoadFrame::B;
  }

  std::string file_;
  fs::path base_;
};

const Tree& MapView::need(const std::string& k, const std::string& expected) const {
  if (const Tree* t = get(k)) return *t;
  r_.fail(t_.pos, at(k), "missing required key '" + k + "'", expected);
}

// ----------------------------------------------------------------------------------------- matrices --

/// Positive definiteness of a symmetric matrix with a positive diagonal, checked on the diagonally scaled
/// matrix (entries may span 1e-6 ... 1e20); returns the inverse, computed the same way, if `inverse`.
bool positiveDefinite(const Matrix6d& a, Matrix6d* inverse) {
  Eigen::Matrix<double, 6, 1> d;
  for (int i = 0; i < 6; ++i) {
    if (!(a(i, i) > 0.0)) return false;
    d(i) = 1.0 / std::sqrt(a(i, i));
  }
  const Matrix6d scaled = d.asDiagonal() * a * d.asDiagonal();
  const Eigen::LLT<Matrix6d> llt(scaled);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::Matrix<double, 6, 1> diag = llt.matrixL().toDenseMatrix().diagonal();
  if (diag.minCoeff() <= 1.0e-12 * diag.maxCoeff()) return false;  // numerically singular
  if (inverse) {
    Matrix6d inv = d.asDiagonal() * llt.solve(Matrix6d::Identity()) * d.asDiagonal();
    *inverse = 0.5 * (inv + inv.transpose());
  }
  return true;
}

std::string firstAsymmetry(const Matrix6d& a) {
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) {
      const double tol = 1.0e-9 * std::max(std::abs(a(i, j)), std::abs(a(j, i)));
      if (std::abs(a(i, j) - a(j, i)) > tol)
        return "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ") = " + fmt(a(i, j)) + " but (" +
               std::to_string(j + 1) + "," + std::to_string(i + 1) + ") = " + fmt(a(j, i));
    }
  return {};
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return s;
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
             "key '" + key.name + "' belongs to time_function type '" + other + "', not '" + type + "'",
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
    }
  }
  return f;
}

// ------------------------------------------------------------------------------------------- sections --

SectionStation Reader::readStation(const Tree& t, const std::string& path, const BeamRange& beam) const {
  static const std::vector<std::string> eng = {
      "EA_N",       "GJ_Nm2",    "EI_flap_Nm2",      "EI_lag_Nm2",
      "GA_chord_N", "GA_flap_N", "tension_centre_m", "shear_centre_m"};
  static const std::vector<std::string> lumped = {"mass_per_length_kg_m", "inertia_diag", "cg_offset_m",
                                                  "inertia_about_cg"};
  std::vector<std::string> allowed = {"r_m", "stiffness_diag", "stiffness", "compliance", "mass"};
  allowed.insert(allowed.end(), eng.begin(), eng.end());
  allowed.insert(allowed.end(), lumped.begin(), lumped.end());
  const MapView m = map(t, path, allowed);

  SectionStation s;
  const Tree& r_node = m.need("r_m", "r_m (m): the radial station, from the rotation axis");
  s.r_m = number(r_node, m.at("r_m"));
  if (!beam.contains(s.r_m))
    fail(r_node, m.at("r_m"), "out of range: " + r_node.text, "r_m in " + beam.text());

  // Which forms are given; two forms of one kind is an error at the key that starts the second.
  const auto stiffness_form = [&](const std::string& k) -> std::string {
    if (k == "stiffness_diag" || k == "stiffness" || k == "compliance") return k;
    if (std::find(eng.begin(), eng.end(), k) != eng.end()) return "engineering";
    return {};
  };
  const auto mass_form = [&](const std::string& k) -> std::string {
    if (k == "mass") return k;
    if (std::find(lumped.begin(), lumped.end(), k) != lumped.end()) return "mass_per_length";
    return {};
  };
  const std::string stiff_expected =
      "exactly one of stiffness_diag, stiffness (6x6), compliance (6x6), or the engineering keys EA_N, "
      "GJ_Nm2, "
      "EI_flap_Nm2, EI_lag_Nm2 [GA_chord_N, GA_flap_N, tension_centre_m, shear_centre_m]";
  const std::string mass_expected =
      "exactly one of mass_per_length_kg_m with inertia_diag [cg_offset_m, inertia_about_cg], or mass (6x6)";
  std::string sform, mform, sfirst, mfirst;
  for (const auto& key : t.keys) {
    const std::string sf = stiffness_form(key.name), mf = mass_form(key.name);
    if (!sf.empty()) {
      if (sform.empty()) {
        sform = sf;
        sfirst = key.name;
      } else if (sf != sform) {
        fail(key.pos, join(path, key.name),
             "two stiffness forms given: '" + sfirst + "' and '" + key.name + "'", stiff_expected);
      }
    }
    if (!mf.empty()) {
      if (mform.empty()) {
        mform = mf;
        mfirst = key.name;
      } else if (mf != mform) {
        fail(key.pos, join(path, key.name), "two mass forms given: '" + mfirst + "' and '" + key.name + "'",
             mass_expected);
      }
    }
  }
  if (sform.empty()) fail(t, path, "missing stiffness: no stiffness form given", stiff_expected);
  if (mform.empty()) fail(t, path, "missing mass: no mass form given", mass_expected);

  // Stiffness and compliance.
  if (sform == "stiffness_diag") {
    const auto k = numbers(*m.get("stiffness_diag"), m.at("stiffness_diag"), 6, kPositive);
    s.stiffness.setZero();
    s.compliance.setZero();
    for (int i = 0; i < 6; ++i) {
      s.stiffness(i, i) = k[static_cast<std::size_t>(i)];
      s.compliance(i, i) = 1.0 / k[static_cast<std::size_t>(i)];
    }
  } else if (sform == "stiffness" || sform == "compliance") {
    const Tree& node = *m.get(sform);
    const std::string kp = m.at(sform);
    const Matrix6d a = matrix6(node, kp);
    const std::string asym = firstAsymmetry(a);
    if (!asym.empty()) fail(node, kp, "not symmetric: " + asym, "a symmetric matrix (to 1e-9 relative)");
    const Matrix6d sym = 0.5 * (a + a.transpose());
    Matrix6d inv;
    if (!positiveDefinite(sym, &inv))
      fail(node, kp, "the " + sform + " matrix is not positive definite",
           "a symmetric positive definite 6x6 matrix");
    s.stiffness = sform == "stiffness" ? sym : inv;
    s.compliance = sform == "stiffness" ? inv : sym;
  } else {
    const std::string why = "(N, N m^2): required with the engineering stiffness form";
    const double EA = needNumber(m, "EA_N", kPositive, "EA_N > 0 " + why);
    const double GJ = needNumber(m, "GJ_Nm2", kPositive, "GJ_Nm2 > 0 " + why);
    const double EIf = needNumber(m, "EI_flap_Nm2", kPositive, "EI_flap_Nm2 > 0 " + why);
    const double EIl = needNumber(m, "EI_lag_Nm2", kPositive, "EI_lag_Nm2 > 0 " + why);
    const double GAc = numberOr(m, "GA_chord_N", kRigidShear, kPositive);
    const double GAf = numberOr(m, "GA_flap_N", kRigidShear, kPositive);
    std::vector<double> tc = {0.0, 0.0}, sc = {0.0, 0.0};
    if (const Tree* n = m.get("tension_centre_m")) tc = numbers(*n, m.at("tension_centre_m"), 2);
    if (const Tree* n = m.get("shear_centre_m")) sc = numbers(*n, m.at("shear_centre_m"), 2);
    const double x2t = tc[0], x3t = tc[1], x2s = sc[0], x3s = sc[1];
    // e_loc = T e_ref; K = T^T D T = sum_k D_k t_k t_k^T with t_k the rows of T; S = T^-1 D^-1 T^-T =
    // sum_k (1/D_k) c_k c_k^T with c_k the columns of T^-1 = 2I - T (T - I is nilpotent of order 2).
    using V6 = Eigen::Matrix<double, 6, 1>;
    Matrix6d T = Matrix6d::Identity();
    T(0, 4) = x3t;
    T(0, 5) = -x2t;
    T(1, 3) = -x3s;
    T(2, 3) = x2s;
    const Matrix6d Tinv = 2.0 * Matrix6d::Identity() - T;
    const V6 D = (V6() << EA, GAc, GAf, GJ, EIf, EIl).finished();
    s.stiffness.setZero();
    s.compliance.setZero();
    for (int k = 0; k < 6; ++k) {
      const V6 row = T.row(k).transpose();
      const V6 col = Tinv.col(k);
      s.stiffness += D(k) * (row * row.transpose());
      s.compliance += (1.0 / D(k)) * (col * col.transpose());
    }
  }

  // Mass.
  if (mform == "mass") {
    const Tree& node = *m.get("mass");
    const std::string kp = m.at("mass");
    const Matrix6d a = matrix6(node, kp);
    const std::string asym = firstAsymmetry(a);
    if (!asym.empty()) fail(node, kp, "not symmetric: " + asym, "a symmetric matrix (to 1e-9 relative)");
    s.mass = 0.5 * (a + a.transpose());
    if (!positiveDefinite(s.mass, nullptr))
      fail(node, path, "the mass matrix of the station at r_m = " + fmt(s.r_m) + " is not positive definite",
           "a symmetric positive definite 6x6 mass matrix");
  } else {
    const double mu = needNumber(m, "mass_per_length_kg_m", kPositive,
                                 "mass_per_length_kg_m > 0 (kg/m), with inertia_diag");
    const auto idiag = numbers(m.need("inertia_diag", "inertia_diag: [i11, i22, i33] (kg m), each >= 0"),
                               m.at("inertia_diag"), 3, kNonNegative);
    std::vector<double> cg = {0.0, 0.0};
    if (const Tree* n = m.get("cg_offset_m")) cg = numbers(*n, m.at("cg_offset_m"), 2);
    const bool about_cg =
        m.get("inertia_about_cg") ? boolean(*m.get("inertia_about_cg"), m.at("inertia_about_cg")) : false;
    const Eigen::Vector3d xi(0.0, cg[0], cg[1]);
    Eigen::Matrix3d inertia = Eigen::Vector3d(idiag[0], idiag[1], idiag[2]).asDiagonal();
    if (about_cg) {  // parallel axis: i_ref = i_cg + mu (|xi|^2 I - xi xi^T)
      inertia(0, 0) += mu * (cg[0] * cg[0] + cg[1] * cg[1]);
      inertia(1, 1) += mu * cg[1] * cg[1];
      inertia(2, 2) += mu * cg[0] * cg[0];
      inertia(1, 2) = inertia(2, 1) = -mu * cg[0] * cg[1];
    }
    s.mass.setZero();
    s.mass.topLeftCorner<3, 3>() = mu * Eigen::Matrix3d::Identity();
    s.mass.topRightCorner<3, 3>() = -mu * skew(xi);
    s.mass.bottomLeftCorner<3, 3>() = mu * skew(xi);
    s.mass.bottomRightCorner<3, 3>() = inertia;
    if (!positiveDefinite(s.mass, nullptr))
      fail(m.keyPos("inertia_diag"), path,
           "the mass matrix of the station at r_m = " + fmt(s.r_m) + " is not positive definite",
           "i11, i22, i33 > 0 and, with cg_offset_m, inertia about the reference line that includes the "
           "offset "
           "(i22 > mu x3^2, i33 > mu x2^2), or inertia_about_cg: true");
  }
  return s;
}

void Reader::readBlade(const Tree& t, const std::string& path, const Tree* radius_node, double radius,
                       BladeSpec& b) const {
  const MapView m = map(t, path, {"root_radius_m", "length_m", "elements", "twist", "sections"});
  b.root_radius_m = numberOr(m, "root_radius_m", 0.0, kNonNegative);
  const Tree* length_node = m.get("length_m");
  if (length_node) b.length_m = number(*length_node, m.at("length_m"), kPositive);
  if (radius_node) {
    if (!(radius > b.root_radius_m))
      fail(*radius_node, "rotor.radius_m", "out of range: " + radius_node->text,
           "radius_m > blade.root_radius_m = " + fmt(b.root_radius_m));
    const double from_radius = radius - b.root_radius_m;
    if (length_node && std::abs(b.length_m - from_radius) > 1.0e-9 * radius)
      fail(*length_node, m.at("length_m"),
           "inconsistent: length_m = " + fmt(b.length_m) +
               " but rotor.radius_m - root_radius_m = " + fmt(from_radius),
           "length_m = radius_m - root_radius_m (to 1e-9 relative), or give only one of them");
    b.length_m = from_radius;
  } else if (!length_node) {
    fail(t, m.at("length_m"), "missing required key 'length_m'", "length_m > 0 (m), or rotor.radius_m");
  }
  b.elements = static_cast<int>(
      integer(m.need("elements", "elements: the number of beam elements, an integer in [1, 100000]"),
              m.at("elements"),
              ICheck{[](long long v) { return v >= 1 && v <= kMaxElements; }, "an integer in [1, 100000]"}));

  BeamRange beam;
  beam.r0 = b.root_radius_m;
  beam.r1 = b.root_radius_m + b.length_m;
  beam.tol = kPositionTol * std::max(1.0, beam.r1);

  if (const Tree* tw = m.get("twist")) {
    const std::string tp = m.at("twist");
    const Tree& items = list(*tw, tp, "a list of {r_m, twist_deg}");
    for (std::size_t i = 0; i < items.items.size(); ++i) {
      const std::string ip = indexed(tp, i);
      const MapView st = map(items.items[i], ip, {"r_m", "twist_deg"});
      const Tree& rn = st.need("r_m", "r_m (m), from the rotation axis");
      TwistStation ts;
      ts.r_m = number(rn, st.at("r_m"));
      if (!beam.contains(ts.r_m)) fail(rn, st.at("r_m"), "out of range: " + rn.text, "r_m in " + beam.text());
      if (!b.twist.empty() && !(ts.r_m > b.twist.back().r_m))
        fail(rn, st.at("r_m"),
             "stations not increasing: r_m = " + fmt(ts.r_m) + " after " + fmt(b.twist.back().r_m),
             "r_m > " + fmt(b.twist.back().r_m) + " (stations in increasing r_m)");
      ts.twist_rad = needNumber(st, "twist_deg", kAny, "twist_deg (deg), nose up positive") * kDegToRad;
      b.twist.push_back(ts);
    }
  }

  const std::string sp = m.at("sections");
  const Tree& sec_node = m.need("sections", "sections: a list of stations {r_m, stiffness form, mass form}");
  const Tree& secs = list(sec_node, sp, "a list of stations {r_m, stiffness form, mass form}");
  if (secs.items.empty()) fail(sec_node, sp, "no stations", "at least one station");
  for (std::size_t i = 0; i < secs.items.size(); ++i) {
    const std::string ip = indexed(sp, i);
    SectionStation s = readStation(secs.items[i], ip, beam);
    if (!b.sections.empty() && !(s.r_m > b.sections.back().r_m)) {
      const Tree& rn = *secs.items[i].find("r_m");
      fail(rn, join(ip, "r_m"),
           "stations not increasing: r_m = " + fmt(s.r_m) + " after " + fmt(b.sections.back().r_m),
           "r_m > " + fmt(b.sections.back().r_m) + " (stations in increasing r_m)");
    }
    b.sections.push_back(s);
  }
}

void Reader::readRotor(const MapView& top, CaseSpec& c) const {
  const Tree& t = top.need("rotor", "a rotor: mapping with at least blade");
  const MapView m = map(t, "rotor",
                        {"blades", "omega_rad_s", "omega_rpm", "rotation", "spin_up", "root", "radius_m",
                         "blade", "control", "aero", "inflow"});
  RotorSpec& r = c.rotor;
  if (const Tree* n = m.get("blades")) {
    const long long nb = integer(*n, m.at("blades"));
    if (nb < 1 || nb > 64) fail(*n, m.at("blades"), "out of range: " + n->text, "an integer in [1, 64]");
    r.blades = static_cast<int>(nb);
  }
  const Tree* rad = m.get("omega_rad_s");
  const Tree* rpm = m.get("omega_rpm");
  if (rad && rpm)
    fail(m.keyPos("omega_rpm"), m.at("omega_rpm"), "give either omega_rad_s or omega_rpm, not both",
         "exactly one of omega_rad_s, omega_rpm");
  const Check nonneg{[](double v) { return v >= 0.0; },
                     "a number >= 0 (use rotation: cw for a clockwise rotor)"};
  if (rad) r.omega_rad_s = number(*rad, m.at("omega_rad_s"), nonneg);
  if (rpm) r.omega_rad_s = number(*rpm, m.at("omega_rpm"), nonneg) * kRpmToRadS;
  r.clockwise = choiceOr(m, "rotation", {"ccw", "cw"}, "ccw") == "cw";
  if (const Tree* n = m.get("spin_up")) r.omega_time_function = timeFunction(*n, m.at("spin_up"));
  double radius = 0.0;
  const Tree* radius_node = m.get("radius_m");
  if (radius_node) radius = number(*radius_node, m.at("radius_m"), kPositive);
  readBlade(m.need("blade", "blade: length_m, elements, sections"), m.at("blade"), radius_node, radius,
            r.blade);
  const double beam_root = r.blade.root_radius_m;
  r.radius_m = r.blade.root_radius_m + r.blade.length_m;
  if (const Tree* n = m.get("aero")) {
    const std::string ap = m.at("aero");
    const MapView am = map(*n, ap,
                           {"chord_m", "airfoil", "airfoils", "aero_centre_offset_m", "root_cutout_m",
                            "tip_loss", "gauss_points", "pitch_rate_terms"});
    AeroSpec& a = r.aero;
    a.enabled = true;
    const Tree& ch = am.need("chord_m", "chord_m: a number > 0, or a list [{r_m, chord_m}, ...]");
    if (ch.kind == Tree::Kind::Seq) {
      for (std::size_t i = 0; i < ch.items.size(); ++i) {
        const MapView cm = map(ch.items[i], indexed(am.at("chord_m"), i), {"r_m", "chord_m"});
        const double rr = number(cm.need("r_m", "r_m"), cm.at("r_m"));
        const double cc = number(cm.need("chord_m", "chord_m > 0"), cm.at("chord_m"), kPositive);
        if (!a.chord_m.empty() && rr <= a.chord_m.back().first)
          fail(*cm.get("r_m"), cm.at("r_m"), "out of range: stations must increase", "increasing r_m");
        a.chord_m.emplace_back(rr, cc);
      }
      if (a.chord_m.empty()) fail(ch, am.at("chord_m"), "empty chord table", "at least one station");
    } else {
      a.chord_m.emplace_back(0.0, number(ch, am.at("chord_m"), kPositive));
    }
    const auto readAirfoil = [&](const Tree& af, const std::string& ap, AeroSpec::Station& st) {
      const MapView fm = map(af, ap, {"linear", "c81", "csv", "r_m"});
      if (const Tree* ln = fm.get("linear")) {
        const MapView lm = map(*ln, fm.at("linear"), {"cl_alpha_per_rad", "alpha0_deg", "cd0", "cm0"});
        st.airfoil = AeroSpec::Airfoil::Linear;
        st.cl_alpha_per_rad = numberOr(lm, "cl_alpha_per_rad", 5.73, kPositive);
        st.alpha0_rad = numberOr(lm, "alpha0_deg", 0.0) * kDegToRad;
        st.cd0 = numberOr(lm, "cd0", 0.01, kNonNegative);
        st.cm0 = numberOr(lm, "cm0", 0.0);
      } else if (const Tree* cn = fm.get("c81")) {
        st.airfoil = AeroSpec::Airfoil::C81;
        st.file = resolveFile(*cn, fm.at("c81"), "a C81 airfoil table");
        (void)readC81(st.file);  // validated here: errors name the table file, line and field
      } else if (const Tree* cs = fm.get("csv")) {
        st.airfoil = AeroSpec::Airfoil::Csv;
        st.file = resolveFile(*cs, fm.at("csv"), "a CSV polar (alpha_deg, cl, cd, cm)");
        (void)readCsvPolar(st.file);
      } else {
        fail(af, ap, "no airfoil given", "one of linear, c81, csv");
      }
      return fm.get("r_m");
    };
    const Tree* one = am.get("airfoil");
    const Tree* many = am.get("airfoils");
    if (one && many)
      fail(am.keyPos("airfoils"), am.at("airfoils"), "give either airfoil or airfoils, not both",
           "airfoil: {...} for one section, airfoils: [{r_m, ...}, ...] for a spanwise distribution");
    if (many) {
      const std::string lp = am.at("airfoils");
      if (many->kind != Tree::Kind::Seq || many->items.empty())
        fail(*many, lp, "wrong type: got " + describe(*many), "a list of {r_m, linear | c81 | csv}");
      for (std::size_t i = 0; i < many->items.size(); ++i) {
        AeroSpec::Station st;
        const Tree* rn = readAirfoil(many->items[i], indexed(lp, i), st);
        if (!rn) fail(many->items[i], indexed(lp, i), "missing required key 'r_m'", "r_m (m) of the station");
        st.r_m = number(*rn, indexed(lp, i) + ".r_m");
        if (!a.stations.empty() && st.r_m <= a.stations.back().r_m)
          fail(*rn, indexed(lp, i) + ".r_m", "out of range: stations must increase", "increasing r_m");
        a.stations.push_back(st);
      }
    } else {
      AeroSpec::Station st;
      const Tree& af = am.need("airfoil", "airfoil: {linear: {...}} | {c81: FILE} | {csv: FILE}");
      if (readAirfoil(af, am.at("airfoil"), st))
        fail(af, am.at("airfoil"), "r_m belongs to the airfoils list", "airfoil: {linear | c81 | csv}");
      a.airfoil = st.airfoil;
      a.cl_alpha_per_rad = st.cl_alpha_per_rad;
      a.alpha0_rad = st.alpha0_rad;
      a.cd0 = st.cd0;
      a.cm0 = st.cm0;
      a.airfoil_file = st.file;
    }
    a.ac_offset_m = numberOr(am, "aero_centre_offset_m", 0.0);
    a.root_cutout_m = numberOr(am, "root_cutout_m", beam_root, kNonNegative);
    a.tip_loss = choiceOr(am, "tip_loss", {"prandtl", "none"}, "none") == "prandtl";
    if (const Tree* pr = am.get("pitch_rate_terms"))
      a.pitch_rate_terms = boolean(*pr, am.at("pitch_rate_terms"));
    if (auto g = optInteger(am, "gauss_points", kAtLeast1)) {
      if (*g > 5) fail(*am.get("gauss_points"), am.at("gauss_points"), "out of range", "1 to 5");
      a.gauss_points = static_cast<int>(*g);
    }
  }
  if (const Tree* n = m.get("inflow")) {
    const MapView im = map(*n, m.at("inflow"), {"model", "harmonics", "radial_shapes"});
    const std::string model =
        choiceOr(im, "model", {"none", "uniform", "drees", "pitt_peters", "peters_he"}, "uniform");
    using M = InflowSpec::Model;
    r.inflow.model = model == "none"          ? M::None
                     : model == "uniform"     ? M::Uniform
                     : model == "drees"       ? M::Drees
                     : model == "pitt_peters" ? M::PittPeters
                                              : M::PetersHe;
    if (auto h = optInteger(im, "harmonics", kAtLeast1)) r.inflow.harmonics = static_cast<int>(*h);
    if (auto h = optInteger(im, "radial_shapes", kAtLeast1)) r.inflow.radial_shapes = static_cast<int>(*h);
  }
  if (const Tree* n = m.get("root")) {
    const MapView root = map(*n, m.at("root"), {"type", "precone_deg", "hinges"});
    const std::string type =
        root.get("type") ? choice(*root.get("type"), root.at("type"), {"clamped", "articulated"}) : "clamped";
    r.root = type == "articulated" ? RotorSpec::Root::Articulated : RotorSpec::Root::Clamped;
    const Check cone{[](double v) { return std::abs(v) <= 30.0; }, "a precone in [-30, 30] deg"};
    r.precone_rad = numberOr(root, "precone_deg", 0.0, cone) * kDegToRad;
    const Tree* hn = root.get("hinges");
    if (r.root == RotorSpec::Root::Articulated) {
      if (!hn)
        fail(*n, root.at("hinges"), "missing required key 'hinges'",
             "hinges: [{type: flap | lag | pitch, radius_m, ...}, ...] from the hub outwards");
      const std::string hp = root.at("hinges");
      if (hn->kind != Tree::Kind::Seq || hn->items.empty() || hn->items.size() > 3)
        fail(*hn, hp, "wrong type: got " + describe(*hn), "a list of 1 to 3 hinges");
      double last = -1.0;
      for (std::size_t i = 0; i < hn->items.size(); ++i) {
        const std::string ip = indexed(hp, i);
        const MapView hm = map(hn->items[i], ip,
                               {"type", "radius_m", "spring_Nm_per_rad", "damper_Nms_per_rad", "delta3_deg"});
        HingeSpec h;
        const std::string ht =
            choice(hm.need("type", "type: flap | lag | pitch"), hm.at("type"), {"flap", "lag", "pitch"});
        h.type = ht == "flap"  ? HingeSpec::Type::Flap
                 : ht == "lag" ? HingeSpec::Type::Lag
                               : HingeSpec::Type::Pitch;
        for (const auto& o : r.hinges)
          if (o.type == h.type)
            fail(*hm.get("type"), hm.at("type"), "a second " + ht + " hinge",
                 "at most one hinge of each type");
        const Tree& rn = hm.need("radius_m", "radius_m >= 0 (m, from the rotation axis)");
        h.radius_m = number(rn, hm.at("radius_m"), kNonNegative);
        if (h.radius_m < last)
          fail(rn, hm.at("radius_m"), "out of range: hinges must be listed from the hub outwards",
               "radius_m >= " + fmt(last));
        if (h.radius_m > beam_root + 1e-12)
          fail(rn, hm.at("radius_m"),
               "out of range: the hinge lies outboard of the beam root (" + fmt(beam_root) + " m)",
               "radius_m <= rotor.blade.root_radius_m");
        last = h.radius_m;
        h.spring_Nm_per_rad = numberOr(hm, "spring_Nm_per_rad", 0.0, kNonNegative);
        h.damper_Nms_per_rad = numberOr(hm, "damper_Nms_per_rad", 0.0, kNonNegative);
        if (hm.get("delta3_deg") && h.type == HingeSpec::Type::Lag)
          fail(hm.keyPos("delta3_deg"), hm.at("delta3_deg"), "delta3_deg applies to the flap or pitch hinge",
               "delta3_deg on the flap hinge or the pitch bearing (CASE_FORMAT.md puts it on the pitch "
               "bearing)");
        const Check d3{[](double v) { return std::abs(v) < 80.0; }, "an angle in (-80, 80) deg"};
        h.delta3_rad = numberOr(hm, "delta3_deg", 0.0, d3) * kDegToRad;
        for (const auto& o : r.hinges)
          if (o.delta3_rad != 0.0 && h.delta3_rad != 0.0)
            fail(hm.keyPos("delta3_deg"), hm.at("delta3_deg"),
                 "delta3 given twice (flap hinge and pitch bearing)", "delta3_deg on one of them");
        r.hinges.push_back(h);
      }
    } else if (hn) {
      fail(root.keyPos("hinges"), root.at("hinges"), "hinges given but the root type is clamped",
           "type: articulated");
    }
  }
  if (const Tree* n = m.get("control")) {
    const std::string cp = m.at("control");
    if (r.root != RotorSpec::Root::Articulated)
      fail(m.keyPos("control"), cp, "a control system needs an articulated root with a pitch hinge",
           "rotor.root.type: articulated with a hinge of type pitch");
    bool has_pitch = false;
    for (const auto& h : r.hinges) has_pitch = has_pitch || h.type == HingeSpec::Type::Pitch;
    if (!has_pitch)
      fail(m.keyPos("control"), cp, "a control system needs a pitch hinge",
           "a hinge {type: pitch, radius_m: ...}");
    const MapView cm = map(*n, cp, {"pitch_horn", "pitch_link", "swashplate", "controls"});
    ControlSpec& ctl = r.control;
    ctl.enabled = true;
    const MapView horn =
        map(cm.need("pitch_horn", "pitch_horn: {attach_m: [x, y, z]}"), cm.at("pitch_horn"), {"attach_m"});
    const auto at = numbers(horn.need("attach_m", "attach_m: [x, y, z] (m)"), horn.at("attach_m"), 3);
    ctl.horn_attach_m = Eigen::Vector3d(at[0], at[1], at[2]);
    const MapView link =
        map(cm.need("pitch_link", "pitch_link: {stiffness_N_m, lower_end_m, ...}"), cm.at("pitch_link"),
            {"stiffness_N_m", "damping_Ns_m", "lower_end_m", "length_m"});
    ctl.link_stiffness_N_m =
        number(link.need("stiffness_N_m", "stiffness_N_m > 0"), link.at("stiffness_N_m"), kPositive);
    ctl.link_damping_Ns_m = numberOr(link, "damping_Ns_m", 0.0, kNonNegative);
    const auto le =
        numbers(link.need("lower_end_m", "lower_end_m: [x, y, z] (m, frame a)"), link.at("lower_end_m"), 3);
    ctl.link_lower_end_m = Eigen::Vector3d(le[0], le[1], le[2]);
    ctl.link_length_m = numberOr(link, "length_m", -1.0, kPositive);
    if (const Tree* sn = cm.get("swashplate")) {
      const MapView sw =
          map(*sn, cm.at("swashplate"), {"phase_deg", "height_m", "tilt_cos_deg", "tilt_sin_deg", "servos"});
      ctl.swashplate_phase_rad = numberOr(sw, "phase_deg", 0.0) * kDegToRad;
      if (const Tree* sv = sw.get("servos")) readServos(*sv, sw, ctl);
      if (sw.get("height_m") || sw.get("tilt_cos_deg") || sw.get("tilt_sin_deg")) {
        ctl.mode = ControlSpec::Mode::Swashplate;
        ctl.height_m = numberOr(sw, "height_m", 0.0);
        ctl.tilt_cos_rad = numberOr(sw, "tilt_cos_deg", 0.0) * kDegToRad;
        ctl.tilt_sin_rad = numberOr(sw, "tilt_sin_deg", 0.0) * kDegToRad;
      }
    }
    if (const Tree* cn = cm.get("controls")) {
      if (ctl.mode == ControlSpec::Mode::Swashplate)
        fail(cm.keyPos("controls"), cm.at("controls"),
             "give either controls or the swashplate's height and tilts, not both", "one of the two");
      const MapView cc = map(*cn, cm.at("controls"), {"collective_deg", "cyclic_cos_deg", "cyclic_sin_deg"});
      ctl.collective_rad = numberOr(cc, "collective_deg", 0.0) * kDegToRad;
      ctl.cyclic_cos_rad = numberOr(cc, "cyclic_cos_deg", 0.0) * kDegToRad;
      ctl.cyclic_sin_rad = numberOr(cc, "cyclic_sin_deg", 0.0) * kDegToRad;
      if (ctl.servos)
        fail(cm.keyPos("controls"), cm.at("controls"),
             "servos command the swashplate's height and tilts, not the pitch controls",
             "swashplate: {height_m, tilt_cos_deg, tilt_sin_deg, servos: {...}}");
    }
    if (ctl.servos) ctl.mode = ControlSpec::Mode::Swashplate;
  }
}

// rotor.control.swashplate.servos (control/servo_swashplate.hpp).
void Reader::readServos(const Tree& t, const MapView& sw, ControlSpec& ctl) const {
  const std::string path = sw.at("servos");
  const MapView so = map(t, path, {"radius_m", "azimuths_deg", "stiffness_N_m", "damping_Ns_m"});
  ctl.servos = true;
  ctl.servo_radius_m = number(so.need("radius_m", "radius_m > 0"), so.at("radius_m"), kPositive);
  const auto az =
      numbers(so.need("azimuths_deg", "azimuths_deg: [a, b, c] (three servos)"), so.at("azimuths_deg"), 3);
  for (int j = 0; j < 3; ++j) ctl.servo_azimuths_rad[static_cast<std::size_t>(j)] = az[j] * kDegToRad;
  // the three servo points must fix the plate: det[1, cos φ_j, sin φ_j] ≠ 0 (not all on one line)
  Eigen::Matrix3d G;
  for (int j = 0; j < 3; ++j) G.row(j) << 1.0, std::cos(az[j] * kDegToRad), std::sin(az[j] * kDegToRad);
  if (std::abs(G.determinant()) < 1e-3)
    fail(so.keyPos("azimuths_deg"), so.at("azimuths_deg"), "the three servos do not fix the plate's tilts",
         "three distinct azimuths, e.g. [0, 120, 240]");
  ctl.servo_stiffness_N_m =
      number(so.need("stiffness_N_m", "stiffness_N_m > 0"), so.at("stiffness_N_m"), kPositive);
  ctl.servo_damping_Ns_m = numberOr(so, "damping_Ns_m", 0.0, kNonNegative);
}

void Reader::readAnalysis(const MapView& top, CaseSpec& c) const {
  const Tree& t = top.need("analysis", "analysis: with at least type (static | transient)");
  const MapView m =
      map(t, "analysis",
          {"type", "integrator", "dt_s", "steps_per_rev", "t_end_s", "revolutions", "newton", "initial_state",
           "output_every", "linear_solver", "jacobian_update", "continuation", "modes", "ida", "periodic"});
  AnalysisSpec& a = c.analysis;
  const Tree& type_node = m.need("type", "type: static | transient | modes | periodic | trim");
  const std::string type =
      choice(type_node, m.at("type"), {"static", "transient", "modes", "periodic", "trim"});
  a.type = type == "static"      ? AnalysisSpec::Type::Static
           : type == "transient" ? AnalysisSpec::Type::Transient
           : type == "modes"     ? AnalysisSpec::Type::Modes
           : type == "periodic"  ? AnalysisSpec::Type::Periodic
                                 : AnalysisSpec::Type::Trim;
  const bool periodic = a.type == AnalysisSpec::Type::Periodic || a.type == AnalysisSpec::Type::Trim;
  if (const Tree* n = m.get("modes")) {
    if (a.type != AnalysisSpec::Type::Modes)
      fail(m.keyPos("modes"), m.at("modes"), "modes settings given but analysis type is '" + type + "'",
           "type: modes");
    const MapView mm = map(*n, m.at("modes"), {"count", "omega_sweep_rad_s", "omega_sweep_rpm"});
    if (auto v = optInteger(mm, "count", kAtLeast1)) a.modes.count = static_cast<int>(*v);
    const Tree* rad = mm.get("omega_sweep_rad_s");
    const Tree* rpm = mm.get("omega_sweep_rpm");
    if (rad && rpm)
      fail(mm.keyPos("omega_sweep_rpm"), mm.at("omega_sweep_rpm"),
           "give either omega_sweep_rad_s or omega_sweep_rpm, not both", "exactly one of the two");
    if (rad || rpm) {
      const Tree& l = rad ? *rad : *rpm;
      const std::string lp = mm.at(rad ? "omega_sweep_rad_s" : "omega_sweep_rpm");
      if (l.kind != Tree::Kind::Seq || l.items.empty())
        fail(l, lp, "wrong type: got " + describe(l), "a non-empty list of spin rates >= 0");
      const double f = rad ? 1.0 : 2.0 * std::numbers::pi / 60.0;
      for (std::size_t i = 0; i < l.items.size(); ++i) {
        const double v = number(l.items[i], indexed(lp, i), kNonNegative) * f;
        if (!a.modes.omega_sweep_rad_s.empty() && v <= a.modes.omega_sweep_rad_s.back())
          fail(l.items[i], indexed(lp, i), "out of range: spin rates must increase", "an increasing list");
        a.modes.omega_sweep_rad_s.push_back(v);
      }
    }
  }
  const bool transient = a.type == AnalysisSpec::Type::Transient;
  if (periodic) {
    if (!(c.rotor.omega_rad_s > 0.0))
      fail(type_node, m.at("type"),
           "a " + type + " analysis needs a rotating rotor, but rotor omega is " + fmt(c.rotor.omega_rad_s),
           "rotor.omega_rad_s or omega_rpm > 0");
    const TimeFunction& g = c.rotor.omega_time_function;
    if (g.type != TimeFunction::Type::Constant || g.value != 1.0)
      fail(type_node, m.at("type"),
           "a " + type + " analysis needs a constant rotor speed, but rotor.spin_up is set",
           "no rotor.spin_up (the periodic state is at constant omega)");
  }
  if (const Tree* n = m.get("periodic")) {
    if (!periodic)
      fail(m.keyPos("periodic"), m.at("periodic"),
           "periodic settings given but analysis type is '" + type + "'", "type: periodic or trim");
    const MapView pm =
        map(*n, m.at("periodic"),
            {"tol_state", "tol_CT_over_sigma", "tol_beta_deg", "min_revolutions", "max_revolutions"});
    PeriodicSpec& p = a.periodic;
    p.tol_state = numberOr(pm, "tol_state", p.tol_state, kPositive);
    p.tol_CT_over_sigma_given = pm.get("tol_CT_over_sigma") != nullptr;
    p.tol_CT_over_sigma = numberOr(pm, "tol_CT_over_sigma", p.tol_CT_over_sigma, kPositive);
    p.tol_beta_given = pm.get("tol_beta_deg") != nullptr;
    p.tol_beta_rad = numberOr(pm, "tol_beta_deg", p.tol_beta_rad / kDegToRad, kPositive) * kDegToRad;
    if (auto v = optInteger(pm, "min_revolutions", kAtLeast1)) p.min_revolutions = static_cast<int>(*v);
    if (auto v = optInteger(pm, "max_revolutions", kAtLeast1)) p.max_revolutions = static_cast<int>(*v);
    if (p.max_revolutions < p.min_revolutions)
      fail(*pm.get(pm.get("max_revolutions") ? "max_revolutions" : "min_revolutions"),
           pm.at(pm.get("max_revolutions") ? "max_revolutions" : "min_revolutions"),
           "out of range: max_revolutions " + std::to_string(p.max_revolutions) + " < min_revolutions " +
               std::to_string(p.min_revolutions),
           "max_revolutions >= min_revolutions");
  }

  if (const Tree* n = m.get("integrator")) {
    a.integrator = choice(*n, m.at("integrator"), {"bdf2", "ida"}) == "ida" ? AnalysisSpec::Integrator::Ida
                                                                            : AnalysisSpec::Integrator::Bdf2;
  }
  if (const Tree* n = m.get("ida")) {
    if (a.integrator != AnalysisSpec::Integrator::Ida)
      fail(m.keyPos("ida"), m.at("ida"), "ida settings given but the integrator is not ida",
           "integrator: ida");
    const MapView im = map(*n, m.at("ida"), {"rtol", "atol", "max_order", "linear", "calc_ic"});
    a.ida.rtol = numberOr(im, "rtol", a.ida.rtol, kPositive);
    a.ida.atol = numberOr(im, "atol", a.ida.atol, kPositive);
    if (const Tree* o = im.get("max_order")) {
      const long long v = integer(*o, im.at("max_order"));
      if (v < 1 || v > 5)
        fail(*o, im.at("max_order"), "out of range: " + o->text, "an integer in [1, 5] (2 advised)");
      a.ida.max_order = static_cast<int>(v);
    }
    a.ida.linear = choiceOr(im, "linear", {"project", "sundials_klu"}, "project") == "project"
                       ? IdaSpec::Linear::Project
                       : IdaSpec::Linear::SundialsKlu;
    if (const Tree* b = im.get("calc_ic")) a.ida.calc_ic = boolean(*b, im.at("calc_ic"));
  }

  const double omega = c.rotor.omega_rad_s;
  const auto need_omega = [&](const std::string& k) {
    if (!(omega > 0.0))
      fail(*m.get(k), m.at(k), k + " needs a rotating rotor, but rotor omega is " + fmt(omega),
           "rotor.omega_rad_s or omega_rpm > 0, or " + std::string(k == "revolutions" ? "t_end_s" : "dt_s"));
  };

  const Tree* dt = m.get("dt_s");
  const Tree* spr = m.get("steps_per_rev");
  if (dt && spr)
    fail(m.keyPos("steps_per_rev"), m.at("steps_per_rev"), "give either dt_s or steps_per_rev, not both",
         "exactly one of dt_s, steps_per_rev");
  if (dt) a.dt_s = number(*dt, m.at("dt_s"), kPositive);
  if (spr) {
    const long long n = integer(*spr, m.at("steps_per_rev"));
    need_omega("steps_per_rev");
    a.dt_s = 2.0 * std::numbers::pi / (omega * static_cast<double>(n));
  }
  if (transient && !dt && !spr)
    fail(t, m.at("dt_s"), "missing required key 'dt_s' (or 'steps_per_rev')",
         "dt_s > 0 (s) or steps_per_rev >= 1 for a transient analysis");
  if (periodic) {
    if (!dt && !spr)
      fail(t, m.at("steps_per_rev"), "missing required key 'steps_per_rev' (or 'dt_s')",
           "steps_per_rev >= 8 for a " + type + " analysis");
    if (a.integrator != AnalysisSpec::Integrator::Bdf2)
      fail(*m.get("integrator"), m.at("integrator"), "a " + type + " analysis marches with bdf2 only",
           "integrator: bdf2");
    const double period = 2.0 * std::numbers::pi / omega;
    const double steps = period / a.dt_s;
    const long long ns = std::llround(steps);
    if (dt && std::abs(steps - static_cast<double>(ns)) > 1e-9 * steps)
      fail(*dt, m.at("dt_s"),
           "dt_s " + fmt(a.dt_s) + " s does not divide the revolution (" + fmt(period) +
               " s) into whole steps",
           "steps_per_rev (or dt_s = 2 pi/(omega N))");
    if (ns < 8)
      fail(dt ? *dt : *spr, m.at(dt ? "dt_s" : "steps_per_rev"),
           "out of range: " + std::to_string(ns) + " steps per revolution",
           "at least 8 steps per revolution");
    a.steps_per_rev = static_cast<int>(ns);
    a.dt_s = period / static_cast<double>(ns);
  }

  const Tree* tend = m.get("t_end_s");
  const Tree* revs = m.get("revolutions");
  if (tend && revs)
    fail(m.keyPos("revolutions"), m.at("revolutions"), "give either t_end_s or revolutions, not both",
         "exactly one of t_end_s, revolutions");
  if (tend) a.t_end_s = number(*tend, m.at("t_end_s"), kPositive);
  if (revs) {
    const double n = number(*revs, m.at("revolutions"), kPositive);
    need_omega("revolutions");
    a.t_end_s = n * 2.0 * std::numbers::pi / omega;
  }
  if (periodic && (tend || revs)) {  // the bound on each periodic solution's revolutions
    const std::string k = tend ? "t_end_s" : "revolutions";
    const Tree* pn = m.get("periodic");
    if (pn && pn->find("max_revolutions"))
      fail(m.keyPos(k), m.at(k), "give either " + k + " or periodic.max_revolutions, not both",
           "one bound on the revolutions of a periodic solution");
    const double nrev = a.t_end_s * omega / (2.0 * std::numbers::pi);
    a.periodic.max_revolutions = static_cast<int>(std::max(1.0, std::ceil(nrev - 1e-9)));
    if (a.periodic.max_revolutions < a.periodic.min_revolutions)
      fail(tend ? *tend : *revs, m.at(k),
           "out of range: " + fmt(nrev) + " revolutions < periodic.min_revolutions " +
               std::to_string(a.periodic.min_revolutions),
           "at least min_revolutions (a periodic solution needs two revolutions to compare)");
  }
  if (transient && !tend && !revs)
    fail(t, m.at("t_end_s"), "missing required key 't_end_s' (or 'revolutions')",
         "t_end_s > 0 (s) or revolutions > 0 for a transient analysis");
  if (transient && a.t_end_s < a.dt_s * (1.0 - 1.0e-12)) {
    const Tree& n = tend ? *tend : *revs;
    fail(n, m.at(tend ? "t_end_s" : "revolutions"),
         "out of range: the end time " + fmt(a.t_end_s) + " s is shorter than one time step (" + fmt(a.dt_s) +
             " s)",
         "t_end_s >= dt_s");
  }

  if (const Tree* n = m.get("newton")) {
    const MapView nm = map(*n, m.at("newton"), {"tol", "max_iter"});
    a.newton.tol = numberOr(nm, "tol", a.newton.tol, kPositive);
    if (auto v = optInteger(nm, "max_iter", kAtLeast1)) a.newton.max_iter = static_cast<int>(*v);
  }
  a.initial_state = choiceOr(m, "initial_state", {"steady", "undeformed"}, "steady") == "steady"
                        ? AnalysisSpec::InitialState::Steady
                        : AnalysisSpec::InitialState::Undeformed;
  if (auto v = optInteger(m, "output_every", kAtLeast1)) a.output_every = static_cast<int>(*v);
  a.linear_solver = choiceOr(m, "linear_solver", {"umfpack", "klu"}, "klu") == "klu"
                        ? AnalysisSpec::LinearSolver::Klu
                        : AnalysisSpec::LinearSolver::Umfpack;
  a.jacobian_update = choiceOr(m, "jacobian_update", {"full", "modified"}, "modified") == "full"
                          ? AnalysisSpec::JacobianUpdate::Full
                          : AnalysisSpec::JacobianUpdate::Modified;
  if (const Tree* n = m.get("continuation")) {
    const MapView cm = map(*n, m.at("continuation"), {"min_fraction", "max_steps"});
    a.continuation_min_fraction =
        numberOr(cm, "min_fraction", a.continuation_min_fraction,
                 Check{[](double v) { return v > 0.0 && v <= 1.0; }, "a number in (0, 1]"});
    if (auto v = optInteger(cm, "max_steps", kAtLeast1)) a.continuation_max_steps = static_cast<int>(*v);
  }
}

// ----------------------------------------------------------------------------------------------- trim --

void Reader::readTrim(const MapView& top, CaseSpec& c) const {
  const bool is_trim = c.analysis.type == AnalysisSpec::Type::Trim;
  const Tree* n = top.get("trim");
  if (!n) {
    if (is_trim) {
      const Tree& an = *top.get("analysis");
      fail(*an.find("type"), "analysis.type", "analysis type 'trim' needs a top-level 'trim:' block",
           "trim: {targets: {CT_over_sigma: ..., beta_1c_deg: ..., beta_1s_deg: ...}}");
    }
    return;
  }
  if (!is_trim)
    fail(top.keyPos("trim"), "trim", "trim settings given but analysis.type is not 'trim'",
         "analysis.type: trim");
  const MapView m =
      map(*n, "trim", {"targets", "controls", "tol", "max_iter", "max_step_deg", "perturbation_deg"});
  TrimSpec& tr = c.trim;
  const ControlSpec& ctl = c.rotor.control;
  if (!ctl.enabled)
    fail(top.keyPos("trim"), "trim",
         "trim moves the controls of the pitch links, but rotor.control is not given",
         "rotor.control with pitch_horn, pitch_link and controls (or swashplate height and tilts)");
  const bool swash = ctl.mode == ControlSpec::Mode::Swashplate;
  const MapView tm = map(m.need("targets", "targets: {CT_over_sigma, beta_1c_deg, beta_1s_deg} (any subset)"),
                         m.at("targets"), {"CT_over_sigma", "beta_1c_deg", "beta_1s_deg"});
  using T = TrimSpec::Target;
  using C = TrimSpec::Control;
  if (const Tree* v = tm.get("CT_over_sigma")) {
    if (!c.rotor.aero.enabled)
      fail(tm.keyPos("CT_over_sigma"), tm.at("CT_over_sigma"), "a thrust target needs rotor.aero",
           "rotor.aero (lifting line) for a C_T/sigma target");
    tr.targets.push_back(T::CT_over_sigma);
    tr.target_values.push_back(number(*v, tm.at("CT_over_sigma")));
  }
  if (const Tree* v = tm.get("beta_1c_deg")) {
    tr.targets.push_back(T::Beta1c);
    tr.target_values.push_back(number(*v, tm.at("beta_1c_deg")) * kDegToRad);
  }
  if (const Tree* v = tm.get("beta_1s_deg")) {
    tr.targets.push_back(T::Beta1s);
    tr.target_values.push_back(number(*v, tm.at("beta_1s_deg")) * kDegToRad);
  }
  if (tr.targets.empty())
    fail(*m.get("targets"), m.at("targets"), "no trim target given",
         "at least one of CT_over_sigma, beta_1c_deg, beta_1s_deg");
  const std::vector<std::string> names =
      swash ? std::vector<std::string>{"height", "tilt_cos", "tilt_sin"}
            : std::vector<std::string>{"collective", "cyclic_cos", "cyclic_sin"};
  const auto control = [&](int k) {
    static const C plain[3] = {C::Collective, C::CyclicCos, C::CyclicSin};
    static const C sw[3] = {C::Height, C::TiltCos, C::TiltSin};
    return swash ? sw[k] : plain[k];
  };
  if (const Tree* cn = m.get("controls")) {
    const std::string cp = m.at("controls");
    if (cn->kind != Tree::Kind::Seq || cn->items.empty())
      fail(*cn, cp, "wrong type: got " + describe(*cn), "a list of controls: " + joinList(names));
    for (std::size_t i = 0; i < cn->items.size(); ++i) {
      const std::string ip = indexed(cp, i);
      const std::string other = swash ? "collective, cyclic_cos, cyclic_sin" : "height, tilt_cos, tilt_sin";
      const std::string v = cn->items[i].kind == Tree::Kind::Scalar ? cn->items[i].text : std::string();
      if (!v.empty() && other.find(v) != std::string::npos &&
          std::find(names.begin(), names.end(), v) == names.end())
        fail(cn->items[i], ip,
             "control '" + v + "' does not match rotor.control, which is given as " +
                 (swash ? "swashplate height and tilts" : "controls (collective and cyclic)"),
             "one of: " + joinList(names));
      const std::string name = choice(cn->items[i], ip, names);
      const int k = static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
      if (std::find(tr.controls.begin(), tr.controls.end(), control(k)) != tr.controls.end())
        fail(cn->items[i], ip, "control '" + name + "' listed twice", "each control at most once");
      tr.controls.push_back(control(k));
    }
    if (tr.controls.size() != tr.targets.size())
      fail(*cn, cp,
           std::to_string(tr.controls.size()) + " controls for " + std::to_string(tr.targets.size()) +
               " targets",
           "as many controls as targets");
  } else {  // the natural pairing: thrust ↔ collective, β1c ↔ longitudinal (sin), β1s ↔ lateral (cos)
    for (T t : tr.targets) tr.controls.push_back(control(t == T::CT_over_sigma ? 0 : t == T::Beta1c ? 2 : 1));
  }
  if (const Tree* tn = m.get("tol")) {
    const MapView tl = map(*tn, m.at("tol"), {"CT_over_sigma", "beta_deg"});
    tr.tol_CT_over_sigma = numberOr(tl, "CT_over_sigma", tr.tol_CT_over_sigma, kPositive);
    tr.tol_beta_rad = numberOr(tl, "beta_deg", tr.tol_beta_rad / kDegToRad, kPositive) * kDegToRad;
  }
  if (auto v = optInteger(m, "max_iter", kAtLeast1)) tr.max_iter = static_cast<int>(*v);
  tr.max_step_rad = numberOr(m, "max_step_deg", tr.max_step_rad / kDegToRad, kPositive) * kDegToRad;
  tr.perturbation_rad =
      numberOr(m, "perturbation_deg", tr.perturbation_rad / kDegToRad,
               Check{[](double v) { return v > 0.0 && v <= 1.0; }, "a number in (0, 1] (deg)"}) *
      kDegToRad;
}

// ---------------------------------------------------------------------------------------------- loads --

PointLoad Reader::readPointLoad(const MapView& m, const BeamRange& beam) const {
  PointLoad p;
  const Tree& at = *m.get("at");
  const std::string ap = m.at("at");
  const std::string expected = "tip, root or {r_m: x} with x in " + beam.text();
  if (at.kind == Tree::Kind::Map) {
    const MapView am = map(at, ap, {"r_m"});
    const Tree& rn = am.need("r_m", expected);
    p.at = PointLoad::At::Station;
    p.r_m = number(rn, am.at("r_m"));
    if (!beam.contains(p.r_m)) fail(rn, am.at("r_m"), "out of range: " + rn.text, "r_m in " + beam.text());
  } else if (at.kind == Tree::Kind::Scalar) {
    const std::string where = choice(at, ap, {"tip", "root"});
    p.at = where == "tip" ? PointLoad::At::Tip : PointLoad::At::Root;
    p.r_m = where == "tip" ? beam.r1 : beam.r0;
  } else {
    fail(at, ap, "wrong type: got " + describe(at), expected);
  }
  p.frame = frame(m);
  if (const Tree* n = m.get("force_N")) {
    const auto v = numbers(*n, m.at("force_N"), 3);
    p.force_N = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (const Tree* n = m.get("moment_Nm")) {
    const auto v = numbers(*n, m.at("moment_Nm"), 3);
    p.moment_Nm = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (const Tree* n = m.get("time_function")) p.time_function = timeFunction(*n, m.at("time_function"));
  return p;
}

DistributedLoad Reader::readDistributed(const Tree& t, const std::string& path, const BeamRange& beam) const {
  const MapView m = map(t, path, {"file", "frame", "time_function"});
  DistributedLoad d;
  const Tree& file_node = m.need("file", "file: a CSV with columns r_m, [psi_deg,] fx_N_m ... mz_Nm_m");
  const std::vector<std::string> value_cols = {"fx_N_m", "fy_N_m", "fz_N_m", "mx_Nm_m", "my_Nm_m", "mz_Nm_m"};
  std::vector<std::string> allowed = {"r_m", "psi_deg", "lift_N_m", "drag_N_m", "moment_Nm_m"};
  allowed.insert(allowed.end(), value_cols.begin(), value_cols.end());
  const CsvTable tab = table(file_node, m.at("file"), allowed, {"r_m"});
  d.file = tab.file;
  d.frame = frame(m);
  if (const Tree* n = m.get("time_function")) d.time_function = timeFunction(*n, m.at("time_function"));

  const auto col = [&](const std::string& name) { return tab.column(name); };
  const int ir = col("r_m"), ipsi = col("psi_deg");
  std::array<int, 6> iv{};
  for (std::size_t k = 0; k < 6; ++k) iv[k] = col(value_cols[k]);
  // Prescribed airloads (seed §V.B): lift (normal, +B3), drag (toward the trailing edge, −B2) and pitching
  // moment (nose up, +B1) per length, in the deformed section frame: a follower load.
  const int il = col("lift_N_m"), id = col("drag_N_m"), im = col("moment_Nm_m");
  const bool airloads = il >= 0 || id >= 0 || im >= 0;
  if (airloads) {
    for (std::size_t k = 0; k < 6; ++k)
      if (iv[k] >= 0)
        fail(file_node, m.at("file"),
             "table '" + tab.file + "' mixes airload columns (lift_N_m, drag_N_m, moment_Nm_m) with " +
                 value_cols[k],
             "either lift/drag/moment columns or fx..mz columns");
    if (m.get("frame") && d.frame != LoadFrame::B)
      fail(*m.get("frame"), m.at("frame"), "airload columns are section loads", "frame: B (or leave it out)");
    d.frame = LoadFrame::B;
  }
  const auto cell = [&](std::size_t row, int c) { return tab.rows[row][static_cast<std::size_t>(c)]; };
  const auto cell_col = [&](std::size_t row, int c) {
    return tab.cell_cols[row][static_cast<std::size_t>(c)];
  };

  std::vector<double> rs, psis;
  for (std::size_t i = 0; i < tab.rows.size(); ++i) {
    const double r = cell(i, ir);
    if (!beam.contains(r))
      throw InputError(tab.file, tab.row_lines[i], cell_col(i, ir), "r_m", "out of range: " + fmt(r),
                       "r_m in " + beam.text());
    rs.push_back(r);
    if (ipsi >= 0) {
      const double p = cell(i, ipsi);
      if (!(p >= 0.0 && p < 360.0))
        throw InputError(tab.file, tab.row_lines[i], cell_col(i, ipsi), "psi_deg", "out of range: " + fmt(p),
                         "psi_deg in [0, 360) (the table is periodic in azimuth; leave out the 360 row)");
      psis.push_back(p);
    }
  }
  std::sort(rs.begin(), rs.end());
  rs.erase(std::unique(rs.begin(), rs.end()), rs.end());
  std::sort(psis.begin(), psis.end());
  psis.erase(std::unique(psis.begin(), psis.end()), psis.end());
  const std::size_t npsi = ipsi >= 0 ? psis.size() : 1;

  std::vector<long> row_of(rs.size() * npsi, -1);
  for (std::size_t i = 0; i < tab.rows.size(); ++i) {
    const std::size_t jr =
        static_cast<std::size_t>(std::lower_bound(rs.begin(), rs.end(), cell(i, ir)) - rs.begin());
    const std::size_t jp = ipsi >= 0
                               ? static_cast<std::size_t>(
                                     std::lower_bound(psis.begin(), psis.end(), cell(i, ipsi)) - psis.begin())
                               : 0;
    long& slot = row_of[jr * npsi + jp];
    if (slot >= 0)
      throw InputError(tab.file, tab.row_lines[i], 1, ipsi >= 0 ? "psi_deg" : "r_m",
                       "duplicate row for r_m = " + fmt(cell(i, ir)) +
                           (ipsi >= 0 ? ", psi_deg = " + fmt(cell(i, ipsi)) : std::string()) +
                           " (first at line " +
                           std::to_string(tab.row_lines[static_cast<std::size_t>(slot)]) + ")",
                       "one row per r_m" + std::string(ipsi >= 0 ? " and psi_deg" : ""));
    slot = static_cast<long>(i);
  }
  for (std::size_t jr = 0; jr < rs.size(); ++jr)
    for (std::size_t jp = 0; jp < npsi; ++jp)
      if (row_of[jr * npsi + jp] < 0)
        fail(file_node, m.at("file"),
             "table '" + tab.file + "' has no row for r_m = " + fmt(rs[jr]) + ", psi_deg = " + fmt(psis[jp]),
             "rows forming a full r_m x psi_deg grid (" + std::to_string(rs.size()) + " x " +
                 std::to_string(psis.size()) + " rows)");

  d.r_m = rs;
  for (double p : psis) d.psi_rad.push_back(p * kDegToRad);
  d.values.resize(rs.size() * npsi);
  for (std::size_t k = 0; k < d.values.size(); ++k) {
    const std::size_t row = static_cast<std::size_t>(row_of[k]);
    for (std::size_t q = 0; q < 6; ++q)
      d.values[k](static_cast<int>(q)) = iv[q] >= 0 ? cell(row, iv[q]) : 0.0;
    if (airloads) {
      d.values[k](1) = id >= 0 ? -cell(row, id) : 0.0;
      d.values[k](2) = il >= 0 ? cell(row, il) : 0.0;
      d.values[k](3) = im >= 0 ? cell(row, im) : 0.0;
    }
  }
  return d;
}

void Reader::readLoads(const Tree& t, const std::string& path, const BeamRange& beam, CaseSpec& c) const {
  const Tree& items = list(t, path, "a list of loads: {at: ..., force_N: ...} or {distributed: {file: ...}}");
  for (std::size_t i = 0; i < items.items.size(); ++i) {
    const std::string ip = indexed(path, i);
    const Tree& item = items.items[i];
    if (item.kind == Tree::Kind::Map && item.find("distributed")) {
      const MapView m = map(item, ip, {"distributed"});
      c.distributed_loads.push_back(readDistributed(*m.get("distributed"), m.at("distributed"), beam));
    } else {
      const MapView m =
          map(item, ip, {"at", "frame", "force_N", "moment_Nm", "time_function", "distributed"});
      m.need("at", "at: tip | root | {r_m: x} for a point load, or distributed: {file: ...}");
      c.point_loads.push_back(readPointLoad(m, beam));
    }
  }
}

// ---------------------------------------------------------------------------------------------- the case --

CaseSpec Reader::resolve(const Tree& root) {
  CaseSpec c;
  c.file = file_;
  if (root.kind == Tree::Kind::Null)
    fail(Pos{}, "", "the case file is empty", "a mapping with schema_version, analysis and rotor");
  const MapView top =
      map(root, "", {"schema_version", "name", "analysis", "rotor", "loads", "output", "flight", "trim"});
  const Tree& sv = top.need("schema_version", "schema_version: 1");
  c.schema_version = static_cast<int>(integer(sv, "schema_version"));
  if (c.schema_version != 1)
    fail(sv, "schema_version", "schema_version " + sv.text + " is not supported by this version", "1");

  if (const Tree* n = top.get("name")) {
    c.name = trim(string(*n, "name", "a non-empty name without '/'"));
    if (c.name.empty() || c.name.find_first_of("/\\") != std::string::npos || c.name == "." || c.name == "..")
      fail(*n, "name", "not a usable name: '" + n->text + "' (it is also the default output folder)",
           "a non-empty name without '/' or '\\'");
  } else {
    c.name = fs::path(file_).stem().string();
  }

  readRotor(top, c);
  readAnalysis(top, c);
  if (const Tree* n = top.get("flight")) {
    const MapView f = map(*n, "flight",
                          {"air_density_kg_m3", "speed_of_sound_m_s", "advance_ratio", "speed_m_s",
                           "shaft_angle_deg", "climb_speed_m_s"});
    FlightSpec& fl = c.flight;
    fl.air_density_kg_m3 = numberOr(f, "air_density_kg_m3", fl.air_density_kg_m3, kPositive);
    fl.speed_of_sound_m_s = numberOr(f, "speed_of_sound_m_s", fl.speed_of_sound_m_s, kPositive);
    fl.shaft_angle_rad =
        numberOr(f, "shaft_angle_deg", 0.0,
                 Check{[](double v) { return std::abs(v) < 90.0; }, "an angle in (-90, 90) deg"}) *
        kDegToRad;
    const Tree* mu = f.get("advance_ratio");
    const Tree* v = f.get("speed_m_s");
    if (mu && v)
      fail(f.keyPos("speed_m_s"), f.at("speed_m_s"), "give either advance_ratio or speed_m_s, not both",
           "exactly one of the two");
    const double tip_speed = c.rotor.omega_rad_s * c.rotor.radius_m;
    if (mu) fl.advance_ratio = number(*mu, f.at("advance_ratio"), kNonNegative);
    if (v) {
      if (!(tip_speed > 0))
        fail(*v, f.at("speed_m_s"), "speed_m_s needs a rotating rotor", "rotor.omega_rad_s > 0");
      fl.advance_ratio =
          number(*v, f.at("speed_m_s"), kNonNegative) * std::cos(fl.shaft_angle_rad) / tip_speed;
    }
    if (const Tree* cl = f.get("climb_speed_m_s")) {
      if (!(tip_speed > 0))
        fail(*cl, f.at("climb_speed_m_s"), "climb_speed_m_s needs a rotating rotor", "rotor.omega_rad_s > 0");
      fl.climb_inflow_ratio = number(*cl, f.at("climb_speed_m_s")) / tip_speed;
    }
  }

  readTrim(top, c);

  BeamRange beam;
  beam.r0 = c.rotor.blade.root_radius_m;
  beam.r1 = c.rotor.blade.root_radius_m + c.rotor.blade.length_m;
  beam.tol = kPositionTol * std::max(1.0, beam.r1);
  if (const Tree* n = top.get("loads")) readLoads(*n, "loads", beam, c);

  int every = c.analysis.output_every;
  if (const Tree* n = top.get("output")) {
    const MapView om = map(*n, "output", {"every", "harmonics", "stations_r_over_R"});
    if (auto v = optInteger(om, "every", kAtLeast1)) every = static_cast<int>(*v);
    if (auto v = optInteger(om, "harmonics",
                            ICheck{[](long long h) { return h >= 1 && h <= 200; }, "an integer in [1, 200]"}))
      c.output.harmonics = static_cast<int>(*v);
    if (const Tree* st = om.get("stations_r_over_R")) {
      const std::string sp = om.at("stations_r_over_R");
      if (st->kind != Tree::Kind::Seq || st->items.empty())
        fail(*st, sp, "wrong type: got " + describe(*st), "a non-empty list of r/R in (0, 1]");
      const double R = c.rotor.radius_m > 0 ? c.rotor.radius_m : beam.r1;
      for (std::size_t i = 0; i < st->items.size(); ++i) {
        const double v = number(st->items[i], indexed(sp, i),
                                Check{[](double x) { return x > 0.0 && x <= 1.0; }, "r/R in (0, 1]"});
        if (v * R < beam.r0 - beam.tol)
          fail(st->items[i], indexed(sp, i),
               "out of range: r/R = " + fmt(v) + " is inboard of the blade root (r/R = " + fmt(beam.r0 / R) +
                   ")",
               "r/R on the blade, in [" + fmt(beam.r0 / R) + ", 1]");
        c.output.stations_r_over_R.push_back(v);
      }
    }
  }
  c.output.every = every;
  c.analysis.output_every = every;
  return c;
}

CaseSpec readParsed(Reader& reader, const std::string& text, const std::vector<std::string>& overrides) {
  Tree root = reader.parseText(text);
  for (const auto& o : overrides) reader.applyOverride(root, o);
  return reader.resolve(root);
}

fs::path baseDir(const std::string& file) { return fs::path(file).parent_path(); }

}  // namespace

// ------------------------------------------------------------------------------------------- public API --

CaseSpec readCase(const std::string& path, const std::vector<std::string>& set_overrides) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(path, 0, 0, "", "cannot open the case file: no such file", "an existing YAML case file");
  if (fs::is_directory(path, ec))
    throw InputError(path, 0, 0, "", "cannot open the case file: it is a directory", "a YAML case file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path, 0, 0, "", "cannot open the case file for reading", "a readable YAML case file");
  std::ostringstream ss;
  ss << in.rdbuf();
  Reader reader(path, baseDir(path));
  return readParsed(reader, ss.str(), set_overrides);
}

CaseSpec readCaseText(const std::string& yaml_text, const std::string& file,
                      const std::vector<std::string>& set_overrides) {
  Reader reader(file, baseDir(file));
  return readParsed(reader, yaml_text, set_overrides);
}

}  // namespace rotorsim
