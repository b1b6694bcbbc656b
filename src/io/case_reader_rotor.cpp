// rotor: spin, blade, twist and sections (the section forms through model/section_properties.hpp); the
// rotor's aero and inflow, root and control: case_reader_aero.cpp, case_reader_hub.cpp.
#include "case_reader_detail.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "rotorsim/core/errors.hpp"

namespace rotorsim::case_reader_detail {

namespace {

/// Positive definiteness of a symmetric matrix with a positive diagonal, checked on the diagonally scaled
/// matrix (entries may span 1e-6 ... 1e20); returns the inverse, computed the same way, if `inverse`.
bool positiveDefinite(const Matrix6d& a, Matrix6d* inverse) {
  Eigen::Matrix<double, 6, 1> d;
  for (int i = 0; i < 6; ++i) {
    if (!(a(i, i) > 0.0)) return false;
    d(i) = 1.0 / std::sqrt(a(i, i));
  }
  const Matrix6d scaled = d.asDiagonal() * a * d.asDiagonal();
  const Eigen::LLT<Matrix6d> llt(scaled);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::Matrix<double, 6, 1> diag = llt.matrixL().toDenseMatrix().diagonal();
  if (diag.minCoeff() <= 1.0e-12 * diag.maxCoeff()) return false;  // numerically singular
  if (inverse) {
    Matrix6d inv = d.asDiagonal() * llt.solve(Matrix6d::Identity()) * d.asDiagonal();
    *inverse = 0.5 * (inv + inv.transpose());
  }
  return true;
}

std::string firstAsymmetry(const Matrix6d& a) {
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) {
      const double tol = 1.0e-9 * std::max(std::abs(a(i, j)), std::abs(a(j, i)));
      if (std::abs(a(i, j) - a(j, i)) > tol)
        return "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ") = " + fmt(a(i, j)) + " but (" +
               std::to_string(j + 1) + "," + std::to_string(i + 1) + ") = " + fmt(a(j, i));
    }
  return {};
}

}  // namespace

// ------------------------------------------------------------------------------------------- sections --

SectionStation Reader::readStation(const Tree& t, const std::string& path, const BeamRange& beam) const {
  static const std::vector<std::string> eng = {
      "EA_N",       "GJ_Nm2",    "EI_flap_Nm2",      "EI_lag_Nm2",
      "GA_chord_N", "GA_flap_N", "tension_centre_m", "shear_centre_m"};
  static const std::vector<std::string> lumped = {"mass_per_length_kg_m", "inertia_diag", "cg_offset_m",
                                                  "inertia_about_cg"};
  std::vector<std::string> allowed = {"r_m", "stiffness_diag", "stiffness", "compliance", "mass"};
  allowed.insert(allowed.end(), eng.begin(), eng.end());
  allowed.insert(allowed.end(), lumped.begin(), lumped.end());
  const MapView m = map(t, path, allowed);

  SectionStation s;
  const Tree& r_node = m.need("r_m", "r_m (m): the radial station, from the rotation axis");
  s.r_m = number(r_node, m.at("r_m"));
  if (!beam.contains(s.r_m))
    fail(r_node, m.at("r_m"), "out of range: " + escapeText(r_node.text, 60), "r_m in " + beam.text());

  // Which forms are given; two forms of one kind is an error at the key that starts the second.
  const auto stiffness_form = [&](const std::string& k) -> std::string {
    if (k == "stiffness_diag" || k == "stiffness" || k == "compliance") return k;
    if (std::find(eng.begin(), eng.end(), k) != eng.end()) return "engineering";
    return {};
  };
  const auto mass_form = [&](const std::string& k) -> std::string {
    if (k == "mass") return k;
    if (std::find(lumped.begin(), lumped.end(), k) != lumped.end()) return "mass_per_length";
    return {};
  };
  const std::string stiff_expected =
      "exactly one of stiffness_diag, stiffness (6x6), compliance (6x6), or the engineering keys EA_N, "
      "GJ_Nm2, "
      "EI_flap_Nm2, EI_lag_Nm2 [GA_chord_N, GA_flap_N, tension_centre_m, shear_centre_m]";
  const std::string mass_expected =
      "exactly one of mass_per_length_kg_m with inertia_diag [cg_offset_m, inertia_about_cg], or mass (6x6)";
  std::string sform, mform, sfirst, mfirst;
  for (const auto& key : t.keys) {
    const std::string sf = stiffness_form(key.name), mf = mass_form(key.name);
    if (!sf.empty()) {
      if (sform.empty()) {
        sform = sf;
        sfirst = key.name;
      } else if (sf != sform) {
        fail(key.pos, join(path, key.name),
             "two stiffness forms given: '" + sfirst + "' and " + quoteText(key.name), stiff_expected);
      }
    }
    if (!mf.empty()) {
      if (mform.empty()) {
        mform = mf;
        mfirst = key.name;
      } else if (mf != mform) {
        fail(key.pos, join(path, key.name),
             "two mass forms given: '" + mfirst + "' and " + quoteText(key.name), mass_expected);
      }
    }
  }
  if (sform.empty()) fail(t, path, "missing stiffness: no stiffness form given", stiff_expected);
  if (mform.empty()) fail(t, path, "missing mass: no mass form given", mass_expected);

  // Stiffness and compliance.
  if (sform == "stiffness_diag") {
    const auto k = numbers(*m.get("stiffness_diag"), m.at("stiffness_diag"), 6, kPositive);
    setDiagonalStiffness(s, Eigen::Matrix<double, 6, 1>(k.data()));
  } else if (sform == "stiffness" || sform == "compliance") {
    const Tree& node = *m.get(sform);
    const std::string kp = m.at(sform);
    const Matrix6d a = matrix6(node, kp);
    const std::string asym = firstAsymmetry(a);
    if (!asym.empty()) fail(node, kp, "not symmetric: " + asym, "a symmetric matrix (to 1e-9 relative)");
    const Matrix6d sym = 0.5 * (a + a.transpose());
    Matrix6d inv;
    if (!positiveDefinite(sym, &inv))
      fail(node, kp, "the " + sform + " matrix is not positive definite",
           "a symmetric positive definite 6x6 matrix");
    s.stiffness = sform == "stiffness" ? sym : inv;
    s.compliance = sform == "stiffness" ? inv : sym;
  } else {
    const std::string why = "(N, N m^2): required with the engineering stiffness form";
    const double EA = needNumber(m, "EA_N", kPositive, "EA_N > 0 " + why);
    const double GJ = needNumber(m, "GJ_Nm2", kPositive, "GJ_Nm2 > 0 " + why);
    const double EIf = needNumber(m, "EI_flap_Nm2", kPositive, "EI_flap_Nm2 > 0 " + why);
    const double EIl = needNumber(m, "EI_lag_Nm2", kPositive, "EI_lag_Nm2 > 0 " + why);
    const double GAc = numberOr(m, "GA_chord_N", kRigidShear, kPositive);
    const double GAf = numberOr(m, "GA_flap_N", kRigidShear, kPositive);
    std::vector<double> tc = {0.0, 0.0}, sc = {0.0, 0.0};
    if (const Tree* n = m.get("tension_centre_m")) tc = numbers(*n, m.at("tension_centre_m"), 2);
    if (const Tree* n = m.get("shear_centre_m")) sc = numbers(*n, m.at("shear_centre_m"), 2);
    EngineeringStiffness e;
    e.EA_N = EA;
    e.GJ_Nm2 = GJ;
    e.EI_flap_Nm2 = EIf;
    e.EI_lag_Nm2 = EIl;
    e.GA_chord_N = GAc;
    e.GA_flap_N = GAf;
    e.tension_centre_m = Eigen::Vector2d(tc[0], tc[1]);
    e.shear_centre_m = Eigen::Vector2d(sc[0], sc[1]);
    setEngineeringStiffness(s, e);
  }

  // Mass.
  if (mform == "mass") {
    const Tree& node = *m.get("mass");
    const std::string kp = m.at("mass");
    const Matrix6d a = matrix6(node, kp);
    const std::string asym = firstAsymmetry(a);
    if (!asym.empty()) fail(node, kp, "not symmetric: " + asym, "a symmetric matrix (to 1e-9 relative)");
    s.mass = 0.5 * (a + a.transpose());
    if (!positiveDefinite(s.mass, nullptr))
      fail(node, path, "the mass matrix of the station at r_m = " + fmt(s.r_m) + " is not positive definite",
           "a symmetric positive definite 6x6 mass matrix");
  } else {
    const double mu = needNumber(m, "mass_per_length_kg_m", kPositive,
                                 "mass_per_length_kg_m > 0 (kg/m), with inertia_diag");
    const auto idiag = numbers(m.need("inertia_diag", "inertia_diag: [i11, i22, i33] (kg m), each >= 0"),
                               m.at("inertia_diag"), 3, kNonNegative);
    std::vector<double> cg = {0.0, 0.0};
    if (const Tree* n = m.get("cg_offset_m")) cg = numbers(*n, m.at("cg_offset_m"), 2);
    const bool about_cg =
        m.get("inertia_about_cg") ? boolean(*m.get("inertia_about_cg"), m.at("inertia_about_cg")) : false;
    setLumpedMass(s, mu, Eigen::Vector3d(idiag[0], idiag[1], idiag[2]), Eigen::Vector2d(cg[0], cg[1]),
                  about_cg);
    if (!positiveDefinite(s.mass, nullptr))
      fail(m.keyPos("inertia_diag"), path,
           "the mass matrix of the station at r_m = " + fmt(s.r_m) + " is not positive definite",
           "i11, i22, i33 > 0 and, with cg_offset_m, inertia about the reference line that includes the "
           "offset "
           "(i22 > mu x3^2, i33 > mu x2^2), or inertia_about_cg: true");
  }
  return s;
}

void Reader::readStructuralDamping(const Tree& t, const std::string& path, StructuralDampingSpec& d) const {
  const MapView m = map(t, path, {"stiffness_proportional_s", "damping_ratio", "mode", "frequency_hz"});
  const std::string forms =
      "exactly one of stiffness_proportional_s (s: a number >= 0 or 6 numbers >= 0), or damping_ratio with "
      "one of mode, frequency_hz";
  const Tree* mu = m.get("stiffness_proportional_s");
  const Tree* zeta = m.get("damping_ratio");
  const Tree* mode = m.get("mode");
  const Tree* freq = m.get("frequency_hz");
  if (mu && (zeta || mode || freq)) {
    const std::string second = zeta ? "damping_ratio" : mode ? "mode" : "frequency_hz";
    fail(m.keyPos(second), m.at(second),
         "two damping forms given: 'stiffness_proportional_s' and '" + second + "'", forms);
  }
  if (mu) {
    const std::string kp = m.at("stiffness_proportional_s");
    if (mu->kind == Tree::Kind::Seq) {
      const auto v = numbers(*mu, kp, 6, kNonNegative);
      d.mu_s = Eigen::Matrix<double, 6, 1>(v.data());
    } else {
      d.mu_s.setConstant(
          number(*mu, kp,
                 Check{[](double v) { return v >= 0.0; }, "a number >= 0 (s), or a list of 6 numbers >= 0"}));
    }
    return;
  }
  if (!zeta) fail(t, m.at("damping_ratio"), "missing required key 'damping_ratio'", forms);
  d.damping_ratio = number(*zeta, m.at("damping_ratio"),
                           Check{[](double v) { return v >= 0.0 && v < 1.0; }, "a number in [0, 1)"});
  if (mode && freq)
    fail(m.keyPos("frequency_hz"), m.at("frequency_hz"), "give either mode or frequency_hz, not both",
         "exactly one of mode (an integer >= 1), frequency_hz (a number > 0) with damping_ratio");
  if (mode) {
    d.target = StructuralDampingSpec::Target::Mode;
    d.mode = static_cast<int>(integer(
        *mode, m.at("mode"), ICheck{[](long long v) { return v >= 1 && v <= 100000; }, "an integer >= 1"}));
    d.resolved = false;  // μ from the damped modes about the steady state (simulation/rotor_analysis.hpp)
  } else if (freq) {
    d.target = StructuralDampingSpec::Target::Frequency;
    d.frequency_hz = number(*freq, m.at("frequency_hz"), kPositive);
    d.mu_s.setConstant(2.0 * d.damping_ratio / (2.0 * std::numbers::pi * d.frequency_hz));  // μ = 2ζ/ω
  } else {
    fail(t, m.at("mode"), "missing the target of damping_ratio",
         "one of mode (an integer >= 1), frequency_hz (a number > 0) with damping_ratio");
  }
}

void Reader::readBlade(const Tree& t, const std::string& path, const Tree* radius_node, double radius,
                       BladeSpec& b) const {
  const MapView m = map(
      t, path, {"root_radius_m", "length_m", "elements", "order", "twist", "sections", "structural_damping"});
  b.root_radius_m = numberOr(m, "root_radius_m", 0.0, kNonNegative);
  const Tree* length_node = m.get("length_m");
  if (length_node) b.length_m = number(*length_node, m.at("length_m"), kPositive);
  if (radius_node) {
    if (!(radius > b.root_radius_m))
      fail(*radius_node, "rotor.radius_m", "out of range: " + radius_node->text,
           "radius_m > blade.root_radius_m = " + fmt(b.root_radius_m));
    const double from_radius = radius - b.root_radius_m;
    if (length_node && std::abs(b.length_m - from_radius) > 1.0e-9 * radius)
      fail(*length_node, m.at("length_m"),
           "inconsistent: length_m = " + fmt(b.length_m) +
               " but rotor.radius_m - root_radius_m = " + fmt(from_radius),
           "length_m = radius_m - root_radius_m (to 1e-9 relative), or give only one of them");
    b.length_m = from_radius;
  } else if (!length_node) {
    fail(t, m.at("length_m"), "missing required key 'length_m'", "length_m > 0 (m), or rotor.radius_m");
  }
  // The discretization: elements × order (structure/beam_element_basis.hpp); both have defaults
  // (model/blade.hpp, chosen by the work–precision measurement in docs/theory.md).
  if (const Tree* e = m.get("elements"))
    b.elements = static_cast<int>(integer(*e, m.at("elements"),
                                          ICheck{[](long long v) { return v >= 1 && v <= kMaxElements; },
                                                 "an integer in [1, " + std::to_string(kMaxElements) + "]"}));
  if (const Tree* o = m.get("order")) {
    b.order = static_cast<int>(integer(*o, m.at("order"),
                                       ICheck{[](long long v) { return v >= 1 && v <= kMaxOrder; },
                                              "an integer in [1, " + std::to_string(kMaxOrder) + "]"}));
    const BladeDiscretization d = bladeDiscretization(b);
    if (static_cast<long long>(d.order) * d.elements > kMaxBeamPoints)
      fail(*o, m.at("order"),
           "too many beam points: elements x order = " + std::to_string(d.elements) + " x " +
               std::to_string(d.order),
           "elements x order <= " + std::to_string(kMaxBeamPoints));
  }

  BeamRange beam;
  beam.r0 = b.root_radius_m;
  beam.r1 = b.root_radius_m + b.length_m;
  beam.tol = kPositionTol * std::max(1.0, beam.r1);

  if (const Tree* tw = m.get("twist")) {
    const std::string tp = m.at("twist");
    const Tree& items = list(*tw, tp, "a list of {r_m, twist_deg}");
    if (items.items.size() > kMaxStations)
      fail(*tw, tp, "out of range: " + std::to_string(items.items.size()) + " stations",
           "at most " + std::to_string(kMaxStations) + " stations");
    for (std::size_t i = 0; i < items.items.size(); ++i) {
      const std::string ip = indexed(tp, i);
      const MapView st = map(items.items[i], ip, {"r_m", "twist_deg"});
      const Tree& rn = st.need("r_m", "r_m (m), from the rotation axis");
      TwistStation ts;
      ts.r_m = number(rn, st.at("r_m"));
      if (!beam.contains(ts.r_m))
        fail(rn, st.at("r_m"), "out of range: " + escapeText(rn.text, 60), "r_m in " + beam.text());
      if (!b.twist.empty() && !(ts.r_m > b.twist.back().r_m))
        fail(rn, st.at("r_m"),
             "stations not increasing: r_m = " + fmt(ts.r_m) + " after " + fmt(b.twist.back().r_m),
             "r_m > " + fmt(b.twist.back().r_m) + " (stations in increasing r_m)");
      ts.twist_rad = needNumber(st, "twist_deg", kAny, "twist_deg (deg), nose up positive") * kDegToRad;
      b.twist.push_back(ts);
    }
  }

  if (const Tree* sd = m.get("structural_damping"))
    readStructuralDamping(*sd, m.at("structural_damping"), b.structural_damping);

  const std::string sp = m.at("sections");
  const Tree& sec_node = m.need("sections", "sections: a list of stations {r_m, stiffness form, mass form}");
  const Tree& secs = list(sec_node, sp, "a list of stations {r_m, stiffness form, mass form}");
  if (secs.items.empty()) fail(sec_node, sp, "no stations", "at least one station");
  if (secs.items.size() > kMaxStations)
    fail(sec_node, sp, "out of range: " + std::to_string(secs.items.size()) + " stations",
         "at most " + std::to_string(kMaxStations) + " stations");
  for (std::size_t i = 0; i < secs.items.size(); ++i) {
    const std::string ip = indexed(sp, i);
    SectionStation s = readStation(secs.items[i], ip, beam);
    if (!b.sections.empty() && !(s.r_m > b.sections.back().r_m)) {
      const Tree& rn = *secs.items[i].find("r_m");
      fail(rn, join(ip, "r_m"),
           "stations not increasing: r_m = " + fmt(s.r_m) + " after " + fmt(b.sections.back().r_m),
           "r_m > " + fmt(b.sections.back().r_m) + " (stations in increasing r_m)");
    }
    b.sections.push_back(s);
  }
}

void Reader::readRotor(const MapView& top, CaseSpec& c) const {
  const Tree& t = top.need("rotor", "a rotor: mapping with at least blade");
  const MapView m = map(t, "rotor",
                        {"blades", "omega_rad_s", "omega_rpm", "rotation", "spin_up", "root", "radius_m",
                         "blade", "control", "aero", "inflow"});
  RotorSpec& r = c.rotor;
  if (const Tree* n = m.get("blades")) {
    const long long nb = integer(*n, m.at("blades"));
    if (nb < 1 || nb > kMaxBlades)
      fail(*n, m.at("blades"), "out of range: " + quoteText(n->text),
           "an integer in [1, " + std::to_string(kMaxBlades) + "]");
    r.blades = static_cast<int>(nb);
  }
  const Tree* rad = m.get("omega_rad_s");
  const Tree* rpm = m.get("omega_rpm");
  if (rad && rpm)
    fail(m.keyPos("omega_rpm"), m.at("omega_rpm"), "give either omega_rad_s or omega_rpm, not both",
         "exactly one of omega_rad_s, omega_rpm");
  const Check nonneg{[](double v) { return v >= 0.0; },
                     "a number >= 0 (use rotation: cw for a clockwise rotor)"};
  if (rad) r.omega_rad_s = number(*rad, m.at("omega_rad_s"), nonneg);
  if (rpm) r.omega_rad_s = number(*rpm, m.at("omega_rpm"), nonneg) * kRpmToRadS;
  r.clockwise = choiceOr(m, "rotation", {"ccw", "cw"}, "ccw") == "cw";
  if (const Tree* n = m.get("spin_up")) r.omega_time_function = timeFunction(*n, m.at("spin_up"));
  double radius = 0.0;
  const Tree* radius_node = m.get("radius_m");
  if (radius_node) radius = number(*radius_node, m.at("radius_m"), kPositive);
  readBlade(m.need("blade", "blade: length_m, elements, sections"), m.at("blade"), radius_node, radius,
            r.blade);
  r.radius_m = r.blade.root_radius_m + r.blade.length_m;
  readAero(m, r);
  readInflow(m, r);
  readRoot(m, r);
  readControl(m, r);
}

}  // namespace rotorsim::case_reader_detail
