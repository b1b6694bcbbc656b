// flight: air, advance ratio or speed, shaft angle, climb.
#include "case_reader_detail.hpp"

#include <cmath>

namespace rotorsim::case_reader_detail {

void Reader::readFlight(const MapView& top, CaseSpec& c) const {
  if (const Tree* n = top.get("flight")) {
    const MapView f = map(*n, "flight",
                          {"air_density_kg_m3", "speed_of_sound_m_s", "advance_ratio", "speed_m_s",
                           "shaft_angle_deg", "climb_speed_m_s"});
    FlightSpec& fl = c.flight;
    fl.air_density_kg_m3 = numberOr(f, "air_density_kg_m3", fl.air_density_kg_m3, kPositive);
    fl.speed_of_sound_m_s = numberOr(f, "speed_of_sound_m_s", fl.speed_of_sound_m_s, kPositive);
    fl.shaft_angle_rad =
        numberOr(f, "shaft_angle_deg", 0.0,
                 Check{[](double v) { return std::abs(v) < 90.0; }, "an angle in (-90, 90) deg"}) *
        kDegToRad;
    const Tree* mu = f.get("advance_ratio");
    const Tree* v = f.get("speed_m_s");
    if (mu && v)
      fail(f.keyPos("speed_m_s"), f.at("speed_m_s"), "give either advance_ratio or speed_m_s, not both",
           "exactly one of the two");
    const double tip_speed = c.rotor.omega_rad_s * c.rotor.radius_m;
    if (mu) fl.advance_ratio = number(*mu, f.at("advance_ratio"), kNonNegative);
    if (v) {
      if (!(tip_speed > 0))
        fail(*v, f.at("speed_m_s"), "speed_m_s needs a rotating rotor", "rotor.omega_rad_s > 0");
      fl.advance_ratio =
          number(*v, f.at("speed_m_s"), kNonNegative) * std::cos(fl.shaft_angle_rad) / tip_speed;
    }
    if (const Tree* cl = f.get("climb_speed_m_s")) {
      if (!(tip_speed > 0))
        fail(*cl, f.at("climb_speed_m_s"), "climb_speed_m_s needs a rotating rotor", "rotor.omega_rad_s > 0");
      fl.climb_inflow_ratio = number(*cl, f.at("climb_speed_m_s")) / tip_speed;
    }
  }
}

}  // namespace rotorsim::case_reader_detail
