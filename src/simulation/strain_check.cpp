#include "rotorsim/simulation/strain_check.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace rotorsim {

double StrainCheck::check(const MultiBladeSystem& sys, double t, const Eigen::VectorXd& x) {
  double largest = 0.0;
  for (int m = 0; m < sys.blades(); ++m) {
    const BeamSystem& b = sys.blade(m);
    const BeamModel& model = b.model();
    const int o = sys.offset(m);
    for (int i = 0; i < b.points(); ++i) {
      const BeamPointProps& q = model.pt[static_cast<std::size_t>(i)];
      Eigen::Matrix<double, 6, 1> fm;
      fm << x.segment<3>(o + BeamSystem::pointState(i, 2)), x.segment<3>(o + BeamSystem::pointState(i, 3));
      // γ = rows 0..2 of S [F; M] (κ, rows 3..5, is not limited: a rotation is exact in this beam)
      const Eigen::Vector3d gamma = q.S.topRows<3>() * fm;
      for (int k = 0; k < 3; ++k) {
        double v = std::abs(gamma(k));
        if (!std::isfinite(v)) v = std::numeric_limits<double>::infinity();
        if (v > largest) largest = v;
        if (!worst_.valid || v > worst_.value) {
          worst_.value = v;
          worst_.signed_value = gamma(k);
          worst_.blade = m + 1;
          worst_.element = q.element + 1;
          worst_.r_m = q.r;
          worst_.time_s = t;
          worst_.component = k;
          worst_.valid = true;
        }
      }
    }
  }
  return largest;
}

std::string StrainCheck::describe(const StrainSample& s) {
  static const char* kind[3] = {"axial strain gamma11", "shear strain 2 gamma12", "shear strain 2 gamma13"};
  char b[200];
  std::snprintf(b, sizeof b, "%s = %.6g at blade %d, element %d (r = %.6g m), t = %.6g s", kind[s.component],
                s.signed_value, s.blade, s.element, s.r_m, s.time_s);
  return b;
}

}  // namespace rotorsim
