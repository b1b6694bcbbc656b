// CheckedFile: an output file that is never a link, never an older file, and whose every write is checked
// (a full disk, a file-size limit or an I/O error raises OutputWriteError naming the file and the reason).
// Opened with O_CREAT | O_EXCL | O_NOFOLLOW: it must not exist yet (the output folder is new for each run).
// Writes collect in a buffer that flush() hands to the kernel in one write(2) where it can, so the rows of a
// sync are whole on disk even if the process is killed right after. close() flushes, fsyncs and closes:
// after it returns, the bytes are on disk.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>

namespace rotorsim {

/// A write to the output folder failed (ENOSPC, EFBIG, EIO, ...): what() names the file and the reason.
class OutputWriteError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class CheckedFile {
public:
  explicit CheckedFile(std::string path);
  ~CheckedFile();  // closes without checking (an error path); call close() to check
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;

  void write(std::string_view text);
  /// printf-style formatted write.
  [[gnu::format(printf, 2, 3)]] void printf(const char* fmt, ...);
  void put(char c);
  /// Hand the buffered bytes to the kernel (the rows are then readable by others); checked.
  void flush();
  /// flush + fsync + close, all checked.
  void close();
  const std::string& path() const { return path_; }
  bool isOpen() const { return fd_ >= 0; }

private:
  [[noreturn]] void fail(int err);
  int fd_ = -1;
  std::string path_, buffer_;
};

/// fsync a directory (after creating, renaming or removing entries in it); errors are reported.
void syncDirectory(const std::string& dir);

}  // namespace rotorsim
