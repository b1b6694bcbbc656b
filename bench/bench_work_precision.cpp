// Work–precision of the seed beam (cases/seed_rotating_beam.yaml: 1 m cantilever, Table-1 section, tip
// force 50 sin 20t along a3) over the discretization (elements × order) and the time integrator, at
// Ω = 0 and 10 rad/s, 0–1 s (issue 11). Start: Ω = 0 the undeformed beam at rest; Ω = 10 the steady
// centrifugal state (the case's initial_state: steady); Ẋ_0 = 0 (the load is 0 at t = 0).
// Error: max over t = k·2e-3 s ∈ (0, 1] of |tip u_k − ref| (k = 1, 2, 3; mm), the reference being converged
// in space and time: 4 elements of order 8 with ESDIRK4 at dt = 5e-5 (checked against 3 × 8 at 1e-4,
// printed). Cost: wall time of the whole analysis in memory (model, steady start and march), best of 3.
//   rotorsim_bench_work_precision [out.csv]              the sweep (several minutes)
//   rotorsim_bench_work_precision --one N P INTEGRATOR DT [TOL [noref]]   one configuration (N elements of
//                                                        order P; Newton tolerance; noref: no error)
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

struct Run {
  bool ok = false;
  std::string reason;
  std::vector<Eigen::Vector3d> tip;  // at t = k kSample, k = 1 …
  double wall = 0;
  long iterations = 0, factorizations = 0;
  int unknowns = 0;
};

double g_tol = 0.0;  // Newton tolerance override (--one … TOL), 0: the case's

Run march(const CaseSpec& spec, int elements, int order, double omega, const std::string& integrator,
          double dt) {
  const auto t0 = std::chrono::steady_clock::now();
  BladeSpec blade = spec.rotor.blade;
  blade.elements = elements;
  blade.order = order;
  BeamSystem sys(buildBeamModel(blade), omega, spec.rotor.omega_time_function, spec.point_loads,
                 spec.distributed_loads);
  auto lin = makeKluSolver();
  NewtonOptions no;
  no.tol = g_tol > 0 ? g_tol : spec.analysis.newton.tol;
  no.max_iter = spec.analysis.newton.max_iter;
  NewtonSolver newton(sys, *lin, no);
  Eigen::VectorXd x = sys.undeformedState(0.0);
  Run r;
  r.unknowns = sys.size();
  if (omega > 0 && !solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged) {
    r.reason = "steady start failed";
    return r;
  }
  std::unique_ptr<TimeIntegrator> integ;
  if (integrator == "bdf2")
    integ = std::make_unique<Bdf2Stepper>(sys, newton, dt, true);
  else if (integrator == "generalized_alpha")
    integ = std::make_unique<GeneralizedAlphaStepper>(sys, newton, dt, 0.5, true);
  else if (integrator == "esdirk3")
    integ = std::make_unique<SdirkStepper>(sys, newton, dt, SdirkScheme::Esdirk3, true);
  else if (integrator == "sdirk4")
    integ = std::make_unique<SdirkStepper>(sys, newton, dt, SdirkScheme::Sdirk4, true);
  else
    integ = std::make_unique<SdirkStepper>(sys, newton, dt, SdirkScheme::Esdirk4, true);
  const long steps = std::lround(kTEnd / dt), every = std::max(1L, std::lround(kSample / dt));
  r.tip.reserve(static_cast<std::size_t>(steps / every + 1));
  const int tip = sys.tipDisplacement();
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
  r.ok = true;
  return r;
}

Run best(const CaseSpec& spec, int n, int p, double omega, const std::string& integ, double dt, int reps) {
  Run b;
  for (int k = 0; k < reps; ++k) {
    Run r = march(spec, n, p, omega, integ, dt);
    if (k == 0 || (r.ok && r.wall < b.wall)) b = r;
  }
  return b;
}

Eigen::Vector3d maxError(const Run& a, const Run& ref) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < a.tip.size() && k < ref.tip.size(); ++k)
    e = e.cwiseMax((a.tip[k] - ref.tip[k]).cwiseAbs());
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  const CaseSpec spec = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_rotating_beam.yaml");
  if (argc > 5 && std::string(argv[1]) == "--one") {
    const int n = std::atoi(argv[2]), p = std::atoi(argv[3]);
    const double dt = std::atof(argv[5]);
    if (argc > 6) g_tol = std::atof(argv[6]);
    const bool with_reference = !(argc > 7 && std::string(argv[7]) == "noref");
    for (double omega : {0.0, 10.0}) {
      const Run r = best(spec, n, p, omega, argv[4], dt, 3);
      const double tol0 = g_tol;
      g_tol = 1e-12;
      const Run ref = with_reference ? march(spec, 4, 8, omega, "esdirk4", 1e-4) : r;
      g_tol = tol0;
      const Eigen::Vector3d e = maxError(r, ref) * 1e3;
      std::printf(
          "Omega %g: %s, %d unknowns, %.1f ms, %ld iterations, %ld factorizations, error vs 4x8 "
          "esdirk4 dt 1e-4: %.3f %.3f %.3f mm\n",
          omega, r.ok ? "ok" : r.reason.c_str(), r.unknowns, r.wall * 1e3, r.iterations, r.factorizations,
          e(0), e(1), e(2));
    }
    return 0;
  }
  const char* out_path = argc > 1 ? argv[1] : nullptr;
  struct Mesh {
    int n, p;
  };
  const std::vector<Mesh> meshes = {{5, 1}, {10, 1}, {20, 1}, {40, 1}, {1, 4}, {1, 5}, {1, 6}, {2, 3},
                                    {2, 4}, {3, 3},  {2, 5},  {4, 3},  {3, 4}, {2, 6}, {4, 4}};
  const std::vector<std::string> integrators = {"bdf2", "generalized_alpha", "esdirk3", "esdirk4"};
  const double dts[] = {2e-3, 1e-3, 5e-4};
  std::string csv =
      "omega_rad_s,elements,order,unknowns,integrator,dt_s,err_u1_mm,err_u2_mm,err_u3_mm,wall_ms,"
      "newton_iterations,factorizations,ok\n";
  std::printf("%s", csv.c_str());
  for (double omega : {0.0, 10.0}) {
    const Run ref = march(spec, 4, 8, omega, "esdirk4", 5e-5);
    const Run ref2 = march(spec, 3, 8, omega, "esdirk4", 1e-4);
    if (!ref.ok || !ref2.ok) {
      std::fprintf(stderr, "reference failed: %s%s\n", ref.reason.c_str(), ref2.reason.c_str());
      return 1;
    }
    const Eigen::Vector3d rc = maxError(ref2, ref) * 1e3;
    std::fprintf(stderr, "# Omega %g: reference 4x8 esdirk4 dt 5e-5 vs 3x8 dt 1e-4: %.2e %.2e %.2e mm\n",
                 omega, rc(0), rc(1), rc(2));
    for (const Mesh& m : meshes)
      for (const std::string& integ : integrators)
        for (double dt : dts) {
          const Run r = best(spec, m.n, m.p, omega, integ, dt, 2);
          const Eigen::Vector3d e =
              r.ok ? Eigen::Vector3d(maxError(r, ref) * 1e3) : Eigen::Vector3d::Constant(NAN);
          char line[512];
          std::snprintf(line, sizeof line, "%g,%d,%d,%d,%s,%g,%.4f,%.4f,%.4f,%.1f,%ld,%ld,%s\n", omega, m.n,
                        m.p, r.unknowns, integ.c_str(), dt, e(0), e(1), e(2), r.wall * 1e3, r.iterations,
                        r.factorizations, r.ok ? "yes" : r.reason.c_str());
          std::printf("%s", line);
          std::fflush(stdout);
          csv += line;
        }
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
