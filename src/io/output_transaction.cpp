#include "rotorsim/io/output_transaction.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rotorsim/io/checked_file.hpp"

namespace rotorsim {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& dir, const std::string& why) {
  throw OutputFolderError("output folder " + dir + ": " + why);
}

bool isEmptyDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_empty(p, ec) && !ec;
}

/// Deletes a superseded result (a NAME.old-* folder): its run.yaml first, made durable, then the rest. A
/// kill during the deletion then leaves a folder without run.yaml, never a torn one whose run.yaml still says
/// complete (remove_all alone deletes in directory order, run.yaml possibly last).
void discardFolder(const fs::path& dir) {
  std::error_code ec;
  if (::unlink((dir / "run.yaml").c_str()) == 0) {
    try {
      syncDirectory(dir.string());
    } catch (const OutputWriteError&) {  // best effort: the folder is on its way out either way
    }
  }
  fs::remove_all(dir, ec);
}

/// Rewrites `status: running` of a dead run's run.yaml as `interrupted` (through a new file and a rename).
bool markInterrupted(const fs::path& dir) {
  std::ifstream in(dir / "run.yaml", std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string running = "status: running\n";
  if (text.rfind(running, 0) != 0) return false;
  text =
      "status: interrupted\nreason: \"the process ended while the run was in progress (killed); the "
      "results stop where it was\"\n" +
      text.substr(running.size());
  const fs::path tmp = dir / "run.yaml.tmp";
  std::error_code ec;
  fs::remove(tmp, ec);
  try {
    CheckedFile f(tmp.string());
    f.write(text);
    f.close();
  } catch (const OutputWriteError&) {
    return false;
  }
  fs::rename(tmp, dir / "run.yaml", ec);
  return !ec;
}

}  // namespace

PreviousResults parsePreviousResults(const std::string& word) {
  if (word == "keep") return PreviousResults::Keep;
  if (word == "replace") return PreviousResults::Replace;
  if (word == "refuse") return PreviousResults::Refuse;
  throw std::invalid_argument("'" + word + "' is not one of keep, replace, refuse");
}

std::string runYamlStatus(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "run.yaml");
  std::string line;
  if (!std::getline(in, line) || line.rfind("status: ", 0) != 0) return {};
  return line.substr(8);
}

OutputTransaction::OutputTransaction(const std::string& dir, PreviousResults previous) : previous_(previous) {
  if (dir.empty()) refuse("''", "an empty path");
  std::error_code ec;
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "out/case/" → "out/case"
  const std::string fname = p.filename().string();
  if (fname.empty() || fname == "." || fname == ".." || p == p.root_path())
    refuse(dir, "not usable as an output folder (give a folder name, e.g. out/case)");
  final_ = p.string();
  name_ = fname;
  fs::path parent = p.parent_path();
  if (parent.empty()) parent = ".";
  parent_ = parent.string();
  fs::create_directories(parent, ec);
  if (ec) refuse(final_, "cannot create its parent folder " + parent_ + ": " + ec.message());
  if (!fs::is_directory(parent, ec)) refuse(final_, "its parent " + parent_ + " is not a folder");

  // One run at a time: flock on a lock file beside the folder (the kernel releases it if we die).
  const std::string lock_path = (parent / ("." + name_ + ".lock")).string();
  lock_fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) refuse(final_, "cannot create the lock file " + lock_path + ": " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char buf[32] = {};
    const ssize_t n = ::pread(lock_fd_, buf, sizeof buf - 1, 0);
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (err == EWOULDBLOCK)
      refuse(final_,
             "busy: another rotorsim run" +
                 (n > 0 ? " (pid " + std::string(buf, static_cast<std::size_t>(n)) + ")" : std::string()) +
                 " is writing it; wait for it or choose another folder with -o");
    refuse(final_, std::string("cannot lock ") + lock_path + ": " + std::strerror(err));
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(lock_fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t w = ::pwrite(lock_fd_, pid.data(), pid.size(), 0);
  }

  // The requested folder: absent, empty, or an earlier run's results.
  const fs::file_status st = fs::symlink_status(p, ec);
  if (fs::exists(st)) {
    if (fs::is_symlink(st)) refuse(final_, "is a symbolic link (give the folder it points to)");
    if (!fs::is_directory(st)) refuse(final_, "exists and is not a folder");
    if (!isEmptyDir(p)) {
      if (!fs::exists(fs::symlink_status(p / "run.yaml", ec)))
        refuse(final_,
               "exists and is not a rotorsim output folder (no run.yaml): give a new or empty folder");
      if (previous_ == PreviousResults::Refuse)
        refuse(final_, "holds the results of an earlier run (status: " + runYamlStatus(final_) +
                           "); remove it or run with --previous keep|replace");
    }
  }

  // Folders of earlier runs into this folder that are still `running`: their process is dead (we hold the
  // lock), so they were killed. Mark them interrupted.
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(name_ + ".running-", 0) != 0 || !e.is_directory(ec) || e.is_symlink(ec)) continue;
    if (markInterrupted(e.path()))
      notes_.push_back("marked " + e.path().string() + " as interrupted (a run into " + final_ +
                       " that was killed left it)");
  }

  // NAME.old-*: a previous result on its way out when a run was killed; delete it.
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(name_ + ".old-", 0) == 0 && e.is_directory(ec) && !e.is_symlink(ec)) discardFolder(e.path());
  }

  // The staging folder: new, ours.
  for (int k = 0; k < 1000 && staging_.empty(); ++k) {
    const fs::path s = parent / (name_ + ".running-" + pid + (k ? "-" + std::to_string(k) : ""));
    if (::mkdir(s.c_str(), 0755) == 0) {
      staging_ = s.string();
    } else if (errno != EEXIST) {
      refuse(final_, "cannot create " + s.string() + ": " + std::strerror(errno));
    }
  }
  if (staging_.empty()) refuse(final_, "cannot create a staging folder beside it");
}

OutputTransaction::~OutputTransaction() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

CommitOutcome OutputTransaction::commit() {
  CommitOutcome out;
  out.dir = final_;
  syncDirectory(staging_);
  std::error_code ec;
  const fs::path p(final_), parent(parent_);
  auto renameOrThrow = [](const fs::path& a, const fs::path& b) {
    std::error_code e;
    fs::rename(a, b, e);
    if (e) throw OutputWriteError("cannot rename " + a.string() + " to " + b.string() + ": " + e.message());
  };
  if (fs::exists(fs::symlink_status(p, ec))) {
    // Checked again under the lock: still a folder of ours (or empty); a link or file is never replaced.
    const fs::file_status st = fs::symlink_status(p, ec);
    if (!fs::is_directory(st) || fs::is_symlink(st))
      throw OutputWriteError(final_ + " is no longer a folder; the results stay in " + staging_);
    const bool previous_complete = runYamlStatus(final_) == "complete";
    if (previous_ == PreviousResults::Keep && previous_complete) {
      const fs::path prev = parent / (name_ + ".previous");
      if (fs::exists(fs::symlink_status(prev, ec))) {
        const fs::file_status ps = fs::symlink_status(prev, ec);
        if (fs::is_directory(ps) && !fs::is_symlink(ps) && !fs::exists(prev / "run.yaml", ec) &&
            !isEmptyDir(prev))
          throw OutputWriteError(prev.string() + " is not a rotorsim output folder; the results stay in " +
                                 staging_);
        // out of the way in one rename, then deleted: a kill during the deletion leaves only a NAME.old-*
        // folder (which the next run deletes), never a half-deleted NAME.previous
        const fs::path trash = parent / (name_ + ".old-" + std::to_string(::getpid()));
        discardFolder(trash);
        renameOrThrow(prev, trash);
        discardFolder(trash);
      }
      renameOrThrow(p, prev);
      out.previous_moved_to = prev.string();
      renameOrThrow(staging_, p);
    } else {
      const fs::path old = parent / (name_ + ".old-" + std::to_string(::getpid()));
      discardFolder(old);
      out.previous_deleted = !isEmptyDir(p);
      renameOrThrow(p, old);
      renameOrThrow(staging_, p);
      discardFolder(old);
    }
  } else {
    renameOrThrow(staging_, p);
  }
  syncDirectory(parent_);
  staging_ = final_;
  return out;
}

}  // namespace rotorsim
