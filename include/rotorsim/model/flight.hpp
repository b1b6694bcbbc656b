// The flight condition: the wind-tunnel state of the rotor (shaft fixed).
#pragma once

namespace rotorsim {

struct FlightSpec {
  double air_density_kg_m3 = 1.225;
  double speed_of_sound_m_s = 340.3;
  double advance_ratio = 0.0;       // μ = V cos αs / (ΩR)
  double shaft_angle_rad = 0.0;     // positive aft
  double climb_inflow_ratio = 0.0;  // λ_c = V_climb/(ΩR), positive up the shaft (axial climb)
};

}  // namespace rotorsim
