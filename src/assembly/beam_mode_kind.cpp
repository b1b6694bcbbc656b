#include "rotorsim/assembly/beam_mode_kind.hpp"

#include <algorithm>

namespace rotorsim {

const char* beamModeKind(const BeamSystem& sys, const Eigen::VectorXd& x, const Eigen::VectorXcd& shape) {
  double e[4] = {0, 0, 0, 0};  // axial, lag, flap, torsion
  const auto& m = sys.model();
  for (int i = 0; i < m.points(); ++i) {
    const auto& q = m.pt[i];
    const Eigen::Vector3cd du = shape.segment<3>(BeamSystem::pointState(i, 0));
    const Eigen::Vector3cd dth = shape.segment<3>(BeamSystem::pointState(i, 1));
    const Eigen::Vector3d axis = sys.pointRotation(x, i) * q.Cab.col(0);
    const double mu = q.Mass(0, 0);
    e[0] += q.length * mu * std::norm(du(0));
    e[1] += q.length * mu * std::norm(du(1));
    e[2] += q.length * mu * std::norm(du(2));
    e[3] += q.length * q.Mass(3, 3) * std::norm(axis.cast<std::complex<double>>().dot(dth));
  }
  static const char* names[4] = {"axial", "lag", "flap", "torsion"};
  return names[std::max_element(e, e + 4) - e];
}

}  // namespace rotorsim
