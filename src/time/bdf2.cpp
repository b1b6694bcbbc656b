#include "rotorsim/time/bdf2.hpp"

#include <cmath>

namespace rotorsim {

Bdf2Stepper::Bdf2Stepper(DaeSystem& sys, NewtonSolver& newton, double dt, bool modified)
    : TimeIntegrator(dt), sys_(sys), newton_(newton), modified_(modified) {
  const int n = sys.size();
  x_.setZero(n);
  x1_.setZero(n);
  x2_.setZero(n);
  b_.setZero(n);
  xdot_.setZero(n);
  hist_ = {&x1_};  // x2 is overwritten right after a step
}

void Bdf2Stepper::init(long step, const Eigen::VectorXd& x, const Eigen::VectorXd& x_previous,
                       const Eigen::VectorXd& xdot) {
  if (invalidate_on_init_) {
    newton_.invalidate();
    newton_.options().modified = modified_;
  }
  step_ = step;
  backward_euler_next_ = !(step > 0 && x_previous.size() == x.size());
  x1_ = x;
  x2_ = backward_euler_next_ ? x : x_previous;
  xdot_ = xdot.size() == x.size() ? xdot : Eigen::VectorXd::Zero(x.size());
  failure_ = StepFailure{};
}

void Bdf2Stepper::predict(Eigen::VectorXd& xp) const {
  if (backward_euler_next_)
    xp = x1_;
  else
    xp = 2.0 * x1_ - x2_;
}

bool Bdf2Stepper::step() {
  const long n = step_ + 1;
  const double t = static_cast<double>(n) * dt_;
  double c;
  if (backward_euler_next_) {
    c = 1.0 / dt_;
    b_ = -x1_ / dt_;
    x_ = x1_;
  } else {
    c = 1.5 / dt_;
    b_ = (-4.0 * x1_ + x2_) / (2.0 * dt_);
    x_ = 2.0 * x1_ - x2_;  // predictor
  }
  const NewtonResult nr = newton_.solve(t, x_, c, b_);
  stats_.newton_iterations += nr.iterations;
  stats_.factorizations += nr.factorizations;
  if (nr.iterations > stats_.max_newton_iterations_per_step)
    stats_.max_newton_iterations_per_step = nr.iterations;
  if (!nr.converged || !sys_.stateAcceptable(x_)) {
    failure_.step = n;
    failure_.time_s = t;
    failure_.residual_norm = nr.residual;
    failure_.reason = nr.converged ? "rotation increment within one step too large (reduce dt_s)" : nr.reason;
    return false;
  }
  xdot_ = c * x_ + b_;
  sys_.acceptState(x_, hist_);  // re-expresses the history in moved references
  x2_ = x1_;
  x1_ = x_;
  step_ = n;
  backward_euler_next_ = false;
  ++stats_.steps;
  return true;
}

Bdf2Result integrateBdf2(DaeSystem& sys, NewtonSolver& newton, Eigen::VectorXd& x, const Bdf2Options& opt,
                         const std::function<bool(long, double, const Eigen::VectorXd&)>& on_step) {
  Bdf2Result res;
  const long nsteps = static_cast<long>(std::llround(opt.t_end / opt.dt));
  const bool continuing = opt.first_step > 0 && opt.x_previous;
  Bdf2Stepper bdf(sys, newton, opt.dt, newton.options().modified);
  bdf.setInvalidateOnInit(false);  // keep the caller's Newton state and options
  bdf.init(continuing ? opt.first_step : 0, x, continuing ? *opt.x_previous : x, Eigen::VectorXd());
  Eigen::VectorXd xp;
  for (long n = opt.first_step + 1; n <= nsteps; ++n) {
    bdf.predict(xp);
    if (opt.before_step) opt.before_step(static_cast<double>(n) * opt.dt, xp);
    const bool ok = bdf.step();
    const IntegratorStatistics& st = bdf.statistics();
    res.newton_iterations = st.newton_iterations;
    res.factorizations = st.factorizations;
    res.max_iterations_per_step = st.max_newton_iterations_per_step;
    if (!ok) {
      res.failed_step = bdf.failure().step;
      res.failed_time = bdf.failure().time_s;
      res.failed_residual = bdf.failure().residual_norm;
      res.reason = bdf.failure().reason;
      x = bdf.state();  // leave the last converged state
      res.x_previous = bdf.previous();
      return res;
    }
    x = bdf.state();
    res.steps = n;
    if (on_step && !on_step(n, bdf.time(), x)) {
      res.failed_step = n;
      res.failed_time = bdf.time();
      res.reason = "stopped after the step";
      res.x_previous = bdf.previous();
      return res;
    }
  }
  res.completed = true;
  res.x_previous = bdf.previous();
  return res;
}

}  // namespace rotorsim
