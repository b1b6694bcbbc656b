#include "rotorsim/simulation/rotor_builder.hpp"

#include <cmath>

namespace rotorsim {

ArticulatedRoot makeArticulatedRoot(const RotorSpec& r, const BeamModel& model) {
  ArticulatedRoot a;
  const Eigen::Matrix3d pc = preconeRotation(r.precone_rad);
  a.n_hinges = static_cast<int>(r.hinges.size());
  // δ3 skews the flap axis; CASE_FORMAT.md lists it with the pitch bearing, so it is taken from either.
  double delta3 = 0.0;
  for (const auto& h : r.hinges) delta3 += h.delta3_rad;
  int pitch_slot = 0;
  for (int k = 0; k < a.n_hinges; ++k) {
    const HingeSpec& h = r.hinges[static_cast<std::size_t>(k)];
    Hinge& g = a.hinges[static_cast<std::size_t>(k)];
    g.point = pc * Eigen::Vector3d(h.radius_m, 0, 0);
    g.spring = h.spring_Nm_per_rad;
    g.damper = h.damper_Nms_per_rad;
    switch (h.type) {
      case HingeSpec::Type::Flap:
        g.kind = Hinge::Kind::Flap;
        g.axis = pc * Eigen::Vector3d(-std::sin(delta3), -std::cos(delta3), 0.0);
        break;
      case HingeSpec::Type::Lag:
        g.kind = Hinge::Kind::Lag;
        g.axis = pc * Eigen::Vector3d(0, 0, -1);
        break;
      case HingeSpec::Type::Pitch:
        g.kind = Hinge::Kind::Pitch;
        g.axis = pc * Eigen::Vector3d(1, 0, 0);
        pitch_slot = k + 1;
        break;
    }
  }
  a.root_point = model.root_point;
  const ControlSpec& c = r.control;
  if (c.enabled && pitch_slot > 0) {
    a.has_link = true;
    a.horn_body = pitch_slot;
    const Hinge& ph = a.hinges[static_cast<std::size_t>(pitch_slot - 1)];
    a.horn_point = ph.point + pc * c.horn_attach_m;
    a.k_pl = c.link_stiffness_N_m;
    a.c_pl = c.link_damping_Ns_m;
    a.l_pl = c.link_length_m > 0 ? c.link_length_m : (a.horn_point - c.link_lower_end_m).norm();
    PitchLinkDrive& d = a.drive;
    d.mode = c.mode == ControlSpec::Mode::Controls ? PitchLinkDrive::Mode::Controls
                                                   : PitchLinkDrive::Mode::Swashplate;
    d.C0 = c.link_lower_end_m;
    d.horn_arm = a.horn_point - ph.point;
    d.pitch_axis = ph.axis;
    d.phase = c.swashplate_phase_rad;
    d.theta0 = c.collective_rad;
    d.theta1c = c.cyclic_cos_rad;
    d.theta1s = c.cyclic_sin_rad;
    d.height = c.height_m;
    d.tilt_c = c.tilt_cos_rad;
    d.tilt_s = c.tilt_sin_rad;
  }
  return a;
}

std::unique_ptr<MultiBladeSystem> makeRotor(const RotorModel& spec, double omega) {
  std::vector<std::unique_ptr<BeamSystem>> blades;
  const RotorSpec& r = spec.rotor;
  for (int m = 0; m < r.blades; ++m) {
    BeamModel model = buildBeamModel(r.blade, r.precone_rad);
    std::optional<ArticulatedRoot> root;
    if (r.root == RotorSpec::Root::Articulated) root = makeArticulatedRoot(r, model);
    blades.push_back(std::make_unique<BeamSystem>(std::move(model), omega, r.omega_time_function,
                                                  spec.point_loads, spec.distributed_loads, root,
                                                  2.0 * M_PI * m / r.blades));
  }
  std::unique_ptr<ServoSwashplateComponent> plate;
  if (r.control.enabled && r.control.servos) {  // the elastic swashplate on servos carries every link
    ServoSwashplate sv;
    sv.radius = r.control.servo_radius_m;
    sv.azimuth = r.control.servo_azimuths_rad;
    sv.stiffness = r.control.servo_stiffness_N_m;
    sv.damping = r.control.servo_damping_Ns_m;
    plate = std::make_unique<ServoSwashplateComponent>(sv);
  }
  return std::make_unique<MultiBladeSystem>(std::move(blades), std::move(plate));
}

}  // namespace rotorsim
