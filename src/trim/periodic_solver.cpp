#include "rotorsim/trim/periodic_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotorsim {

PeriodicResult solvePeriodic(RotorMarch& march, const PeriodicOptions& opt,
                             const std::function<void(int, const RevolutionOutputs&)>& on_revolution) {
  PeriodicResult res;
  RevolutionOutputs prev;
  for (int k = 1; k <= opt.max_revolutions; ++k) {
    res.start_of_last = march.snapshot();
    RevolutionOutputs out;
    if (!march.revolution(out)) {
      res.step_failed = true;
      const Bdf2Result& f = march.failure();
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "time step %ld failed at t = %.6g s (revolution %d of this solve): ", f.failed_step,
                    f.failed_time, k);
      res.reason = buf + f.reason;
      return res;
    }
    res.revolutions = k;
    if (k > 1) {
      res.change.CT_over_sigma = std::abs(out.CT_over_sigma - prev.CT_over_sigma);
      res.change.beta0 = std::abs(out.beta0 - prev.beta0);
      res.change.beta1c = std::abs(out.beta1c - prev.beta1c);
      res.change.beta1s = std::abs(out.beta1s - prev.beta1s);
    }
    res.change.state_change = out.state_change;
    res.change.state_change_index = out.state_change_index;
    res.last = out;
    if (on_revolution) on_revolution(k, out);
    if (k > 1 && k >= opt.min_revolutions && res.change.CT_over_sigma <= opt.tol_CT_over_sigma &&
        res.change.beta0 <= opt.tol_beta_rad && res.change.beta1c <= opt.tol_beta_rad &&
        res.change.beta1s <= opt.tol_beta_rad && out.state_change <= opt.tol_state) {
      res.converged = true;
      return res;
    }
    prev = out;
  }
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "not periodic after %d revolutions: last changes |dCT/sigma| = %.3g (tol %.3g), |dbeta| = "
                "%.3g deg (tol %.3g), state %.3g (tol %.3g)",
                res.revolutions, res.change.CT_over_sigma, opt.tol_CT_over_sigma,
                std::max({res.change.beta0, res.change.beta1c, res.change.beta1s}) * 180.0 / M_PI,
                opt.tol_beta_rad * 180.0 / M_PI, res.change.state_change, opt.tol_state);
  res.reason = buf;
  if (res.change.state_change > opt.tol_state)
    res.reason += " (largest state change: " + march.system().unknownName(res.last.state_change_index) + ")";
  return res;
}

}  // namespace rotorsim
