#include "rotorsim/time/bdf2.hpp"

#include <cmath>

namespace rotorsim {

Bdf2Result integrateBdf2(DaeSystem& sys, NewtonSolver& newton, Eigen::VectorXd& x, const Bdf2Options& opt,
                         const std::function<bool(long, double, const Eigen::VectorXd&)>& on_step) {
  Bdf2Result res;
  const long nsteps = static_cast<long>(std::llround(opt.t_end / opt.dt));
  const double dt = opt.dt;
  const bool continuing = opt.first_step > 0 && opt.x_previous;
  Eigen::VectorXd x1 = x, x2 = continuing ? *opt.x_previous : x, b(x.size());
  std::vector<Eigen::VectorXd*> hist{&x1};  // x2 is overwritten right after
  for (long n = opt.first_step + 1; n <= nsteps; ++n) {
    const double t = static_cast<double>(n) * dt;
    double c;
    if (n == 1 || (n == opt.first_step + 1 && !continuing)) {
      c = 1.0 / dt;
      b = -x1 / dt;
    } else {
      c = 1.5 / dt;
      b = (-4.0 * x1 + x2) / (2.0 * dt);
      x = 2.0 * x1 - x2;  // predictor
    }
    if (opt.before_step) opt.before_step(t, x);
    const NewtonResult nr = newton.solve(t, x, c, b);
    res.newton_iterations += nr.iterations;
    res.factorizations += nr.factorizations;
    if (nr.iterations > res.max_iterations_per_step) res.max_iterations_per_step = nr.iterations;
    if (!nr.converged || !sys.stateAcceptable(x)) {
      res.failed_step = n;
      res.failed_time = t;
      res.failed_residual = nr.residual;
      res.reason = nr.converged ? "rotation increment within one step too large (reduce dt_s)" : nr.reason;
      x = x1;  // leave the last converged state
      res.x_previous = x2;
      return res;
    }
    sys.acceptState(x, hist);  // re-expresses the history in moved references
    x2 = x1;
    x1 = x;
    res.steps = n;
    if (on_step && !on_step(n, t, x)) {
      res.failed_step = n;
      res.failed_time = t;
      res.reason = "stopped after the step";
      res.x_previous = x2;
      return res;
    }
  }
  res.completed = true;
  res.x_previous = x2;
  return res;
}

}  // namespace rotorsim
