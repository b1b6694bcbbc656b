// Small text helpers shared by the input readers (layer 0).
#pragma once
#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "rotorsim/core/errors.hpp"  // escapeText

namespace rotorsim {

/// `s` without leading and trailing blanks (space, tab, CR, LF).
inline std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r' || s[b] == '\n')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r' || s[e - 1] == '\n')) --e;
  return std::string(s.substr(b, e - b));
}

/// A finite number written in full (leading '+' allowed), or nothing.
inline std::optional<double> parseDouble(std::string_view text) {
  std::string s = trim(text);
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  if (v.empty()) return std::nullopt;
  double x = 0.0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || p != v.data() + v.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

/// escapeText cut to about 60 characters, in single quotes: how a value or key from the input is echoed.
inline std::string quoteText(std::string_view s) { return "'" + escapeText(s, 60) + "'"; }

/// Appends what `in` holds to `out`, in chunks, stopping once `out` is longer than `limit`: a file past the
/// limit is refused without being loaded, and a small one costs no more than its size.
template <class Stream>
void readAtMost(Stream& in, std::string& out, std::size_t limit) {
  char buf[1 << 16];
  while (out.size() <= limit && in.read(buf, sizeof buf).gcount() > 0) {
    out.append(buf, static_cast<std::size_t>(in.gcount()));
    if (!in) break;
  }
}

/// Text as read from a file, made uniform before it is parsed: a leading UTF-8 byte-order mark dropped, CRLF
/// and lone CR (old Mac files) turned into LF, so every reader counts lines the same way.
inline std::string normaliseText(std::string_view s) {
  if (s.size() >= 3 && s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\r') {
      out += s[i];
    } else {
      out += '\n';
      if (i + 1 < s.size() && s[i + 1] == '\n') ++i;
    }
  }
  return out;
}

/// Where a byte that no text input holds (NUL, a C0 control other than tab and LF, DEL) first occurs in
/// normalised text: 1-based line and column (in bytes), and the byte.
struct BinaryByte {
  int line = 1, column = 1;
  unsigned char byte = 0;
};
inline std::optional<BinaryByte> findBinaryByte(std::string_view s) {
  BinaryByte at;
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      ++at.line;
      at.column = 1;
      continue;
    }
    if ((c < 0x20 && c != '\t') || c == 0x7f) {
      at.byte = c;
      return at;
    }
    ++at.column;
  }
  return std::nullopt;
}

/// The message for findBinaryByte's find: "binary content: byte \x00 (NUL) ...".
inline std::string binaryByteMessage(const BinaryByte& b) {
  std::string m = "binary content: control byte " + escapeText(std::string(1, static_cast<char>(b.byte)));
  if (b.byte == 0) m += " (NUL)";
  return m + " in a text file";
}

}  // namespace rotorsim
