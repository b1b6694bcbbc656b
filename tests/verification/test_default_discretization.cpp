// The default discretization (3 elements of order 4) and the default transient integrator (ESDIRK3 with
// modified Newton) meet issue 11's accuracy targets on the seed beam at the seed's dt = 1e-3 s: tip u1, u3
// within 1 mm and u2 within 0.3 mm of the converged solution, at Ω = 0 (undeformed start) and Ω = 10 rad/s
// (steady centrifugal start), here over 0–0.5 s. Reference: 2 elements of order 6 with ESDIRK4 at dt = 5e-4,
// within 4e-3 mm of a solution converged in space and time (bench/bench_work_precision.cpp, docs/theory.md).
// The seed's own settings (10 × order 1, BDF2) are shown to miss by more than 5 mm, so the check
// discriminates.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/solve/steady_solver.hpp"
#include "rotorsim/time/bdf2.hpp"
#include "rotorsim/time/sdirk.hpp"

using namespace rotorsim;

namespace {

constexpr double kSample = 2e-3, kTEnd = 0.5;

std::vector<Eigen::Vector3d> tipHistory(const BladeSpec& blade, const CaseSpec& spec, double omega,
                                        const std::string& integrator, double dt) {
  BeamSystem sys(buildBeamModel(blade), omega, spec.rotor.omega_time_function, spec.point_loads,
                 spec.distributed_loads);
  auto lin = makeKluSolver();
  NewtonOptions no;
  no.tol = spec.analysis.newton.tol;
  NewtonSolver newton(sys, *lin, no);
  Eigen::VectorXd x = sys.undeformedState(0.0);
  if (omega > 0) REQUIRE(solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged);
  std::unique_ptr<TimeIntegrator> integ;
  if (integrator == "bdf2")
    integ = std::make_unique<Bdf2Stepper>(sys, newton, dt, true);
  else
    integ = std::make_unique<SdirkStepper>(
        sys, newton, dt, integrator == "esdirk4" ? SdirkScheme::Esdirk4 : SdirkScheme::Esdirk3, true);
  integ->init(0, x, x, Eigen::VectorXd::Zero(sys.size()));
  const long steps = std::lround(kTEnd / dt), every = std::lround(kSample / dt);
  std::vector<Eigen::Vector3d> tip;
  for (long n = 1; n <= steps; ++n) {
    REQUIRE(integ->step());
    if (n % every == 0) tip.push_back(integ->state().segment<3>(sys.tipDisplacement()));
  }
  return tip;
}

Eigen::Vector3d maxError(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  REQUIRE(a.size() == b.size());
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < a.size(); ++k) e = e.cwiseMax((a[k] - b[k]).cwiseAbs());
  return e;
}

}  // namespace

TEST_CASE("Seed beam at the default discretization and integrator: within 1 mm (u2 0.3 mm) at dt = 1e-3",
          "[verification]") {
  const CaseSpec spec = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_rotating_beam.yaml");
  const double omega = GENERATE(0.0, 10.0);
  INFO("Omega " << omega);
  BladeSpec defaults = spec.rotor.blade, reference = spec.rotor.blade, seed = spec.rotor.blade;
  defaults.elements = defaults.order = 0;  // the defaults
  REQUIRE(bladeDiscretization(defaults).elements == 3);
  REQUIRE(bladeDiscretization(defaults).order == 4);
  reference.elements = 2;
  reference.order = 6;
  const auto ref = tipHistory(reference, spec, omega, "esdirk4", 5e-4);
  AnalysisSpec a;
  a.type = AnalysisSpec::Type::Transient;
  resolveIntegrator(a, false);
  REQUIRE(a.integrator == AnalysisSpec::Integrator::Esdirk3);
  const Eigen::Vector3d e = maxError(tipHistory(defaults, spec, omega, "esdirk3", 1e-3), ref) * 1e3;
  INFO("default settings: tip error u1 " << e(0) << " u2 " << e(1) << " u3 " << e(2) << " mm");
  CHECK(e(0) < 1.0);
  CHECK(e(1) < 0.3);
  CHECK(e(2) < 1.0);
  const Eigen::Vector3d es = maxError(tipHistory(seed, spec, omega, "bdf2", 1e-3), ref) * 1e3;
  INFO("seed settings (10 x order 1, BDF2): " << es(0) << " " << es(1) << " " << es(2) << " mm");
  CHECK(es(2) > 5.0);
}
