// Cost per revolution of the seed's 4-blade rotor in forward flight
// (cases/seed_rotor_forward_flight_peters_he.yaml, μ = 0.1142, 360 steps/rev, loosely coupled lifting line)
// with the inflow models, as ratios against the vacuum rotor (no aerodynamics) measured in the same run.
//   usage: rotorsim_bench_aero [revolutions (default 2)]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "rotorsim/coupling/rotor_aerodynamics.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/time/bdf2.hpp"

using namespace rotorsim;

namespace {
double perRev(const CaseSpec& spec, double revs, bool with_aero) {
  const auto rotor = makeRotor(RotorModel::fromCase(spec), spec.rotor.omega_rad_s);
  std::unique_ptr<RotorAerodynamics> aero;
  if (with_aero) aero = std::make_unique<RotorAerodynamics>(spec.rotor, spec.flight, *rotor);
  auto lin = makeKluSolver();
  NewtonSolver newton(*rotor, *lin, NewtonOptions{});
  Eigen::VectorXd x = rotor->undeformedState(0.0, true);
  if (aero)
    solveCoupledSteady(*rotor, *aero, newton, x, SteadyOptions{});
  else
    solveSteady(*rotor, newton, 0.0, x, SteadyOptions{});
  newton.options().modified = true;
  newton.invalidate();
  Bdf2Options bo;
  bo.dt = spec.analysis.dt_s;
  bo.t_end = revs * 2 * M_PI / spec.rotor.omega_rad_s;
  if (aero)
    bo.before_step = [&](double t, const Eigen::VectorXd& xp) {
      aero->advanceInflow(bo.dt);
      aero->computeLoads(t, xp);
    };
  const auto t0 = std::chrono::steady_clock::now();
  integrateBdf2(*rotor, newton, x, bo, nullptr);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / revs;
}
}  // namespace

int main(int argc, char** argv) {
  const double revs = argc > 1 ? std::atof(argv[1]) : 2.0;
  CaseSpec spec =
      readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_rotor_forward_flight_peters_he.yaml");
  const double vac = perRev(spec, revs, false);
  std::printf("seed rotor, mu = %.4f, 360 steps/rev, %g revolutions; ms per revolution (ratio to vacuum)\n",
              spec.flight.advance_ratio, revs);
  std::printf("%-28s %10.1f %8.2f\n", "vacuum (no aerodynamics)", 1e3 * vac, 1.0);
  const std::pair<const char*, InflowSpec::Model> models[] = {
      {"uniform (Glauert)", InflowSpec::Model::Uniform},
      {"Drees", InflowSpec::Model::Drees},
      {"Pitt-Peters", InflowSpec::Model::PittPeters},
      {"Peters-He (4 harm., r^6)", InflowSpec::Model::PetersHe}};
  for (const auto& [name, model] : models) {
    spec.rotor.inflow.model = model;
    const double t = perRev(spec, revs, true);
    std::printf("%-28s %10.1f %8.2f\n", name, 1e3 * t, t / vac);
  }
  return 0;
}
