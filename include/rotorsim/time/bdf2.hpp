// Second-order backward differences (BDF2) with Newton at every step (seed §II, eq. 12):
//   step 1:  Ẋ_1 = (X_1 − X_0)/Δt                    (backward Euler, c = 1/Δt)
//   step n:  Ẋ_n = (3X_n − 4X_{n−1} + X_{n−2})/(2Δt)  (c = 3/(2Δt))
// Predictor: linear extrapolation of the last two states. Converged states go through
// DaeSystem::acceptState so rotation references can move, with the history re-expressed.
#pragma once
#include <functional>

#include "rotorsim/solve/newton.hpp"
#include "rotorsim/time/time_integrator.hpp"

namespace rotorsim {

struct Bdf2Options {
  double dt = 1e-3;
  double t_end = 1.0;
  /// Called before each step's Newton solve with the step's time and predicted state (loose coupling:
  /// the aerodynamic loads of the step are evaluated there and held during the Newton iterations).
  std::function<void(double, const Eigen::VectorXd&)> before_step;
  /// Continuing a march: the index of the step that produced x (t = first_step·dt) and the state one step
  /// before it, so the first step is already BDF2. first_step = 0 starts with backward Euler.
  long first_step = 0;
  const Eigen::VectorXd* x_previous = nullptr;
};

struct Bdf2Result {
  bool completed = false;
  long steps = 0;              // steps completed
  long newton_iterations = 0;  // total
  int max_iterations_per_step = 0;
  long factorizations = 0;
  // failure location
  long failed_step = -1;
  double failed_time = 0.0;
  double failed_residual = 0.0;
  std::string reason;
  /// The state one step before the returned x (BDF2 history, for continuing the march).
  Eigen::VectorXd x_previous;
};

/// BDF2 as a TimeIntegrator (the formulas above): Newton on F(t, X, cX + b) = 0 per step, the predictor as
/// Newton's start, backward Euler for step 1; ẋ = cX + b, the rate Newton solved with. Converged states go
/// through DaeSystem::acceptState (rotation rebasing) with X_{n−1} re-expressed.
class Bdf2Stepper final : public TimeIntegrator {
public:
  /// `modified`: modified Newton (the factorization is kept across steps; dropped at every init).
  Bdf2Stepper(DaeSystem& sys, NewtonSolver& newton, double dt, bool modified);
  const char* name() const override { return "bdf2"; }
  void init(long step, const Eigen::VectorXd& x, const Eigen::VectorXd& x_previous,
            const Eigen::VectorXd& xdot) override;
  void predict(Eigen::VectorXd& xp) const override;
  bool step() override;
  const Eigen::VectorXd& state() const override { return x1_; }
  const Eigen::VectorXd& rate() const override { return xdot_; }
  const Eigen::VectorXd& previous() const override { return x2_; }
  const IntegratorStatistics& statistics() const override { return stats_; }
  /// init() drops Newton's factorization and sets its update (default), or leaves Newton as it is.
  void setInvalidateOnInit(bool on) { invalidate_on_init_ = on; }

private:
  DaeSystem& sys_;
  NewtonSolver& newton_;
  bool modified_;
  bool invalidate_on_init_ = true;
  bool backward_euler_next_ = true;  // the first step of a start without history
  Eigen::VectorXd x_, x1_, x2_, b_, xdot_;
  std::vector<Eigen::VectorXd*> hist_;
  IntegratorStatistics stats_;
};

/// Integrates from (first_step·dt, x) to t_end (steps first_step+1 … round(t_end/dt), t = n·dt). After every
/// completed step `on_step(step, t, x)` is called; it may return false to stop (e.g. output failure).
Bdf2Result integrateBdf2(DaeSystem& sys, NewtonSolver& newton, Eigen::VectorXd& x, const Bdf2Options& opt,
                         const std::function<bool(long, double, const Eigen::VectorXd&)>& on_step);

}  // namespace rotorsim
