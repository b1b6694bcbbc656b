// The kill test of issue 13 (docs/case-format.md "The output folder as a transaction"): a transient and a
// trim, each killed with SIGKILL at 20 random moments (a fixed seed, so a failure reproduces; the moments are
// printed), into a folder that holds a complete result of the same case. After every kill:
//   - every folder whose run.yaml says `complete` holds exactly the complete result: the same CSV files as an
//     uninterrupted run, byte for byte (the analysis is deterministic), so no torn or partial result is
//     ever called complete;
//   - a complete result survives: the folder or its .previous says complete (the kill may fall between the
//     two renames of the commit, never losing both);
//   - every folder a killed run left says `running` or, once the next run marked it, `interrupted` (or it is
//     an out.old-* folder: a superseded result killed while being deleted, which the next run deletes), or
//     it is a staging folder killed between its mkdir and its first run.yaml (written whole, by a rename):
//     then it holds no result at all. (That window is microseconds; a loaded machine hit it once.)
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <thread>

#include "child_process.hpp"
#include "output_files.hpp"
#include "rotorsim/io/output_transaction.hpp"

namespace fs = std::filesystem;
using rotorsim::test::ChildProcess;

namespace {

using Files = std::map<std::string, std::string>;  // CSV name → bytes

Files csvFiles(const fs::path& dir) {
  Files f;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".csv") f[e.path().filename().string()] = rotorsim::test::slurp(e.path());
  return f;
}

void killTest(const std::string& case_name, std::uint32_t seed) {
  const fs::path base = fs::path(ROTORSIM_TEST_OUTPUT_DIR) / ("kill_" + case_name);
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string c = std::string(ROTORSIM_SOURCE_DIR) + "/cases/" + case_name + ".yaml";
  const std::string out = (base / "out").string();
  const auto t0 = std::chrono::steady_clock::now();
  {
    ChildProcess ref({ROTORSIM_BINARY, "run", c, "-o", out}, (base / "ref.err").string());
    REQUIRE(ref.wait());
    REQUIRE(ref.exitCode() == 0);
  }
  const double duration = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Files reference = csvFiles(out);
  REQUIRE(reference.size() >= 3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> moment(0.0, 1.0 * duration);
  int killed_running = 0, finished = 0;
  for (int i = 0; i < 20; ++i) {
    const double t_kill = moment(rng);
    INFO(case_name << ": kill " << i << " at " << t_kill << " s of a " << duration << " s run");
    ChildProcess run({ROTORSIM_BINARY, "run", c, "-o", out}, (base / "run.err").string());
    std::this_thread::sleep_for(std::chrono::duration<double>(t_kill));
    const bool was_running = run.running();
    run.signal(SIGKILL);
    REQUIRE(run.wait(std::chrono::seconds(60)));
    (was_running && run.exitCode() == -SIGKILL) ? ++killed_running : ++finished;
    bool a_complete_survives = false;
    for (const auto& e : fs::directory_iterator(base)) {
      if (!e.is_directory() || e.path().filename().string().rfind("out", 0) != 0) continue;
      const std::string name = e.path().filename().string();
      const std::string st = rotorsim::runYamlStatus(e.path().string());
      INFO("folder " << name << " status " << st);
      if (st == "complete") {
        CHECK(csvFiles(e.path()) == reference);
        if (name == "out" || name == "out.previous") a_complete_survives = true;
      } else if (name.rfind("out.old-", 0) != 0) {  // out.old-*: an older result killed while being deleted
        CHECK(name.rfind("out.running-", 0) == 0);  // only a killed run's folder is not complete
        if (st.empty())
          CHECK(csvFiles(e.path()).empty());  // killed before its run.yaml: nothing written
        else
          CHECK((st == "running" || st == "interrupted"));
      }
    }
    CHECK(a_complete_survives);
  }
  WARN(case_name << ": " << killed_running << " of 20 kills hit a running analysis, " << finished
                 << " came after it ended");
  CHECK(killed_running >= 8);  // the moments do test the run, not only its end
}

}  // namespace

TEST_CASE("kill safety: a transient killed with SIGKILL at 20 random moments", "[regression]") {
  killTest("seed_rotating_beam", 20261217u);
}

TEST_CASE("kill safety: a trim killed with SIGKILL at 20 random moments", "[regression]") {
  killTest("seed_rotor_hover_trim", 13u);
}
