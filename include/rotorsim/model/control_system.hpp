// The control system as a user describes it (seed eqs. 13–16): rigid pitch horn, elastic pitch link, rigid
// rotating swashplate driven by pitch controls or by its height and tilts.
#pragma once
#include <Eigen/Dense>
#include <array>

namespace rotorsim {

struct ControlSpec {
  bool enabled = false;
  Eigen::Vector3d horn_attach_m =
      Eigen::Vector3d::Zero();  // P relative to the pitch bearing, frame a, zero pitch
  Eigen::Vector3d link_lower_end_m = Eigen::Vector3d::Zero();  // C at zero controls, frame a (absolute)
  double link_stiffness_N_m = 0.0;
  double link_damping_Ns_m = 0.0;
  double link_length_m = -1.0;        // undeformed length; < 0: |P − C| at zero controls (unstressed)
  double swashplate_phase_rad = 0.0;  // azimuth of the link's lower end relative to its blade
  enum class Mode { Controls, Swashplate };
  Mode mode = Mode::Controls;
  double collective_rad = 0.0, cyclic_cos_rad = 0.0, cyclic_sin_rad = 0.0;  // θ0, θ1c, θ1s
  double height_m = 0.0, tilt_cos_rad = 0.0, tilt_sin_rad = 0.0;            // swashplate form
  // swashplate.servos: the elastic non-rotating swashplate on three servos (control/servo_swashplate.hpp);
  // absent: the prescribed (rigid) swashplate. Needs the swashplate form of the controls.
  bool servos = false;
  double servo_radius_m = 0.0, servo_stiffness_N_m = 0.0, servo_damping_Ns_m = 0.0;
  std::array<double, 3> servo_azimuths_rad{0.0, 0.0, 0.0};
};

}  // namespace rotorsim
