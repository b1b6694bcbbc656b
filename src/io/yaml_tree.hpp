// The case file as a plain tree that keeps the line and column of every node (src/io internal): YAML text to
// Tree (yaml-cpp is included by yaml_tree.cpp only), the CLI's `--set key.path=value` overrides applied to
// the tree, and the did-you-mean suggestions of the case reader's messages.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotorsim::case_reader_detail {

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

// Reader limits (docs/case-format.md "Input limits"): far beyond any real case, they keep hostile text from
// exhausting the stack (deep nesting: yaml-cpp's parser and the tree conversion recurse) or the memory
// (aliases, `&a [*a, *a]`, repeat what they name without costing text).
inline constexpr std::size_t kMaxCaseBytes = 4u << 20;  // a case file, and one --set value
inline constexpr int kMaxDepth = 64;                    // nested lists and mappings
inline constexpr std::size_t kMaxNodes = 200000;        // tree nodes after alias expansion

/// "an empty value", "a list", "a mapping", "'text'" or "the string \"text\"" (for messages); text is
/// escaped and cut (quoteText).
std::string describe(const Tree& t);

/// Parses YAML text into a tree; `file` names it in messages (InputError "FILE:LINE:COL: error: YAML syntax
/// error: ..." or a duplicate key). The text is normalised first (BOM, CR and CRLF line ends), then checked
/// against the limits above: size, binary bytes, nesting depth (on the text, before yaml-cpp sees it), alias
/// cycles and the expanded node count.
Tree parseYaml(const std::string& text, const std::string& file);

/// Applies one `--set key.path=value` override to the tree (the value parsed as a YAML scalar or flow
/// collection; missing mapping keys are created). Throws InputError with file `--set`.
void applyOverride(Tree& root, const std::string& spec);

/// The closest candidate to `word`, if close enough to be a likely typo; empty otherwise.
std::string suggest(const std::string& word, const std::vector<std::string>& candidates);

/// An integer (optional '+', surrounding blanks), or nothing.
std::optional<long long> parseInteger(std::string_view text);
/// Shortest text that reads back as the same double (for messages).
std::string fmt(double v);
/// "a, b, c".
std::string joinList(const std::vector<std::string>& v);
/// Key paths: join("rotor", "blade") = "rotor.blade", indexed("loads", 2) = "loads[2]".
std::string join(const std::string& path, const std::string& key);
std::string indexed(const std::string& path, std::size_t i);

}  // namespace rotorsim::case_reader_detail
