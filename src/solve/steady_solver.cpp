#include "rotorsim/solve/steady_solver.hpp"

#include <algorithm>
#include <cstdio>

namespace rotorsim {

SteadyResult solveSteady(DaeSystem& sys, NewtonSolver& newton, double t, Eigen::VectorXd& x,
                         const SteadyOptions& opt) {
  SteadyResult res;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.size());
  Eigen::VectorXd x_prev = x, x_prev2 = x, trial = x;
  double lam = 0.0, lam_prev = 0.0, step = 1.0;
  std::vector<Eigen::VectorXd*> hist{&x_prev, &x_prev2};
  std::string newton_failure;  // the last failed Newton solve: its reason and load fraction
  while (lam < 1.0) {
    if (res.load_steps + res.rejected_steps >= opt.max_steps) {
      res.reason = "continuation: maximum number of load steps reached";
      if (!newton_failure.empty()) res.reason += "; last Newton failure: " + newton_failure;
      break;
    }
    step = std::min(step, 1.0 - lam);
    const double target = (1.0 - lam < 1e-12 + step) ? 1.0 : lam + step;
    // secant predictor from the last two accepted states
    trial = x;
    if (res.load_steps >= 1 && lam > lam_prev) trial += (target - lam) / (lam - lam_prev) * (x - x_prev);
    sys.setContinuation(target);
    const NewtonResult nr = newton.solve(t, trial, 0.0, zero);
    res.newton_iterations += nr.iterations;
    res.residual = nr.residual;
    res.last_history = newton.history();
    if (nr.converged && sys.stateAcceptable(trial)) {
      x_prev2 = x_prev;
      x_prev = x;
      x = trial;
      lam_prev = lam;
      lam = target;
      ++res.load_steps;
      hist = {&x_prev, &x_prev2};
      sys.acceptState(x, hist);
      if (nr.iterations <= 5) step *= 2.0;
      continue;
    }
    ++res.rejected_steps;
    res.reason = nr.converged ? "continuation: rotation increment too large" : nr.reason;
    if (!nr.converged) {
      char frac[40];
      std::snprintf(frac, sizeof frac, "%.6g", target);
      newton_failure = std::string(nr.reason) + " (Newton at load fraction " + frac + ")";
    }
    step *= 0.5;
    newton.invalidate();
    if (step < opt.min_fraction) {
      res.reason = "continuation: load step fell below the minimum fraction";
      if (!newton_failure.empty()) res.reason += "; last Newton failure: " + newton_failure;
      break;
    }
  }
  res.lambda = lam;
  res.converged = lam >= 1.0;
  if (res.converged) res.reason.clear();
  sys.setContinuation(lam);
  return res;
}

}  // namespace rotorsim
