// Helpers that build uniform blades and systems directly (without a case file) for unit/verification tests.
#pragma once
#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/io/case_spec.hpp"
#include "rotorsim/solve/newton.hpp"
#include "rotorsim/solve/steady_solver.hpp"

namespace rotorsim::testing {

// diagonalSection (a 6×6 diagonal stiffness and lumped mass) is the library's: model/section_properties.hpp.

/// The seed's Table 1 section: μ = 0.2 kg/m, i = (1e-4, 1e-6, 1e-4), K = (1e6, 1e20, 1e20, 50, 50, 1000).
inline SectionStation seedSection(double r) {
  Eigen::Matrix<double, 6, 1> k;
  k << 1e6, 1e20, 1e20, 50, 50, 1000;
  return diagonalSection(r, k, 0.2, Eigen::Vector3d(1e-4, 1e-6, 1e-4));
}

inline BladeSpec uniformBlade(double length, int elements, const SectionStation& s,
                              double root_radius = 0.0) {
  BladeSpec b;
  b.root_radius_m = root_radius;
  b.length_m = length;
  b.elements = elements;
  SectionStation a = s, z = s;
  a.r_m = root_radius;
  z.r_m = root_radius + length;
  b.sections = {a, z};
  return b;
}

inline PointLoad tipLoad(const Eigen::Vector3d& f, const Eigen::Vector3d& m, LoadFrame frame = LoadFrame::A) {
  PointLoad p;
  p.at = PointLoad::At::Tip;
  p.frame = frame;
  p.force_N = f;
  p.moment_Nm = m;
  return p;
}

}  // namespace rotorsim::testing

namespace rotorsim::testing {

struct StaticSolution {
  Eigen::VectorXd x;
  SteadyResult result;
};

/// Steady solve of `sys` from its undeformed state with automatic load stepping.
inline StaticSolution solveStatic(BeamSystem& sys, bool use_umfpack = false) {
  auto lin = use_umfpack ? makeUmfpackSolver() : makeKluSolver();
  NewtonSolver newton(sys, *lin, NewtonOptions{});
  StaticSolution s;
  s.x = sys.undeformedState(0.0);
  s.result = solveSteady(sys, newton, 0.0, s.x, SteadyOptions{});
  return s;
}

inline Eigen::Matrix<double, 6, 1> diag6(double k1, double k2, double k3, double k4, double k5, double k6) {
  return (Eigen::Matrix<double, 6, 1>() << k1, k2, k3, k4, k5, k6).finished();
}

/// Observed order of convergence from three solutions on meshes h, h/2, h/4.
inline double observedOrder(double q1, double q2, double q3) {
  return std::log2(std::abs(q1 - q2) / std::abs(q2 - q3));
}

}  // namespace rotorsim::testing
