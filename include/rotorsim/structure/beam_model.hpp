// The immutable beam model: uniform mesh of N elements along a1 (rotated by the precone), element-centre
// properties (compliance S, mass M and its inverse), the undeformed section frames C^{ab} (pretwist about a1)
// and positions r0.
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "rotorsim/model/blade.hpp"

namespace rotorsim {

struct BeamElementProps {
  double h = 0.0;         // element length ΔL
  double x_centre = 0.0;  // beam coordinate of the centre (from the root)
  double r_centre = 0.0;  // radial station of the centre (root_radius + x)
  Eigen::Vector3d r0;     // undeformed position of the centre in frame a
  Eigen::Matrix3d Cab;    // undeformed section frame b at the centre, components in a
  Matrix6d S;             // compliance: [γ; κ] = S [F; M]
  Matrix6d Mass;          // [P; H] = Mass [V; Ω]
  Matrix6d Minv;          // [V; Ω] = Minv [P; H]
};

struct BeamModel {
  int n = 0;
  double root_radius = 0.0;
  double length = 0.0;
  std::vector<BeamElementProps> el;
  std::vector<double> node_x;  // beam coordinate of the nodes, size n + 1
  Eigen::Matrix3d Cab_root = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Cab_tip = Eigen::Matrix3d::Identity();
  Eigen::Vector3d root_point = Eigen::Vector3d::Zero();  // undeformed beam root, frame a
  double precone = 0.0;
  double max_bending_stiffness = 0.0;  // for residual scaling
  double max_mass_per_length = 0.0;

  /// Element containing beam coordinate x and the local coordinate ξ ∈ [0, 1].
  void locate(double x, int& element, double& xi) const;
};

/// Pretwist at radial station r (linear interpolation of the twist table; 0 if none).
double twistAt(const BladeSpec& blade, double r);
/// C^{ab} for pretwist β: rotation about a1 by β (nose up: a2 toward a3).
Eigen::Matrix3d twistFrame(double beta);
/// Section properties at radial station r: compliance and mass interpolated linearly between stations.
void sectionAt(const BladeSpec& blade, double r, Matrix6d& S, Matrix6d& M);

/// Precone β_p rotates the undeformed blade about −a2 (tip up) at the hub centre.
BeamModel buildBeamModel(const BladeSpec& blade, double precone_rad = 0.0);
/// The precone rotation: about −a2 by β_p.
Eigen::Matrix3d preconeRotation(double precone_rad);

}  // namespace rotorsim
