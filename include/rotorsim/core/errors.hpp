// Error types shared by every layer (ARCHITECTURE.md layer 0).
#pragma once
#include <stdexcept>
#include <string>

#include "rotorsim/core/text.hpp"

namespace rotorsim {

/// Invalid input: names the file, the 1-based line and column, the key path and what was expected.
/// what() is formatted as "FILE:LINE:COL: error: key.path: message (expected ...)", always one line: control
/// characters in any part (the file name included) are escaped (escapeText), so no input can split the line
/// or drive the terminal.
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
