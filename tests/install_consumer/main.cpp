// Uses the installed rotorsim package (tests/install_consumer) through its public API only: a cantilever
// built in code (the seed's Table 1 section, L = 1 m, not spinning) under a small dead tip force P a3,
// solved by RotorAnalysis::steady(); the root loads must be the statics' F3 = P, M2 = −P L (to 1e-6 of
// P L: the deflection, 1e-4 L, tilts the force arm by less than that).
#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <iostream>

#include "rotorsim/simulation/rotor_analysis.hpp"

int main() {
  using namespace rotorsim;
  if (std::strcmp(ROTORSIM_VERSION, ROTORSIM_EXPECTED_VERSION) != 0) {
    std::cerr << "rotorsim_consumer: unexpected version " << ROTORSIM_VERSION << "\n";
    return 1;
  }
  RotorModel m;
  m.rotor.blade.length_m = 1.0;
  m.rotor.blade.elements = 10;
  const Eigen::Matrix<double, 6, 1> K =
      (Eigen::Matrix<double, 6, 1>() << 1e6, 1e20, 1e20, 50, 50, 1000).finished();
  m.rotor.blade.sections = {diagonalSection(0.0, K, 0.2, {1e-4, 1e-6, 1e-4})};
  const double P = 0.01;
  PointLoad tip;
  tip.force_N = {0.0, 0.0, P};
  m.point_loads = {tip};
  m.resolve();
  AnalysisSettings s;
  s.analysis.type = AnalysisSpec::Type::Static;
  const AnalysisResult r = RotorAnalysis(m, s).steady();
  if (!r.ok) {
    std::cerr << "rotorsim_consumer: steady solve failed: " << r.reason << "\n";
    return 1;
  }
  const ChannelTable& root = r["root_loads"];
  const double F3 = root.at(0, "F3_N"), M2 = root.at(0, "M2_Nm");
  if (std::abs(F3 - P) > 1e-6 * P || std::abs(M2 + P * 1.0) > 1e-6 * P) {
    std::cerr << "rotorsim_consumer: root loads F3 = " << F3 << " N, M2 = " << M2 << " N m (expected " << P
              << ", " << -P << ")\n";
    return 1;
  }
  std::cout << "rotorsim_consumer: linked rotorsim " << ROTORSIM_VERSION << "; root F3 = " << F3
            << " N, M2 = " << M2 << " N m\n";
  return 0;
}
