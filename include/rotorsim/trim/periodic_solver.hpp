// Periodic steady state by marching: revolutions until the revolution-to-revolution change of the trim
// outputs (C_T/σ, β0, β1c, β1s) and of the state at ψ = 0 is below tolerance:
//   |Δ C_T/σ| ≤ tol_CT_over_sigma,  |Δβ_j| ≤ tol_beta,  ‖(X_k − X_{k−1})/colScale‖_∞ ≤ tol_state.
//
// Method::Anderson accelerates the same fixed point z = S(z) of the revolution map (trim/revolution_map.hpp)
// by Anderson mixing (Walker & Ni 2011, type II, mixing 1): with the residuals f_i = w∘(S(z_i) − z_i) of the
// last m + 1 revolutions,
//   γ = argmin ‖f_k − ΔF γ‖₂,  ΔF = [f_{i+1} − f_i],   z_{k+1} = S(z_k) − ΔG γ,  ΔG = [S(z_{i+1}) − S(z_i)].
// For a linear map this is GMRES on (I − Φ)z = b (Φ the monodromy matrix): the number of revolutions grows
// with the number of lightly damped modes, not with how lightly damped they are (a mode of multiplier
// |λ| = 0.95 costs the plain march ~180 revolutions to 1e-4). Every revolution is a plain revolution of the
// march, so the convergence test is the march's own. Safeguards: the first revolution (the trim's control
// blend) and any revolution in which an element's reference moved restart the history; a residual that grows
// more than tenfold over the smallest one restarts it too.
#pragma once
#include <functional>
#include <string>

#include "rotorsim/trim/rotor_march.hpp"

namespace rotorsim {

struct PeriodicOptions {
  enum class Method { March, Anderson };
  Method method = Method::March;
  int memory = 6;  // Anderson: revolutions kept (m)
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
  int extrapolations = 0;       // Anderson steps taken (revolutions started from an extrapolated state)
  RevolutionOutputs last;       // outputs of the last revolution
  RevolutionOutputs change;     // |last − previous|, state_change of the last revolution
  MarchSnapshot start_of_last;  // the march at the start of the last revolution (to re-run it)
  std::string reason;
};

/// March from the current state of `march` until periodic. `on_revolution(k, outputs)` after each.
PeriodicResult solvePeriodic(RotorMarch& march, const PeriodicOptions& opt,
                             const std::function<void(int, const RevolutionOutputs&)>& on_revolution = {});

}  // namespace rotorsim
