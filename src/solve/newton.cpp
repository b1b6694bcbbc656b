#include "rotorsim/solve/newton.hpp"

#include <chrono>
#include <cmath>

namespace rotorsim {

namespace {
double now() {
  using clk = std::chrono::steady_clock;
  return std::chrono::duration<double>(clk::now().time_since_epoch()).count();
}
}  // namespace

NewtonSolver::NewtonSolver(DaeSystem& sys, SparseLinearSolver& lin, NewtonOptions opt)
    : sys_(sys), lin_(lin), opt_(opt) {
  const int n = sys_.size();
  r_.setZero(n);
  dx_.setZero(n);
  xdot_.setZero(n);
  inv_row_ = sys_.rowScale().cwiseInverse();
  history_.reserve(static_cast<std::size_t>(opt_.max_iter) + 2);
  lin_.analyze(sys_.jacobian());
}

double NewtonSolver::scaledNorm(const Eigen::VectorXd& r) const {
  double m = 0.0;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double v = std::abs(r(i) * inv_row_(i));
    if (!(v <= m)) m = v;  // also propagates NaN
  }
  return m;
}

NewtonResult NewtonSolver::solve(double t, Eigen::VectorXd& x, double c, const Eigen::VectorXd& b) {
  NewtonResult res;
  if (history_.capacity() < static_cast<std::size_t>(opt_.max_iter) + 2)
    history_.reserve(static_cast<std::size_t>(opt_.max_iter) + 2);  // only if max_iter was raised
  history_.clear();
  if (have_factor_ && c != factor_c_) have_factor_ = false;
  double prev = 0.0;
  for (int it = 0;; ++it) {
    const double t0 = now();
    xdot_.noalias() = c * x + b;
    const bool need_factor = !opt_.modified || !have_factor_;
    sys_.evaluate(t, x, xdot_, c, r_, need_factor);
    timings_.assembly_s += now() - t0;
    const double nrm = scaledNorm(r_);
    history_.push_back(nrm);
    res.residual = nrm;
    res.iterations = it;
    if (!std::isfinite(nrm)) {
      res.reason = "residual is not finite";
      return res;
    }
    if (nrm <= opt_.tol) {
      res.converged = true;
      return res;
    }
    if (it >= opt_.max_iter) {
      res.reason = "maximum Newton iterations reached";
      return res;
    }
    if (nrm > opt_.divergence) {
      res.reason = "Newton iteration diverged";
      return res;
    }
    bool refactor = need_factor;
    if (opt_.modified && have_factor_ && it > 0 && nrm > opt_.reuse_ratio * prev) refactor = true;
    if (refactor && !need_factor) {
      const double ta = now();
      sys_.evaluate(t, x, xdot_, c, r_, true);
      timings_.assembly_s += now() - ta;
    }
    if (refactor) {
      const double tf = now();
      if (!lin_.factor(sys_.jacobian())) {
        res.reason = "singular Jacobian";
        return res;
      }
      timings_.factor_s += now() - tf;
      ++res.factorizations;
      have_factor_ = true;
      factor_c_ = c;
    }
    const double ts = now();
    if (!lin_.solve(r_.data(), dx_.data())) {
      res.reason = "linear solve failed";
      return res;
    }
    timings_.solve_s += now() - ts;
    x -= dx_;
    prev = nrm;
  }
}

}  // namespace rotorsim
