#include "rotorsim/inflow/momentum_inflow.hpp"

#include <algorithm>
#include <cmath>

namespace rotorsim {

MomentumSolution solveGlauert(double CT, double mu, double lambda_free, double guess,
                              const MomentumInflowOptions& o) {
  MomentumSolution s;
  const double c = 0.5 * CT, eps2 = o.min_mass_flow * o.min_mass_flow;
  auto f = [&](double x, double& df) {
    const double l = lambda_free + x, m = std::sqrt(mu * mu + l * l + eps2);
    df = m + x * l / m;
    return x * m - c;
  };
  if (c == 0.0) {
    s.converged = true;
    return s;
  }
  // Bracket [lo, hi] with f(lo) < 0 < f(hi): f(0) = −c, and f(x) ~ x|x| for large |x|.
  double lo, hi, df;
  const double scale = std::max({std::abs(guess), std::sqrt(std::abs(c)), std::abs(lambda_free), 1e-8});
  if (c > 0.0) {
    lo = 0.0;
    hi = scale;
    while (f(hi, df) <= 0.0) hi *= 2.0;
  } else {
    hi = 0.0;
    lo = -scale;
    while (f(lo, df) >= 0.0) lo *= 2.0;
  }
  double x = std::isfinite(guess) ? std::clamp(guess, lo, hi) : 0.5 * (lo + hi);
  for (int it = 1; it <= o.max_iterations; ++it) {
    const double fx = f(x, df);
    s.iterations = it;
    if (fx == 0.0) {
      s.converged = true;
      break;
    }
    if (fx < 0.0)
      lo = x;
    else
      hi = x;
    double xn = (df != 0.0) ? x - fx / df : 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    const double step = xn - x;
    x = xn;
    if (std::abs(step) <= o.tolerance * std::max(1.0, std::abs(x)) || hi - lo <= o.tolerance) {
      s.converged = true;
      break;
    }
  }
  s.lambda_id = x;
  return s;
}

bool MomentumInflow::init(const InflowInput& in) {
  const double h = opt_.kappa * std::copysign(std::sqrt(0.5 * std::abs(in.CT)), in.CT);
  x_(0) = h + (in.CT >= 0.0 ? std::max(0.0, -in.lambda_free) : std::min(0.0, -in.lambda_free));
  return steady(in);
}

bool MomentumInflow::steady(const InflowInput& in) {
  in_ = in;
  const MomentumSolution s = solveGlauert(in.CT, in.mu, in.lambda_free, x_(0) / opt_.kappa, opt_);
  x_(0) = opt_.kappa * s.lambda_id;
  converged_ = s.converged;
  return s.converged;
}

void MomentumInflow::residual(const State& x, const State& /*xdot*/, const InflowInput& in, State& r) const {
  const double id = x(0) / opt_.kappa, l = in.lambda_free + id;
  const double m = std::sqrt(in.mu * in.mu + l * l + opt_.min_mass_flow * opt_.min_mass_flow);
  r(0) = 2.0 * id * m - in.CT;
}

void MomentumInflow::jacobian(const State& x, const InflowInput& in, Matrix& dr_dx, Matrix& dr_dxdot) const {
  const double id = x(0) / opt_.kappa, l = in.lambda_free + id;
  const double m = std::sqrt(in.mu * in.mu + l * l + opt_.min_mass_flow * opt_.min_mass_flow);
  dr_dx(0, 0) = 2.0 * (m + id * l / m) / opt_.kappa;
  dr_dxdot(0, 0) = 0.0;
}

}  // namespace rotorsim
