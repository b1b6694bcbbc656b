// The analytic Jacobian of a DaeSystem against central finite differences of its residual
// (tests/support/fd_jacobian.hpp), entry by entry: |J − J_fd| ≤ 1e-6 of the row's largest entry (at least 1);
// the FD step 1e-6 relative leaves ~1e-9 truncation and round-off of the residual scale.
#pragma once
#include <catch2/catch.hpp>

#include "fd_jacobian.hpp"

namespace rotorsim::test {

inline void checkAgainstFiniteDifferences(DaeSystem& sys, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                          double c, double t = 0.37) {
  const int n = sys.size();
  Eigen::VectorXd r(n);
  sys.evaluate(t, x, xd, c, r, true);
  const Eigen::MatrixXd J = Eigen::MatrixXd(sys.jacobian().toEigen());
  const Eigen::MatrixXd Jfd = finiteDifferenceJacobian(sys, t, x, xd, c);
  for (int i = 0; i < n; ++i) {
    const double scale = std::max(1.0, J.row(i).cwiseAbs().maxCoeff());
    for (int k = 0; k < n; ++k) {
      INFO("row " << i << " col " << k << " analytic " << J(i, k) << " fd " << Jfd(i, k));
      REQUIRE(std::abs(J(i, k) - Jfd(i, k)) <= 1e-6 * scale);
    }
  }
}

}  // namespace rotorsim::test
