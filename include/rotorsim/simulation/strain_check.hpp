// StrainCheck: is the answer inside the small-strain theory the beam rests on? (docs/theory.md, "Validity
// checks"). The intrinsic beam is geometrically exact in the rotations but linear-elastic in the generalised
// strains: [γ; κ] = S [F; M] (S the section compliance), with the cross-section taken as rigid in its plane.
// That constitutive law is a small-strain one: at axial or shear strains of a few percent a real section has
// left it (and stiff blades fail far earlier). After each accepted solution the check takes the largest of
// |γ11| (axial) and |2γ12|, |2γ13| (transverse shear) over every point of every blade, and remembers the
// worst (blade, element, r, time, component, value). Allocation-free: a 6×6 product per point.
#pragma once
#include <Eigen/Dense>
#include <string>

#include "rotorsim/assembly/multi_blade_system.hpp"

namespace rotorsim {

struct StrainSample {
  double value = 0.0;         // |γ_k|, the largest over the points and components
  double signed_value = 0.0;  // γ_k itself (< 0: compression)
  int blade = 0;              // 1-based
  int element = 0;            // 1-based
  double r_m = 0.0;           // radial station of the point
  double time_s = 0.0;
  int component = 0;  // 0 axial γ11, 1 shear 2γ12, 2 shear 2γ13
  bool valid = false;
};

class StrainCheck {
public:
  /// |γ| at or beyond this (100%) fails a run whatever analysis.checks.strict says.
  static constexpr double kMeaningless = 1.0;
  /// The largest axial/shear strain of state x at time t (also kept as worst() if it is the largest yet).
  /// A non-finite strain counts as +inf (the solve checks should have refused such a state).
  double check(const MultiBladeSystem& sys, double t, const Eigen::VectorXd& x);
  const StrainSample& worst() const { return worst_; }
  /// "axial strain 3.2 at blade 1, element 10 (r = 1.02 m), t = 0.1 s"
  static std::string describe(const StrainSample& s);

private:
  StrainSample worst_;
};

}  // namespace rotorsim
