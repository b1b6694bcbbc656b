#include "rotorsim/trim/revolution_map.hpp"

#include "rotorsim/coupling/rotor_aerodynamics.hpp"

namespace rotorsim {

RevolutionMap::RevolutionMap(RotorMarch& march) : march_(march) {
  const MultiBladeSystem& sys = march.system();
  const Eigen::VectorXd& mask = sys.differentialMask();
  for (int i = 0; i < sys.size(); ++i)
    if (mask(i) != 0.0) d_.push_back(i);
  n_inflow_ = static_cast<int>(RotorAerodynamics::inflowStates(march.snapshot().aero).size());
  const int nd = differentialSize();
  w_.resize(3 * nd + n_inflow_);
  for (int k = 0; k < nd; ++k) {
    const double w = 1.0 / sys.colScale()(d_[static_cast<std::size_t>(k)]);
    w_(k) = w_(nd + k) = w_(2 * nd + k) = w;
  }
  w_.tail(n_inflow_).setConstant(100.0);
}

Eigen::VectorXd RevolutionMap::pack(const MarchSnapshot& s) const {
  const int nd = differentialSize();
  Eigen::VectorXd z(size());
  const double dt = march_.dt();
  const bool rate = s.xdot.size() == s.x.size();
  for (int k = 0; k < nd; ++k) {
    const int i = d_[static_cast<std::size_t>(k)];
    z(k) = s.x(i);
    z(nd + k) = s.x_previous(i);
    z(2 * nd + k) = rate ? dt * s.xdot(i) : 0.0;
  }
  if (n_inflow_ > 0) z.tail(n_inflow_) = RotorAerodynamics::inflowStates(s.aero);
  return z;
}

MarchSnapshot RevolutionMap::unpack(const MarchSnapshot& like, const Eigen::VectorXd& z) const {
  MarchSnapshot s = like;
  const int nd = differentialSize();
  if (s.xdot.size() != s.x.size()) s.xdot = Eigen::VectorXd::Zero(s.x.size());
  const double dt = march_.dt();
  for (int k = 0; k < nd; ++k) {
    const int i = d_[static_cast<std::size_t>(k)];
    s.x(i) = z(k);
    s.x_previous(i) = z(nd + k);
    s.xdot(i) = z(2 * nd + k) / dt;
  }
  if (n_inflow_ > 0) s.aero = RotorAerodynamics::withInflowStates(like.aero, z.tail(n_inflow_));
  return s;
}

bool RevolutionMap::sameReferences(const MarchSnapshot& a, const MarchSnapshot& b) {
  if (a.references.size() != b.references.size()) return false;
  for (std::size_t m = 0; m < a.references.size(); ++m) {
    if (a.references[m].size() != b.references[m].size()) return false;
    for (std::size_t e = 0; e < a.references[m].size(); ++e)
      if (a.references[m][e] != b.references[m][e]) return false;
  }
  return true;
}

}  // namespace rotorsim
