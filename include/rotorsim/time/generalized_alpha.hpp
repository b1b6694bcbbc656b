// Generalized-α for first-order systems (Jansen, Whiting & Hulbert, CMAME 190, 2000, eqs. 13–17, 23–25;
// with the DAE F(t, X, Ẋ) = 0 in place of their semi-discrete Navier–Stokes residual):
//   F(t_{n+αf}, X_{n+αf}, Ẋ_{n+αm}) = 0
//   X_{n+αf} = X_n + αf (X_{n+1} − X_n),   Ẋ_{n+αm} = Ẋ_n + αm (Ẋ_{n+1} − Ẋ_n)
//   X_{n+1} = X_n + h Ẋ_n + hγ (Ẋ_{n+1} − Ẋ_n)
//   αm = (3 − ρ∞)/(2(1 + ρ∞)),  αf = 1/(1 + ρ∞),  γ = 1/2 + αm − αf   (second order, ρ∞ ∈ [0, 1] the
//   spectral radius at h → ∞; ρ∞ = 1: no dissipation, ρ∞ = 0: L-stable)
// Newton's unknown is Z = X_{n+αf}; eliminating X_{n+1}, Ẋ_{n+1}:
//   Ẋ_{n+αm} = c Z + b,   c = αm/(αf γ h),   b = (1 − αm/γ) Ẋ_n − c X_n
// so the Jacobian is ∂F/∂X + c ∂F/∂Ẋ with c constant across steps (modified Newton keeps its factorization),
// and afterwards X_{n+1} = X_n + (Z − X_n)/αf, Ẋ_{n+1} = Ẋ_n + (X_{n+1} − X_n − h Ẋ_n)/(hγ).
// The start needs a consistent Ẋ_0 (a steady state or a body at rest under no load: Ẋ_0 = 0, what init takes
// when no rate is given). Algebraic unknowns satisfy their equations at t_{n+αf}; their X_{n+1} is the
// extrapolation above. History (X_n, Ẋ_n): init from a snapshot resumes bit for bit; rotations are rebased
// with the rate as pseudo-states (time/rate_rebasing.hpp).
#pragma once
#include "rotorsim/solve/newton.hpp"
#include "rotorsim/time/rate_rebasing.hpp"
#include "rotorsim/time/time_integrator.hpp"

namespace rotorsim {

struct GeneralizedAlphaParameters {
  double alpha_m, alpha_f, gamma;
  static GeneralizedAlphaParameters fromRhoInf(double rho_inf) {
    const double am = (3.0 - rho_inf) / (2.0 * (1.0 + rho_inf)), af = 1.0 / (1.0 + rho_inf);
    return {am, af, 0.5 + am - af};
  }
};

class GeneralizedAlphaStepper final : public TimeIntegrator {
public:
  GeneralizedAlphaStepper(DaeSystem& sys, NewtonSolver& newton, double dt, double rho_inf, bool modified);
  const char* name() const override { return "generalized_alpha"; }
  void init(long step, const Eigen::VectorXd& x, const Eigen::VectorXd& x_previous,
            const Eigen::VectorXd& xdot) override;
  /// X_n + h Ẋ_n.
  void predict(Eigen::VectorXd& xp) const override;
  bool step() override;
  const Eigen::VectorXd& state() const override { return xn_; }
  const Eigen::VectorXd& rate() const override { return xdotn_; }
  const Eigen::VectorXd& previous() const override { return xprev_; }
  const IntegratorStatistics& statistics() const override { return stats_; }
  void setInvalidateOnInit(bool on) { invalidate_on_init_ = on; }
  const GeneralizedAlphaParameters& parameters() const { return p_; }

private:
  DaeSystem& sys_;
  NewtonSolver& newton_;
  GeneralizedAlphaParameters p_;
  bool modified_;
  bool invalidate_on_init_ = true;
  Eigen::VectorXd xn_, xdotn_, xprev_, z_, b_, x1_;
  RateRebasing rebasing_;
  IntegratorStatistics stats_;
};

}  // namespace rotorsim
