// analysis: type, time step and end, integrator, Newton, modes, periodic, IDA and generalized-α settings.
#include "case_reader_detail.hpp"

#include <cmath>

namespace rotorsim::case_reader_detail {

void Reader::readAnalysis(const MapView& top, CaseSpec& c) const {
  const Tree& t = top.need("analysis", "analysis: with at least type (static | transient)");
  const MapView m = map(t, "analysis",
                        {"type", "integrator", "dt_s", "steps_per_rev", "t_end_s", "revolutions", "newton",
                         "initial_state", "output_every", "linear_solver", "jacobian_update", "continuation",
                         "modes", "ida", "generalized_alpha", "periodic", "floquet", "checks"});
  AnalysisSpec& a = c.analysis;
  const Tree& type_node = m.need("type", "type: static | transient | modes | periodic | trim");
  const std::string type =
      choice(type_node, m.at("type"), {"static", "transient", "modes", "periodic", "trim"});
  a.type = type == "static"      ? AnalysisSpec::Type::Static
           : type == "transient" ? AnalysisSpec::Type::Transient
           : type == "modes"     ? AnalysisSpec::Type::Modes
           : type == "periodic"  ? AnalysisSpec::Type::Periodic
                                 : AnalysisSpec::Type::Trim;
  const bool periodic = a.type == AnalysisSpec::Type::Periodic || a.type == AnalysisSpec::Type::Trim;
  if (const Tree* n = m.get("modes")) {
    if (a.type != AnalysisSpec::Type::Modes)
      fail(m.keyPos("modes"), m.at("modes"), "modes settings given but analysis type is '" + type + "'",
           "type: modes");
    const MapView mm =
        map(*n, m.at("modes"), {"count", "omega_sweep_rad_s", "omega_sweep_rpm", "solver", "target_hz"});
    if (auto v = optInteger(mm, "count", kAtLeast1)) a.modes.count = static_cast<int>(*v);
    if (const Tree* v = mm.get("solver"))
      a.modes.solver = choice(*v, mm.at("solver"), {"sparse", "dense"}) == "dense"
                           ? ModesSpec::Solver::Dense
                           : ModesSpec::Solver::Sparse;
    a.modes.target_hz = numberOr(mm, "target_hz", a.modes.target_hz, kNonNegative);
    const Tree* rad = mm.get("omega_sweep_rad_s");
    const Tree* rpm = mm.get("omega_sweep_rpm");
    if (rad && rpm)
      fail(mm.keyPos("omega_sweep_rpm"), mm.at("omega_sweep_rpm"),
           "give either omega_sweep_rad_s or omega_sweep_rpm, not both", "exactly one of the two");
    if (rad || rpm) {
      const Tree& l = rad ? *rad : *rpm;
      const std::string lp = mm.at(rad ? "omega_sweep_rad_s" : "omega_sweep_rpm");
      if (l.kind != Tree::Kind::Seq || l.items.empty())
        fail(l, lp, "wrong type: got " + describe(l), "a non-empty list of spin rates >= 0");
      const double f = rad ? 1.0 : 2.0 * std::numbers::pi / 60.0;
      for (std::size_t i = 0; i < l.items.size(); ++i) {
        const double v = number(l.items[i], indexed(lp, i), kNonNegative) * f;
        if (!a.modes.omega_sweep_rad_s.empty() && v <= a.modes.omega_sweep_rad_s.back())
          fail(l.items[i], indexed(lp, i), "out of range: spin rates must increase", "an increasing list");
        a.modes.omega_sweep_rad_s.push_back(v);
      }
    }
  }
  const bool transient = a.type == AnalysisSpec::Type::Transient;
  if (periodic) {
    if (!(c.rotor.omega_rad_s > 0.0))
      fail(type_node, m.at("type"),
           "a " + type + " analysis needs a rotating rotor, but rotor omega is " + fmt(c.rotor.omega_rad_s),
           "rotor.omega_rad_s or omega_rpm > 0");
    const TimeFunction& g = c.rotor.omega_time_function;
    if (g.type != TimeFunction::Type::Constant || g.value != 1.0)
      fail(type_node, m.at("type"),
           "a " + type + " analysis needs a constant rotor speed, but rotor.spin_up is set",
           "no rotor.spin_up (the periodic state is at constant omega)");
  }
  if (const Tree* n = m.get("periodic")) {
    if (!periodic)
      fail(m.keyPos("periodic"), m.at("periodic"),
           "periodic settings given but analysis type is '" + type + "'", "type: periodic or trim");
    const MapView pm = map(*n, m.at("periodic"),
                           {"method", "memory", "tol_state", "tol_CT_over_sigma", "tol_beta_deg",
                            "min_revolutions", "max_revolutions"});
    PeriodicSpec& p = a.periodic;
    p.method = choiceOr(pm, "method", {"anderson", "march"}, "anderson") == "anderson"
                   ? PeriodicSpec::Method::Anderson
                   : PeriodicSpec::Method::March;
    if (auto v = optInteger(pm, "memory", kAtLeast1)) p.memory = static_cast<int>(*v);
    p.tol_state = numberOr(pm, "tol_state", p.tol_state, kPositive);
    p.tol_CT_over_sigma_given = pm.get("tol_CT_over_sigma") != nullptr;
    p.tol_CT_over_sigma = numberOr(pm, "tol_CT_over_sigma", p.tol_CT_over_sigma, kPositive);
    p.tol_beta_given = pm.get("tol_beta_deg") != nullptr;
    p.tol_beta_rad = numberOr(pm, "tol_beta_deg", p.tol_beta_rad / kDegToRad, kPositive) * kDegToRad;
    if (auto v = optInteger(pm, "min_revolutions", kAtLeast1)) p.min_revolutions = static_cast<int>(*v);
    if (auto v = optInteger(pm, "max_revolutions", kAtLeast1)) p.max_revolutions = static_cast<int>(*v);
    if (p.max_revolutions < p.min_revolutions)
      fail(*pm.get(pm.get("max_revolutions") ? "max_revolutions" : "min_revolutions"),
           pm.at(pm.get("max_revolutions") ? "max_revolutions" : "min_revolutions"),
           "out of range: max_revolutions " + std::to_string(p.max_revolutions) + " < min_revolutions " +
               std::to_string(p.min_revolutions),
           "max_revolutions >= min_revolutions");
  }

  if (const Tree* n = m.get("floquet")) {
    if (!periodic)
      fail(m.keyPos("floquet"), m.at("floquet"), "floquet settings given but analysis type is '" + type + "'",
           "type: periodic or trim");
    const MapView fm = map(*n, m.at("floquet"), {"modes", "perturbation", "tol", "max_krylov"});
    FloquetSpec& f = a.floquet;
    if (auto v = optInteger(fm, "modes", kAtLeast1)) f.modes = static_cast<int>(*v);
    f.perturbation = numberOr(fm, "perturbation", f.perturbation, kPositive);
    f.tol = numberOr(fm, "tol", f.tol, kPositive);
    if (auto v = optInteger(fm, "max_krylov", kAtLeast1)) f.max_krylov = static_cast<int>(*v);
    if (f.modes == 0) f.modes = 12;
  }

  if (const Tree* n = m.get("checks")) {  // validity checks of the answer (docs/theory.md)
    const MapView cm = map(*n, m.at("checks"), {"strain_limit", "strict"});
    a.checks.strain_limit = numberOr(cm, "strain_limit", a.checks.strain_limit, kPositive);
    if (const Tree* b = cm.get("strict")) a.checks.strict = boolean(*b, cm.at("strict"));
  }

  if (const Tree* n = m.get("integrator")) {
    using I = AnalysisSpec::Integrator;
    const std::string name =
        choice(*n, m.at("integrator"),
               {"auto", "bdf2", "ida", "sdirk3", "esdirk3", "sdirk4", "esdirk4", "generalized_alpha"});
    for (I i : {I::Auto, I::Bdf2, I::Ida, I::Sdirk3, I::Esdirk3, I::Sdirk4, I::Esdirk4, I::GeneralizedAlpha})
      if (name == integratorName(i)) a.integrator = i;
  }
  if (const Tree* n = m.get("generalized_alpha")) {
    if (a.integrator != AnalysisSpec::Integrator::GeneralizedAlpha)
      fail(m.keyPos("generalized_alpha"), m.at("generalized_alpha"),
           "generalized_alpha settings given but the integrator is not generalized_alpha",
           "integrator: generalized_alpha");
    const MapView gm = map(*n, m.at("generalized_alpha"), {"rho_inf"});
    if (const Tree* r = gm.get("rho_inf")) {
      const double v = number(*r, gm.at("rho_inf"));
      if (!(v >= 0.0 && v <= 1.0))
        fail(*r, gm.at("rho_inf"), "out of range: " + r->text, "a number in [0, 1]");
      a.generalized_alpha.rho_inf = v;
    }
  }
  if (const Tree* n = m.get("ida")) {
    if (a.integrator != AnalysisSpec::Integrator::Ida)
      fail(m.keyPos("ida"), m.at("ida"), "ida settings given but the integrator is not ida",
           "integrator: ida");
    const MapView im = map(*n, m.at("ida"), {"rtol", "atol", "max_order", "linear", "calc_ic"});
    a.ida.rtol = numberOr(im, "rtol", a.ida.rtol, kPositive);
    a.ida.atol = numberOr(im, "atol", a.ida.atol, kPositive);
    if (const Tree* o = im.get("max_order")) {
      const long long v = integer(*o, im.at("max_order"));
      if (v < 1 || v > 5)
        fail(*o, im.at("max_order"), "out of range: " + o->text, "an integer in [1, 5] (2 advised)");
      a.ida.max_order = static_cast<int>(v);
    }
    a.ida.linear = choiceOr(im, "linear", {"project", "sundials_klu"}, "project") == "project"
                       ? IdaSpec::Linear::Project
                       : IdaSpec::Linear::SundialsKlu;
    if (const Tree* b = im.get("calc_ic")) a.ida.calc_ic = boolean(*b, im.at("calc_ic"));
  }

  const double omega = c.rotor.omega_rad_s;
  const auto need_omega = [&](const std::string& k) {
    if (!(omega > 0.0))
      fail(*m.get(k), m.at(k), k + " needs a rotating rotor, but rotor omega is " + fmt(omega),
           "rotor.omega_rad_s or omega_rpm > 0, or " + std::string(k == "revolutions" ? "t_end_s" : "dt_s"));
  };

  const Tree* dt = m.get("dt_s");
  const Tree* spr = m.get("steps_per_rev");
  if (dt && spr)
    fail(m.keyPos("steps_per_rev"), m.at("steps_per_rev"), "give either dt_s or steps_per_rev, not both",
         "exactly one of dt_s, steps_per_rev");
  if (dt) a.dt_s = number(*dt, m.at("dt_s"), kPositive);
  if (spr) {
    const long long n = integer(*spr, m.at("steps_per_rev"));
    need_omega("steps_per_rev");
    a.dt_s = 2.0 * std::numbers::pi / (omega * static_cast<double>(n));
  }
  if (transient && !dt && !spr)
    fail(t, m.at("dt_s"), "missing required key 'dt_s' (or 'steps_per_rev')",
         "dt_s > 0 (s) or steps_per_rev >= 1 for a transient analysis");
  if (periodic) {
    if (!dt && !spr)
      fail(t, m.at("steps_per_rev"), "missing required key 'steps_per_rev' (or 'dt_s')",
           "steps_per_rev >= 8 for a " + type + " analysis");
    const double period = 2.0 * std::numbers::pi / omega;
    const double steps = period / a.dt_s;
    const long long ns = std::llround(steps);
    if (dt && std::abs(steps - static_cast<double>(ns)) > 1e-9 * steps)
      fail(*dt, m.at("dt_s"),
           "dt_s " + fmt(a.dt_s) + " s does not divide the revolution (" + fmt(period) +
               " s) into whole steps",
           "steps_per_rev (or dt_s = 2 pi/(omega N))");
    if (ns < 8)
      fail(dt ? *dt : *spr, m.at(dt ? "dt_s" : "steps_per_rev"),
           "out of range: " + std::to_string(ns) + " steps per revolution",
           "at least 8 steps per revolution");
    a.steps_per_rev = static_cast<int>(ns);
    a.dt_s = period / static_cast<double>(ns);
  }

  const Tree* tend = m.get("t_end_s");
  const Tree* revs = m.get("revolutions");
  if (tend && revs)
    fail(m.keyPos("revolutions"), m.at("revolutions"), "give either t_end_s or revolutions, not both",
         "exactly one of t_end_s, revolutions");
  if (tend) a.t_end_s = number(*tend, m.at("t_end_s"), kPositive);
  if (revs) {
    const double n = number(*revs, m.at("revolutions"), kPositive);
    need_omega("revolutions");
    a.t_end_s = n * 2.0 * std::numbers::pi / omega;
  }
  if (periodic && (tend || revs)) {  // the bound on each periodic solution's revolutions
    const std::string k = tend ? "t_end_s" : "revolutions";
    const Tree* pn = m.get("periodic");
    if (pn && pn->find("max_revolutions"))
      fail(m.keyPos(k), m.at(k), "give either " + k + " or periodic.max_revolutions, not both",
           "one bound on the revolutions of a periodic solution");
    const double nrev = a.t_end_s * omega / (2.0 * std::numbers::pi);
    a.periodic.max_revolutions = static_cast<int>(std::max(1.0, std::ceil(nrev - 1e-9)));
    if (a.periodic.max_revolutions < a.periodic.min_revolutions)
      fail(tend ? *tend : *revs, m.at(k),
           "out of range: " + fmt(nrev) + " revolutions < periodic.min_revolutions " +
               std::to_string(a.periodic.min_revolutions),
           "at least min_revolutions (a periodic solution needs two revolutions to compare)");
  }
  if (transient && !tend && !revs)
    fail(t, m.at("t_end_s"), "missing required key 't_end_s' (or 'revolutions')",
         "t_end_s > 0 (s) or revolutions > 0 for a transient analysis");
  if (transient && a.t_end_s < a.dt_s * (1.0 - 1.0e-12)) {
    const Tree& n = tend ? *tend : *revs;
    fail(n, m.at(tend ? "t_end_s" : "revolutions"),
         "out of range: the end time " + fmt(a.t_end_s) + " s is shorter than one time step (" + fmt(a.dt_s) +
             " s)",
         "t_end_s >= dt_s");
  }

  if (const Tree* n = m.get("newton")) {
    const MapView nm = map(*n, m.at("newton"), {"tol", "max_iter"});
    a.newton.tol = numberOr(nm, "tol", a.newton.tol, kPositive);
    if (auto v = optInteger(nm, "max_iter", kAtLeast1)) a.newton.max_iter = static_cast<int>(*v);
  }
  a.initial_state = choiceOr(m, "initial_state", {"steady", "undeformed"}, "steady") == "steady"
                        ? AnalysisSpec::InitialState::Steady
                        : AnalysisSpec::InitialState::Undeformed;
  if (auto v = optInteger(m, "output_every", kAtLeast1)) a.output_every = static_cast<int>(*v);
  a.linear_solver = choiceOr(m, "linear_solver", {"umfpack", "klu"}, "klu") == "klu"
                        ? AnalysisSpec::LinearSolver::Klu
                        : AnalysisSpec::LinearSolver::Umfpack;
  a.jacobian_update = choiceOr(m, "jacobian_update", {"full", "modified"}, "modified") == "full"
                          ? AnalysisSpec::JacobianUpdate::Full
                          : AnalysisSpec::JacobianUpdate::Modified;
  if (const Tree* n = m.get("continuation")) {
    const MapView cm = map(*n, m.at("continuation"), {"min_fraction", "max_steps"});
    a.continuation_min_fraction =
        numberOr(cm, "min_fraction", a.continuation_min_fraction,
                 Check{[](double v) { return v > 0.0 && v <= 1.0; }, "a number in (0, 1]"});
    if (auto v = optInteger(cm, "max_steps", kAtLeast1)) a.continuation_max_steps = static_cast<int>(*v);
  }
}

}  // namespace rotorsim::case_reader_detail
