// Singly-diagonally-implicit Runge–Kutta (SDIRK / ESDIRK) steps, L-stable and stiffly accurate, on the DAE
// F(t, X, Ẋ) = 0 (schemes: time/sdirk_tableau.hpp). Stage i of the step from (t_n, x_n, ẋ_n) is one Newton
// solve for X_i with the stage rate written as K_i = c X_i + b_i:
//   c = 1/(hγ),   b_i = −(x_n + h Σ_{j<i} a_ij K_j)/(hγ),   F(t_n + c_i h, X_i, c X_i + b_i) = 0
// (Hairer & Wanner II §IV.6 for DIRK methods; §VI.1 for index-1 DAEs). c is the same for every stage and
// every step, so modified Newton keeps one factorization across stages and steps. Stiffly accurate:
// x_{n+1} = X_s, ẋ_{n+1} = K_s (which satisfies F(t_{n+1}, x_{n+1}, ẋ_{n+1}) = 0).
// ESDIRK: the explicit first stage is K_1 = ẋ_n, the rate of the previous step (or the snapshot's rate given
// to init). A start without a rate (init with an empty ẋ) takes its first step with the scheme's SDIRK
// starter of the same γ (fully implicit first stage: no ẋ_n needed), then continues with the ESDIRK.
// Stage predictor: K_i extrapolated linearly in c_j from the last two known rates (ẋ_n at c = 0 included).
// History is (x_n, ẋ_n) only, so init(step, x, ·, ẋ) from a snapshot resumes a march bit for bit (with
// full Newton, or modified Newton restarted at init as it is here by default).
// Rotations: converged steps go through DaeSystem::acceptState with the rate as pseudo-states
// (time/rate_rebasing.hpp).
#pragma once
#include <vector>

#include "rotorsim/solve/newton.hpp"
#include "rotorsim/time/rate_rebasing.hpp"
#include "rotorsim/time/sdirk_tableau.hpp"
#include "rotorsim/time/time_integrator.hpp"

namespace rotorsim {

class SdirkStepper final : public TimeIntegrator {
public:
  /// `modified`: modified Newton (one factorization kept across stages and steps; dropped at every init).
  SdirkStepper(DaeSystem& sys, NewtonSolver& newton, double dt, SdirkScheme scheme, bool modified);
  const char* name() const override { return tab_.name; }
  /// ẋ of size 0: no rate known (an ESDIRK then takes its first step with its SDIRK starter).
  void init(long step, const Eigen::VectorXd& x, const Eigen::VectorXd& x_previous,
            const Eigen::VectorXd& xdot) override;
  /// x_n + h ẋ_n.
  void predict(Eigen::VectorXd& xp) const override;
  bool step() override;
  const Eigen::VectorXd& state() const override { return xn_; }
  const Eigen::VectorXd& rate() const override { return xdotn_; }
  const Eigen::VectorXd& previous() const override { return xprev_; }
  const IntegratorStatistics& statistics() const override { return stats_; }
  void setInvalidateOnInit(bool on) { invalidate_on_init_ = on; }
  const SdirkTableau& tableau() const { return tab_; }

private:
  DaeSystem& sys_;
  NewtonSolver& newton_;
  const SdirkTableau& tab_;
  bool modified_;
  bool invalidate_on_init_ = true;
  bool have_rate_ = false;
  Eigen::VectorXd xn_, xdotn_, xprev_, x_, b_;
  Eigen::MatrixXd k_;  // stage rates K_i, one column per stage
  RateRebasing rebasing_;
  IntegratorStatistics stats_;
};

}  // namespace rotorsim
