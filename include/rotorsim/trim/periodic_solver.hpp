// Periodic steady state by marching: revolutions until the revolution-to-revolution change of the trim
// outputs (C_T/σ, β0, β1c, β1s) and of the state at ψ = 0 is below tolerance:
//   |Δ C_T/σ| ≤ tol_CT_over_sigma,  |Δβ_j| ≤ tol_beta,  ‖(X_k − X_{k−1})/colScale‖_∞ ≤ tol_state.
#pragma once
#include <functional>
#include <string>

#include "rotorsim/trim/rotor_march.hpp"

namespace rotorsim {

struct PeriodicOptions {
  double tol_state = 1e-4;
  double tol_CT_over_sigma = 1e-6;
  double tol_beta_rad = 1e-3 * M_PI / 180.0;
  int min_revolutions = 2;
  int max_revolutions = 60;
};

struct PeriodicResult {
  bool converged = false;
  bool step_failed = false;  // a time step failed (march.failure() has where and why)
  int revolutions = 0;
  RevolutionOutputs last;       // outputs of the last revolution
  RevolutionOutputs change;     // |last − previous|, state_change of the last revolution
  MarchSnapshot start_of_last;  // the march at the start of the last revolution (to re-run it)
  std::string reason;
};

/// March from the current state of `march` until periodic. `on_revolution(k, outputs)` after each.
PeriodicResult solvePeriodic(RotorMarch& march, const PeriodicOptions& opt,
                             const std::function<void(int, const RevolutionOutputs&)>& on_revolution = {});

}  // namespace rotorsim
