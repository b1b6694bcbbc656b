// PitchLink and its swashplate drive (seed §III, eqs. 13–16). The link runs from the horn point P (on the
// blade cuff, outboard of the pitch bearing) to C on the rigid rotating swashplate. With A′C′ = r_P − C:
//   E = |A′C′| − l_pl,  Ė = e · (ṙ_P − Ċ),  e = A′C′/|A′C′|,  link tension T = k_pl E + c_pl Ė,
// and the link pulls the horn with −T e (tension positive). The lower end moves vertically:
//   C(t) = C0 + Δz(t) a3,
// either from pitch controls θ_c(ψ_C) = θ0 + θ1c cos ψ_C + θ1s sin ψ_C converted through the nominal linkage
// (Δz = vertical displacement of P when the blade is pitched rigidly by θ_c about the pitch axis, so a rigid
// link gives exactly θ_c when the blade does not flap or lag; flapping lifts the horn by about h sin θ cos β,
// so a rigid link then holds θ ≈ asin(sin θ_c / cos β), plus the kinematic pitch–flap coupling of a horn
// point off the flap axis), or from the swashplate's height and tilts: Δz = h + r_C (α_c cos ψ_C + α_s sin
// ψ_C). ψ_C = ψ_m + phase is the azimuth of the lower end.
#pragma once
#include <Eigen/Geometry>
#include <cmath>

#include "rotorsim/hub/hinge_chain.hpp"

namespace rotorsim {

struct PitchLinkDrive {
  enum class Mode { Controls, Swashplate };
  Mode mode = Mode::Controls;
  Eigen::Vector3d C0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d horn_arm = Eigen::Vector3d::Zero();     // X_P − p_pitch (undeformed)
  Eigen::Vector3d pitch_axis = Eigen::Vector3d::UnitX();  // n_pitch (undeformed)
  double phase = 0.0;
  double theta0 = 0.0, theta1c = 0.0, theta1s = 0.0;
  double height = 0.0, tilt_c = 0.0, tilt_s = 0.0;

  /// Commanded pitch at lower-end azimuth ψ_C.
  double commandedPitch(double psi_c) const {
    return theta0 + theta1c * std::cos(psi_c) + theta1s * std::sin(psi_c);
  }
  /// Lower end position and velocity for blade azimuth ψ_m and spin rate Ω.
  void lowerEnd(double psi_m, double omega, Eigen::Vector3d& C, Eigen::Vector3d& Cdot) const {
    const double pc = psi_m + phase;
    double dz, dz_dpsi;
    if (mode == Mode::Controls) {
      const double th = commandedPitch(pc);
      const double dth = -theta1c * std::sin(pc) + theta1s * std::cos(pc);
      const Eigen::Matrix3d R = axisRotation<double>(pitch_axis, th);
      dz = (R * horn_arm - horn_arm)(2);
      dz_dpsi = (pitch_axis.cross(R * horn_arm))(2) * dth;
    } else {
      const double rc = std::hypot(C0(0), C0(1));
      dz = height + rc * (tilt_c * std::cos(pc) + tilt_s * std::sin(pc));
      dz_dpsi = rc * (-tilt_c * std::sin(pc) + tilt_s * std::cos(pc));
    }
    C = C0 + dz * Eigen::Vector3d::UnitZ();
    Cdot = (dz_dpsi * omega) * Eigen::Vector3d::UnitZ();
  }
  /// Radius of the lower end's circle about the shaft.
  double lowerEndRadius() const { return std::hypot(C0(0), C0(1)); }
  /// g(ψ_C) = ∂Δz/∂s: vertical travel of the lower end per unit plate heave and tilts s = (h, α_c, α_s).
  Eigen::Vector3d plateGradient(double psi_m) const {
    const double pc = psi_m + phase, rc = lowerEndRadius();
    return Eigen::Vector3d(1.0, rc * std::cos(pc), rc * std::sin(pc));
  }
  /// Lower end on a swashplate whose heave and tilts are unknowns s (rotor level, control/servo_swashplate):
  /// Δz = g(ψ_C)·s as in the swashplate form, Δż = g·ṡ + Ω (dg/dψ)·s. Templated for AD.
  template <class T>
  void lowerEndOnPlate(double psi_m, double omega, const Vec3<T>& s, const Vec3<T>& sdot, Vec3<T>& C,
                       Vec3<T>& Cdot) const {
    const double pc = psi_m + phase, rc = lowerEndRadius();
    const double cp = std::cos(pc), sp = std::sin(pc);
    const T dz = s(0) + rc * (s(1) * cp + s(2) * sp);
    const T dz_dpsi = rc * (-s(1) * sp + s(2) * cp);
    C = C0.cast<T>();
    C(2) += dz;
    Cdot.setZero();
    Cdot(2) = sdot(0) + rc * (sdot(1) * cp + sdot(2) * sp) + dz_dpsi * omega;
  }
};

}  // namespace rotorsim
