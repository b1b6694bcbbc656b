// The rotorsim command line: exit statuses 0 / 2 / 3, the error format, and a failed solve that keeps its
// partial results readable and marked incomplete in run.yaml.
#include <sys/wait.h>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

struct Run {
  int status;
  std::string err;
};

Run rotorsim(const std::string& args, const std::string& tag) {
  const std::string errfile = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/cli_" + tag + ".err";
  const std::string cmd = std::string(ROTORSIM_BINARY) + " " + args + " 2> " + errfile + " > /dev/null";
  const int raw = std::system(cmd.c_str());
  std::ifstream f(errfile);
  std::stringstream ss;
  ss << f.rdbuf();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ss.str()};
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string writeCase(const std::string& name, const std::string& text) {
  const std::string path = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

const char* kBeam = R"(schema_version: 1
name: cli_case
analysis:
  type: transient
  dt_s: 1.0e-3
  t_end_s: 0.05
rotor:
  omega_rad_s: 10.0
  blade:
    length_m: 1.0
    elements: 4
    sections:
      - r_m: 0.0
        stiffness_diag: [1.0e6, 1.0e20, 1.0e20, 50.0, 50.0, 1000.0]
        mass_per_length_kg_m: 0.2
        inertia_diag: [1.0e-4, 1.0e-6, 1.0e-4]
loads:
  - at: tip
    force_N: [0.0, 0.0, 50.0]
    time_function: {type: sine, omega_rad_s: 20.0}
)";

}  // namespace

TEST_CASE("CLI: a valid case runs (exit 0) and check validates it", "[unit]") {
  const std::string c = writeCase("cli_ok", kBeam);
  const std::string out = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/cli_ok_out";
  CHECK(rotorsim("check " + c, "check").status == 0);
  const Run r = rotorsim("run " + c + " -o " + out + " --set rotor.blade.elements=6", "ok");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string y = slurp(out + "/run.yaml");
  CHECK(y.find("status: complete") != std::string::npos);
  CHECK(y.find("elements: 6") != std::string::npos);  // the --set override is echoed in the resolved input
  for (const char* f : {"tip.csv", "root_loads.csv", "span.csv"})
    CHECK(std::filesystem::exists(out + "/" + f));
  CHECK(slurp(out + "/tip.csv")
            .rfind("time_s,psi_deg,blade,u1_m,u2_m,u3_m,flap_m,lag_m,twist_deg,rot1,rot2,rot3", 0) == 0);
}

TEST_CASE("CLI: invalid input exits 2 with FILE:LINE:COL: error: key", "[unit]") {
  std::string text = kBeam;
  text.replace(text.find("omega_rad_s: 10.0"), 17, "omega_rad_sec: 10.0");
  const std::string c = writeCase("cli_bad", text);
  const Run r = rotorsim("run " + c, "bad");
  CHECK(r.status == 2);
  CHECK(r.err.find(c + ":8:3: error: rotor.omega_rad_sec: unknown key") != std::string::npos);
  CHECK(r.err.find("did you mean 'omega_rad_s'") != std::string::npos);
  CHECK(rotorsim("run /nonexistent/case.yaml", "missing").status == 2);
  CHECK(rotorsim("frobnicate", "usage").status == 2);
}

TEST_CASE("CLI: a failed solve exits 3, keeps partial results and says where and why", "[unit]") {
  // One Newton iteration allowed and an unreachable tolerance: the first transient step cannot converge.
  std::string text = kBeam;
  text.replace(text.find("  t_end_s: 0.05\n"), 16,
               "  t_end_s: 0.05\n  newton: {tol: 1.0e-30, max_iter: 3}\n");
  const std::string c = writeCase("cli_fail", text);
  const std::string out = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/cli_fail_out";
  const Run r = rotorsim("run " + c + " -o " + out, "fail");
  CHECK(r.status == 3);
  CHECK(r.err.find("solve failed") != std::string::npos);
  const std::string y = slurp(out + "/run.yaml");
  CHECK(y.find("status: failed") != std::string::npos);
  CHECK(y.find("step: 0") != std::string::npos);  // the steady start failed
  CHECK(y.find("residual_norm:") != std::string::npos);
  CHECK(std::filesystem::exists(out + "/tip.csv"));  // readable (header) even though nothing converged
  // A transient failure: undeformed start under a large load with max_iter = 2 fails at step 1; the t = 0
  // row stays written and run.yaml gives the step, time and residual.
  std::string t2 = kBeam;
  t2.replace(
      t2.find("  t_end_s: 0.05\n"), 16,
      "  t_end_s: 0.05\n  initial_state: undeformed\n  newton: {max_iter: 2}\n  jacobian_update: full\n");
  t2.replace(t2.find("force_N: [0.0, 0.0, 50.0]"), 25, "force_N: [0.0, 0.0, 5.0e4]");
  const std::string c2 = writeCase("cli_fail2", t2);
  const std::string out2 = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/cli_fail2_out";
  const Run r2 = rotorsim("run " + c2 + " -o " + out2, "fail2");
  CHECK(r2.status == 3);
  const std::string y2 = slurp(out2 + "/run.yaml");
  CHECK(y2.find("status: failed") != std::string::npos);
  CHECK(y2.find("step: 1") != std::string::npos);
  // the time of the failed solve: inside step 1 (0, 1e-3] (ESDIRK3, the default here, fails at a stage time)
  const std::size_t at = y2.find("time_s: ");
  REQUIRE(at != std::string::npos);
  const double t_fail = std::stod(y2.substr(at + 8, 24));
  CHECK(t_fail > 0.0);
  CHECK(t_fail <= 1.0e-3);
  CHECK(y2.find("of esdirk3") != std::string::npos);  // the reason names the stage and the scheme
  const std::string tip = slurp(out2 + "/tip.csv");
  CHECK(tip.find("\n0,0,1,") != std::string::npos);  // the t = 0 row
  CHECK(tip.find("nan") == std::string::npos);
  CHECK(tip.find("inf") == std::string::npos);
}
