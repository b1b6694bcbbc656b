// The case file's tree with source positions, --set overrides and suggestions (src/io/yaml_tree.hpp). The
// only source file of rotorsim that includes yaml-cpp.
#include "yaml_tree.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>

#include "rotorsim/core/errors.hpp"
#include "rotorsim/core/text.hpp"

namespace rotorsim::case_reader_detail {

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

namespace {

[[noreturn]] void badOverridePath(const std::string& path, const std::string& why) {
  throw InputError("--set", 0, 0, path, "malformed key path: " + why,
                   "key.path=value, e.g. rotor.blade.sections[2].r_m=0.5");
}

[[noreturn]] void fail(const std::string& file, const Pos& p, const std::string& key, const std::string& msg,
                       const std::string& expected = {}) {
  if (p.from_set) throw InputError("--set", 0, 0, key, msg, expected);
  throw InputError(file, p.line, p.col, key, msg, expected);
}

Tree fromYaml(const YAML::Node& n, bool from_set, const std::string& path, const std::string& file) {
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
      for (const auto& item : n) t.items.push_back(fromYaml(item, from_set, indexed(path, i++), file));
      break;
    }
    case YAML::NodeType::Map:
      t.kind = Tree::Kind::Map;
      for (const auto& kv : n) {
        Tree::Key key;
        const YAML::Mark km = kv.first.Mark();
        if (!from_set && km.line >= 0) key.pos = Pos{km.line + 1, km.column + 1, false};
        key.pos.from_set = from_set;
        if (!kv.first.IsScalar()) fail(file, key.pos, path, "a key must be a plain name", "key: value");
        key.name = kv.first.Scalar();
        const std::string kpath = join(path, key.name);
        if (const Tree::Key* prev = t.findKey(key.name))
          fail(
              file, key.pos, kpath,
              "duplicate key '" + key.name + "' (first given at line " + std::to_string(prev->pos.line) + ")",
              "each key once per mapping");
        Tree value = fromYaml(kv.second, from_set, kpath, file);
        if (value.kind == Tree::Kind::Null) value.pos = key.pos;  // yaml-cpp marks an empty value oddly
        t.keys.push_back(std::move(key));
        t.items.push_back(std::move(value));
      }
      break;
  }
  return t;
}
}  // namespace

std::string describe(const Tree& t) {
  switch (t.kind) {
    case Tree::Kind::Null: return "an empty value";
    case Tree::Kind::Seq: return "a list";
    case Tree::Kind::Map: return "a mapping";
    case Tree::Kind::Scalar: return t.quoted ? "the string \"" + t.text + "\"" : "'" + t.text + "'";
  }
  return "?";
}

Tree parseYaml(const std::string& text, const std::string& file) {
  try {
    const YAML::Node root = YAML::Load(text);
    return fromYaml(root, false, "", file);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
    const int col = e.mark.column >= 0 ? e.mark.column + 1 : 0;
    throw InputError(file, line, col, "", "YAML syntax error: " + e.msg, "valid YAML (indent with spaces)");
  }
}
void applyOverride(Tree& root, const std::string& spec) {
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
    value_tree = fromYaml(YAML::Load(value), true, path, "--set");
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
                         "cannot set '" + s.key + "': '" + (sofar.empty() ? "(top level)" : sofar) + "' is " +
                             describe(*cur) + ", not a mapping");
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
}  // namespace rotorsim::case_reader_detail
