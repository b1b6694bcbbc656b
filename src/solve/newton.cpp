#include "rotorsim/solve/newton.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace rotorsim {

namespace {
double now() {
  using clk = std::chrono::steady_clock;
  return std::chrono::duration<double>(clk::now().time_since_epoch()).count();
}
/// A scale s is usable when s and 1/s are finite and non-zero: then ‖F/s‖ can neither overflow the scale
/// away (s = inf gives F/s = 0 for every finite F) nor divide by zero.
bool usableScale(double s) {
  const double inv = 1.0 / s;
  return std::isfinite(s) && s > 0.0 && std::isfinite(inv) && inv > 0.0;
}
/// First index of a non-finite entry (−1 if none).
int firstNonFinite(const double* v, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return static_cast<int>(i);
  return -1;
}
std::string shortNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
}  // namespace

NewtonSolver::NewtonSolver(DaeSystem& sys, SparseLinearSolver& lin, NewtonOptions opt)
    : sys_(sys), lin_(lin), opt_(opt) {
  const int n = sys_.size();
  r_.setZero(n);
  dx_.setZero(n);
  xdot_.setZero(n);
  const Eigen::VectorXd& rs = sys_.rowScale();
  inv_row_.setZero(n);
  for (int i = 0; i < n; ++i) {
    if (!usableScale(rs(i))) {
      if (bad_scale_ < 0) bad_scale_ = i;
      continue;  // inv_row_ stays 0; solve() refuses to run
    }
    inv_row_(i) = 1.0 / rs(i);
  }
  history_.reserve(static_cast<std::size_t>(opt_.max_iter) + 2);
  lin_.analyze(sys_.jacobian());
}

std::string NewtonSolver::unknownName(int i) const {
  if (names_) return names_(i);
  return "unknown #" + std::to_string(i);
}

NewtonResult& NewtonSolver::failValidity(NewtonResult& res, int index, const std::string& what) {
  message_ = what;  // allocates, but only on failure
  res.reason = message_.c_str();
  res.bad_index = index;
  res.converged = false;
  return res;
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
  if (bad_scale_ >= 0)
    return failValidity(res, bad_scale_,
                        "the residual scale of row " + std::to_string(bad_scale_) + " (" +
                            unknownName(bad_scale_) + ") is " + shortNumber(sys_.rowScale()(bad_scale_)) +
                            ": not a finite, positive, invertible number, so convergence cannot be judged");
  if (const int k = firstNonFinite(x.data(), x.size()); k >= 0)
    return failValidity(res, k, "the start state is not finite at " + unknownName(k));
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
      const int k = firstNonFinite(r_.data(), r_.size());
      if (k < 0) return failValidity(res, -1, "the scaled residual overflows");
      return failValidity(res, k,
                          "residual is not finite: row " + std::to_string(k) + " (the equation of " +
                              unknownName(k) + ") is " + shortNumber(r_(k)));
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
      const BlockSparseMatrix& J = sys_.jacobian();
      const std::vector<double>& v = J.values();
      if (const int e = firstNonFinite(v.data(), static_cast<Eigen::Index>(v.size())); e >= 0) {
        // the column of entry e: col_ptr[j] <= e < col_ptr[j + 1]
        const std::vector<int>& cp = J.colPtr();
        int col = 0;
        while (col + 1 < static_cast<int>(cp.size()) && cp[static_cast<std::size_t>(col) + 1] <= e) ++col;
        const int row = J.rowIdx()[static_cast<std::size_t>(e)];
        have_factor_ = false;
        return failValidity(res, col,
                            "Jacobian entry is not finite: d(row " + std::to_string(row) +
                                ", the equation of " + unknownName(row) + ")/d(" + unknownName(col) +
                                ") = " + shortNumber(v[static_cast<std::size_t>(e)]));
      }
      const double tf = now();
      if (!lin_.factor(J)) {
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
    if (const int k = firstNonFinite(dx_.data(), dx_.size()); k >= 0)
      return failValidity(res, k, "Newton increment is not finite at " + unknownName(k));
    x -= dx_;
    prev = nrm;
  }
}

}  // namespace rotorsim
