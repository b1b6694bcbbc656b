// rotorsim command line: argument parsing and nothing else (CASE_FORMAT.md "Command line").
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "rotorsim/core/errors.hpp"
#include "rotorsim/core/interrupt.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/run_case.hpp"

namespace {

const char* kUsage =
    "usage:\n"
    "  rotorsim run CASE.yaml [-o OUTDIR] [--set key.path=value ...] [--previous keep|replace|refuse]\n"
    "                                        run a case (OUTDIR: out/<case name>)\n"
    "  rotorsim check CASE.yaml [--set key.path=value ...]             validate only\n"
    "  rotorsim plot OUTDIR [--format png|svg] [--dest DIR]           standard plots of an output folder\n"
    "  rotorsim sweep SWEEP.yaml [-o OUTDIR] [--scheduler ADDRESS] [--workers N] [--serial]\n"
    "                                        a parameter sweep on Dask (docs/python.md)\n"
    "  rotorsim --version | --help\n"
    "--previous: what happens to an earlier run's results in OUTDIR: keep (default: a complete one is moved\n"
    "  to OUTDIR.previous), replace (deleted), refuse (exit 2 before any work)\n"
    "exit status: 0 success, 2 invalid input or unusable output folder (nothing run), 3 solve or write\n"
    "  failed (partial results kept), 130/143 interrupted by SIGINT/SIGTERM (results so far kept)\n";

int usageError(const std::string& msg) {
  std::fprintf(stderr, "rotorsim: error: %s\n%s", msg.c_str(), kUsage);
  return 2;
}

/// SIGINT, SIGTERM: stop at the end of the current step (core/interrupt.hpp); a second one ends the process
/// at once (SA_RESETHAND). SIGXFSZ ignored, so that a file-size limit is a failed write, not a crash.
void installSignalHandlers() {
  struct sigaction sa {};
  sa.sa_handler = [](int sig) { rotorsim::requestInterrupt(sig); };
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGXFSZ, SIG_IGN);
  signal(SIGPIPE, SIG_IGN);
}

/// `plot` and `sweep` are the Python package's (python/rotorsim): run `python -m rotorsim CMD ARGS...` with
/// the interpreter the package was built for and the build tree's package first on PYTHONPATH.
int runPython(const std::vector<std::string>& args) {
#ifdef ROTORSIM_PYTHON_EXECUTABLE
  std::error_code ec;
  if (std::filesystem::is_directory(ROTORSIM_PYTHON_DIR "/rotorsim", ec)) {
    const char* old = std::getenv("PYTHONPATH");
    const std::string path = std::string(ROTORSIM_PYTHON_DIR) + (old && *old ? std::string(":") + old : "");
    setenv("PYTHONPATH", path.c_str(), 1);
  }
  std::vector<std::string> argv_s = {ROTORSIM_PYTHON_EXECUTABLE, "-m", "rotorsim"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(ROTORSIM_PYTHON_EXECUTABLE, argv.data());
  std::fprintf(stderr, "rotorsim: error: %s: cannot run %s: %s\n", args[0].c_str(),
               ROTORSIM_PYTHON_EXECUTABLE, std::strerror(errno));
  return 2;
#else
  std::fprintf(stderr,
               "rotorsim: error: %s: this rotorsim was built without the Python package "
               "(-DROTORSIM_PYTHON=ON)\n",
               args[0].c_str());
  return 2;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usageError("no command given");
  if (args[0] == "--help" || args[0] == "-h") {
    std::printf("rotorsim %s: rotor aeroelastic analysis (geometrically exact intrinsic beam)\n%s",
                ROTORSIM_VERSION, kUsage);
    return 0;
  }
  if (args[0] == "--version") {
    std::printf("rotorsim %s\n", ROTORSIM_VERSION);
    return 0;
  }
  const std::string cmd = args[0];
  if (cmd == "plot" || cmd == "sweep") return runPython(args);
  if (cmd != "run" && cmd != "check") return usageError("unknown command '" + cmd + "'");
  std::string case_file, outdir;
  std::vector<std::string> sets;
  rotorsim::RunOptions options;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output") {
      if (i + 1 >= args.size()) return usageError(a + " needs a directory");
      outdir = args[++i];
    } else if (a == "--set") {
      if (i + 1 >= args.size()) return usageError("--set needs key.path=value");
      sets.push_back(args[++i]);
    } else if (a == "--previous" || a.rfind("--previous=", 0) == 0) {
      std::string w;
      if (a == "--previous") {
        if (i + 1 >= args.size()) return usageError("--previous needs keep, replace or refuse");
        w = args[++i];
      } else {
        w = a.substr(11);
      }
      try {
        options.previous = rotorsim::parsePreviousResults(w);
      } catch (const std::exception& e) {
        return usageError(std::string("--previous: ") + e.what());
      }
    } else if (a.rfind("--set=", 0) == 0) {
      sets.push_back(a.substr(6));
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'");
    } else if (case_file.empty()) {
      case_file = a;
    } else {
      return usageError("more than one case file given");
    }
  }
  if (case_file.empty()) return usageError("no case file given");
  try {
    const rotorsim::CaseSpec spec = rotorsim::readCase(case_file, sets);
    if (cmd == "check") {
      std::printf("%s: ok\n", case_file.c_str());
      return 0;
    }
    if (outdir.empty()) outdir = "out/" + spec.name;
    options.show_progress = isatty(STDERR_FILENO) != 0;
    installSignalHandlers();
    rotorsim::RunSummary sum;
    try {
      sum = rotorsim::runCase(spec, outdir, options);
    } catch (const rotorsim::OutputFolderError& e) {
      std::fprintf(stderr, "%s: error: %s\n", case_file.c_str(), e.what());
      return 2;
    }
    for (const auto& n : sum.notes) std::fprintf(stderr, "%s: note: %s\n", case_file.c_str(), n.c_str());
    for (const auto& w : sum.warnings)
      std::fprintf(stderr, "%s: warning: %s\n", case_file.c_str(), w.c_str());
    if (!sum.previous_moved_to.empty())
      std::fprintf(stderr, "%s: note: the previous complete results are kept in %s\n", case_file.c_str(),
                   sum.previous_moved_to.c_str());
    if (sum.status == "interrupted") {
      std::fprintf(stderr, "%s: interrupted: %s (results so far in %s, run.yaml status: interrupted)\n",
                   case_file.c_str(), sum.reason.c_str(), sum.results_dir.c_str());
      return sum.exit_code;
    }
    if (!sum.ok) {
      std::fprintf(stderr, "%s: error: solve failed: %s (partial results in %s, run.yaml status: failed)\n",
                   case_file.c_str(), sum.reason.c_str(), sum.results_dir.c_str());
      return 3;
    }
    std::fprintf(stderr, "%s: complete in %.3f s, results in %s\n", case_file.c_str(), sum.wall_time_s,
                 sum.results_dir.c_str());
    return 0;
  } catch (const rotorsim::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", case_file.c_str(), e.what());
    return 3;
  }
}
