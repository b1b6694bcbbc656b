// Applied loads of a case: point forces and moments (tip, root or any station) and distributed loads per
// unit length from a table over r and ψ; dead (frame a) or follower (frame B), each with a time function.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "rotorsim/math/time_function.hpp"

namespace rotorsim {

enum class LoadFrame { A, B };  // A: dead (hub rotating frame a), B: follower (deformed section frame)

struct PointLoad {
  enum class At { Tip, Root, Station };
  At at = At::Tip;
  double r_m = 0.0;  // for Station: radial station from the rotation axis
  LoadFrame frame = LoadFrame::A;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();
  TimeFunction time_function;
};

/// Distributed loads per unit length from a table over r (and optionally azimuth psi):
/// values[(ir * npsi + ipsi)] = [fx fy fz mx my mz] (N/m, N m/m), bilinear interpolation,
/// periodic in psi. psi_rad empty means no azimuth dependence.
struct DistributedLoad {
  std::string file;  // where the table came from (for messages and run.yaml); empty when built in code
  LoadFrame frame = LoadFrame::A;
  std::vector<double> r_m;
  std::vector<double> psi_rad;
  std::vector<Eigen::Matrix<double, 6, 1>> values;
  TimeFunction time_function;
};

}  // namespace rotorsim
