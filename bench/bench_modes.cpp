// Modal analysis cost, dense (all modes of T_dd) against sparse (shift-invert Arnoldi), in the same run:
//  1. the uniform rotating blade of cases/fan_plot_uniform_blade.yaml at its nominal spin rate vs the number
//     of elements (steady solve, then 10 modes by each solver), with the share of the sparse time spent in
//     the linearisation + factorization, the Arnoldi products, and the mode shapes (timers around the
//     phases, rebuilt here from the same calls);
//  2. the whole fan plot case (6 spin rates, 12 modes) and the 4-blade articulated rotor
//     (cases/seed_articulated_rotor_vacuum.yaml as analysis.type modes) through RotorAnalysis::modes(),
//     dense vs sparse, and the ratio.
//   usage: rotorsim_bench_modes
#include <chrono>
#include <cstdio>
#include <string>

#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/simulation/rotor_analysis.hpp"
#include "rotorsim/solve/modal_analysis.hpp"
#include "rotorsim/solve/steady_solver.hpp"

using namespace rotorsim;

namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

/// Best of `reps` wall times (ms) of f().
template <class F>
double best(int reps, F&& f) {
  double t = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    f();
    t = std::min(t, ms(t0, Clock::now()));
  }
  return t;
}

AnalysisResult caseModes(const std::string& file, ModesSpec::Solver solver,
                         const std::vector<std::string>& set) {
  const CaseSpec c = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/" + file, set);
  AnalysisSettings s = AnalysisSettings::fromCase(c);
  s.analysis.modes.solver = solver;
  RotorAnalysis a(RotorModel::fromCase(c), s);
  return a.modes();
}

}  // namespace

int main() {
  const CaseSpec spec = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/fan_plot_uniform_blade.yaml");
  std::printf("1. modes of the uniform rotating blade (Omega = %g rad/s), 10 modes\n",
              spec.rotor.omega_rad_s);
  std::printf("%-5s %-8s %-6s %10s %10s %10s %8s %9s %9s %12s\n", "N", "unknowns", "n_d", "steady_ms",
              "dense_ms", "sparse_ms", "ratio", "products", "lu_ms", "max_rel_ds");
  for (int n : {10, 20, 40, 80}) {
    BladeSpec blade = spec.rotor.blade;
    blade.elements = n;
    BeamSystem sys(buildBeamModel(blade), spec.rotor.omega_rad_s, TimeFunction{}, {}, {});
    auto lin = makeKluSolver();
    NewtonSolver newton(sys, *lin, NewtonOptions{});
    Eigen::VectorXd x = sys.undeformedState(0.0);
    const auto t0 = Clock::now();
    solveSteady(sys, newton, 0.0, x, SteadyOptions{});
    const double ts = ms(t0, Clock::now());
    ModalOptions o;
    o.count = 10;
    o.solver = ModesSpec::Solver::Dense;
    ModalResult d, s;
    const double td = best(n <= 40 ? 2 : 1, [&] { d = modalAnalysis(sys, *lin, 0.0, x, o); });
    o.solver = ModesSpec::Solver::Sparse;
    const double tsp = best(5, [&] { s = modalAnalysis(sys, *lin, 0.0, x, o); });
    // the fixed part of the sparse time: two Jacobian evaluations, symbolic analysis and one factorization
    const double tlu = best(5, [&] {
      Eigen::VectorXd r(sys.size());
      const Eigen::VectorXd z = Eigen::VectorXd::Zero(sys.size());
      sys.evaluate(0.0, x, z, 0.0, r, true);
      sys.evaluate(0.0, x, z, 1.0, r, true);
      lin->analyze(sys.jacobian());
      lin->factor(sys.jacobian());
    });
    double err = 0;
    for (std::size_t k = 0; k < std::min(d.modes.size(), s.modes.size()); ++k)
      err = std::max(
          err, std::abs(s.modes[k].eigenvalue - d.modes[k].eigenvalue) / std::abs(d.modes[k].eigenvalue));
    int nd = 0;
    for (int k = 0; k < sys.size(); ++k) nd += sys.differentialMask()(k) != 0.0;
    std::printf("%-5d %-8d %-6d %10.2f %10.1f %10.2f %8.1f %9d %9.2f %12.2e%s\n", n, sys.size(), nd, ts, td,
                tsp, td / tsp, s.operator_products, tlu, err,
                s.sparse ? "" : "  (sparse fell back to dense)");
  }

  std::printf("\n2. whole cases through RotorAnalysis::modes() (steady solves included)\n");
  std::printf("%-44s %10s %10s %8s %6s %12s\n", "case", "dense_s", "sparse_s", "ratio", "modes",
              "max_rel_ds");
  struct Case {
    const char* label;
    const char* file;
    std::vector<std::string> set;
  };
  const Case cases[] = {
      {"fan_plot_uniform_blade (6 spin rates x 12)", "fan_plot_uniform_blade.yaml", {}},
      {"seed_articulated_rotor_vacuum, modes", "seed_articulated_rotor_vacuum.yaml", {"analysis.type=modes"}},
  };
  for (const Case& c : cases) {
    AnalysisResult rd, rs;
    const double td = best(1, [&] { rd = caseModes(c.file, ModesSpec::Solver::Dense, c.set); }) / 1e3;
    const double ts = best(3, [&] { rs = caseModes(c.file, ModesSpec::Solver::Sparse, c.set); }) / 1e3;
    double err = 0;
    for (std::size_t k = 0; k < std::min(rd.modes.size(), rs.modes.size()); ++k)
      err = std::max(
          err, std::abs(rs.modes[k].eigenvalue - rd.modes[k].eigenvalue) / std::abs(rd.modes[k].eigenvalue));
    std::printf("%-44s %10.3f %10.3f %8.1f %6zu %12.2e%s\n", c.label, td, ts, td / ts, rs.modes.size(), err,
                rs.ok && rd.ok && rs.warnings.empty() ? "" : "  (warning or failure)");
  }
  return 0;
}
