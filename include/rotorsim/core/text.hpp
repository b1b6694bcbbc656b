// Small text helpers shared by the input readers (layer 0).
#pragma once
#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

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

/// `s` made safe to echo on one line of a message: \n, \r, \t, and \xHH for every other control byte (C0,
/// DEL) and for bytes that are not valid UTF-8, \u00HH for the C1 controls (U+0080..U+009F, which
/// some terminals obey); valid UTF-8 text is kept. With max_chars > 0, text longer than that many characters
/// is cut there and ends in "…". Escaping escaped text again changes nothing (a backslash is kept as is), so
/// InputError::format can apply it to text that callers already escaped.
inline std::string escapeText(std::string_view s, std::size_t max_chars = 0) {
  static const char* const hex = "0123456789abcdef";
  std::string out;
  std::size_t chars = 0, i = 0;
  const auto byteEscape = [&](unsigned char c) {
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 15];
  };
  while (i < s.size()) {
    if (max_chars > 0 && chars == max_chars) {
      out += "\u2026";
      return out;
    }
    const unsigned char c = static_cast<unsigned char>(s[i]);
    ++chars;
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      byteEscape(c);
    } else if (c < 0x80) {
      out += static_cast<char>(c);
    } else {
      // A UTF-8 sequence: its length from the lead byte, then continuation bytes 10xxxxxx; overlong forms,
      // surrogates and code points past U+10FFFF count as invalid.
      const std::size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                            : c >= 0xe0 && c <= 0xef ? 3
                            : c >= 0xf0 && c <= 0xf4 ? 4
                                                     : 0;
      bool ok = n > 0 && i + n <= s.size();
      for (std::size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xc0) == 0x80;
      if (ok && n == 3) {
        const unsigned char c1 = static_cast<unsigned char>(s[i + 1]);
        ok = !(c == 0xe0 && c1 < 0xa0) && !(c == 0xed && c1 >= 0xa0);
      }
      if (ok && n == 4) {
        const unsigned char c1 = static_cast<unsigned char>(s[i + 1]);
        ok = !(c == 0xf0 && c1 < 0x90) && !(c == 0xf4 && c1 >= 0x90);
      }
      if (!ok) {
        byteEscape(c);
      } else if (n == 2 && c == 0xc2 && static_cast<unsigned char>(s[i + 1]) < 0xa0) {
        out += "\\u00";  // a C1 control
        out += hex[static_cast<unsigned char>(s[i + 1]) >> 4];
        out += hex[static_cast<unsigned char>(s[i + 1]) & 15];
        i += 2;
        continue;
      } else {
        out.append(s.substr(i, n));
        i += n;
        continue;
      }
    }
    ++i;
  }
  return out;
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
