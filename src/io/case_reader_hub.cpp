// rotor.root (clamped or articulated, hinges) and rotor.control (pitch horn, pitch link, swashplate,
// controls).
#include "case_reader_detail.hpp"

#include <cmath>

namespace rotorsim::case_reader_detail {

void Reader::readRoot(const MapView& m, RotorSpec& r) const {
  const double beam_root = r.blade.root_radius_m;
  if (const Tree* n = m.get("root")) {
    const MapView root = map(*n, m.at("root"), {"type", "precone_deg", "hinges"});
    const std::string type =
        root.get("type") ? choice(*root.get("type"), root.at("type"), {"clamped", "articulated"}) : "clamped";
    r.root = type == "articulated" ? RotorSpec::Root::Articulated : RotorSpec::Root::Clamped;
    const Check cone{[](double v) { return std::abs(v) <= 30.0; }, "a precone in [-30, 30] deg"};
    r.precone_rad = numberOr(root, "precone_deg", 0.0, cone) * kDegToRad;
    const Tree* hn = root.get("hinges");
    if (r.root == RotorSpec::Root::Articulated) {
      if (!hn)
        fail(*n, root.at("hinges"), "missing required key 'hinges'",
             "hinges: [{type: flap | lag | pitch, radius_m, ...}, ...] from the hub outwards");
      const std::string hp = root.at("hinges");
      if (hn->kind != Tree::Kind::Seq || hn->items.empty() || hn->items.size() > 3)
        fail(*hn, hp, "wrong type: got " + describe(*hn), "a list of 1 to 3 hinges");
      double last = -1.0;
      for (std::size_t i = 0; i < hn->items.size(); ++i) {
        const std::string ip = indexed(hp, i);
        const MapView hm = map(hn->items[i], ip,
                               {"type", "radius_m", "spring_Nm_per_rad", "damper_Nms_per_rad", "delta3_deg"});
        HingeSpec h;
        const std::string ht =
            choice(hm.need("type", "type: flap | lag | pitch"), hm.at("type"), {"flap", "lag", "pitch"});
        h.type = ht == "flap"  ? HingeSpec::Type::Flap
                 : ht == "lag" ? HingeSpec::Type::Lag
                               : HingeSpec::Type::Pitch;
        for (const auto& o : r.hinges)
          if (o.type == h.type)
            fail(*hm.get("type"), hm.at("type"), "a second " + ht + " hinge",
                 "at most one hinge of each type");
        const Tree& rn = hm.need("radius_m", "radius_m >= 0 (m, from the rotation axis)");
        h.radius_m = number(rn, hm.at("radius_m"), kNonNegative);
        if (h.radius_m < last)
          fail(rn, hm.at("radius_m"), "out of range: hinges must be listed from the hub outwards",
               "radius_m >= " + fmt(last));
        if (h.radius_m > beam_root + 1e-12)
          fail(rn, hm.at("radius_m"),
               "out of range: the hinge lies outboard of the beam root (" + fmt(beam_root) + " m)",
               "radius_m <= rotor.blade.root_radius_m");
        last = h.radius_m;
        h.spring_Nm_per_rad = numberOr(hm, "spring_Nm_per_rad", 0.0, kNonNegative);
        h.damper_Nms_per_rad = numberOr(hm, "damper_Nms_per_rad", 0.0, kNonNegative);
        if (hm.get("delta3_deg") && h.type == HingeSpec::Type::Lag)
          fail(hm.keyPos("delta3_deg"), hm.at("delta3_deg"), "delta3_deg applies to the flap or pitch hinge",
               "delta3_deg on the flap hinge or the pitch bearing (CASE_FORMAT.md puts it on the pitch "
               "bearing)");
        const Check d3{[](double v) { return std::abs(v) < 80.0; }, "an angle in (-80, 80) deg"};
        h.delta3_rad = numberOr(hm, "delta3_deg", 0.0, d3) * kDegToRad;
        for (const auto& o : r.hinges)
          if (o.delta3_rad != 0.0 && h.delta3_rad != 0.0)
            fail(hm.keyPos("delta3_deg"), hm.at("delta3_deg"),
                 "delta3 given twice (flap hinge and pitch bearing)", "delta3_deg on one of them");
        r.hinges.push_back(h);
      }
    } else if (hn) {
      fail(root.keyPos("hinges"), root.at("hinges"), "hinges given but the root type is clamped",
           "type: articulated");
    }
  }
}

void Reader::readControl(const MapView& m, RotorSpec& r) const {
  if (const Tree* n = m.get("control")) {
    const std::string cp = m.at("control");
    if (r.root != RotorSpec::Root::Articulated)
      fail(m.keyPos("control"), cp, "a control system needs an articulated root with a pitch hinge",
           "rotor.root.type: articulated with a hinge of type pitch");
    bool has_pitch = false;
    for (const auto& h : r.hinges) has_pitch = has_pitch || h.type == HingeSpec::Type::Pitch;
    if (!has_pitch)
      fail(m.keyPos("control"), cp, "a control system needs a pitch hinge",
           "a hinge {type: pitch, radius_m: ...}");
    const MapView cm = map(*n, cp, {"pitch_horn", "pitch_link", "swashplate", "controls"});
    ControlSpec& ctl = r.control;
    ctl.enabled = true;
    const MapView horn =
        map(cm.need("pitch_horn", "pitch_horn: {attach_m: [x, y, z]}"), cm.at("pitch_horn"), {"attach_m"});
    const auto at = numbers(horn.need("attach_m", "attach_m: [x, y, z] (m)"), horn.at("attach_m"), 3);
    ctl.horn_attach_m = Eigen::Vector3d(at[0], at[1], at[2]);
    const MapView link =
        map(cm.need("pitch_link", "pitch_link: {stiffness_N_m, lower_end_m, ...}"), cm.at("pitch_link"),
            {"stiffness_N_m", "damping_Ns_m", "lower_end_m", "length_m"});
    ctl.link_stiffness_N_m =
        number(link.need("stiffness_N_m", "stiffness_N_m > 0"), link.at("stiffness_N_m"), kPositive);
    ctl.link_damping_Ns_m = numberOr(link, "damping_Ns_m", 0.0, kNonNegative);
    const auto le =
        numbers(link.need("lower_end_m", "lower_end_m: [x, y, z] (m, frame a)"), link.at("lower_end_m"), 3);
    ctl.link_lower_end_m = Eigen::Vector3d(le[0], le[1], le[2]);
    ctl.link_length_m = numberOr(link, "length_m", -1.0, kPositive);
    if (const Tree* sn = cm.get("swashplate")) {
      const MapView sw =
          map(*sn, cm.at("swashplate"), {"phase_deg", "height_m", "tilt_cos_deg", "tilt_sin_deg", "servos"});
      ctl.swashplate_phase_rad = numberOr(sw, "phase_deg", 0.0) * kDegToRad;
      if (const Tree* sv = sw.get("servos")) readServos(*sv, sw, ctl);
      if (sw.get("height_m") || sw.get("tilt_cos_deg") || sw.get("tilt_sin_deg")) {
        ctl.mode = ControlSpec::Mode::Swashplate;
        ctl.height_m = numberOr(sw, "height_m", 0.0);
        ctl.tilt_cos_rad = numberOr(sw, "tilt_cos_deg", 0.0) * kDegToRad;
        ctl.tilt_sin_rad = numberOr(sw, "tilt_sin_deg", 0.0) * kDegToRad;
      }
    }
    if (const Tree* cn = cm.get("controls")) {
      if (ctl.mode == ControlSpec::Mode::Swashplate)
        fail(cm.keyPos("controls"), cm.at("controls"),
             "give either controls or the swashplate's height and tilts, not both", "one of the two");
      const MapView cc = map(*cn, cm.at("controls"), {"collective_deg", "cyclic_cos_deg", "cyclic_sin_deg"});
      ctl.collective_rad = numberOr(cc, "collective_deg", 0.0) * kDegToRad;
      ctl.cyclic_cos_rad = numberOr(cc, "cyclic_cos_deg", 0.0) * kDegToRad;
      ctl.cyclic_sin_rad = numberOr(cc, "cyclic_sin_deg", 0.0) * kDegToRad;
      if (ctl.servos)
        fail(cm.keyPos("controls"), cm.at("controls"),
             "servos command the swashplate's height and tilts, not the pitch controls",
             "swashplate: {height_m, tilt_cos_deg, tilt_sin_deg, servos: {...}}");
    }
    if (ctl.servos) ctl.mode = ControlSpec::Mode::Swashplate;
  }
}

// rotor.control.swashplate.servos (control/servo_swashplate.hpp).
void Reader::readServos(const Tree& t, const MapView& sw, ControlSpec& ctl) const {
  const std::string path = sw.at("servos");
  const MapView so = map(t, path, {"radius_m", "azimuths_deg", "stiffness_N_m", "damping_Ns_m"});
  ctl.servos = true;
  ctl.servo_radius_m = number(so.need("radius_m", "radius_m > 0"), so.at("radius_m"), kPositive);
  const auto az =
      numbers(so.need("azimuths_deg", "azimuths_deg: [a, b, c] (three servos)"), so.at("azimuths_deg"), 3);
  for (int j = 0; j < 3; ++j) ctl.servo_azimuths_rad[static_cast<std::size_t>(j)] = az[j] * kDegToRad;
  // the three servo points must fix the plate: det[1, cos φ_j, sin φ_j] ≠ 0 (not all on one line)
  Eigen::Matrix3d G;
  for (int j = 0; j < 3; ++j) G.row(j) << 1.0, std::cos(az[j] * kDegToRad), std::sin(az[j] * kDegToRad);
  if (std::abs(G.determinant()) < 1e-3)
    fail(so.keyPos("azimuths_deg"), so.at("azimuths_deg"), "the three servos do not fix the plate's tilts",
         "three distinct azimuths, e.g. [0, 120, 240]");
  ctl.servo_stiffness_N_m =
      number(so.need("stiffness_N_m", "stiffness_N_m > 0"), so.at("stiffness_N_m"), kPositive);
  ctl.servo_damping_Ns_m = numberOr(so, "damping_Ns_m", 0.0, kNonNegative);
}

}  // namespace rotorsim::case_reader_detail
