// The rotor as a user describes it: blades, spin, hub (clamped or articulated), control system,
// aerodynamics and inflow. Plain values in SI; io fills them from a case file, or a program sets them.
#pragma once
#include <vector>

#include "rotorsim/math/time_function.hpp"
#include "rotorsim/model/aerodynamics.hpp"
#include "rotorsim/model/blade.hpp"
#include "rotorsim/model/control_system.hpp"
#include "rotorsim/model/hinge.hpp"

namespace rotorsim {

struct RotorSpec {
  int blades = 1;
  double omega_rad_s = 0.0;
  bool clockwise = false;            // rotation: cw mirrors the fixed-frame y axis only
  TimeFunction omega_time_function;  // Omega(t) = omega_rad_s * g(t) (spin-up); constant 1 by default
  enum class Root { Clamped, Articulated };
  Root root = Root::Clamped;
  double precone_rad = 0.0;
  std::vector<HingeSpec> hinges;  // articulated: from the hub outwards, at most one of each type
  ControlSpec control;
  AeroSpec aero;
  InflowSpec inflow;
  double radius_m = 0.0;  // hub centre to tip (root radius + length)
  BladeSpec blade;
};

}  // namespace rotorsim
