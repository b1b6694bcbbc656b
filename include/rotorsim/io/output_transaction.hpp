// OutputTransaction: a run's output folder as a transaction (docs/case-format.md "The output folder as a
// transaction"). The results are written into a new folder beside the requested one, OUT.running-PID, and
// renamed into place at the end, whatever the status, so that
//   - a run never mixes with another: an exclusive lock (flock on PARENT/.OUT.lock, released by the kernel
//     when the process dies) makes a second run into the same folder fail at once (exit 2);
//   - files of an earlier run never stay beside new ones, and nothing is written through a link: the folder
//     is new and every file is created with O_EXCL | O_NOFOLLOW (io/checked_file.hpp);
//   - a complete result is never lost without the user's say: PreviousResults::Keep (the default) moves a
//     previous complete result to OUT.previous (one generation) before the new one takes its place, Replace
//     deletes it, Refuse exits 2 before any work if OUT holds results;
//   - a folder that is not rotorsim's (no run.yaml) is never deleted or replaced.
// A run killed with SIGKILL leaves OUT untouched and OUT.running-PID behind with `status: running`; the next
// run into OUT (holding the lock, so it knows that process is dead) marks it `interrupted`.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorsim {

/// The output folder cannot be used (not creatable, busy, not a rotorsim folder, refused): exit 2.
class OutputFolderError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// What to do with the results of an earlier run in the output folder.
enum class PreviousResults { Keep, Replace, Refuse };
/// "keep" | "replace" | "refuse" → the policy; throws std::invalid_argument otherwise.
PreviousResults parsePreviousResults(const std::string& word);

struct CommitOutcome {
  std::string dir;                // where the results are now (the requested folder)
  std::string previous_moved_to;  // the previous complete result moved there (Keep), or empty
  bool previous_deleted = false;  // a previous result was deleted (Replace, or it was not complete)
};

class OutputTransaction {
public:
  /// Locks the folder, checks it, marks stale folders of killed runs, creates the staging folder.
  /// Throws OutputFolderError.
  OutputTransaction(const std::string& dir, PreviousResults previous);
  ~OutputTransaction();  // releases the lock; an uncommitted staging folder stays as it is
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  const std::string& stagingDir() const { return staging_; }
  const std::string& finalDir() const { return final_; }
  /// Notes for the user (stale folders of killed runs found and marked).
  const std::vector<std::string>& notes() const { return notes_; }

  /// Renames the staging folder into place, per the policy. Throws OutputWriteError if a rename fails (the
  /// results then stay in stagingDir()).
  CommitOutcome commit();

private:
  std::string final_, parent_, name_, staging_;
  PreviousResults previous_;
  int lock_fd_ = -1;
  std::vector<std::string> notes_;
};

/// The `status:` of the run.yaml in `dir` ("complete", "failed", "interrupted", "running"), or "" if there
/// is none.
std::string runYamlStatus(const std::string& dir);

}  // namespace rotorsim
