// trim: targets, controls and tolerances of the wind-tunnel trim.
#include "case_reader_detail.hpp"

#include <algorithm>

namespace rotorsim::case_reader_detail {

void Reader::readTrim(const MapView& top, CaseSpec& c) const {
  const bool is_trim = c.analysis.type == AnalysisSpec::Type::Trim;
  const Tree* n = top.get("trim");
  if (!n) {
    if (is_trim) {
      const Tree& an = *top.get("analysis");
      fail(*an.find("type"), "analysis.type", "analysis type 'trim' needs a top-level 'trim:' block",
           "trim: {targets: {CT_over_sigma: ..., beta_1c_deg: ..., beta_1s_deg: ...}}");
    }
    return;
  }
  if (!is_trim)
    fail(top.keyPos("trim"), "trim", "trim settings given but analysis.type is not 'trim'",
         "analysis.type: trim");
  const MapView m =
      map(*n, "trim", {"targets", "controls", "tol", "max_iter", "max_step_deg", "perturbation_deg"});
  TrimSpec& tr = c.trim;
  const ControlSpec& ctl = c.rotor.control;
  if (!ctl.enabled)
    fail(top.keyPos("trim"), "trim",
         "trim moves the controls of the pitch links, but rotor.control is not given",
         "rotor.control with pitch_horn, pitch_link and controls (or swashplate height and tilts)");
  const bool swash = ctl.mode == ControlSpec::Mode::Swashplate;
  const MapView tm = map(m.need("targets", "targets: {CT_over_sigma, beta_1c_deg, beta_1s_deg} (any subset)"),
                         m.at("targets"), {"CT_over_sigma", "beta_1c_deg", "beta_1s_deg"});
  using T = TrimSpec::Target;
  using C = TrimSpec::Control;
  if (const Tree* v = tm.get("CT_over_sigma")) {
    if (!c.rotor.aero.enabled)
      fail(tm.keyPos("CT_over_sigma"), tm.at("CT_over_sigma"), "a thrust target needs rotor.aero",
           "rotor.aero (lifting line) for a C_T/sigma target");
    tr.targets.push_back(T::CT_over_sigma);
    tr.target_values.push_back(number(*v, tm.at("CT_over_sigma")));
  }
  if (const Tree* v = tm.get("beta_1c_deg")) {
    tr.targets.push_back(T::Beta1c);
    tr.target_values.push_back(number(*v, tm.at("beta_1c_deg")) * kDegToRad);
  }
  if (const Tree* v = tm.get("beta_1s_deg")) {
    tr.targets.push_back(T::Beta1s);
    tr.target_values.push_back(number(*v, tm.at("beta_1s_deg")) * kDegToRad);
  }
  if (tr.targets.empty())
    fail(*m.get("targets"), m.at("targets"), "no trim target given",
         "at least one of CT_over_sigma, beta_1c_deg, beta_1s_deg");
  const std::vector<std::string> names =
      swash ? std::vector<std::string>{"height", "tilt_cos", "tilt_sin"}
            : std::vector<std::string>{"collective", "cyclic_cos", "cyclic_sin"};
  const auto control = [&](int k) {
    static const C plain[3] = {C::Collective, C::CyclicCos, C::CyclicSin};
    static const C sw[3] = {C::Height, C::TiltCos, C::TiltSin};
    return swash ? sw[k] : plain[k];
  };
  if (const Tree* cn = m.get("controls")) {
    const std::string cp = m.at("controls");
    if (cn->kind != Tree::Kind::Seq || cn->items.empty())
      fail(*cn, cp, "wrong type: got " + describe(*cn), "a list of controls: " + joinList(names));
    for (std::size_t i = 0; i < cn->items.size(); ++i) {
      const std::string ip = indexed(cp, i);
      const std::string other = swash ? "collective, cyclic_cos, cyclic_sin" : "height, tilt_cos, tilt_sin";
      const std::string v = cn->items[i].kind == Tree::Kind::Scalar ? cn->items[i].text : std::string();
      if (!v.empty() && other.find(v) != std::string::npos &&
          std::find(names.begin(), names.end(), v) == names.end())
        fail(cn->items[i], ip,
             "control " + quoteText(v) + " does not match rotor.control, which is given as " +
                 (swash ? "swashplate height and tilts" : "controls (collective and cyclic)"),
             "one of: " + joinList(names));
      const std::string name = choice(cn->items[i], ip, names);
      const int k = static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
      if (std::find(tr.controls.begin(), tr.controls.end(), control(k)) != tr.controls.end())
        fail(cn->items[i], ip, "control " + quoteText(name) + " listed twice", "each control at most once");
      tr.controls.push_back(control(k));
    }
    if (tr.controls.size() != tr.targets.size())
      fail(*cn, cp,
           std::to_string(tr.controls.size()) + " controls for " + std::to_string(tr.targets.size()) +
               " targets",
           "as many controls as targets");
  } else {  // the natural pairing: thrust ↔ collective, β1c ↔ longitudinal (sin), β1s ↔ lateral (cos)
    for (T t : tr.targets) tr.controls.push_back(control(t == T::CT_over_sigma ? 0 : t == T::Beta1c ? 2 : 1));
  }
  if (const Tree* tn = m.get("tol")) {
    const MapView tl = map(*tn, m.at("tol"), {"CT_over_sigma", "beta_deg"});
    tr.tol_CT_over_sigma = numberOr(tl, "CT_over_sigma", tr.tol_CT_over_sigma, kPositive);
    tr.tol_beta_rad = numberOr(tl, "beta_deg", tr.tol_beta_rad / kDegToRad, kPositive) * kDegToRad;
  }
  if (auto v = optInteger(m, "max_iter", kAtLeast1)) tr.max_iter = static_cast<int>(*v);
  tr.max_step_rad = numberOr(m, "max_step_deg", tr.max_step_rad / kDegToRad, kPositive) * kDegToRad;
  tr.perturbation_rad =
      numberOr(m, "perturbation_deg", tr.perturbation_rad / kDegToRad,
               Check{[](double v) { return v > 0.0 && v <= 1.0; }, "a number in (0, 1] (deg)"}) *
      kDegToRad;
}

}  // namespace rotorsim::case_reader_detail
