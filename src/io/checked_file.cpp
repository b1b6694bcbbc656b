#include "rotorsim/io/checked_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace rotorsim {

CheckedFile::CheckedFile(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(errno);
  buffer_.reserve(1 << 16);
}

CheckedFile::~CheckedFile() {
  if (fd_ >= 0) ::close(fd_);
}

void CheckedFile::fail(int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  buffer_.clear();
  throw OutputWriteError("cannot write " + path_ + ": " + std::strerror(err ? err : EIO));
}

void CheckedFile::write(std::string_view text) { buffer_.append(text); }

void CheckedFile::printf(const char* fmt, ...) {
  char b[128];
  std::va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(b, sizeof b, fmt, ap);
  va_end(ap);
  if (n < 0) fail(EINVAL);
  if (static_cast<std::size_t>(n) < sizeof b) {
    buffer_.append(b, static_cast<std::size_t>(n));
    return;
  }
  std::string big(static_cast<std::size_t>(n) + 1, '\0');
  va_start(ap, fmt);
  std::vsnprintf(big.data(), big.size(), fmt, ap);
  va_end(ap);
  buffer_.append(big.data(), static_cast<std::size_t>(n));
}

void CheckedFile::put(char c) { buffer_.push_back(c); }

void CheckedFile::flush() {
  if (fd_ < 0) throw OutputWriteError("cannot write " + path_ + ": the file is closed");
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t w = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail(errno);
    }
    if (w == 0) fail(ENOSPC);
    done += static_cast<std::size_t>(w);
  }
  buffer_.clear();
}

void CheckedFile::close() {
  if (fd_ < 0) return;
  flush();
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) fail(errno);
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0 && errno != EINTR) fail(errno);
}

void syncDirectory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw OutputWriteError("cannot open folder " + dir + ": " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && err != EINVAL && err != EROFS)
    throw OutputWriteError("cannot sync folder " + dir + ": " + std::strerror(err));
}

}  // namespace rotorsim
