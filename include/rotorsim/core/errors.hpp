// Error types shared by every layer (ARCHITECTURE.md layer 0).
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rotorsim {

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

/// Invalid input: names the file, the 1-based line and column, the key path and what was expected.
/// what() is formatted as "FILE:LINE:COL: error: key.path: message (expected ...)", always one line: control
/// characters in any part (the file name included) are escaped (escapeText above), so no input can split the
/// line or drive the terminal.
class InputError : public std::runtime_error {
public:
  InputError(std::string file, int line, int column, std::string key, std::string message,
             std::string expected = {})
      : std::runtime_error(format(file, line, column, key, message, expected)), file_(std::move(file)),
        line_(line), column_(column), key_(std::move(key)), message_(std::move(message)),
        expected_(std::move(expected)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }
  const std::string& expected() const { return expected_; }

  static std::string format(const std::string& file, int line, int column, const std::string& key,
                            const std::string& message, const std::string& expected) {
    std::string s = escapeText(file);
    if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column > 0 ? column : 1);
    s += ": error: ";
    if (!key.empty()) s += escapeText(key) + ": ";
    s += message.empty() ? std::string("invalid input") : escapeText(message);
    if (!expected.empty()) s += " (expected " + escapeText(expected) + ")";
    return s;
  }

private:
  std::string file_;
  int line_, column_;
  std::string key_, message_, expected_;
};

/// A solve that did not converge: where (step, time) and why (residual norm, reason).
class SolveError : public std::runtime_error {
public:
  SolveError(long step, double time, double residual, const std::string& reason)
      : std::runtime_error(reason), step_(step), time_(time), residual_(residual) {}
  long step() const { return step_; }
  double time() const { return time_; }
  double residual() const { return residual_; }

private:
  long step_;
  double time_, residual_;
};

}  // namespace rotorsim
