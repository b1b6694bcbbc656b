// The case file's tree with source positions, --set overrides and suggestions (src/io/yaml_tree.hpp). The
// only source file of rotorsim that includes yaml-cpp.
#include "yaml_tree.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <unordered_map>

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
  throw InputError(file, std::max(p.line, 1), std::max(p.col, 1), key, msg, expected);
}

// Text checks before yaml-cpp parses it: size, binary bytes, and the nesting depth. yaml-cpp 0.7 recurses
// once per level (its own guard stops at 2000 levels, deep enough to overflow a small stack under ASan), so
// the depth is estimated here from the text: flow brackets outside quotes and comments, plus, for block
// lines, the number of indentation levels open and the compact "- " / "? " indicators that start the line.
void checkText(const std::string& text, const std::string& file, const Pos& origin) {
  if (text.size() > kMaxCaseBytes)
    fail(file, origin, "", "the text is larger than the limit of " + std::to_string(kMaxCaseBytes) + " bytes",
         "a case file of at most 4 MiB (large tables belong in table files)");
  if (const auto b = findBinaryByte(text)) {
    Pos p = origin;
    if (!p.from_set) p = Pos{b->line, b->column, false};
    fail(file, p, "", binaryByteMessage(*b), "a YAML text file (UTF-8)");
  }
  int flow = 0, line = 1, col = 0;
  char quote = 0;
  bool comment = false, line_start = true;
  std::vector<int> indents;  // open block indentation levels
  int lead = 0;              // leading blanks of the current line
  char prev = '\n';
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    ++col;
    if (c == '\n') {
      ++line;
      col = 0;
      comment = false;
      line_start = true;
      lead = 0;
      prev = c;
      continue;
    }
    if (comment) continue;
    if (quote) {
      if (c == '\\' && quote == '"') {
        ++i;  // an escape: the next byte is never the closing quote
        ++col;
      } else if (c == quote) {
        quote = 0;
      }
      prev = c;
      continue;
    }
    int depth = flow;
    if (line_start && flow == 0) {
      if (c == ' ') {
        ++lead;
        prev = c;
        continue;
      }
      line_start = false;
      if (c == '#') {
        comment = true;
        continue;
      }
      while (!indents.empty() && indents.back() >= lead) indents.pop_back();
      indents.push_back(lead);
      // Compact indicators on the line ("- - - x", "? ? x") each open one more level.
      int compact = 0;
      std::size_t j = i;
      while (j + 1 < text.size() && (text[j] == '-' || text[j] == '?') && (text[j + 1] == ' ')) {
        ++compact;
        j += 2;
        while (j < text.size() && text[j] == ' ') ++j;
      }
      depth = static_cast<int>(indents.size()) + compact;
    } else if (line_start) {
      line_start = false;
    }
    if (c == '#' && (prev == ' ' || prev == '\t' || prev == '\n')) {
      comment = true;
      continue;
    }
    if ((c == '\'' || c == '"') && (prev == ' ' || prev == '\t' || prev == '\n' || prev == '[' ||
                                    prev == '{' || prev == ',' || prev == ':' || prev == '-'))
      quote = c;
    if (c == '[' || c == '{') depth = ++flow + static_cast<int>(indents.size());
    if ((c == ']' || c == '}') && flow > 0) --flow;
    if (depth > kMaxDepth) {
      Pos p = origin;
      if (!p.from_set) p = Pos{line, col, false};
      fail(file, p, "", "nesting deeper than " + std::to_string(kMaxDepth) + " levels",
           "at most " + std::to_string(kMaxDepth) + " nested lists and mappings");
    }
    prev = c;
  }
}

// yaml-cpp to Tree. An alias is the very node it names (yaml-cpp 0.7 builds a graph), so a node met again
// among its own ancestors is a cycle (`&a [*a]`), and every visit counts against the node budget, which
// bounds what aliases can expand to.
class Converter {
public:
  Converter(std::string file, bool from_set, Pos origin)
      : file_(std::move(file)), from_set_(from_set), origin_(origin) {}

  Tree convert(const YAML::Node& n, const std::string& path, const Pos& parent) {
    Tree t;
    const YAML::Mark m = n.Mark();
    t.pos = parent;
    if (!from_set_ && m.line >= 0) t.pos = Pos{m.line + 1, m.column + 1, false};
    t.pos.from_set = from_set_;
    if (from_set_) t.pos = origin_;
    if (++nodes_ > kMaxNodes)
      fail(file_, t.pos, path,
           "the document expands to more than " + std::to_string(kMaxNodes) +
               " nodes (an alias repeats all it names)",
           "at most " + std::to_string(kMaxNodes) + " values after alias expansion");
    if (n.IsSequence() || n.IsMap()) {
      for (const YAML::Node& a : ancestors_)
        if (a.is(n))
          fail(file_, t.pos, path, "recursive alias: the node contains an alias to itself",
               "an alias to a node defined before it, outside it");
      if (static_cast<int>(ancestors_.size()) >= kMaxDepth)
        fail(file_, t.pos, path, "nesting deeper than " + std::to_string(kMaxDepth) + " levels",
             "at most " + std::to_string(kMaxDepth) + " nested lists and mappings");
      ancestors_.push_back(n);
    }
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
        for (const auto& item : n) t.items.push_back(convert(item, indexed(path, i++), t.pos));
        break;
      }
      case YAML::NodeType::Map:
        t.kind = Tree::Kind::Map;
        for (const auto& kv : n) {
          Tree::Key key;
          const YAML::Mark km = kv.first.Mark();
          key.pos = t.pos;
          if (!from_set_ && km.line >= 0) key.pos = Pos{km.line + 1, km.column + 1, false};
          key.pos.from_set = from_set_;
          if (++nodes_ > kMaxNodes)
            fail(file_, key.pos, path,
                 "the document expands to more than " + std::to_string(kMaxNodes) +
                     " nodes (an alias repeats all it names)",
                 "at most " + std::to_string(kMaxNodes) + " values after alias expansion");
          if (!kv.first.IsScalar()) fail(file_, key.pos, path, "a key must be a plain name", "key: value");
          key.name = kv.first.Scalar();
          const std::string kpath = join(path, key.name);
          if (const Tree::Key* prev = t.findKey(key.name))
            fail(file_, key.pos, kpath,
                 "duplicate key " + quoteText(key.name) + " (first given at line " +
                     std::to_string(prev->pos.line) + ")",
                 "each key once per mapping");
          Tree value = convert(kv.second, kpath, key.pos);
          if (value.kind == Tree::Kind::Null) value.pos = key.pos;  // yaml-cpp marks an empty value oddly
          t.keys.push_back(std::move(key));
          t.items.push_back(std::move(value));
        }
        break;
    }
    if (n.IsSequence() || n.IsMap()) ancestors_.pop_back();
    return t;
  }

private:
  std::string file_;
  bool from_set_;
  Pos origin_;
  std::size_t nodes_ = 0;
  std::vector<YAML::Node> ancestors_;
};

// The size of the node graph once aliases are expanded, memoised on each collection's source offset (an
// alias is the node it names, at the same offset): an alias bomb is refused in time linear in the text,
// before the conversion walks the expansion. A cycle or a depth beyond kMaxDepth counts once here; the
// converter reports it. `over` gets the position of the first (innermost) collection past the budget.
std::size_t expandedSize(const YAML::Node& n, std::unordered_map<std::size_t, std::size_t>& memo, int depth,
                         YAML::Mark& over) {
  if (!n.IsSequence() && !n.IsMap()) return 1;
  if (depth > kMaxDepth) return 1;
  const YAML::Mark m = n.Mark();
  const bool keyed = m.pos >= 0;
  if (keyed) {
    const auto it = memo.find(static_cast<std::size_t>(m.pos));
    if (it != memo.end()) return it->second;
    memo[static_cast<std::size_t>(m.pos)] = 1;  // in progress: a cycle counts once
  }
  std::size_t size = 1;
  if (n.IsSequence()) {
    for (const auto& item : n)
      if ((size += expandedSize(item, memo, depth + 1, over)) > kMaxNodes) break;
  } else {
    for (const auto& kv : n)
      if ((size += 1 + expandedSize(kv.second, memo, depth + 1, over)) > kMaxNodes) break;
  }
  size = std::min(size, kMaxNodes + 1);
  if (size > kMaxNodes && over.pos < 0) over = m;
  if (keyed) memo[static_cast<std::size_t>(m.pos)] = size;
  return size;
}

// YAML text to Tree with the limits and yaml-cpp's exceptions turned into InputErrors.
Tree load(const std::string& text, const std::string& file, bool from_set, const std::string& path) {
  Pos origin;
  origin.from_set = from_set;
  checkText(text, file, origin);
  try {
    const YAML::Node root = YAML::Load(text);
    Pos top{1, 1, from_set};
    std::unordered_map<std::size_t, std::size_t> memo;
    YAML::Mark over = YAML::Mark::null_mark();
    if (expandedSize(root, memo, 0, over) > kMaxNodes) {
      Pos p = from_set
                  ? origin
                  : Pos{over.line >= 0 ? over.line + 1 : 1, over.column >= 0 ? over.column + 1 : 1, false};
      fail(file, p, path,
           "the document expands to more than " + std::to_string(kMaxNodes) +
               " nodes (an alias repeats all it names)",
           "at most " + std::to_string(kMaxNodes) + " values after alias expansion");
    }
    return Converter(file, from_set, origin).convert(root, path, top);
  } catch (const YAML::Exception& e) {
    if (from_set)
      throw InputError("--set", 0, 0, path, "cannot parse the value " + quoteText(text) + ": " + e.msg,
                       "a YAML scalar or flow collection, e.g. 5e-4, tip, [0, 0, 1]");
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
    const int col = e.mark.column >= 0 ? e.mark.column + 1 : 1;
    throw InputError(file, line, col, "", "YAML syntax error: " + e.msg, "valid YAML (indent with spaces)");
  }
}

}  // namespace

std::string describe(const Tree& t) {
  switch (t.kind) {
    case Tree::Kind::Null: return "an empty value";
    case Tree::Kind::Seq: return "a list";
    case Tree::Kind::Map: return "a mapping";
    case Tree::Kind::Scalar:
      return t.quoted ? "the string \"" + escapeText(t.text, 60) + "\"" : quoteText(t.text);
  }
  return "?";
}

Tree parseYaml(const std::string& text, const std::string& file) {
  return load(normaliseText(text), file, false, "");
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

  Tree value_tree = load(value, "--set", true, path);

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
                         "cannot set " + quoteText(s.key) + ": " +
                             quoteText(sofar.empty() ? "(top level)" : sofar) + " is " + describe(*cur) +
                             ", not a mapping");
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
        throw InputError("--set", 0, 0, path, quoteText(sofar) + " is " + describe(*cur) + ", not a list",
                         "an index only after a list key");
      if (static_cast<std::size_t>(s.index) >= cur->items.size())
        throw InputError("--set", 0, 0, path,
                         "index " + std::to_string(s.index) + " is out of range: " + quoteText(sofar) +
                             " has " + std::to_string(cur->items.size()) + " items",
                         "an index in [0, " + std::to_string(cur->items.size()) + ")");
      sofar = indexed(sofar, static_cast<std::size_t>(s.index));
      cur = &cur->items[static_cast<std::size_t>(s.index)];
    }
  }
  *cur = std::move(value_tree);
}
}  // namespace rotorsim::case_reader_detail
