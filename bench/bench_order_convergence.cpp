// Error against the number of unknowns for elements of any order (issue 11, "exponential convergence in p"):
//   elastica   k = 16 cantilever, tip deflection against the shooting reference (tests/support/
//              elastica_reference.hpp), |w − w_ref|/L;
//   wright     Wright's rotating blade at Ω = 12 rad/s, largest relative error of flap and lag 1–3 against
//              2 elements of order 10;
//   seed_beam  the seed beam's tip history over 0–1 s at Ω = 10 rad/s, max |u3 − u3_ref| (mm), every run with
//              ESDIRK4 at dt = 2.5e-4 (time error < 1e-3 mm), reference 4 × order 8 at the same dt.
// Meshes: order 1 refined in h, and 1–2 elements raised in p. CSV on stdout (problem, elements, order,
// unknowns, error); scripts/plot_order_convergence.py draws docs/order_convergence.png.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "../tests/support/elastica_reference.hpp"
#include "rotorsim/assembly/beam_mode_kind.hpp"
#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/solve/modal_analysis.hpp"
#include "rotorsim/solve/steady_solver.hpp"
#include "rotorsim/time/sdirk.hpp"

using namespace rotorsim;

namespace {

BladeSpec uniform(double L, int n, int p, const SectionStation& s) {
  BladeSpec b;
  b.length_m = L;
  b.elements = n;
  b.order = p;
  SectionStation a = s, z = s;
  a.r_m = 0;
  z.r_m = L;
  b.sections = {a, z};
  return b;
}

Eigen::VectorXd steady(BeamSystem& sys) {
  auto lin = makeKluSolver();
  NewtonSolver newton(sys, *lin, NewtonOptions{});
  Eigen::VectorXd x = sys.undeformedState(0.0);
  solveSteady(sys, newton, 0.0, x, SteadyOptions{});
  return x;
}

double elasticaError(int n, int p, double w_ref, int& unknowns) {
  Eigen::Matrix<double, 6, 1> k;
  k << 1e9, 1e20, 1e20, 1.0, 1.0, 10.0;
  PointLoad tip;
  tip.at = PointLoad::At::Tip;
  tip.force_N = Eigen::Vector3d(0, 0, 16.0);
  BeamSystem sys(buildBeamModel(uniform(1.0, n, p, diagonalSection(0, k, 1.0, Eigen::Vector3d(1, 1, 1)))),
                 0.0, TimeFunction{}, {tip}, {});
  unknowns = sys.size();
  const Eigen::VectorXd x = steady(sys);
  return std::abs(x(sys.tipDisplacement() + 2) - w_ref);
}

std::map<std::string, std::vector<double>> wright(int n, int p, int& unknowns) {
  Eigen::Matrix<double, 6, 1> k;
  k << 1e12, 1e20, 1e20, 1e5, 1e8, 1e9;
  BeamSystem sys(
      buildBeamModel(uniform(31.623, n, p, diagonalSection(0, k, 100.0, Eigen::Vector3d(2e-4, 1e-4, 1e-4)))),
      12.0, TimeFunction{}, {}, {});
  unknowns = sys.size();
  const Eigen::VectorXd x = steady(sys);
  auto lin = makeKluSolver();
  std::map<std::string, std::vector<double>> out;
  for (const auto& m : modalAnalysis(sys, *lin, 0.0, x, 16))
    out[beamModeKind(sys, x, m.shape)].push_back(std::abs(m.eigenvalue));
  return out;
}

std::vector<double> seedTip(const CaseSpec& spec, int n, int p, int& unknowns) {
  BladeSpec blade = spec.rotor.blade;
  blade.elements = n;
  blade.order = p;
  BeamSystem sys(buildBeamModel(blade), 10.0, spec.rotor.omega_time_function, spec.point_loads,
                 spec.distributed_loads);
  unknowns = sys.size();
  auto lin = makeKluSolver();
  NewtonOptions no;
  no.tol = 1e-10;
  NewtonSolver newton(sys, *lin, no);
  Eigen::VectorXd x = sys.undeformedState(0.0);
  solveSteady(sys, newton, 0.0, x, SteadyOptions{});
  const double dt = 2.5e-4;
  SdirkStepper integ(sys, newton, dt, SdirkScheme::Esdirk4, true);
  integ.init(0, x, x, Eigen::VectorXd::Zero(sys.size()));
  std::vector<double> u3;
  for (long k = 1; k <= 4000; ++k) {
    if (!integ.step()) break;
    if (k % 8 == 0) u3.push_back(integ.state()(sys.tipDisplacement() + 2));
  }
  return u3;
}

}  // namespace

int main() {
  std::printf("problem,elements,order,unknowns,error\n");
  const double w16 = rotorsim::test::elasticaReference(16.0).w_over_L;
  int u = 0;
  for (int n : {2, 4, 8, 16, 32, 64}) {
    const double e = elasticaError(n, 1, w16, u);
    std::printf("elastica,%d,1,%d,%.3e\n", n, u, e);
  }
  for (int p = 2; p <= 9; ++p) {
    const double e = elasticaError(2, p, w16, u);
    std::printf("elastica,2,%d,%d,%.3e\n", p, u, e);
  }
  std::fflush(stdout);
  auto ref = wright(2, 10, u);
  auto werr = [&](int n, int p) {
    auto f = wright(n, p, u);
    double e = 0;
    for (const char* kind : {"flap", "lag"})
      for (int j = 0; j < 3; ++j) e = std::max(e, std::abs(f[kind][j] / ref[kind][j] - 1.0));
    return e;
  };
  for (int n : {5, 10, 20, 40, 80}) {
    const double e = werr(n, 1);
    std::printf("wright,%d,1,%d,%.3e\n", n, u, e);
  }
  for (int p = 4; p <= 9; ++p) {
    const double e = werr(1, p);
    std::printf("wright,1,%d,%d,%.3e\n", p, u, e);
  }
  std::fflush(stdout);
  const CaseSpec spec = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_rotating_beam.yaml");
  const std::vector<double> r = seedTip(spec, 4, 8, u);
  auto serr = [&](int n, int p) {
    const std::vector<double> a = seedTip(spec, n, p, u);
    double e = 0;
    for (std::size_t k = 0; k < a.size() && k < r.size(); ++k) e = std::max(e, std::abs(a[k] - r[k]));
    return e * 1e3;
  };
  for (int n : {5, 10, 20, 40}) {
    const double e = serr(n, 1);
    std::printf("seed_beam,%d,1,%d,%.3e\n", n, u, e);
  }
  for (int p = 2; p <= 7; ++p) {
    const double e = serr(1, p);
    std::printf("seed_beam,1,%d,%d,%.3e\n", p, u, e);
  }
  return 0;
}
