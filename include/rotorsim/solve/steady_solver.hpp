// Steady solve in frame a (Ẋ = 0, c = 0) with automatic load stepping: natural-parameter continuation
// in λ (DaeSystem::setContinuation; for beams the applied loads × λ at the full spin rate) from the given
// start (λ = 0). Each step starts from a secant predictor; a failed
// or unsafe step is halved, an easy one (≤ 5 iterations) lets the next step double. The user never
// chooses the steps.
#pragma once
#include <string>

#include "rotorsim/solve/newton.hpp"

namespace rotorsim {

struct SteadyOptions {
  double min_fraction = 1e-6;  // smallest λ step before giving up
  int max_steps = 2000;
};

struct SteadyResult {
  bool converged = false;
  int load_steps = 0;  // accepted continuation steps
  int rejected_steps = 0;
  int newton_iterations = 0;  // total, accepted and rejected
  double lambda = 0.0;        // reached
  double residual = 0.0;
  std::string
      reason;  // why it failed, with the last Newton failure (which row or unknown, which load fraction)
  std::vector<double> last_history;  // scaled residuals of the final Newton solve
};

/// x: start state for λ = 0 (the system's undeformed state); on return the λ reached.
SteadyResult solveSteady(DaeSystem& sys, NewtonSolver& newton, double t, Eigen::VectorXd& x,
                         const SteadyOptions& opt);

}  // namespace rotorsim
