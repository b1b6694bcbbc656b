// The steady state in frame a of a case's rotor (structure only), for tests that start from it.
#pragma once
#include <catch2/catch.hpp>
#include <memory>

#include "rotorsim/io/case_spec.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/solve/steady_solver.hpp"

namespace rotorsim::test {

struct SteadyRotor {
  std::unique_ptr<MultiBladeSystem> rotor;
  Eigen::VectorXd x;
};

/// The rotor of `c` at its spin rate, solved to its steady state (REQUIREs convergence).
inline SteadyRotor steadyRotor(const CaseSpec& c) {
  SteadyRotor s{makeRotor(RotorModel::fromCase(c), c.rotor.omega_rad_s), {}};
  auto lin = makeKluSolver();
  NewtonSolver newton(*s.rotor, *lin, NewtonOptions{});
  s.x = s.rotor->undeformedState(0.0, true);
  const auto r = solveSteady(*s.rotor, newton, 0.0, s.x, SteadyOptions{});
  REQUIRE(r.converged);
  return s;
}

}  // namespace rotorsim::test
