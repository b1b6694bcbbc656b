// IDA vs BDF2 on the seed's beam (cases/seed_rotating_beam.yaml, N = 10, 0–t_end s): wall time at equal
// accuracy, and IDA's two linear-solver paths (Project = the project's KLU/UMFPACK wrapper behind a custom
// SUNLinearSolver, SundialsKlu = SUNLinSol_KLU on a SUNSparseMatrix).
// Accuracy: RMS over t = 0.01 k of the tip u3 error against IDA at rtol = atol = 1e-10 (error control on u,
// θ). BDF2 sweeps dt with full and modified Newton (KLU); IDA sweeps rtol = atol. Equal accuracy: for each
// BDF2 run the IDA wall time and rtol at the same error, interpolated log-log along the IDA sweep (Project +
// KLU).
//   usage: rotorsim_bench_ida [repeats (default 3)] [t_end_s (default 1.0)]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/solve/steady_solver.hpp"
#include "rotorsim/time/bdf2.hpp"
#include "rotorsim/time/ida_integrator.hpp"

using namespace rotorsim;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Forwards to a real solver and times factor/solve (the Project path's split).
class TimedSolver final : public SparseLinearSolver {
public:
  explicit TimedSolver(std::unique_ptr<SparseLinearSolver> s) : s_(std::move(s)) {}
  void analyze(const BlockSparseMatrix& a) override { s_->analyze(a); }
  bool factor(const BlockSparseMatrix& a) override {
    const auto t0 = Clock::now();
    const bool ok = s_->factor(a);
    factor_s += since(t0);
    return ok;
  }
  bool solve(const double* b, double* x) override {
    const auto t0 = Clock::now();
    const bool ok = s_->solve(b, x);
    solve_s += since(t0);
    ++solves;
    return ok;
  }
  std::string name() const override { return s_->name(); }
  double factor_s = 0, solve_s = 0;
  long solves = 0;

private:
  std::unique_ptr<SparseLinearSolver> s_;
};

struct Result {
  bool ok = false;
  double wall = 0, factor = 0, solve = 0, err = 0;
  long steps = 0, jacobians = 0, solves = 0, newton = 0;
  std::vector<double> u3;  // tip u3 every 0.01 s
};

BeamSystem makeSystem(const CaseSpec& spec) {
  BladeSpec blade = spec.rotor.blade;
  blade.elements = 10;
  return BeamSystem(buildBeamModel(blade), spec.rotor.omega_rad_s, spec.rotor.omega_time_function,
                    spec.point_loads, spec.distributed_loads);
}

Result runBdf2(const CaseSpec& spec, double dt, bool modified, double t_end) {
  BeamSystem sys = makeSystem(spec);
  TimedSolver lin(makeKluSolver());
  NewtonOptions no;
  no.tol = spec.analysis.newton.tol;
  no.max_iter = spec.analysis.newton.max_iter;
  NewtonSolver newton(sys, lin, no);
  Eigen::VectorXd x = sys.undeformedState(0.0);
  Result r;
  if (!solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged) return r;
  newton.options().modified = modified;
  newton.invalidate();
  lin.factor_s = lin.solve_s = 0;
  Bdf2Options bo;
  bo.dt = dt;
  bo.t_end = t_end;
  const long every = std::lround(0.01 / dt);
  r.u3.reserve(std::size_t(t_end / 0.01) + 2);
  const auto t0 = Clock::now();
  const Bdf2Result br = integrateBdf2(sys, newton, x, bo, [&](long n, double, const Eigen::VectorXd& s) {
    if (n % every == 0) r.u3.push_back(s(sys.tipDisplacement() + 2));
    return true;
  });
  r.wall = since(t0);
  r.ok = br.completed;
  r.steps = br.steps;
  r.jacobians = br.factorizations;
  r.newton = br.newton_iterations;
  r.factor = lin.factor_s;
  r.solve = lin.solve_s;
  return r;
}

Eigen::VectorXd kinematicMask(const BeamSystem& sys) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(sys.size());
  for (int i = 0; i < sys.points(); ++i) m.segment<6>(BeamSystem::pointState(i, 0)).setOnes();
  return m;
}

Result runIda(const CaseSpec& spec, double tol, IdaOptions::Linear linear, bool umfpack, double t_end) {
  BeamSystem sys = makeSystem(spec);
  TimedSolver lin(umfpack ? makeUmfpackSolver() : makeKluSolver());
  NewtonSolver newton(sys, lin, NewtonOptions{});
  Eigen::VectorXd x = sys.undeformedState(0.0);
  Result r;
  if (!solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged) return r;
  lin.factor_s = lin.solve_s = 0;
  IdaOptions o;
  o.rtol = o.atol = tol;
  o.t_end = t_end;
  o.output_dt = 0.01;
  o.error_mask = kinematicMask(sys);
  o.linear = linear;
  r.u3.reserve(std::size_t(t_end / 0.01) + 2);
  const auto t0 = Clock::now();
  const IdaResult ir = integrateIda(sys, lin, x, o, [&](long, double, const Eigen::VectorXd& s) {
    r.u3.push_back(s(sys.tipDisplacement() + 2));
    return true;
  });
  r.wall = since(t0);
  r.ok = ir.completed;
  if (!r.ok) std::printf("  IDA rtol %g failed: %s\n", tol, ir.reason.c_str());
  r.steps = ir.stats.steps;
  r.jacobians = ir.stats.jacobian_evals;
  r.newton = ir.stats.nonlinear_iterations;
  r.factor = lin.factor_s;
  r.solve = lin.solve_s;
  r.solves = lin.solves;
  return r;
}

double rmsError(const std::vector<double>& a, const std::vector<double>& ref) {
  if (a.size() != ref.size() || a.empty()) return NAN;
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - ref[i]) * (a[i] - ref[i]);
  return std::sqrt(s / double(a.size()));
}

template <class F>
Result best(int repeats, const std::vector<double>& ref, F run) {
  Result b;
  for (int k = 0; k < repeats; ++k) {
    Result r = run();
    if (k == 0 || r.wall < b.wall) b = std::move(r);
  }
  b.err = rmsError(b.u3, ref);
  return b;
}

/// Interpolate y at error e along (err_i, y_i), log-log; the sweep is ordered by decreasing error.
double atError(const std::vector<double>& err, const std::vector<double>& y, double e) {
  for (std::size_t i = 0; i + 1 < err.size(); ++i)
    if ((err[i] >= e && e >= err[i + 1]) || (err[i] <= e && e <= err[i + 1])) {
      const double s = std::log(e / err[i]) / std::log(err[i + 1] / err[i]);
      return std::exp(std::log(y[i]) + s * std::log(y[i + 1] / y[i]));
    }
  return NAN;  // outside the sweep
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  const double t_end = argc > 2 ? std::atof(argv[2]) : 1.0;
  const CaseSpec spec = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_rotating_beam.yaml");
  std::printf(
      "seed rotating beam, N = 10, 0-%g s, best of %d; error = RMS tip u3 error (m) every 0.01 s vs IDA "
      "rtol = atol = 1e-10\n",
      t_end, repeats);
  const Result ref = runIda(spec, 1e-10, IdaOptions::Linear::Project, false, t_end);
  if (!ref.ok) return 1;
  std::printf("reference: %ld steps, %.2f s\n\n", ref.steps, ref.wall);

  std::printf("%-26s %9s %8s %8s %8s %9s %7s %7s\n", "BDF2 (KLU)", "error", "wall_s", "steps", "newton",
              "factor", "fact%", "solve%");
  const std::vector<double> dts{2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4};
  std::vector<Result> bdf_mod, bdf_full;
  for (double dt : dts)
    for (bool mod : {true, false}) {
      Result r = best(repeats, ref.u3, [&] { return runBdf2(spec, dt, mod, t_end); });
      std::printf("dt %-8g %-15s %9.3g %8.4f %8ld %8ld %9ld %7.1f %7.1f%s\n", dt,
                  mod ? "modified Newton" : "full Newton", r.err, r.wall, r.steps, r.newton, r.jacobians,
                  100 * r.factor / r.wall, 100 * r.solve / r.wall, r.ok ? "" : "  FAILED");
      (mod ? bdf_mod : bdf_full).push_back(std::move(r));
    }

  struct Path {
    const char* name;
    IdaOptions::Linear linear;
    bool umfpack;
  };
  const Path paths[3] = {{"Project/KLU", IdaOptions::Linear::Project, false},
                         {"SundialsKlu", IdaOptions::Linear::SundialsKlu, false},
                         {"Project/UMFPACK", IdaOptions::Linear::Project, true}};
  const std::vector<double> tols{1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8};
  std::vector<std::vector<Result>> ida(3);
  std::printf("\n%-26s %9s %8s %8s %8s %9s %7s %7s\n", "IDA, max_order 2", "error", "wall_s", "steps",
              "nl_iter", "jacobians", "fact%", "solve%");
  for (int p = 0; p < 3; ++p)
    for (double tol : tols) {
      Result r =
          best(repeats, ref.u3, [&] { return runIda(spec, tol, paths[p].linear, paths[p].umfpack, t_end); });
      const bool split = paths[p].linear == IdaOptions::Linear::Project;
      std::printf("rtol %-8g %-15s %9.3g %8.4f %8ld %8ld %9ld %7.1f %7.1f%s\n", tol, paths[p].name, r.err,
                  r.wall, r.steps, r.newton, r.jacobians, split ? 100 * r.factor / r.wall : NAN,
                  split ? 100 * r.solve / r.wall : NAN, r.ok ? "" : "  FAILED");
      ida[p].push_back(std::move(r));
    }

  // Equal accuracy along the Project/KLU sweep.
  std::vector<double> ie, iw, it;
  for (std::size_t k = 0; k < tols.size(); ++k)
    if (ida[0][k].ok) {
      ie.push_back(ida[0][k].err);
      iw.push_back(ida[0][k].wall);
      it.push_back(tols[k]);
    }
  std::printf("\nequal accuracy (IDA Project/KLU interpolated log-log at the BDF2 error):\n");
  std::printf("%-10s %9s %11s %11s %11s %10s %10s\n", "BDF2 dt", "error", "BDF2mod_s", "BDF2full_s", "IDA_s",
              "IDA_rtol", "mod/IDA");
  for (std::size_t k = 0; k < dts.size(); ++k) {
    const double e = bdf_mod[k].err, w = atError(ie, iw, e), tol = atError(ie, it, e);
    std::printf("%-10g %9.3g %11.4f %11.4f %11.4f %10.3g %10.2f\n", dts[k], e, bdf_mod[k].wall,
                bdf_full[k].wall, w, tol, bdf_mod[k].wall / w);
  }

  std::printf("\nlinear paths, wall time relative to Project/KLU at the same rtol:\n%-10s", "rtol");
  for (const Path& p : paths) std::printf(" %15s", p.name);
  std::printf("\n");
  for (std::size_t k = 0; k < tols.size(); ++k) {
    std::printf("%-10g", tols[k]);
    for (int p = 0; p < 3; ++p) std::printf(" %15.3f", ida[p][k].wall / ida[0][k].wall);
    std::printf("\n");
  }
  double f = 0, s = 0;
  long nf = 0, ns = 0;
  for (const Result& r : ida[0]) {
    f += r.factor;
    s += r.solve;
    nf += r.jacobians;
    ns += r.solves;
  }
  std::printf("Project/KLU over the sweep: %.1f us per factorization, %.2f us per solve\n",
              1e6 * f / double(nf), 1e6 * s / double(ns));
  return 0;
}
