// Central finite differences of a DaeSystem's residual in the Jacobian form ∂F/∂x + c ∂F/∂ẋ (ẋ moves with
// c·h on the differential unknowns), the reference the analytic Jacobians are tested against.
#pragma once
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "rotorsim/assembly/dae_system.hpp"

namespace rotorsim::test {

inline Eigen::MatrixXd finiteDifferenceJacobian(DaeSystem& sys, double t, const Eigen::VectorXd& x,
                                                const Eigen::VectorXd& xd, double c, double rel_step = 1e-6) {
  const int n = sys.size();
  Eigen::VectorXd rp(n), rm(n);
  Eigen::MatrixXd Jfd(n, n);
  for (int k = 0; k < n; ++k) {
    const double h = rel_step * std::max(1.0, std::abs(x(k)));
    Eigen::VectorXd xp = x, xm = x, xdp = xd, xdm = xd;
    xp(k) += h;
    xm(k) -= h;
    xdp(k) += c * h * sys.differentialMask()(k);
    xdm(k) -= c * h * sys.differentialMask()(k);
    sys.evaluate(t, xp, xdp, c, rp, false);
    sys.evaluate(t, xm, xdm, c, rm, false);
    Jfd.col(k) = (rp - rm) / (2 * h);
  }
  return Jfd;
}

}  // namespace rotorsim::test
