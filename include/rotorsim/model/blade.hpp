// A blade as a user describes it: where the beam starts, its length and mesh, the section and pretwist
// station tables (model/section_properties.hpp).
#pragma once
#include <vector>

#include "rotorsim/model/section_properties.hpp"

namespace rotorsim {

/// The default discretization of a blade, chosen by the work–precision measurement (docs/theory.md,
/// "Default discretization and integrator"): 3 elements of order 4.
inline constexpr int kDefaultBladeElements = 3;
inline constexpr int kDefaultElementOrder = 4;

/// Structural damping of the beam: Kelvin–Voigt, stiffness proportional (docs/theory.md, "Structural
/// damping"). The equilibrium rows take the total resultant (F, M) + D S (Ḟ, Ṁ), D = diag(√μ) K diag(√μ).
struct StructuralDampingSpec {
  /// μ (s) per strain component [axial, shear2, shear3, torsion, bend2, bend3]; all 0: no damping.
  Eigen::Matrix<double, 6, 1> mu_s = Eigen::Matrix<double, 6, 1>::Zero();
  /// The modal target μ came from (case key damping_ratio with mode or frequency_hz), for the echo; with
  /// Target::Mode, μ is resolved from the damped modes about the steady state before an analysis runs.
  enum class Target { None, Mode, Frequency };
  Target target = Target::None;
  double damping_ratio = 0.0;
  int mode = 0;
  double frequency_hz = 0.0;
  bool resolved = true;  // false: Target::Mode still to be resolved (mu_s not yet set)
  bool damped() const { return (mu_s.array() != 0.0).any(); }
};

struct BladeSpec {
  double root_radius_m = 0.0;  // where the beam starts (distance from the rotation axis)
  double length_m = 1.0;       // beam length, root attachment to tip
  // The mesh: `elements` elements of polynomial order `order` (structure/beam_element_basis.hpp; order 1 is
  // the seed's element). 0 = not given: neither given, the default discretization; only `elements` given,
  // order 1 (a mesh chosen as in release 0.1 keeps the seed's element); only `order` given, the default
  // element count.
  int elements = 0;
  int order = 0;
  std::vector<SectionStation> sections;  // sorted by r_m; linear interpolation, held at the ends
  std::vector<TwistStation> twist;       // sorted by r_m; empty = no pretwist
  StructuralDampingSpec structural_damping;
};

/// The discretization a blade resolves to (the rules above).
struct BladeDiscretization {
  int elements = kDefaultBladeElements, order = kDefaultElementOrder;
};
inline BladeDiscretization bladeDiscretization(const BladeSpec& b) {
  BladeDiscretization d;
  if (b.elements > 0) {
    d.elements = b.elements;
    d.order = b.order > 0 ? b.order : 1;
  } else if (b.order > 0) {
    d.order = b.order;
  }
  return d;
}

}  // namespace rotorsim
