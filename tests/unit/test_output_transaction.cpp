// The output folder as a transaction (docs/case-format.md "The output folder as a transaction"), through the
// rotorsim executable: a lock against a second run, SIGINT/SIGTERM ending at a step with run.yaml
// `interrupted` (exit 130/143), a write that fails (a file-size limit) as exit 3, an unusable folder as exit
// 2 before any work, previous results kept / replaced / refused, no file of an earlier analysis left beside
// new ones, no link followed, and the folder a killed run left marked `interrupted` by the next run.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "child_process.hpp"
#include "output_files.hpp"
#include "rotorsim/io/output_transaction.hpp"

namespace fs = std::filesystem;
using rotorsim::test::ChildProcess;
using rotorsim::test::slurp;

namespace {

const std::string kDir = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/transaction";

/// The cli test's beam (4 elements, tip sine force), marched to t_end_s.
std::string beamCase(const std::string& name, double t_end_s, const std::string& extra = {}) {
  std::ostringstream s;
  s << "schema_version: 1\nname: " << name
    << "\nanalysis:\n  type: transient\n  dt_s: 1.0e-3\n  t_end_s: " << t_end_s << "\n"
    << extra
    << "rotor:\n  omega_rad_s: 10.0\n  blade:\n    length_m: 1.0\n    elements: 4\n    sections:\n"
       "      - r_m: 0.0\n        stiffness_diag: [1.0e6, 1.0e20, 1.0e20, 50.0, 50.0, 1000.0]\n"
       "        mass_per_length_kg_m: 0.2\n        inertia_diag: [1.0e-4, 1.0e-6, 1.0e-4]\n"
       "loads:\n  - at: tip\n    force_N: [0.0, 0.0, 50.0]\n    time_function: {type: sine, omega_rad_s: "
       "20.0}\n";
  fs::create_directories(kDir);
  const std::string path = kDir + "/" + name + ".yaml";
  std::ofstream(path) << s.str();
  return path;
}

struct Cli {
  int status;
  std::string err;
};

Cli runCli(const std::string& args, const std::string& tag, const std::string& prefix = {}) {
  const std::string errfile = kDir + "/" + tag + ".err";
  const std::string cmd =
      prefix + std::string(ROTORSIM_BINARY) + " " + args + " 2> " + errfile + " > /dev/null";
  const int raw = std::system(("bash -c '" + cmd + "'").c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(errfile)};
}

std::string status(const std::string& dir) { return rotorsim::runYamlStatus(dir); }

/// Waits until `dir`'s staging folder (DIR.running-*) exists; false after 60 s.
bool waitForStaging(const std::string& dir) {
  const fs::path p(dir);
  for (int i = 0; i < 12000; ++i) {
    for (const auto& e : fs::directory_iterator(p.parent_path()))
      if (e.path().filename().string().rfind(p.filename().string() + ".running-", 0) == 0 &&
          fs::exists(e.path() / "tip.csv"))
        return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

/// Every line of a CSV is whole (ends in '\n') and has the header's number of fields; time never decreases.
void checkWholeRows(const std::string& path) {
  const std::string text = slurp(path);
  INFO(path);
  REQUIRE(!text.empty());
  CHECK(text.back() == '\n');
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto fields = [](const std::string& l) { return 1 + std::count(l.begin(), l.end(), ','); };
  const long n = fields(line);
  double last_t = -1e300;
  while (std::getline(in, line)) {
    CHECK(fields(line) == n);
    const double t = std::stod(line.substr(0, line.find(',')));
    CHECK(t >= last_t);
    last_t = t;
  }
}

void removeAll(const std::string& name) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(kDir, ec))
    if (e.path().filename().string().rfind(name, 0) == 0 ||
        e.path().filename().string().rfind("." + name, 0) == 0)
      fs::remove_all(e.path(), ec);
}

}  // namespace

TEST_CASE("output folder: a second run into a busy folder exits 2 at once; SIGTERM ends the first at a step",
          "[unit]") {
  removeAll("busy");
  const std::string c = beamCase("busy", 30.0), out = kDir + "/busy";
  ChildProcess first({ROTORSIM_BINARY, "run", c, "-o", out}, kDir + "/busy_first.err");
  REQUIRE(waitForStaging(out));
  const Cli second = runCli("run " + c + " -o " + out, "busy_second");
  CHECK(second.status == 2);
  CHECK(second.err.find("busy: another rotorsim run (pid " + std::to_string(first.pid()) + ")") !=
        std::string::npos);
  CHECK(first.running());  // the second did not wait for the first
  first.signal(SIGTERM);
  REQUIRE(first.wait(std::chrono::seconds(60)));
  CHECK(first.exitCode() == 143);
  CHECK(first.stderrText().find("interrupted by SIGTERM") != std::string::npos);
  CHECK(status(out) == "interrupted");
  CHECK(slurp(out + "/run.yaml").find("reason: \"interrupted by SIGTERM") != std::string::npos);
  for (const char* f : {"tip.csv", "root_loads.csv", "span.csv"}) checkWholeRows(out + "/" + f);
}

TEST_CASE("output folder: SIGINT stops the march at a step, exit 130, results readable", "[unit]") {
  removeAll("sigint");
  const std::string c = beamCase("sigint", 30.0), out = kDir + "/sigint";
  ChildProcess run({ROTORSIM_BINARY, "run", c, "-o", out}, kDir + "/sigint.err");
  REQUIRE(waitForStaging(out));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  run.signal(SIGINT);
  REQUIRE(run.wait(std::chrono::seconds(60)));
  CHECK(run.exitCode() == 130);
  CHECK(status(out) == "interrupted");
  checkWholeRows(out + "/tip.csv");
}

TEST_CASE("output folder: a failed write (file-size limit) is exit 3 with the reason, never complete",
          "[unit]") {
  removeAll("full");
  const std::string c = beamCase("full", 2.0), out = kDir + "/full";
  // ulimit -f 20: no file may grow past 20 KiB (EFBIG, as a full disk gives ENOSPC)
  const Cli r = runCli("run " + c + " -o " + out, "full", "ulimit -f 20; ");
  CHECK(r.status == 3);
  CHECK(r.err.find("File too large") != std::string::npos);
  CHECK(status(out) == "failed");
  CHECK(slurp(out + "/run.yaml").find("cannot write " + out + "/") != std::string::npos);
}

TEST_CASE("output folder: an unusable folder is exit 2 before any work", "[unit]") {
  removeAll("unusable");
  const std::string c = beamCase("unusable", 0.01);
  std::ofstream(kDir + "/unusable_file") << "x";
  const Cli under_file = runCli("run " + c + " -o " + kDir + "/unusable_file/out", "unusable1");
  CHECK(under_file.status == 2);
  CHECK(under_file.err.find("cannot create its parent folder") != std::string::npos);
  const Cli is_file = runCli("run " + c + " -o " + kDir + "/unusable_file", "unusable2");
  CHECK(is_file.status == 2);
  CHECK(is_file.err.find("exists and is not a folder") != std::string::npos);
  // A folder of the user's (no run.yaml) is never replaced
  fs::create_directories(kDir + "/unusable_user");
  std::ofstream(kDir + "/unusable_user/notes.txt") << "mine";
  const Cli user = runCli("run " + c + " -o " + kDir + "/unusable_user", "unusable3");
  CHECK(user.status == 2);
  CHECK(user.err.find("not a rotorsim output folder") != std::string::npos);
  CHECK(slurp(kDir + "/unusable_user/notes.txt") == "mine");
  CHECK(!fs::exists(kDir + "/unusable_user/run.yaml"));
}

TEST_CASE("output folder: previous results kept, replaced or refused; a failed run keeps the complete one",
          "[unit]") {
  removeAll("prev");
  const std::string out = kDir + "/prev";
  const std::string a = beamCase("prev_a", 0.02), b = beamCase("prev_b", 0.03);
  REQUIRE(runCli("run " + a + " -o " + out, "prev1").status == 0);
  const std::string tip_a = slurp(out + "/tip.csv"), yaml_a = slurp(out + "/run.yaml");
  const Cli second = runCli("run " + b + " -o " + out, "prev2");
  REQUIRE(second.status == 0);
  CHECK(second.err.find("previous complete results are kept in " + out + ".previous") != std::string::npos);
  CHECK(slurp(out + ".previous/tip.csv") == tip_a);
  CHECK(slurp(out + ".previous/run.yaml") == yaml_a);
  const std::string tip_b = slurp(out + "/tip.csv");
  CHECK(tip_b != tip_a);
  // a failed run: the latest complete result moves to .previous, intact; the failed one is in the folder
  const std::string f = beamCase("prev_fail", 0.05, "  newton: {tol: 1.0e-30, max_iter: 3}\n");
  CHECK(runCli("run " + f + " -o " + out, "prev3").status == 3);
  CHECK(status(out) == "failed");
  CHECK(slurp(out + ".previous/tip.csv") == tip_b);
  // a second failure does not push the complete result out: a failed one is not kept
  CHECK(runCli("run " + f + " -o " + out, "prev4").status == 3);
  CHECK(slurp(out + ".previous/tip.csv") == tip_b);
  // refuse: exit 2, nothing touched
  const std::string failed_yaml = slurp(out + "/run.yaml");
  const Cli refused = runCli("run " + a + " -o " + out + " --previous refuse", "prev5");
  CHECK(refused.status == 2);
  CHECK(refused.err.find("holds the results of an earlier run (status: failed)") != std::string::npos);
  CHECK(slurp(out + "/run.yaml") == failed_yaml);
  // replace: the previous complete result goes, no new .previous
  fs::remove_all(out + ".previous");
  REQUIRE(runCli("run " + a + " -o " + out, "prev6").status == 0);
  REQUIRE(runCli("run " + b + " -o " + out + " --previous replace", "prev7").status == 0);
  CHECK(!fs::exists(out + ".previous"));
  CHECK(slurp(out + "/tip.csv") == tip_b);
  CHECK(runCli("run " + a + " -o " + out + " --previous sometimes", "prev8").status == 2);
}

TEST_CASE("output folder: no file of an earlier analysis stays, and no link is followed", "[unit]") {
  removeAll("mixed");
  const std::string out = kDir + "/mixed";
  const std::string modes = beamCase("mixed_modes", 0.01);
  {
    std::string text = slurp(modes);
    text.replace(text.find("type: transient"), 15, "type: modes");
    std::ofstream(modes) << text;
  }
  REQUIRE(runCli("run " + modes + " -o " + out + " --previous replace", "mixed1").status == 0);
  REQUIRE(fs::exists(out + "/modes.csv"));
  REQUIRE(
      runCli("run " + beamCase("mixed_tr", 0.01) + " -o " + out + " --previous replace", "mixed2").status ==
      0);
  CHECK(!fs::exists(out + "/modes.csv"));
  CHECK(fs::exists(out + "/tip.csv"));
  // a link planted in the folder (tip.csv → a file outside it) is neither followed nor kept
  const std::string victim = kDir + "/mixed_victim.txt";
  std::ofstream(victim) << "precious";
  fs::remove(out + "/tip.csv");
  fs::create_symlink(victim, out + "/tip.csv");
  REQUIRE(
      runCli("run " + beamCase("mixed_tr", 0.01) + " -o " + out + " --previous replace", "mixed3").status ==
      0);
  CHECK(slurp(victim) == "precious");
  CHECK(!fs::is_symlink(out + "/tip.csv"));
  // the folder itself a link: refused
  fs::create_directory_symlink(out, kDir + "/mixed_link");
  const Cli link = runCli("run " + beamCase("mixed_tr", 0.01) + " -o " + kDir + "/mixed_link", "mixed4");
  CHECK(link.status == 2);
  CHECK(link.err.find("is a symbolic link") != std::string::npos);
}

TEST_CASE(
    "output folder: a killed run leaves the folder untouched; the next run marks its folder interrupted",
    "[unit]") {
  removeAll("killed");
  const std::string out = kDir + "/killed";
  REQUIRE(runCli("run " + beamCase("killed_ok", 0.02) + " -o " + out, "killed1").status == 0);
  const std::string before = slurp(out + "/tip.csv") + slurp(out + "/run.yaml");
  std::string staging;
  {
    ChildProcess run({ROTORSIM_BINARY, "run", beamCase("killed_long", 30.0), "-o", out},
                     kDir + "/killed.err");
    REQUIRE(waitForStaging(out));
    staging = out + ".running-" + std::to_string(run.pid());
    run.signal(SIGKILL);
    REQUIRE(run.wait(std::chrono::seconds(60)));
    CHECK(run.exitCode() == -SIGKILL);
  }
  CHECK(slurp(out + "/tip.csv") + slurp(out + "/run.yaml") == before);
  CHECK(status(staging) == "running");
  checkWholeRows(staging + "/tip.csv");  // whole rows even so: each sync is one write(2)
  const Cli next = runCli("run " + beamCase("killed_ok", 0.02) + " -o " + out, "killed2");
  CHECK(next.status == 0);
  CHECK(next.err.find("marked " + staging + " as interrupted") != std::string::npos);
  CHECK(status(staging) == "interrupted");
}

TEST_CASE("output folder: OutputTransaction locks within a process too, and commits per policy", "[unit]") {
  removeAll("lib");
  const std::string out = kDir + "/lib";
  {
    rotorsim::OutputTransaction a(out, rotorsim::PreviousResults::Keep);
    CHECK_THROWS_AS(rotorsim::OutputTransaction(out, rotorsim::PreviousResults::Keep),
                    rotorsim::OutputFolderError);
    std::ofstream(a.stagingDir() + "/run.yaml") << "status: complete\n";
    const rotorsim::CommitOutcome c = a.commit();
    CHECK(c.dir == out);
    CHECK(c.previous_moved_to.empty());
  }
  rotorsim::OutputTransaction b(out, rotorsim::PreviousResults::Keep);  // the lock is free again
  std::ofstream(b.stagingDir() + "/run.yaml") << "status: failed\n";
  const rotorsim::CommitOutcome c = b.commit();
  CHECK(c.previous_moved_to == out + ".previous");
  CHECK(status(out) == "failed");
  CHECK(status(out + ".previous") == "complete");
  CHECK_THROWS_AS(rotorsim::parsePreviousResults("always"), std::invalid_argument);
}
