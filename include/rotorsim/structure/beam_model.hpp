// The immutable beam model: a uniform mesh of N elements of order p along a1 (rotated by the precone)
// (structure/beam_element_basis.hpp). Each element carries p Gauss points; each point has the section there
// (compliance S, mass M and its inverse), its undeformed frame C^{ab} (pretwist about a1) and position r0.
// Order 1 is the seed's element (one point, the element centre).
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "rotorsim/model/blade.hpp"
#include "rotorsim/structure/beam_element_basis.hpp"

namespace rotorsim {

/// A Gauss point of an element: where the beam's states live and its equations are sampled.
struct BeamPointProps {
  int element = 0;      // the element it belongs to
  int local = 0;        // its index g within the element
  double xi = 0.5;      // local coordinate in [0, 1]
  double weight = 1.0;  // Gauss weight w_g (Σ_g w_g = 1 per element)
  double h = 0.0;       // length of its element
  double length = 0.0;  // span it represents, w_g h
  double x = 0.0;       // beam coordinate (from the root)
  double r = 0.0;       // radial station (root_radius + x)
  Eigen::Vector3d r0;   // undeformed position in frame a
  Eigen::Matrix3d Cab;  // undeformed section frame b, components in a
  Matrix6d S;           // compliance: [γ; κ] = S [F; M]
  Matrix6d Mass;        // [P; H] = Mass [V; Ω]
  Matrix6d Minv;        // [V; Ω] = Minv [P; H]
  // Structural damping: the equilibrium rows take (F, M)_total = (F, M) + DS (Ḟ, Ṁ), DS = D S,
  // D = diag(√μ) K diag(√μ) (μ I for a scalar μ). Only where `damped`.
  bool damped = false;
  Matrix6d DS = Matrix6d::Zero();
};

/// An element: its span, order and where its points and test functions start.
struct BeamElementSpan {
  double x_left = 0.0, h = 0.0;
  double x_centre = 0.0, r_centre = 0.0;
  int order = 1;
  int first_point = 0;  // its points are first_point .. first_point + order − 1; its test functions
                        // first_point .. first_point + order (the last is the next element's first)
  const BeamElementBasis* basis = nullptr;
};

struct BeamModel {
  int n = 0;  // elements
  double root_radius = 0.0;
  double length = 0.0;
  std::vector<BeamElementSpan> el;
  std::vector<BeamPointProps> pt;  // all Gauss points, root to tip
  std::vector<double> node_x;      // beam coordinate of the element ends, size n + 1
  Eigen::Matrix3d Cab_root = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Cab_tip = Eigen::Matrix3d::Identity();
  Eigen::Vector3d root_point = Eigen::Vector3d::Zero();  // undeformed beam root, frame a
  double precone = 0.0;
  double max_bending_stiffness = 0.0;  // for residual scaling
  double max_mass_per_length = 0.0;
  std::vector<TwistStation> twist;  // the pretwist table (frames at any station)
  int max_order = 1;
  bool damped = false;  // structural damping at any point (F, M are then differential unknowns there)

  int points() const { return static_cast<int>(pt.size()); }
  /// Test functions (weak-form nodes): element ends and interior ones, points() + 1.
  int tests() const { return points() + 1; }
  /// Element containing beam coordinate x and the local coordinate ξ ∈ [0, 1].
  void locate(double x, int& element, double& xi) const;
  /// Undeformed section frame C^{ab} and position at beam coordinate x.
  Eigen::Matrix3d sectionFrame(double x) const;
  Eigen::Vector3d sectionPosition(double x) const;
};

/// Pretwist at radial station r (linear interpolation of the twist table; 0 if none).
double twistAt(const std::vector<TwistStation>& twist, double r);
inline double twistAt(const BladeSpec& blade, double r) { return twistAt(blade.twist, r); }
/// C^{ab} for pretwist β: rotation about a1 by β (nose up: a2 toward a3).
Eigen::Matrix3d twistFrame(double beta);
/// Section properties at radial station r: compliance and mass interpolated linearly between stations.
void sectionAt(const BladeSpec& blade, double r, Matrix6d& S, Matrix6d& M);
/// The damping map DS = diag(√μ) K diag(√μ) S of a section with compliance S (K = S⁻¹): μ I when all μ
/// are equal, else diag(√μ) S⁻¹ (diag(√μ) S) by LU.
Matrix6d dampingMap(const Eigen::Matrix<double, 6, 1>& mu, const Matrix6d& S);

/// Precone β_p rotates the undeformed blade about −a2 (tip up) at the hub centre.
BeamModel buildBeamModel(const BladeSpec& blade, double precone_rad = 0.0);
/// The precone rotation: about −a2 by β_p.
Eigen::Matrix3d preconeRotation(double precone_rad);

}  // namespace rotorsim
