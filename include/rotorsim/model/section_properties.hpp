// Sectional properties of a blade (CONVENTIONS.md, Hodges/VABS order) and their construction from the forms
// a user gives: a 6×6 diagonal, full 6×6 stiffness or compliance, or engineering properties; the mass matrix
// from mass per length, inertia and centre-of-mass offset, or a full 6×6.
#pragma once
#include <Eigen/Dense>

namespace rotorsim {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Sectional properties at one radial station, Hodges/VABS order (CONVENTIONS.md).
struct SectionStation {
  double r_m = 0.0;     // radial station, from the rotation axis (hub centre)
  Matrix6d stiffness;   // K: [F1 F2 F3 M1 M2 M3] = K [g11 2g12 2g13 k1 k2 k3]
  Matrix6d compliance;  // S = K^-1, built exactly where the input allows (diagonal / engineering form)
  Matrix6d mass;        // [[mu I, -mu xi~], [mu xi~, i]] about the reference line
};

/// Default shear stiffness GA (N): effectively shear-rigid (its compliance is 1e-20).
inline constexpr double kRigidShearStiffness = 1.0e20;

/// Engineering stiffness of a section: EA, GJ, EI about axis 2 (flap) and 3 (lag), shear stiffnesses, and
/// the tension and shear centres (x2, x3) relative to the reference line, positive toward the leading edge.
struct EngineeringStiffness {
  double EA_N = 0, GJ_Nm2 = 0, EI_flap_Nm2 = 0, EI_lag_Nm2 = 0;
  double GA_chord_N = kRigidShearStiffness, GA_flap_N = kRigidShearStiffness;
  Eigen::Vector2d tension_centre_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d shear_centre_m = Eigen::Vector2d::Zero();
};

/// K = diag(k), S = diag(1/k) (exact compliance).
void setDiagonalStiffness(SectionStation& s, const Eigen::Matrix<double, 6, 1>& k);
/// K and S from engineering properties: with the offset map T (e_loc = T e_ref; T − I nilpotent, so
/// T⁻¹ = 2I − T), K = Tᵀ D T and S = T⁻¹ D⁻¹ T⁻ᵀ, D = diag(EA, GA_chord, GA_flap, GJ, EI_flap, EI_lag).
void setEngineeringStiffness(SectionStation& s, const EngineeringStiffness& e);
/// Mass matrix [[μΔ, −μ ξ̃], [μ ξ̃, i]] with ξ = (0, x2, x3); `about_cg`: i is given about the centre of mass
/// and moved to the reference line by the parallel-axis theorem, i_ref = i_cg + μ(|ξ|²Δ − ξξᵀ).
void setLumpedMass(SectionStation& s, double mass_per_length_kg_m, const Eigen::Vector3d& inertia_diag_kg_m,
                   const Eigen::Vector2d& cg_offset_m = Eigen::Vector2d::Zero(), bool about_cg = false);

/// A station with diagonal stiffness and lumped mass (the form of the seed's Table 1).
SectionStation diagonalSection(double r_m, const Eigen::Matrix<double, 6, 1>& stiffness_diag,
                               double mass_per_length_kg_m, const Eigen::Vector3d& inertia_diag_kg_m,
                               const Eigen::Vector2d& cg_offset_m = Eigen::Vector2d::Zero());

struct TwistStation {
  double r_m = 0.0;
  double twist_rad = 0.0;  // pretwist, nose up positive (rotation about a1)
};

}  // namespace rotorsim
