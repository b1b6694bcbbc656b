#include "rotorsim/trim/rotor_march.hpp"

#include <chrono>
#include <cmath>

#include "rotorsim/trim/harmonic_analysis.hpp"

namespace rotorsim {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

double bladeFlapping(const BeamSystem& blade, const Eigen::VectorXd& x) {
  if (const auto& root = blade.articulatedRoot()) {
    for (int k = 0; k < root->n_hinges; ++k)
      if (root->hinges[static_cast<std::size_t>(k)].kind == Hinge::Kind::Flap)
        return x(blade.hingeAngles() + k);
  }
  const auto& m = blade.model();
  const Eigen::Vector3d tip =
      m.root_point + m.length * m.Cab_tip.col(0) + x.segment<3>(blade.tipDisplacement());
  return std::atan2(tip(2), std::hypot(tip(0), tip(1)));
}

RotorMarch::RotorMarch(MultiBladeSystem& sys, NewtonSolver& newton, RotorAerodynamics* aero,
                       int steps_per_rev, double dt, bool modified)
    : sys_(sys), newton_(newton), aero_(aero), steps_per_rev_(steps_per_rev), dt_(dt), modified_(modified) {
  // configuration unknowns (u, θ of the elements and the tip, hinge angles), each over its scale
  config_weight_ = Eigen::VectorXd::Zero(sys.size());
  for (int m = 0; m < sys.blades(); ++m) {
    const BeamSystem& b = sys.blade(m);
    const int o = sys.offset(m);
    auto mark = [&](int i, int n) {
      for (int k = i; k < i + n; ++k) config_weight_(o + k) = 1.0 / b.colScale()(k);
    };
    for (int i = 0; i < b.elements(); ++i) mark(BeamSystem::elementState(i, 0), 6);
    mark(b.tipDisplacement(), 6);
    if (const auto& r = b.articulatedRoot()) mark(b.hingeAngles(), r->n_hinges);
  }
  psi_.resize(static_cast<std::size_t>(steps_per_rev));
  beta_.resize(static_cast<std::size_t>(steps_per_rev * sys.blades()));
  ct_.resize(static_cast<std::size_t>(steps_per_rev));
}

void RotorMarch::start(const Eigen::VectorXd& x0) {
  step_ = 0;
  x_ = x0;
  x_prev_ = x0;
  if (aero_) aero_->computeLoads(0.0, x_);
}

bool RotorMarch::advance(long steps, const StepObserver& observe, int record_every) {
  return run(steps, observe, record_every, false);
}

bool RotorMarch::run(long steps, const StepObserver& observe, int record_every, bool collect) {
  newton_.invalidate();
  newton_.options().modified = modified_;
  stop_ = false;
  x_start_ = x_;
  Bdf2Options bo;
  bo.dt = dt_;
  bo.first_step = step_;
  bo.x_previous = &x_prev_;
  bo.t_end = static_cast<double>(step_ + steps) * dt_;
  bo.before_step = [&](double t, const Eigen::VectorXd& xp) {
    if (before_step_) before_step_(t);
    if (aero_) {
      const auto t0 = Clock::now();
      aero_->advanceInflow(dt_);
      const auto t1 = Clock::now();
      aero_->computeLoads(t, xp);
      stats_.inflow_s += seconds(t1 - t0);
      stats_.airloads_s += seconds(Clock::now() - t1);
    }
  };
  const long first = step_;
  const int nb = sys_.blades();
  Eigen::VectorXd xlast = x_;  // the previous converged state, for Ẋ
  last_ = integrateBdf2(sys_, newton_, x_, bo, [&](long n, double t, const Eigen::VectorXd& xs) {
    const auto k = static_cast<std::size_t>(n - first - 1);
    if (aero_) {
      const auto t0 = Clock::now();
      const bool record = record_every > 0 && ((n - first) % record_every == 0 || n - first == steps);
      aero_->computeLoads(t, xs, record);
      stats_.airloads_s += seconds(Clock::now() - t0);
    }
    if (collect) {
      psi_[k] = sys_.blade(0).azimuth(t);
      for (int m = 0; m < nb; ++m)
        beta_[k * static_cast<std::size_t>(nb) + static_cast<std::size_t>(m)] =
            bladeFlapping(sys_.blade(m), sys_.part(xs, m));
      ct_[k] = aero_ ? aero_->totals().CT_over_sigma : 0.0;
    }
    if (observe) {
      // Ẋ of the step's BDF formula (backward Euler on the very first step)
      if (n == 1)
        xdot_ = (xs - xlast) / dt_;
      else
        xdot_ = (3.0 * xs - 4.0 * xlast + (n - first == 1 ? x_prev_ : xprev2_)) / (2.0 * dt_);
      observe(n, t, xs, xdot_);
    }
    xprev2_ = xlast;
    xlast = xs;
    return !stop_;
  });
  stats_.newton_iterations += last_.newton_iterations;
  stats_.factorizations += last_.factorizations;
  stats_.max_iterations_per_step = std::max(stats_.max_iterations_per_step, last_.max_iterations_per_step);
  if (!last_.completed || stop_) {
    stats_.steps += std::max(0L, last_.steps - first);
    step_ = std::max(first, last_.steps);
    x_prev_ = last_.x_previous;
    return false;
  }
  stats_.steps += steps;
  step_ = first + steps;
  x_prev_ = last_.x_previous;
  return true;
}

bool RotorMarch::revolution(RevolutionOutputs& out, const StepObserver& observe, bool record_sections) {
  if (!run(steps_per_rev_, observe, record_sections ? 1 : 0, true)) return false;
  stats_.revolutions += 1;
  const int nb = sys_.blades();
  // trim outputs of the revolution
  out = RevolutionOutputs{};
  double ct = 0;
  for (double v : ct_) ct += v;
  out.CT_over_sigma = ct / steps_per_rev_;
  std::vector<double> pm(static_cast<std::size_t>(steps_per_rev_)), bm(pm.size());
  for (int m = 0; m < nb; ++m) {
    for (std::size_t k = 0; k < pm.size(); ++k) {
      pm[k] = psi_[k] + 2.0 * M_PI * m / nb;
      bm[k] = beta_[k * static_cast<std::size_t>(nb) + static_cast<std::size_t>(m)];
    }
    const HarmonicCoefficients h = harmonicCoefficients(pm.data(), bm.data(), steps_per_rev_, 1);
    out.beta0 += h.cos[0] / nb;
    out.beta1c += h.cos[1] / nb;
    out.beta1s += h.sin[1] / nb;
  }
  Eigen::Index imax = 0;
  out.state_change = ((x_ - x_start_).array() * config_weight_.array()).abs().maxCoeff(&imax);
  out.state_change_index = static_cast<int>(imax);
  return true;
}

MarchSnapshot RotorMarch::snapshot() const {
  MarchSnapshot s;
  s.step = step_;
  s.x = x_;
  s.x_previous = x_prev_;
  for (int m = 0; m < sys_.blades(); ++m) s.references.push_back(sys_.blade(m).references());
  if (aero_) s.aero = aero_->saveState();
  return s;
}

void RotorMarch::restore(const MarchSnapshot& s) {
  step_ = s.step;
  x_ = s.x;
  x_prev_ = s.x_previous;
  for (int m = 0; m < sys_.blades(); ++m)
    sys_.blade(m).setReferences(s.references[static_cast<std::size_t>(m)]);
  if (aero_) aero_->restoreState(s.aero);
}

}  // namespace rotorsim
