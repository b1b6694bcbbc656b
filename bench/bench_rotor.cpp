// Cost per revolution of the seed's 4-blade articulated rotor in vacuum
// (cases/seed_articulated_rotor_vacuum.yaml, 360 steps/rev) with 1° of cyclic added so every step has Newton
// work: all blades in one system (MultiBladeSystem, block-diagonal Jacobian) vs one system per blade
// integrated in turn. Ratios against the one-system run measured in the same process.
//   usage: rotorsim_bench_rotor [revolutions (default 2)]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/solve/steady_solver.hpp"
#include "rotorsim/time/bdf2.hpp"

using namespace rotorsim;

namespace {
struct Cost {
  double wall = 0;
  long iterations = 0, steps = 0;
};

Cost integrate(const CaseSpec& spec, double revs) {
  const auto rotor = makeRotor(RotorModel::fromCase(spec), spec.rotor.omega_rad_s);
  auto lin = makeKluSolver();
  NewtonOptions no;
  NewtonSolver newton(*rotor, *lin, no);
  Eigen::VectorXd x = rotor->undeformedState(0.0, true);
  solveSteady(*rotor, newton, 0.0, x, SteadyOptions{});
  newton.options().modified = true;
  newton.invalidate();
  Bdf2Options bo;
  bo.dt = spec.analysis.dt_s;
  bo.t_end = revs * 2 * M_PI / spec.rotor.omega_rad_s;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = integrateBdf2(*rotor, newton, x, bo, nullptr);
  Cost c;
  c.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  c.iterations = r.newton_iterations;
  c.steps = r.steps;
  return c;
}
}  // namespace

int main(int argc, char** argv) {
  const double revs = argc > 1 ? std::atof(argv[1]) : 2.0;
  CaseSpec spec = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_articulated_rotor_vacuum.yaml");
  spec.rotor.control.cyclic_cos_rad = M_PI / 180.0;
  const Cost all = integrate(spec, revs);
  CaseSpec one = spec;
  one.rotor.blades = 1;
  Cost sep;
  for (int m = 0; m < spec.rotor.blades; ++m) {
    const Cost c = integrate(one, revs);
    sep.wall += c.wall;
    sep.iterations += c.iterations;
    sep.steps += c.steps;
  }
  std::printf("4-blade articulated rotor in vacuum, 1 deg cyclic, %g revolutions, %d steps/rev\n", revs,
              static_cast<int>(std::lround(2 * M_PI / spec.rotor.omega_rad_s / spec.analysis.dt_s)));
  std::printf("%-26s %12s %10s %12s\n", "variant", "ms/rev", "ratio", "newton it/step");
  std::printf("%-26s %12.2f %10.3f %12.2f\n", "one system (4 blades)", 1e3 * all.wall / revs, 1.0,
              double(all.iterations) / double(all.steps));
  std::printf("%-26s %12.2f %10.3f %12.2f\n", "one system per blade", 1e3 * sep.wall / revs,
              sep.wall / all.wall, double(sep.iterations) / double(sep.steps));
  return 0;
}
