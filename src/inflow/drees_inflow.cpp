#include "rotorsim/inflow/drees_inflow.hpp"

#include <cmath>

namespace rotorsim {

DreesCoefficients dreesCoefficients(double mu, double lambda) {
  DreesCoefficients c;
  const double m = std::abs(mu);
  // χ capped at 90°: disk_flow's X = tan(χ/2) with its derivative, and sin χ = μ/V0 below the cap.
  const DiskFlow f = diskFlow(m, lambda, 0.0, DiskFlowOptions{1.5707963267948966, 0.0});
  const double V0 = std::hypot(m, lambda);
  c.ky = -2.0 * mu;
  if (f.skew_capped) {
    c.kx = (4.0 / 3.0) * (1.0 - 1.8 * m * m);
    c.dkx = 0.0;
  } else {
    c.kx = (4.0 / 3.0) * (f.X - 1.8 * m * V0);
    c.dkx = (4.0 / 3.0) * (f.dX - (V0 > 0.0 ? 1.8 * m * lambda / V0 : 0.0));
  }
  return c;
}

double DreesInflow::inflow(const State& x, const InflowInput& in, double rbar, double psi) {
  const DreesCoefficients c = dreesCoefficients(in.mu, in.lambda_free + x(0));
  return x(0) * (1.0 + rbar * (c.kx * std::cos(psi) + c.ky * std::sin(psi)));
}

DreesInflow::State DreesInflow::inflowGradient(const State& x, const InflowInput& in, double rbar,
                                               double psi) {
  const DreesCoefficients c = dreesCoefficients(in.mu, in.lambda_free + x(0));
  State g;
  g(0) = 1.0 + rbar * (c.kx * std::cos(psi) + c.ky * std::sin(psi)) + x(0) * rbar * c.dkx * std::cos(psi);
  return g;
}

}  // namespace rotorsim
