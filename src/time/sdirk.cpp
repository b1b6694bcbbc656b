#include "rotorsim/time/sdirk.hpp"

namespace rotorsim {

SdirkStepper::SdirkStepper(DaeSystem& sys, NewtonSolver& newton, double dt, SdirkScheme scheme, bool modified)
    : TimeIntegrator(dt), sys_(sys), newton_(newton), tab_(sdirkTableau(scheme)), modified_(modified),
      rebasing_(sys.size()) {
  const int n = sys.size();
  xn_.setZero(n);
  xdotn_.setZero(n);
  xprev_.setZero(n);
  x_.setZero(n);
  b_.setZero(n);
  k_.setZero(n, SdirkTableau::kMaxStages);
}

void SdirkStepper::init(long step, const Eigen::VectorXd& x, const Eigen::VectorXd& x_previous,
                        const Eigen::VectorXd& xdot) {
  if (invalidate_on_init_) {
    newton_.invalidate();
    newton_.options().modified = modified_;
  }
  step_ = step;
  xn_ = x;
  xprev_ = x_previous.size() == x.size() ? x_previous : x;
  have_rate_ = xdot.size() == x.size();
  if (have_rate_)
    xdotn_ = xdot;
  else
    xdotn_.setZero(x.size());
  failure_ = StepFailure{};
}

void SdirkStepper::predict(Eigen::VectorXd& xp) const { xp = xn_ + dt_ * xdotn_; }

bool SdirkStepper::step() {
  const SdirkTableau& tab = have_rate_ ? tab_ : sdirkTableau(tab_.starter);
  const long n = step_ + 1;
  const double h = dt_, tn = static_cast<double>(step_) * dt_;
  const double hg = h * tab.gamma, c = 1.0 / hg;
  int first = 0;
  if (tab.explicit_first) {
    k_.col(0) = xdotn_;  // K_1 = ẋ_n (X_1 = x_n)
    first = 1;
  }
  int iterations = 0;
  for (int i = first; i < tab.stages; ++i) {
    // X_i = x_n + h Σ_{j<i} a_ij K_j + hγ K_i  ⇒  K_i = c X_i + b_i
    b_ = xn_;
    for (int j = 0; j < i; ++j)
      if (tab.a[i][j] != 0.0) b_.noalias() += (h * tab.a[i][j]) * k_.col(j);
    // Predictor: K_i extrapolated linearly in c from the last two known rates (ẋ_n at c = 0 counts as one),
    // K_i ≈ K_{i−1} when only one is known.
    const auto rateAt = [&](int j) -> Eigen::Ref<const Eigen::VectorXd> {
      if (j < 0) return xdotn_;
      return k_.col(j);
    };
    const double cp1 = i >= 1 ? tab.c[i - 1] : 0.0, cp2 = i >= 2 ? tab.c[i - 2] : 0.0;
    const bool two = (i >= 2 || (i == 1 && !tab.explicit_first)) && cp1 != cp2;
    if (two) {
      const double sx = (tab.c[i] - cp1) / (cp1 - cp2);
      x_.noalias() = b_ + (hg * (1.0 + sx)) * rateAt(i - 1) - (hg * sx) * rateAt(i - 2);
    } else {
      x_.noalias() = b_ + hg * rateAt(i - 1);
    }
    b_ *= -c;
    // c_s = 1 (stiffly accurate): the last stage at t_{n+1} = (n+1)·Δt exactly, as the other steppers
    const double ti = i == tab.stages - 1 ? static_cast<double>(n) * dt_ : tn + tab.c[i] * h;
    const NewtonResult nr = newton_.solve(ti, x_, c, b_);
    iterations += nr.iterations;
    stats_.newton_iterations += nr.iterations;
    stats_.factorizations += nr.factorizations;
    if (!nr.converged) {
      failure_.step = n;
      failure_.time_s = ti;
      failure_.residual_norm = nr.residual;
      failure_.reason = std::string(nr.reason) + " (stage " + std::to_string(i + 1) + " of " + tab.name + ")";
      return false;
    }
    k_.col(i).noalias() = c * x_ + b_;
  }
  if (iterations > stats_.max_newton_iterations_per_step) stats_.max_newton_iterations_per_step = iterations;
  if (!sys_.stateAcceptable(x_)) {
    failure_.step = n;
    failure_.time_s = static_cast<double>(n) * dt_;
    failure_.residual_norm = 0.0;
    failure_.reason = "rotation increment within one step too large (reduce dt_s)";
    return false;
  }
  // Stiffly accurate: x_{n+1} = X_s, ẋ_{n+1} = K_s.
  xprev_ = xn_;
  xn_ = x_;
  xdotn_ = k_.col(tab.stages - 1);
  rebasing_.accept(sys_, xn_, xdotn_, h, &xprev_);
  have_rate_ = true;
  step_ = n;
  ++stats_.steps;
  return true;
}

}  // namespace rotorsim
