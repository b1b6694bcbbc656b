#include "rotorsim/time/generalized_alpha.hpp"

namespace rotorsim {

GeneralizedAlphaStepper::GeneralizedAlphaStepper(DaeSystem& sys, NewtonSolver& newton, double dt,
                                                 double rho_inf, bool modified)
    : TimeIntegrator(dt), sys_(sys), newton_(newton), p_(GeneralizedAlphaParameters::fromRhoInf(rho_inf)),
      modified_(modified), rebasing_(sys.size()) {
  const int n = sys.size();
  xn_.setZero(n);
  xdotn_.setZero(n);
  xprev_.setZero(n);
  z_.setZero(n);
  b_.setZero(n);
  x1_.setZero(n);
}

void GeneralizedAlphaStepper::init(long step, const Eigen::VectorXd& x, const Eigen::VectorXd& x_previous,
                                   const Eigen::VectorXd& xdot) {
  if (invalidate_on_init_) {
    newton_.invalidate();
    newton_.options().modified = modified_;
  }
  step_ = step;
  xn_ = x;
  xprev_ = x_previous.size() == x.size() ? x_previous : x;
  if (xdot.size() == x.size())
    xdotn_ = xdot;
  else
    xdotn_.setZero(x.size());
  failure_ = StepFailure{};
}

void GeneralizedAlphaStepper::predict(Eigen::VectorXd& xp) const { xp = xn_ + dt_ * xdotn_; }

bool GeneralizedAlphaStepper::step() {
  const long n = step_ + 1;
  const double h = dt_, am = p_.alpha_m, af = p_.alpha_f, g = p_.gamma;
  const double t = (static_cast<double>(step_) + af) * dt_;
  const double c = am / (af * g * h);
  b_.noalias() = (1.0 - am / g) * xdotn_ - c * xn_;
  z_.noalias() = xn_ + (af * h) * xdotn_;  // predictor X_{n+1} ≈ X_n + h Ẋ_n
  const NewtonResult nr = newton_.solve(t, z_, c, b_);
  stats_.newton_iterations += nr.iterations;
  stats_.factorizations += nr.factorizations;
  if (nr.iterations > stats_.max_newton_iterations_per_step)
    stats_.max_newton_iterations_per_step = nr.iterations;
  if (nr.converged) x1_.noalias() = xn_ + (z_ - xn_) / af;
  if (!nr.converged || !sys_.stateAcceptable(x1_)) {
    failure_.step = n;
    failure_.time_s = static_cast<double>(n) * dt_;
    failure_.residual_norm = nr.residual;
    failure_.reason = nr.converged ? "rotation increment within one step too large (reduce dt_s)" : nr.reason;
    return false;
  }
  // Ẋ_{n+1} = Ẋ_n + (X_{n+1} − X_n − h Ẋ_n)/(hγ)
  xdotn_ = (1.0 - 1.0 / g) * xdotn_ + (x1_ - xn_) / (h * g);
  xprev_ = xn_;
  xn_ = x1_;
  rebasing_.accept(sys_, xn_, xdotn_, h, &xprev_);
  step_ = n;
  ++stats_.steps;
  return true;
}

}  // namespace rotorsim
