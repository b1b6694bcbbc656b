// TimeIntegrator: the one interface every march (coupling/… trim/rotor_march.hpp) advances a DaeSystem
// with, one step of Δt at a time: BDF2 with Newton (time/bdf2.hpp, Bdf2Stepper) and SUNDIALS IDA
// (time/ida_integrator.hpp, IdaStepper). Between steps the caller may change the system's external loads
// (loose coupling: the airloads of step n are evaluated at predict() and held during the step).
//   init(step, x, x_previous, ẋ)   start at t = step·Δt (a snapshot: the state, the one before it, its rate)
//   predict(x_p)                   the state extrapolated to the next step
//   step()                         advance to t + Δt; false on failure (failure() says where and why)
//   state(), rate(), previous()    X_n, Ẋ_n by the integrator's own formula, X_{n−1}
#pragma once
#include <Eigen/Dense>
#include <string>

namespace rotorsim {

struct StepFailure {
  long step = -1;
  double time_s = 0.0;
  double residual_norm = 0.0;  // scaled max |F_i| / scale_i
  std::string reason;
};

struct IntegratorStatistics {
  long steps = 0, newton_iterations = 0, factorizations = 0;
  int max_newton_iterations_per_step = 0;
  // IDA only (its own counters)
  long residual_evaluations = 0, jacobian_evaluations = 0, error_test_failures = 0, nonlinear_failures = 0;
  int last_order = 0;
  double last_step_s = 0.0;
};

class TimeIntegrator {
public:
  virtual ~TimeIntegrator() = default;
  virtual const char* name() const = 0;
  virtual void init(long step, const Eigen::VectorXd& x, const Eigen::VectorXd& x_previous,
                    const Eigen::VectorXd& xdot) = 0;
  virtual void predict(Eigen::VectorXd& xp) const = 0;
  virtual bool step() = 0;
  virtual const Eigen::VectorXd& state() const = 0;
  virtual const Eigen::VectorXd& rate() const = 0;
  virtual const Eigen::VectorXd& previous() const = 0;
  virtual const IntegratorStatistics& statistics() const = 0;

  long stepIndex() const { return step_; }
  double dt() const { return dt_; }
  double time() const { return static_cast<double>(step_) * dt_; }
  const StepFailure& failure() const { return failure_; }

protected:
  explicit TimeIntegrator(double dt) : dt_(dt) {}
  long step_ = 0;
  double dt_;
  StepFailure failure_;
};

}  // namespace rotorsim
