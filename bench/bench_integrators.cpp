// Work–precision of the time integrators on the seed beam (cases/seed_rotating_beam.yaml: 1 m cantilever,
// Table-1 section, tip force 50 sin 20t along a3) at Ω = 0 and 10 rad/s, 0–1 s.
// Start: Ω = 0 the undeformed beam at rest; Ω = 10 the steady centrifugal state (initial_state: steady);
// both with Ẋ_0 = 0, consistent since the load is 0 at t = 0.
// Time error only: every run uses the same fine mesh (default 40 elements); the reference is ESDIRK4 with
// modified Newton at dt_ref (default 5e-5 s) on that mesh, checked against ESDIRK4 at 2 dt_ref (printed).
// Errors: max over t = k·2e-3 s ∈ (0, 1] of |tip u_k − ref| (k = 1, 2, 3; mm). Cost: wall time, Newton
// iterations and factorizations of the march (steady start excluded). A second table times the case's own
// mesh (10 elements) at dt = 1e-3, best of 3.
//   usage: rotorsim_bench_integrators [out.csv] [elements (40)] [dt_ref (5e-5)] [--timing-only]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/solve/steady_solver.hpp"
#include "rotorsim/time/bdf2.hpp"
#include "rotorsim/time/generalized_alpha.hpp"
#include "rotorsim/time/sdirk.hpp"

using namespace rotorsim;

namespace {

constexpr double kSample = 2e-3, kTEnd = 1.0;

struct Method {
  std::string name;
  int kind;  // 0 bdf2, 1 sdirk, 2 generalized-α
  SdirkScheme scheme = SdirkScheme::Sdirk3;
  double rho = 0.5;
};

struct Run {
  bool ok = false;
  std::string reason;
  std::vector<Eigen::Vector3d> tip;  // at t = k kSample, k = 1 …
  double wall = 0;
  long iterations = 0, factorizations = 0, steps = 0;
};

Run march(const CaseSpec& spec, int elements, double omega, const Method& m, double dt, bool modified) {
  BladeSpec blade = spec.rotor.blade;
  blade.elements = elements;
  BeamSystem sys(buildBeamModel(blade), omega, spec.rotor.omega_time_function, spec.point_loads,
                 spec.distributed_loads);
  auto lin = makeKluSolver();
  NewtonOptions no;
  no.tol = spec.analysis.newton.tol;
  no.max_iter = spec.analysis.newton.max_iter;
  NewtonSolver newton(sys, *lin, no);
  Eigen::VectorXd x = sys.undeformedState(0.0);
  Run r;
  if (omega > 0 && !solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged) {
    r.reason = "steady start failed";
    return r;
  }
  std::unique_ptr<TimeIntegrator> integ;
  if (m.kind == 0)
    integ = std::make_unique<Bdf2Stepper>(sys, newton, dt, modified);
  else if (m.kind == 1)
    integ = std::make_unique<SdirkStepper>(sys, newton, dt, m.scheme, modified);
  else
    integ = std::make_unique<GeneralizedAlphaStepper>(sys, newton, dt, m.rho, modified);
  const long steps = std::lround(kTEnd / dt), every = std::lround(kSample / dt);
  r.tip.reserve(static_cast<std::size_t>(steps / every + 1));
  const int tip = sys.tipDisplacement();
  const auto t0 = std::chrono::steady_clock::now();
  integ->init(0, x, x, Eigen::VectorXd::Zero(sys.size()));
  for (long n = 1; n <= steps; ++n) {
    if (!integ->step()) {
      r.reason = integ->failure().reason;
      return r;
    }
    if (n % every == 0) r.tip.push_back(integ->state().segment<3>(tip));
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.iterations = integ->statistics().newton_iterations;
  r.factorizations = integ->statistics().factorizations;
  r.steps = steps;
  r.ok = true;
  return r;
}

Eigen::Vector3d maxError(const Run& a, const Run& ref) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < a.tip.size() && k < ref.tip.size(); ++k)
    e = e.cwiseMax((a.tip[k] - ref.tip[k]).cwiseAbs());
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  const char* out_path = argc > 1 ? argv[1] : nullptr;
  const int elements = argc > 2 ? std::atoi(argv[2]) : 40;
  const double dt_ref = argc > 3 ? std::atof(argv[3]) : 5e-5;
  const bool timing_only = argc > 4 && std::string(argv[4]) == "--timing-only";
  const CaseSpec spec = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_rotating_beam.yaml");
  const std::vector<Method> methods = {
      {"bdf2", 0},
      {"generalized_alpha(0.5)", 2, SdirkScheme::Sdirk3, 0.5},
      {"generalized_alpha(0.8)", 2, SdirkScheme::Sdirk3, 0.8},
      {"generalized_alpha(1.0)", 2, SdirkScheme::Sdirk3, 1.0},
      {"sdirk3", 1, SdirkScheme::Sdirk3},
      {"esdirk3", 1, SdirkScheme::Esdirk3},
      {"sdirk4", 1, SdirkScheme::Sdirk4},
      {"esdirk4", 1, SdirkScheme::Esdirk4},
  };
  const double dts[] = {2e-3, 1e-3, 5e-4, 2.5e-4};
  std::string csv =
      "integrator,newton,dt_s,omega_rad_s,err_u1_mm,err_u2_mm,err_u3_mm,wall_ms,newton_iterations,"
      "factorizations,elements,ok\n";
  std::printf("%s", csv.c_str());
  for (double omega : {0.0, 10.0}) {
    if (timing_only) break;
    const Method ref_m{"esdirk4", 1, SdirkScheme::Esdirk4};
    const Run ref = march(spec, elements, omega, ref_m, dt_ref, true);
    const Run ref2 = march(spec, elements, omega, ref_m, 2 * dt_ref, true);
    if (!ref.ok || !ref2.ok) {
      std::fprintf(stderr, "reference failed: %s%s\n", ref.reason.c_str(), ref2.reason.c_str());
      return 1;
    }
    const Eigen::Vector3d rc = maxError(ref2, ref) * 1e3;
    std::fprintf(stderr, "# Omega %g: reference esdirk4 dt %g vs %g: %.2e %.2e %.2e mm\n", omega, dt_ref,
                 2 * dt_ref, rc(0), rc(1), rc(2));
    for (const Method& m : methods)
      for (bool modified : {false, true})
        for (double dt : dts) {
          const Run r = march(spec, elements, omega, m, dt, modified);
          const Eigen::Vector3d e =
              r.ok ? Eigen::Vector3d(maxError(r, ref) * 1e3) : Eigen::Vector3d::Constant(NAN);
          char line[512];
          std::snprintf(line, sizeof line, "%s,%s,%g,%g,%.4f,%.4f,%.4f,%.1f,%ld,%ld,%d,%s\n", m.name.c_str(),
                        modified ? "modified" : "full", dt, omega, e(0), e(1), e(2), r.wall * 1e3,
                        r.iterations, r.factorizations, elements, r.ok ? "yes" : r.reason.c_str());
          std::printf("%s", line);
          std::fflush(stdout);
          csv += line;
        }
  }
  // Cost on the case's own mesh (10 elements), dt = 1e-3, 0–1 s, best of 3.
  std::fprintf(stderr, "# 10 elements, dt 1e-3, 0-1 s, best of 3 (wall ms, iterations, factorizations)\n");
  for (double omega : {0.0, 10.0})
    for (const Method& m : methods)
      for (bool modified : {false, true}) {
        Run best;
        for (int k = 0; k < 3; ++k) {
          Run r = march(spec, 10, omega, m, 1e-3, modified);
          if (k == 0 || (r.ok && r.wall < best.wall)) best = r;
        }
        char line[512];
        std::snprintf(line, sizeof line, "%s,%s,%g,%g,,,,%.1f,%ld,%ld,10,%s\n", m.name.c_str(),
                      modified ? "modified" : "full", 1e-3, omega, best.wall * 1e3, best.iterations,
                      best.factorizations, best.ok ? "yes" : best.reason.c_str());
        std::printf("%s", line);
        csv += line;
      }
  if (out_path) {
    if (FILE* f = std::fopen(out_path, "w")) {
      std::fputs(csv.c_str(), f);
      std::fclose(f);
    } else {
      std::fprintf(stderr, "cannot write %s\n", out_path);
      return 1;
    }
  }
  return 0;
}
