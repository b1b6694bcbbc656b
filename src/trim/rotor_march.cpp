#include "rotorsim/trim/rotor_march.hpp"

#include "rotorsim/core/interrupt.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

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
    : sys_(sys), own_(std::make_unique<Bdf2Stepper>(sys, newton, dt, modified)), integ_(*own_), aero_(aero),
      steps_per_rev_(steps_per_rev), dt_(dt) {
  setUp();
}

RotorMarch::RotorMarch(MultiBladeSystem& sys, TimeIntegrator& integrator, RotorAerodynamics* aero,
                       int steps_per_rev)
    : sys_(sys), integ_(integrator), aero_(aero), steps_per_rev_(steps_per_rev), dt_(integrator.dt()) {
  setUp();
}

void RotorMarch::setUp() {
  // configuration unknowns (u, θ of the points and the tip, hinge angles), each over its scale
  config_weight_ = Eigen::VectorXd::Zero(sys_.size());
  for (int m = 0; m < sys_.blades(); ++m) {
    const BeamSystem& b = sys_.blade(m);
    const int o = sys_.offset(m);
    auto mark = [&](int i, int n) {
      for (int k = i; k < i + n; ++k) config_weight_(o + k) = 1.0 / b.colScale()(k);
    };
    for (int i = 0; i < b.points(); ++i) mark(BeamSystem::pointState(i, 0), 6);
    mark(b.tipDisplacement(), 6);
    if (const auto& r = b.articulatedRoot()) mark(b.hingeAngles(), r->n_hinges);
  }
  const auto S = static_cast<std::size_t>(std::max(0, steps_per_rev_));
  psi_.resize(S);
  beta_.resize(S * static_cast<std::size_t>(sys_.blades()));
  ct_.resize(S);
  xdot_ = Eigen::VectorXd::Zero(sys_.size());
}

void RotorMarch::start(const Eigen::VectorXd& x0) {
  step_ = 0;
  x_ = x0;
  x_prev_ = x0;
  xdot_ = Eigen::VectorXd::Zero(x0.size());  // a steady state (or the undeformed rotor at rest in frame a)
  if (aero_) aero_->computeLoadsWithInflowGain(0.0, x_);
}

bool StepAlternation::add(double v) {
  const double d = v - last_;
  const bool have = n_ >= 2;
  last_ = v;
  if (n_ < 2) ++n_;
  if (have && d * d_ < 0.0 && std::abs(d) > floor_rel * std::abs(v) + floor_abs &&
      std::abs(d) >= ratio * std::abs(d_))
    ++count_;
  else
    count_ = 0;
  if (n_ >= 2) d_ = d;
  return count_ >= steps;
}

bool RotorMarch::advance(long steps, const StepObserver& observe, int record_every) {
  return run(steps, observe, record_every, false);
}

bool RotorMarch::run(long steps, const StepObserver& observe, int record_every, bool collect) {
  stop_ = false;
  last_ = Bdf2Result{};
  x_start_ = x_;
  integ_.init(step_, x_, x_prev_, xdot_);
  const long first = step_;
  const int nb = sys_.blades();
  const IntegratorStatistics st0 = integ_.statistics();
  bool ok = true;
  StepAlternation alternation;  // C_T of the converged steps (the loose coupling's divergence detector)
  auto invalid = [&](long n, double t, const std::string& why) {
    last_ = Bdf2Result{};
    last_.failed_step = n;
    last_.failed_time = t;
    last_.reason = why;
    last_.steps = n - 1;
    ok = false;
  };
  for (long n = first + 1; n <= first + steps; ++n) {
    const double t = static_cast<double>(n) * dt_;
    integ_.predict(xp_);
    if (before_step_) before_step_(t);
    if (aero_) {
      const auto t0 = Clock::now();
      aero_->advanceInflow(dt_);
      const auto t1 = Clock::now();
      aero_->computeLoads(t, xp_);
      stats_.inflow_s += seconds(t1 - t0);
      stats_.airloads_s += seconds(Clock::now() - t1);
      if (const char* bad = aero_->invalidValue()) {
        invalid(n, t, std::string(bad) + " (airloads at the predicted state of the step)");
        break;
      }
    }
    if (!integ_.step()) {
      const StepFailure& f = integ_.failure();
      last_ = Bdf2Result{};
      last_.failed_step = f.step;
      last_.failed_time = f.time_s;
      last_.failed_residual = f.residual_norm;
      last_.reason = f.reason;
      last_.steps = n - 1;
      ok = false;
      break;
    }
    x_prev_ = integ_.previous();
    x_ = integ_.state();
    xdot_ = integ_.rate();
    step_ = n;
    ++stats_.steps;
    const auto k = static_cast<std::size_t>(n - first - 1);
    if (aero_) {
      const auto t0 = Clock::now();
      const bool record = record_every > 0 && ((n - first) % record_every == 0 || n - first == steps);
      aero_->computeLoadsWithInflowGain(t, x_, record);
      stats_.airloads_s += seconds(Clock::now() - t0);
      if (const char* bad = aero_->invalidValue()) {
        invalid(n, t, std::string(bad) + " (airloads of the converged step)");
        break;
      }
      if (alternation.add(aero_->totals().CT)) {
        char b[240];
        std::snprintf(b, sizeof b,
                      "the loosely coupled airloads and inflow diverge: C_T alternates from step to step "
                      "without decaying for %d steps (C_T = %.6g); the march would settle on a wrong state",
                      StepAlternation::steps, aero_->totals().CT);
        invalid(n, t, b);
        break;
      }
    }
    if (collect) {
      psi_[k] = sys_.blade(0).azimuth(t);
      for (int m = 0; m < nb; ++m)
        beta_[k * static_cast<std::size_t>(nb) + static_cast<std::size_t>(m)] =
            bladeFlapping(sys_.blade(m), sys_.part(x_, m));
      ct_[k] = aero_ ? aero_->totals().CT_over_sigma : 0.0;
    }
    if (observe) observe(n, t, x_, xdot_);
    if (stop_ || interruptRequested()) {  // an observer's request, or SIGINT/SIGTERM (core/interrupt.hpp)
      stop_ = true;
      ok = false;
      last_ = Bdf2Result{};
      last_.failed_step = n;
      last_.failed_time = t;
      last_.reason = interruptRequested() ? "interrupted after step " + std::to_string(n)
                                          : std::string("stopped after the step");
      break;
    }
  }
  const IntegratorStatistics& st = integ_.statistics();
  stats_.newton_iterations += st.newton_iterations - st0.newton_iterations;
  stats_.factorizations += st.factorizations - st0.factorizations;
  stats_.max_iterations_per_step =
      std::max(stats_.max_iterations_per_step, st.max_newton_iterations_per_step);
  if (ok) last_.completed = true;
  return ok;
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
  s.xdot = xdot_;
  for (int m = 0; m < sys_.blades(); ++m) s.references.push_back(sys_.blade(m).references());
  if (aero_) s.aero = aero_->saveState();
  return s;
}

void RotorMarch::restore(const MarchSnapshot& s) {
  step_ = s.step;
  x_ = s.x;
  x_prev_ = s.x_previous;
  xdot_ = s.xdot.size() == s.x.size() ? s.xdot : Eigen::VectorXd::Zero(s.x.size());
  for (int m = 0; m < sys_.blades(); ++m)
    sys_.blade(m).setReferences(s.references[static_cast<std::size_t>(m)]);
  if (aero_) aero_->restoreState(s.aero);
}

}  // namespace rotorsim
