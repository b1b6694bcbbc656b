// rotorsim command line: argument parsing and nothing else (CASE_FORMAT.md "Command line").
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "rotorsim/core/errors.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/run_case.hpp"

namespace {

const char* kUsage =
    "usage:\n"
    "  rotorsim run CASE.yaml [-o OUTDIR] [--set key.path=value ...]   run a case (OUTDIR: out/<case name>)\n"
    "  rotorsim check CASE.yaml [--set key.path=value ...]             validate only\n"
    "  rotorsim --version | --help\n"
    "exit status: 0 success, 2 invalid input (nothing run), 3 solve failed (partial results kept)\n";

int usageError(const std::string& msg) {
  std::fprintf(stderr, "rotorsim: error: %s\n%s", msg.c_str(), kUsage);
  return 2;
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
  if (cmd != "run" && cmd != "check") return usageError("unknown command '" + cmd + "'");
  std::string case_file, outdir;
  std::vector<std::string> sets;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output") {
      if (i + 1 >= args.size()) return usageError(a + " needs a directory");
      outdir = args[++i];
    } else if (a == "--set") {
      if (i + 1 >= args.size()) return usageError("--set needs key.path=value");
      sets.push_back(args[++i]);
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
    const auto sum = rotorsim::runCase(spec, outdir, isatty(STDERR_FILENO) != 0);
    if (!sum.ok) {
      std::fprintf(stderr, "%s: error: solve failed: %s (partial results in %s, run.yaml status: failed)\n",
                   case_file.c_str(), sum.reason.c_str(), outdir.c_str());
      return 3;
    }
    std::fprintf(stderr, "%s: complete in %.3f s, results in %s\n", case_file.c_str(), sum.wall_time_s,
                 outdir.c_str());
    return 0;
  } catch (const rotorsim::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", case_file.c_str(), e.what());
    return 3;
  }
}
