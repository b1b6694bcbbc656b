// Quasi-steady 2D airloads of one lifting-line section (seed §V.C; Johnson, Rotorcraft Aeromechanics ch. 8).
// Input: the air velocity relative to the section, w = (w1, w2, w3) in the deformed section frame B
// (axis 1 spanwise, 2 chordwise toward the leading edge, 3 normal). Yawed-flow independence: the 2D loads
// use the in-plane part U = √(w2² + w3²); the radial component w1 is reported, not loaded.
//   α = atan2(w3, −w2)            (air arriving at the leading edge from below gives α > 0; reverse flow
//                                   makes |α| > 90°, covered by tables over ±180°)
//   lift  L' = ½ρU²c c_l  along  l = (0,  w3, −w2)/U   (perpendicular to the flow)
//   drag  D' = ½ρU²c c_d  along  d = (0,  w2,  w3)/U   (with the flow)
//   moment M' = ½ρU²c² c_m about the aerodynamic centre, nose up = +axis 1, transferred to the reference
//   line through the chordwise offset y_ac (positive toward the leading edge).
// Mach = U / a. Prandtl tip loss multiplies the lift and moment by F (computed by the caller).
// Optional pitch-rate terms (Theodorsen with C(k) = 1 and no acceleration terms), for a section pitching nose
// up at q (rad/s, relative to the air) about the reference line, in forward flow only (w2 < 0):
//   circulatory: c_l, c_d, c_m at the 3/4-chord angle α + q (c/2 − y_ac)/U;
//   non-circulatory: normal force (π/2)(qc/U) at mid-chord plus a couple −(π/8)(qc/U), i.e.
//   Δc_n = (π/2)(qc/U) and Δc_m about the quarter chord (the aerodynamic centre) −(π/4)(qc/U).
#pragma once
#include <Eigen/Dense>
#include <cmath>

namespace rotorsim {

struct SectionAirloads {
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();   // per unit length, frame B, at the reference line
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();  // per unit length, about the reference line
  double alpha = 0.0, mach = 0.0, U = 0.0;
  double lift = 0.0, drag = 0.0, moment = 0.0;  // N/m, N/m, N m/m (moment about the ac)
  double cl = 0.0, cd = 0.0, cm = 0.0;
};

/// `coeffs(alpha, mach, cl, cd, cm)` gives the airfoil coefficients.
template <class Coefficients>
SectionAirloads sectionAirloads(const Eigen::Vector3d& w, double rho, double sound, double chord, double y_ac,
                                double tip_loss, const Coefficients& coeffs, double pitch_rate = 0.0) {
  SectionAirloads s;
  const double U = std::hypot(w(1), w(2));
  s.U = U;
  if (U < 1e-12) return s;
  s.alpha = std::atan2(w(2), -w(1));
  s.mach = U / sound;
  const bool rate = pitch_rate != 0.0 && w(1) < 0.0;
  const double qc = rate ? pitch_rate * chord / U : 0.0;  // q c / U
  if (rate) s.alpha += pitch_rate * (0.5 * chord - y_ac) / U;
  coeffs(s.alpha, s.mach, s.cl, s.cd, s.cm);
  s.cm -= 0.25 * M_PI * qc;
  const double q = 0.5 * rho * U * U * chord;
  s.lift = q * s.cl * tip_loss;
  s.drag = q * s.cd;
  s.moment = q * chord * s.cm * tip_loss;
  const Eigen::Vector3d l(0.0, w(2) / U, -w(1) / U), d(0.0, w(1) / U, w(2) / U);
  s.force_B = s.lift * l + s.drag * d;
  // non-circulatory normal force along the section normal B3, its moment about the ac is in Δc_m above
  const Eigen::Vector3d n_force(0.0, 0.0, q * 0.5 * M_PI * qc * tip_loss);
  s.force_B += n_force;
  s.moment_B = Eigen::Vector3d(s.moment, 0.0, 0.0) + Eigen::Vector3d(0.0, y_ac, 0.0).cross(s.force_B);
  return s;
}

/// Prandtl tip loss F = (2/π) arccos(exp(−(N/2)(1 − r̄)/φ)), φ the inflow angle (≥ a small floor).
inline double prandtlTipLoss(int blades, double r_over_R, double phi) {
  const double f = 0.5 * blades * (1.0 - r_over_R) / std::max(std::abs(phi), 1e-6);
  return (2.0 / M_PI) * std::acos(std::clamp(std::exp(-f), 0.0, 1.0));
}

}  // namespace rotorsim
