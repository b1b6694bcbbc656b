// A blade as a user describes it: where the beam starts, its length and mesh, the section and pretwist
// station tables (model/section_properties.hpp).
#pragma once
#include <vector>

#include "rotorsim/model/section_properties.hpp"

namespace rotorsim {

struct BladeSpec {
  double root_radius_m = 0.0;  // where the beam starts (distance from the rotation axis)
  double length_m = 1.0;       // beam length, root attachment to tip
  int elements = 10;
  int order =
      1;  // polynomial order of the elements (1: the seed's element; structure/beam_element_basis.hpp)
  std::vector<SectionStation> sections;  // sorted by r_m; linear interpolation, held at the ends
  std::vector<TwistStation> twist;       // sorted by r_m; empty = no pretwist
};

}  // namespace rotorsim
