// RotorMarch: the one coupled march of every time-domain analysis (transient, periodic, trim): the rotor
// advanced by a TimeIntegrator (BDF2 or IDA) with the loosely coupled airloads and inflow, step by step or
// revolution by revolution, with snapshots so a march can be resumed bit-identically (trim perturbations,
// the output pass).
//
// Step n (t_n = n Δt), with loose coupling as in the seed:
//   1. inflow states advanced over Δt with the totals of the converged step n−1;
//   2. airloads evaluated at the integrator's prediction (BDF2: 2X_{n−1} − X_{n−2}; IDA: X + Δt Ẋ) and held
//      during the step;
//   3. the integrator's step; 4. airloads (totals) of the converged X_n for the outputs and step n+1.
// The integrator is re-initialised at the start of every advance/revolution (BDF2: Newton's factorization
// dropped; IDA: IDAReInit at (X, Ẋ)), so a revolution is a deterministic function of its starting snapshot
// and the controls.
//
// Trim outputs of a revolution (S steps, samples at the end of each step):
//   C_T/σ = (1/S) Σ C_T/σ(t_k);  β0, β1c, β1s = harmonics of each blade's flapping on its own azimuth ψ_m,
//   averaged over the blades. Flapping is the flap hinge angle; without a flap hinge the tip-equivalent
//   angle β = atan2(z_tip, r_tip) (tip position in frame a: height over the rotor plane, distance from the
//   axis).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rotorsim/assembly/multi_blade_system.hpp"
#include "rotorsim/coupling/rotor_aerodynamics.hpp"
#include "rotorsim/solve/newton.hpp"
#include "rotorsim/time/bdf2.hpp"

namespace rotorsim {

/// Flapping angle of one blade (rad) from its own state x (see above).
double bladeFlapping(const BeamSystem& blade, const Eigen::VectorXd& x);

struct MarchSnapshot {
  long step = 0;                        // index of the step that produced x
  Eigen::VectorXd x, x_previous, xdot;  // BDF2 history; IDA restarts from (x, ẋ)
  std::vector<std::vector<Eigen::Matrix3d>> references;
  RotorAerodynamics::State aero;
};

struct RevolutionOutputs {
  double CT_over_sigma = 0;
  double beta0 = 0, beta1c = 0, beta1s = 0;  // rad
  double state_change = 0;  // ‖(X_end − X_start)/scale‖_∞ over the configuration unknowns (u, θ, hinges)
  int state_change_index = 0;  // the unknown where it is largest
};

struct MarchStatistics {
  long steps = 0, newton_iterations = 0, factorizations = 0;
  int max_iterations_per_step = 0;
  long revolutions = 0;
  double airloads_s = 0, inflow_s = 0;  // wall time in the airloads and the inflow update
};

/// Divergence detector of a loose coupling: a sequence (C_T of the converged steps) whose step-to-step change
/// alternates in sign without decaying (|d_n| ≥ ratio |d_{n−1}|, above a floor) for `steps` steps in a row.
/// No physical response of a march that resolves it oscillates at the step period 2Δt (BDF2 damps it
/// strongly): it is a fixed-point iteration with gain ≤ −1, or its limit cycle.
class StepAlternation {
public:
  static constexpr int steps = 12;
  static constexpr double ratio = 0.98, floor_rel = 1e-7, floor_abs = 1e-12;
  /// Add the next value; true once the sequence diverges as above.
  bool add(double v);

private:
  double last_ = 0.0, d_ = 0.0;
  int n_ = 0, count_ = 0;
};

class RotorMarch {
public:
  /// BDF2 (time/bdf2.hpp) with `newton`; `aero` may be null (vacuum). `modified`: modified Newton.
  RotorMarch(MultiBladeSystem& sys, NewtonSolver& newton, RotorAerodynamics* aero, int steps_per_rev,
             double dt, bool modified);
  /// Any integrator of the one interface (time/time_integrator.hpp): BDF2 or IDA. Its Δt is the march's.
  RotorMarch(MultiBladeSystem& sys, TimeIntegrator& integrator, RotorAerodynamics* aero, int steps_per_rev);

  /// The state at t = 0 (e.g. the steady solution); the airloads of x0 are computed.
  void start(const Eigen::VectorXd& x0);

  /// Called after every converged step with (step, t, X, Ẋ) — Ẋ by the BDF formula of that step — once the
  /// airloads of X are computed (recorded sections if `record_sections`).
  using StepObserver =
      std::function<void(long step, double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot)>;
  /// March one revolution. False if a step failed (failure() says where and why; the state is left at the
  /// last converged step).
  bool revolution(RevolutionOutputs& out, const StepObserver& observe = {}, bool record_sections = false);
  /// March `steps` steps (a transient: any number, not tied to revolutions); the aerodynamic sections are
  /// recorded at every `record_every`-th step and the last (0: never). False if a step failed or a stop
  /// was requested.
  bool advance(long steps, const StepObserver& observe = {}, int record_every = 0);
  /// Ask the march to stop after the current step (from an observer).
  void requestStop() { stop_ = true; }
  bool stopped() const { return stop_; }

  /// Called before every step with its time (e.g. a control schedule); empty: nothing.
  void setBeforeStep(std::function<void(double)> f) { before_step_ = std::move(f); }

  MarchSnapshot snapshot() const;
  void restore(const MarchSnapshot& s);

  const Eigen::VectorXd& state() const { return x_; }
  long step() const { return step_; }
  double time() const { return static_cast<double>(step_) * dt_; }
  int stepsPerRevolution() const { return steps_per_rev_; }
  double dt() const { return dt_; }
  const MarchStatistics& statistics() const { return stats_; }
  /// Where and why the last step failed (failed_step, failed_time, failed_residual, reason).
  const Bdf2Result& failure() const { return last_; }
  const TimeIntegrator& integrator() const { return integ_; }
  MultiBladeSystem& system() { return sys_; }

private:
  bool run(long steps, const StepObserver& observe, int record_every, bool collect);
  void setUp();
  MultiBladeSystem& sys_;
  std::unique_ptr<TimeIntegrator> own_;
  TimeIntegrator& integ_;
  RotorAerodynamics* aero_;
  int steps_per_rev_;
  double dt_;
  long step_ = 0;
  Eigen::VectorXd x_, x_prev_, x_start_, xdot_, xp_, config_weight_;
  std::vector<double> psi_, beta_, ct_;
  std::function<void(double)> before_step_;
  Bdf2Result last_;
  MarchStatistics stats_;
  bool stop_ = false;
};

}  // namespace rotorsim
