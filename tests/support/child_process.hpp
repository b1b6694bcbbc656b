// Running the rotorsim executable as a child process in tests: spawn with arguments, stderr to a file, send a
// signal, wait for it (with a time limit), and read how it ended.
#pragma once
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace rotorsim::test {

class ChildProcess {
public:
  /// Starts `argv` (argv[0] the executable path); stdout to /dev/null, stderr to `stderr_file`.
  ChildProcess(const std::vector<std::string>& argv, const std::string& stderr_file) : err_(stderr_file) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    const int rc = posix_spawn(&pid_, a[0], &fa, nullptr, a.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error("posix_spawn failed for " + argv[0]);
  }
  ~ChildProcess() {
    if (!done_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status_, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void signal(int sig) const { ::kill(pid_, sig); }
  /// True if it ended (status() then valid) within `limit`.
  bool wait(std::chrono::duration<double> limit = std::chrono::seconds(600)) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (!done_) {
      const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
      if (r == pid_) {
        done_ = true;
        break;
      }
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }
  bool running() {
    if (done_) return false;
    const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
    if (r == pid_) done_ = true;
    return !done_;
  }
  /// Exit status, or -signal if killed by a signal.
  int exitCode() const { return WIFEXITED(status_) ? WEXITSTATUS(status_) : -WTERMSIG(status_); }
  std::string stderrText() const {
    std::ifstream f(err_);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  pid_t pid() const { return pid_; }

private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool done_ = false;
  std::string err_;
};

}  // namespace rotorsim::test
