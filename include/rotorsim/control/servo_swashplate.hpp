// ServoSwashplate: the elastic non-rotating swashplate on three servo actuators (the seed's control system
// with its fixed-frame flexibility). The plate is a rigid body with three unknowns s = (h, α_c, α_s):
// heave and the two tilts in frame H (CONVENTIONS.md), so that the plate point at azimuth ψ (from x aft
// toward y) rises by
//   Δz(ψ) = h + r (α_c cos ψ + α_s sin ψ)        (small tilts: the same kinematics as the swashplate form
//                                                   of the pitch-link drive, control/pitch_link.hpp)
// The rotating ring rides on it rigidly, so pitch link m's lower end C_m at radius r_C and azimuth ψ_C,m
// (its blade's azimuth + phase) rises by g_m·s, g_m = (1, r_C cos ψ_C,m, r_C sin ψ_C,m).
// Servo j stands at azimuth φ_j, radius r_s, and connects to the plate point G_j·s, G_j = (1, r_s cos φ_j,
// r_s sin φ_j). It is a spring k_s and a damper c_s in parallel, in series with an actuator of commanded
// length: its elastic extension is ε_j = G_j s − ℓ_j(t), and it pushes the plate up with f_j = −k_s ε_j −
// c_s ε̇_j, where ℓ_j = G_j s* is the command that puts a rigid plate at the commanded heave and tilts s*
// (the swashplate form of the controls, turned by trim like the prescribed plate). The command rate is not
// fed to the damper (commands change slowly: trim blends them over a revolution): ε̇_j = G_j ṡ.
// Equilibrium of the massless plate, by virtual work (δC_m,z = g_m·δs; the link pulls C toward its horn
// point with T_m e_m, e_m the link's unit vector from C to P; horizontal loads go to the plate's guide):
//   Gᵀ (k_s (G s − G s*) + c_s G ṡ) − Σ_m T_m e_m,z g_m = 0,
// i.e. K (s − s*) + C ṡ = Q with K = k_s GᵀG, C = c_s GᵀG, Q = Σ_m T_m e_m,z g_m. With three servos
// 120° apart GᵀG = diag(3, 3r_s²/2, 3r_s²/2). As k_s → ∞, s → s*: the prescribed swashplate.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace rotorsim {

struct ServoSwashplate {
  double radius = 0.0;                           // r_s (m)
  std::array<double, 3> azimuth{0.0, 0.0, 0.0};  // φ_j (rad), frame H, from x aft toward y
  double stiffness = 0.0;                        // k_s (N/m)
  double damping = 0.0;                          // c_s (N s/m)

  /// Rows G_j: vertical travel of servo j's plate point per unit (h, α_c, α_s).
  Eigen::Matrix3d geometry() const {
    Eigen::Matrix3d G;
    for (int j = 0; j < 3; ++j)
      G.row(j) << 1.0, radius * std::cos(azimuth[static_cast<std::size_t>(j)]),
          radius * std::sin(azimuth[static_cast<std::size_t>(j)]);
    return G;
  }
  /// Commanded servo lengths ℓ = G s* (relative to the unstressed servos at s* = 0).
  Eigen::Vector3d commandedLengths(const Eigen::Vector3d& s_cmd) const { return geometry() * s_cmd; }
  /// Force of each servo on the plate (up positive) at plate state s, ṡ and command s*.
  Eigen::Vector3d servoForces(const Eigen::Vector3d& s, const Eigen::Vector3d& sdot,
                              const Eigen::Vector3d& s_cmd) const {
    const Eigen::Matrix3d G = geometry();
    return -stiffness * (G * s - G * s_cmd) - damping * (G * sdot);
  }
  /// Residual of the plate's equilibrium, K (s − s*) + C ṡ − Q (rows: heave force, α_c and α_s moments).
  Eigen::Vector3d residual(const Eigen::Vector3d& s, const Eigen::Vector3d& sdot,
                           const Eigen::Vector3d& s_cmd, const Eigen::Vector3d& Q) const {
    return -geometry().transpose() * servoForces(s, sdot, s_cmd) - Q;
  }
  /// K = k_s GᵀG and C = c_s GᵀG.
  Eigen::Matrix3d stiffnessMatrix() const { return stiffness * geometry().transpose() * geometry(); }
  Eigen::Matrix3d dampingMatrix() const { return damping * geometry().transpose() * geometry(); }
};

}  // namespace rotorsim
