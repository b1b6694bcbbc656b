#include "rotorsim/trim/periodic_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>

#include "rotorsim/trim/revolution_map.hpp"

namespace rotorsim {

PeriodicResult solvePeriodic(RotorMarch& march, const PeriodicOptions& opt,
                             const std::function<void(int, const RevolutionOutputs&)>& on_revolution) {
  PeriodicResult res;
  RevolutionOutputs prev;
  const bool anderson = opt.method == PeriodicOptions::Method::Anderson && opt.memory > 0;
  std::unique_ptr<RevolutionMap> map;
  if (anderson) map = std::make_unique<RevolutionMap>(march);
  struct Entry {
    Eigen::VectorXd g, f;  // S(z_i), w∘(S(z_i) − z_i)
  };
  std::deque<Entry> hist;
  double f_min = 0.0;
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
    if (anderson && k < opt.max_revolutions) {
      const MarchSnapshot end = march.snapshot();
      if (k == 1 || !RevolutionMap::sameReferences(res.start_of_last, end)) {
        hist.clear();  // the control blend of the first revolution, or a moved reference
        continue;
      }
      const Eigen::VectorXd& w = map->weights();
      Entry e;
      e.g = map->pack(end);
      e.f = w.cwiseProduct(e.g - map->pack(res.start_of_last));
      const double fn = e.f.norm();
      if (!hist.empty() && fn > 10.0 * f_min) hist.clear();
      if (hist.empty() || fn < f_min) f_min = fn;
      hist.push_back(std::move(e));
      while (static_cast<int>(hist.size()) > opt.memory + 1) hist.pop_front();
      const auto mk = static_cast<Eigen::Index>(hist.size()) - 1;
      if (mk < 1) continue;
      Eigen::MatrixXd dF(hist.back().f.size(), mk), dG(hist.back().g.size(), mk);
      for (Eigen::Index j = 0; j < mk; ++j) {
        const auto i = static_cast<std::size_t>(j);
        dF.col(j) = hist[i + 1].f - hist[i].f;
        dG.col(j) = hist[i + 1].g - hist[i].g;
      }
      const Eigen::VectorXd gamma = dF.colPivHouseholderQr().solve(hist.back().f);
      if (!gamma.allFinite()) {
        hist.clear();
        continue;
      }
      march.restore(map->unpack(end, hist.back().g - dG * gamma));
      ++res.extrapolations;
    }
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
