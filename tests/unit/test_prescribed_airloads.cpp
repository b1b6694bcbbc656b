// Prescribed airloads from a table over (r, ψ) with lift/drag/moment columns (seed §V.B): read as a follower
// section load (lift +B3, drag −B2, moment +B1) and applied; checked against the closed-form root loads of a
// stiff cantilever under uniform loads (shear f L, moment f L²/2; small deflection: 1e-6 relative).
#include <catch2/catch.hpp>
#include <fstream>

#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/solve/steady_solver.hpp"

using namespace rotorsim;

TEST_CASE("Prescribed airloads: lift, drag, moment columns over r and psi", "[unit]") {
  const std::string dir = ROTORSIM_TEST_OUTPUT_DIR;
  {
    std::ofstream f(dir + "/airloads_table.csv");
    f << "r_m,psi_deg,lift_N_m,drag_N_m,moment_Nm_m\n";
    for (double r : {0.0, 1.0})
      for (double p : {0.0, 90.0, 180.0, 270.0}) f << r << "," << p << ",2.0,0.3,0.05\n";
  }
  std::ofstream(dir + "/airloads_case.yaml") << R"(schema_version: 1
analysis: {type: static}
rotor:
  blade:
    length_m: 1.0
    elements: 8
    sections:
      - {r_m: 0.0, stiffness_diag: [1.0e9, 1.0e20, 1.0e20, 1.0e6, 1.0e6, 1.0e6], mass_per_length_kg_m: 1.0,
         inertia_diag: [1.0e-3, 5.0e-4, 5.0e-4]}
loads:
  - distributed: {file: airloads_table.csv}
)";
  const CaseSpec c = readCase(dir + "/airloads_case.yaml");
  REQUIRE(c.distributed_loads.size() == 1);
  const auto& d = c.distributed_loads[0];
  CHECK(d.frame == LoadFrame::B);
  CHECK(d.psi_rad.size() == 4);
  CHECK(d.values[0](2) == 2.0);
  CHECK(d.values[0](1) == -0.3);
  CHECK(d.values[0](3) == 0.05);
  const auto rotor = makeRotor(RotorModel::fromCase(c), 0.0);
  auto lin = makeKluSolver();
  NewtonSolver newton(*rotor, *lin, NewtonOptions{});
  Eigen::VectorXd x = rotor->undeformedState(0.0, false);
  REQUIRE(solveSteady(*rotor, newton, 0.0, x, SteadyOptions{}).converged);
  CHECK(x(2) == Approx(2.0).epsilon(1e-6));   // F3 = f L
  CHECK(x(1) == Approx(-0.3).epsilon(1e-6));  // F2 = −drag L
  CHECK(x(4) == Approx(-1.0).epsilon(1e-6));  // M2 = −f L²/2
  CHECK(x(3) == Approx(0.05).epsilon(1e-5));  // M1 = moment L
}
