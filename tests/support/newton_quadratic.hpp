// Quadratic convergence of one Newton solve from its residual history (NewtonSolver::history()): in the
// terminal phase (from 5% of the initial scaled residual down to round-off) r_{k+1} ≤ 10 r_k², on at least
// two iterations. Shared by the large-deflection Newton tests of every element order;
// checkNewtonQuadraticFromUndeformed runs the one full-Newton solve (tol 1e-14) they check.
#pragma once
#include <catch2/catch.hpp>
#include <sstream>
#include <vector>

#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/solve/newton.hpp"
#include "rotorsim/solve/sparse_linear_solver.hpp"

namespace rotorsim::test {

inline void checkQuadraticConvergence(const std::vector<double>& h) {
  std::ostringstream hist;
  for (double v : h) hist << v << " ";
  INFO("residual history: " << hist.str());
  int quadratic_steps = 0;
  for (std::size_t k = 0; k + 1 < h.size(); ++k)
    if (h[k] < 5e-2 && h[k + 1] > 1e-15) {
      CHECK(h[k + 1] <= 10.0 * h[k] * h[k]);
      ++quadratic_steps;
    }
  CHECK(quadratic_steps >= 2);
}

/// One full Newton solve of sys's steady equations from its undeformed state, checked as above.
inline void checkNewtonQuadraticFromUndeformed(BeamSystem& sys) {
  auto lin = makeKluSolver();
  NewtonOptions no;
  no.tol = 1e-14;
  NewtonSolver newton(sys, *lin, no);
  Eigen::VectorXd x = sys.undeformedState(0.0);
  const NewtonResult r = newton.solve(0.0, x, 0.0, Eigen::VectorXd::Zero(sys.size()));
  REQUIRE(r.converged);
  checkQuadraticConvergence(newton.history());
}

}  // namespace rotorsim::test
