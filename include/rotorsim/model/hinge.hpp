// One hinge of an articulated root (rotor.root.hinges, from the hub outwards).
#pragma once

namespace rotorsim {

struct HingeSpec {
  enum class Type { Flap, Lag, Pitch };
  Type type = Type::Flap;
  double radius_m = 0.0;  // distance of the hinge from the rotation axis (along the arm)
  double spring_Nm_per_rad = 0.0;
  double damper_Nms_per_rad = 0.0;
  double delta3_rad = 0.0;  // flap hinge only: pitch–flap coupling, δ3 > 0 pitch down for flap up
};

}  // namespace rotorsim
