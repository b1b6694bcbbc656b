#include "rotorsim/structure/beam_model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotorsim {

void BeamModel::locate(double x, int& element, double& xi) const {
  const double h = length / n;
  int e = static_cast<int>(std::floor(x / h));
  element = std::clamp(e, 0, n - 1);
  xi = std::clamp((x - node_x[element]) / h, 0.0, 1.0);
}

double twistAt(const std::vector<TwistStation>& t, double r) {
  if (t.empty()) return 0.0;
  if (r <= t.front().r_m) return t.front().twist_rad;
  if (r >= t.back().r_m) return t.back().twist_rad;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (r <= t[k].r_m) {
      const double w = (r - t[k - 1].r_m) / (t[k].r_m - t[k - 1].r_m);
      return (1.0 - w) * t[k - 1].twist_rad + w * t[k].twist_rad;
    }
  }
  return t.back().twist_rad;
}

Eigen::Matrix3d twistFrame(double beta) {
  const double c = std::cos(beta), s = std::sin(beta);
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, c, -s, 0, s, c;
  return m;
}

void sectionAt(const BladeSpec& blade, double r, Matrix6d& S, Matrix6d& M) {
  const auto& st = blade.sections;
  if (st.empty()) throw std::invalid_argument("blade has no sections");
  if (st.size() == 1 || r <= st.front().r_m) {
    S = st.front().compliance;
    M = st.front().mass;
    return;
  }
  if (r >= st.back().r_m) {
    S = st.back().compliance;
    M = st.back().mass;
    return;
  }
  for (std::size_t k = 1; k < st.size(); ++k) {
    if (r <= st[k].r_m) {
      const double w = (r - st[k - 1].r_m) / (st[k].r_m - st[k - 1].r_m);
      S = (1.0 - w) * st[k - 1].compliance + w * st[k].compliance;
      M = (1.0 - w) * st[k - 1].mass + w * st[k].mass;
      return;
    }
  }
}

Matrix6d dampingMap(const Eigen::Matrix<double, 6, 1>& mu, const Matrix6d& S) {
  if ((mu.array() == mu(0)).all()) return mu(0) * Matrix6d::Identity();  // D S = μ K S = μ I
  const Eigen::Matrix<double, 6, 1> r = mu.cwiseSqrt();
  const Matrix6d rS = r.asDiagonal() * S;
  return r.asDiagonal() * Matrix6d(S.partialPivLu().solve(rS));  // diag(√μ) K diag(√μ) S
}

Eigen::Matrix3d preconeRotation(double precone_rad) {
  return Eigen::AngleAxisd(precone_rad, -Eigen::Vector3d::UnitY()).toRotationMatrix();
}

BeamModel buildBeamModel(const BladeSpec& blade, double precone_rad) {
  BeamModel m;
  m.precone = precone_rad;
  const Eigen::Matrix3d pc = preconeRotation(precone_rad);
  const BladeDiscretization disc = bladeDiscretization(blade);
  m.n = disc.elements;
  if (m.n < 1) throw std::invalid_argument("a beam needs at least one element");
  m.root_radius = blade.root_radius_m;
  m.length = blade.length_m;
  m.twist = blade.twist;
  const double h = m.length / m.n;
  const BeamElementBasis& basis = beamElementBasis(disc.order);
  m.max_order = disc.order;
  m.el.resize(m.n);
  m.node_x.resize(m.n + 1);
  for (int j = 0; j <= m.n; ++j) m.node_x[j] = j * h;
  for (int i = 0; i < m.n; ++i) {
    auto& e = m.el[i];
    e.x_left = m.node_x[i];
    e.h = h;
    e.x_centre = (i + 0.5) * h;
    e.r_centre = m.root_radius + e.x_centre;
    e.order = disc.order;
    e.first_point = static_cast<int>(m.pt.size());
    e.basis = &basis;
    for (int g = 0; g < e.order; ++g) {
      BeamPointProps q;
      q.element = i;
      q.local = g;
      q.xi = basis.xi(g);
      q.weight = basis.weight(g);
      q.h = h;
      q.length = q.weight * h;
      q.x = (i + q.xi) * h;  // (i + ½) h for order 1, exactly the seed's element centre
      q.r = m.root_radius + q.x;
      q.r0 = pc * Eigen::Vector3d(q.r, 0.0, 0.0);
      q.Cab = pc * twistFrame(twistAt(blade, q.r));
      sectionAt(blade, q.r, q.S, q.Mass);
      q.Minv = q.Mass.inverse();
      const Matrix6d K = q.S.inverse();
      m.max_bending_stiffness = std::max({m.max_bending_stiffness, K(3, 3), K(4, 4), K(5, 5)});
      m.max_mass_per_length = std::max(m.max_mass_per_length, q.Mass(0, 0));
      if (blade.structural_damping.damped()) {
        q.damped = m.damped = true;
        q.DS = dampingMap(blade.structural_damping.mu_s, q.S);
      }
      m.pt.push_back(q);
    }
  }
  m.Cab_root = pc * twistFrame(twistAt(blade, m.root_radius));
  m.Cab_tip = pc * twistFrame(twistAt(blade, m.root_radius + m.length));
  m.root_point = pc * Eigen::Vector3d(m.root_radius, 0.0, 0.0);
  return m;
}

Eigen::Matrix3d BeamModel::sectionFrame(double x) const {
  return preconeRotation(precone) * twistFrame(twistAt(twist, root_radius + x));
}

Eigen::Vector3d BeamModel::sectionPosition(double x) const {
  return preconeRotation(precone) * Eigen::Vector3d(root_radius + x, 0.0, 0.0);
}

}  // namespace rotorsim
