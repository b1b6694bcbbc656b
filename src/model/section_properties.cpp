#include "rotorsim/model/section_properties.hpp"

namespace rotorsim {

namespace {
Eigen::Matrix3d skewOf(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v(2), v(1), v(2), 0, -v(0), -v(1), v(0), 0;
  return s;
}
}  // namespace

void setDiagonalStiffness(SectionStation& s, const Eigen::Matrix<double, 6, 1>& k) {
  s.stiffness.setZero();
  s.compliance.setZero();
  for (int i = 0; i < 6; ++i) {
    s.stiffness(i, i) = k(i);
    s.compliance(i, i) = 1.0 / k(i);
  }
}

void setEngineeringStiffness(SectionStation& s, const EngineeringStiffness& e) {
  // e_loc = T e_ref; K = T^T D T = sum_k D_k t_k t_k^T with t_k the rows of T; S = T^-1 D^-1 T^-T =
  // sum_k (1/D_k) c_k c_k^T with c_k the columns of T^-1 = 2I - T (T - I is nilpotent of order 2).
  using V6 = Eigen::Matrix<double, 6, 1>;
  const double x2t = e.tension_centre_m(0), x3t = e.tension_centre_m(1);
  const double x2s = e.shear_centre_m(0), x3s = e.shear_centre_m(1);
  Matrix6d T = Matrix6d::Identity();
  T(0, 4) = x3t;
  T(0, 5) = -x2t;
  T(1, 3) = -x3s;
  T(2, 3) = x2s;
  const Matrix6d Tinv = 2.0 * Matrix6d::Identity() - T;
  const V6 D = (V6() << e.EA_N, e.GA_chord_N, e.GA_flap_N, e.GJ_Nm2, e.EI_flap_Nm2, e.EI_lag_Nm2).finished();
  s.stiffness.setZero();
  s.compliance.setZero();
  for (int k = 0; k < 6; ++k) {
    const V6 row = T.row(k).transpose();
    const V6 col = Tinv.col(k);
    s.stiffness += D(k) * (row * row.transpose());
    s.compliance += (1.0 / D(k)) * (col * col.transpose());
  }
}

void setLumpedMass(SectionStation& s, double mu, const Eigen::Vector3d& idiag, const Eigen::Vector2d& cg,
                   bool about_cg) {
  const Eigen::Vector3d xi(0.0, cg(0), cg(1));
  Eigen::Matrix3d inertia = idiag.asDiagonal();
  if (about_cg) {  // parallel axis: i_ref = i_cg + mu (|xi|^2 I - xi xi^T)
    inertia(0, 0) += mu * (cg(0) * cg(0) + cg(1) * cg(1));
    inertia(1, 1) += mu * cg(1) * cg(1);
    inertia(2, 2) += mu * cg(0) * cg(0);
    inertia(1, 2) = inertia(2, 1) = -mu * cg(0) * cg(1);
  }
  s.mass.setZero();
  s.mass.topLeftCorner<3, 3>() = mu * Eigen::Matrix3d::Identity();
  s.mass.topRightCorner<3, 3>() = -mu * skewOf(xi);
  s.mass.bottomLeftCorner<3, 3>() = mu * skewOf(xi);
  s.mass.bottomRightCorner<3, 3>() = inertia;
}

SectionStation diagonalSection(double r_m, const Eigen::Matrix<double, 6, 1>& k, double mu,
                               const Eigen::Vector3d& idiag, const Eigen::Vector2d& cg) {
  SectionStation s;
  s.r_m = r_m;
  setDiagonalStiffness(s, k);
  setLumpedMass(s, mu, idiag, cg, false);
  return s;
}

}  // namespace rotorsim
