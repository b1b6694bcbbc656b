// The analytic point Jacobian of the beam kernel (structure/beam_element.hpp) against forward-mode AD of the
// same kernel (18 directions: u, θ, F, M, P, H), block by block: AD is exact, so they agree to round-off
// (1e-10 of the largest entry of the block row). Blocks the kernel declares unused must be zero in AD.
#pragma once
#include <catch2/catch.hpp>

#include "rotorsim/structure/beam_element.hpp"

namespace rotorsim::test {

/// `o`: beamPointResidual<AD> with the 18 directions seeded; `jac`: beamPointJacobian at the same state.
/// `damped`: the damped flux pattern; `velocity_rows`: also the f_P, f_H rows.
template <class Out>
void checkPointJacobianAgainstAD(const Out& o, const BeamPointJacobian& jac, int order, bool damped,
                                 bool velocity_rows) {
  auto compare = [&](const auto& out, auto used, int row, const auto& an_row, const char* what) {
    Eigen::Matrix<double, 3, 18> ad;
    for (int i = 0; i < 3; ++i) ad.row(i) = out(i).derivatives().transpose();
    const double scale = std::max(1.0, ad.cwiseAbs().maxCoeff());
    for (int col = 0; col < kCols; ++col) {
      const Eigen::Matrix3d an = used(row, col) ? Eigen::Matrix3d(an_row[col]) : Eigen::Matrix3d::Zero();
      INFO(what << " row " << row << " col block " << col << " order " << order << "\nanalytic\n"
                << an << "\nAD\n"
                << ad.middleCols<3>(3 * col));
      CHECK((an - ad.middleCols<3>(3 * col)).cwiseAbs().maxCoeff() <= 1e-10 * scale);
    }
  };
  for (int r = 0; r < kWeakRows; ++r) {
    compare(
        o.flux[r], [damped](int q, int c2) { return beamFluxUsed(q, c2, damped); }, r, jac.flux[r], "flux");
    compare(
        o.source[r], [](int q, int c2) { return beamSourceUsed(q, c2); }, r, jac.source[r], "source");
  }
  if (!velocity_rows) return;
  compare(
      o.fP, [](int q, int c2) { return beamVelocityUsed(q, c2); }, kFP, jac.velocity[kFP], "f_P");
  compare(
      o.fH, [](int q, int c2) { return beamVelocityUsed(q, c2); }, kFH, jac.velocity[kFH], "f_H");
}

}  // namespace rotorsim::test
