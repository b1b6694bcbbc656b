// Writes the resolved CaseSpec as YAML text by hand (no YAML library): see resolved_case_writer.hpp.
#include "rotorsim/io/resolved_case_writer.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

namespace rotorsim {

std::string yamlDouble(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (v == 0.0) return "0.0";  // also for -0.0
  // Shortest text that reads back as the same double: fixed notation for moderate magnitudes, else
  // scientific.
  const double a = std::abs(v);
  const std::chars_format f =
      (a >= 1.0e-5 && a < 1.0e16) ? std::chars_format::fixed : std::chars_format::scientific;
  char buf[128];
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, f);
  std::string s = ec == std::errc() ? std::string(buf, p) : std::string("0");
  if (s.find('.') == std::string::npos) {
    const std::size_t e = s.find('e');
    if (e == std::string::npos)
      s += ".0";
    else
      s.insert(e, ".0");
  }
  return s;
}

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0xf];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

template <class Vec>
std::string flow(const Vec& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(v.size()); ++i) {
    if (i) s += ", ";
    s += yamlDouble(v(i));
  }
  return s + "]";
}

std::string flowVector(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + yamlDouble(v[i]);
  return s + "]";
}

std::string timeFunction(const TimeFunction& f) {
  switch (f.type) {
    case TimeFunction::Type::Constant: return "{type: constant, value: " + yamlDouble(f.value) + "}";
    case TimeFunction::Type::Sine:
      return "{type: sine, omega_rad_s: " + yamlDouble(f.omega_rad_s) +
             ", phase_rad: " + yamlDouble(f.phase_rad) + "}";
    case TimeFunction::Type::Ramp:
      return "{type: ramp, t_start_s: " + yamlDouble(f.t_start_s) + ", t_ramp_s: " + yamlDouble(f.t_ramp_s) +
             "}";
    case TimeFunction::Type::Table:
      return "{type: table, t_s: " + flowVector(f.t_s) + ", g: " + flowVector(f.g) + "}";
  }
  return "{}";
}

const char* frameName(LoadFrame f) { return f == LoadFrame::A ? "a" : "B"; }

class Out {
public:
  Out(std::ostream& os, int base) : os_(os), base_(base) {}
  void line(int level, const std::string& text) {
    os_ << std::string(static_cast<std::size_t>(base_ + 2 * level), ' ') << text << '\n';
  }
  void matrix(int level, const std::string& key, const Matrix6d& m) {
    line(level, key + ":");
    for (int i = 0; i < 6; ++i) line(level + 1, "- " + flow(m.row(i)));
  }

private:
  std::ostream& os_;
  int base_;
};

}  // namespace

void writeResolvedCase(std::ostream& os, const CaseSpec& c, int indent) {
  Out o(os, indent);
  o.line(0, "file: " + quoted(c.file));
  o.line(0, "schema_version: " + std::to_string(c.schema_version));
  o.line(0, "name: " + quoted(c.name));

  const AnalysisSpec& a = c.analysis;
  o.line(0, "analysis:");
  o.line(1, std::string("type: ") + (a.type == AnalysisSpec::Type::Static      ? "static"
                                     : a.type == AnalysisSpec::Type::Transient ? "transient"
                                     : a.type == AnalysisSpec::Type::Modes     ? "modes"
                                     : a.type == AnalysisSpec::Type::Periodic  ? "periodic"
                                                                               : "trim"));
  const bool periodic = a.type == AnalysisSpec::Type::Periodic || a.type == AnalysisSpec::Type::Trim;
  if (periodic) {
    const PeriodicSpec& p = a.periodic;
    o.line(1, "steps_per_rev: " + std::to_string(a.steps_per_rev));
    o.line(1, "periodic: {tol_state: " + yamlDouble(p.tol_state) + ", tol_CT_over_sigma: " +
                  yamlDouble(p.tol_CT_over_sigma) + ", tol_beta_rad: " + yamlDouble(p.tol_beta_rad) +
                  ", min_revolutions: " + std::to_string(p.min_revolutions) +
                  ", max_revolutions: " + std::to_string(p.max_revolutions) +
                  "}  # under trim, output tolerances not given are a tenth of the trim tolerances");
  }
  if (a.type == AnalysisSpec::Type::Modes) {
    std::string sweep;
    for (double w : a.modes.omega_sweep_rad_s) sweep += (sweep.empty() ? "" : ", ") + yamlDouble(w);
    o.line(1, "modes: {count: " + std::to_string(a.modes.count) + ", omega_sweep_rad_s: [" + sweep + "]}");
  }
  o.line(1, std::string("integrator: ") + (a.integrator == AnalysisSpec::Integrator::Ida ? "ida" : "bdf2"));
  if (a.integrator == AnalysisSpec::Integrator::Ida)
    o.line(1, "ida: {rtol: " + yamlDouble(a.ida.rtol) + ", atol: " + yamlDouble(a.ida.atol) +
                  ", max_order: " + std::to_string(a.ida.max_order) +
                  ", linear: " + (a.ida.linear == IdaSpec::Linear::Project ? "project" : "sundials_klu") +
                  ", calc_ic: " + (a.ida.calc_ic ? "true" : "false") + "}");
  o.line(1, "dt_s: " + yamlDouble(a.dt_s));
  o.line(1, "t_end_s: " + yamlDouble(a.t_end_s));
  o.line(1, "newton: {tol: " + yamlDouble(a.newton.tol) + ", max_iter: " + std::to_string(a.newton.max_iter) +
                "}");
  o.line(1, std::string("initial_state: ") +
                (a.initial_state == AnalysisSpec::InitialState::Steady ? "steady" : "undeformed"));
  o.line(1, "output_every: " + std::to_string(a.output_every));
  o.line(1, std::string("linear_solver: ") +
                (a.linear_solver == AnalysisSpec::LinearSolver::Klu ? "klu" : "umfpack"));
  o.line(1, std::string("jacobian_update: ") +
                (a.jacobian_update == AnalysisSpec::JacobianUpdate::Full ? "full" : "modified"));
  o.line(1, "continuation: {min_fraction: " + yamlDouble(a.continuation_min_fraction) +
                ", max_steps: " + std::to_string(a.continuation_max_steps) + "}");

  const RotorSpec& r = c.rotor;
  o.line(0, "rotor:");
  o.line(1, "blades: " + std::to_string(r.blades));
  o.line(1, "omega_rad_s: " + yamlDouble(r.omega_rad_s));
  o.line(1, std::string("rotation: ") + (r.clockwise ? "cw" : "ccw"));
  o.line(1, "spin_up: " + timeFunction(r.omega_time_function));
  o.line(1, "root: {type: clamped}");
  const BladeSpec& b = r.blade;
  o.line(1, "blade:");
  o.line(2, "root_radius_m: " + yamlDouble(b.root_radius_m));
  o.line(2, "length_m: " + yamlDouble(b.length_m));
  o.line(2, "tip_radius_m: " + yamlDouble(b.root_radius_m + b.length_m));
  o.line(2, "elements: " + std::to_string(b.elements));
  if (b.twist.empty()) {
    o.line(2, "twist: []");
  } else {
    o.line(2, "twist:");
    for (const auto& t : b.twist)
      o.line(3, "- {r_m: " + yamlDouble(t.r_m) + ", twist_rad: " + yamlDouble(t.twist_rad) + "}");
  }
  if (b.sections.empty()) {
    o.line(2, "sections: []");
  } else {
    o.line(
        2,
        "sections:  # [F1 F2 F3 M1 M2 M3] = stiffness [g11 2g12 2g13 k1 k2 k3]; compliance = stiffness^-1");
    for (const auto& s : b.sections) {
      o.line(3, "- r_m: " + yamlDouble(s.r_m));
      o.matrix(4, "stiffness", s.stiffness);
      o.matrix(4, "compliance", s.compliance);
      o.matrix(4, "mass", s.mass);
    }
  }

  if (c.point_loads.empty()) {
    o.line(0, "point_loads: []");
  } else {
    o.line(0, "point_loads:");
    for (const auto& p : c.point_loads) {
      const char* at = p.at == PointLoad::At::Tip ? "tip" : p.at == PointLoad::At::Root ? "root" : "station";
      o.line(1, std::string("- at: ") + at);
      o.line(2, "r_m: " + yamlDouble(p.r_m));
      o.line(2, std::string("frame: ") + frameName(p.frame));
      o.line(2, "force_N: " + flow(p.force_N));
      o.line(2, "moment_Nm: " + flow(p.moment_Nm));
      o.line(2, "time_function: " + timeFunction(p.time_function));
    }
  }

  if (c.distributed_loads.empty()) {
    o.line(0, "distributed_loads: []");
  } else {
    o.line(0, "distributed_loads:");
    for (const auto& d : c.distributed_loads) {
      o.line(1, "- file: " + quoted(d.file));
      o.line(2, std::string("frame: ") + frameName(d.frame));
      o.line(2, "time_function: " + timeFunction(d.time_function));
      o.line(2, "r_m: " + flowVector(d.r_m));
      o.line(2, "psi_rad: " + flowVector(d.psi_rad));
      if (d.values.empty()) {
        o.line(2, "values: []");
      } else {
        o.line(2, "values:  # [fx_N_m, fy_N_m, fz_N_m, mx_Nm_m, my_Nm_m, mz_Nm_m], row ir*npsi + ipsi");
        for (const auto& v : d.values) o.line(3, "- " + flow(v));
      }
    }
  }

  if (a.type == AnalysisSpec::Type::Trim) {
    const TrimSpec& t = c.trim;
    static const char* tn[3] = {"CT_over_sigma", "beta_1c_rad", "beta_1s_rad"};
    static const char* cn[6] = {"collective", "cyclic_cos", "cyclic_sin", "height", "tilt_cos", "tilt_sin"};
    o.line(0, "trim:");
    o.line(1, "targets:");
    for (std::size_t i = 0; i < t.targets.size(); ++i)
      o.line(2, std::string(tn[static_cast<int>(t.targets[i])]) + ": " + yamlDouble(t.target_values[i]));
    std::string cl;
    for (auto ctl : t.controls) cl += (cl.empty() ? "" : ", ") + std::string(cn[static_cast<int>(ctl)]);
    o.line(1, "controls: [" + cl + "]");
    o.line(1, "tol: {CT_over_sigma: " + yamlDouble(t.tol_CT_over_sigma) +
                  ", beta_rad: " + yamlDouble(t.tol_beta_rad) + "}");
    o.line(1, "max_iter: " + std::to_string(t.max_iter));
    o.line(1, "max_step_rad: " + yamlDouble(t.max_step_rad));
    o.line(1, "perturbation_rad: " + yamlDouble(t.perturbation_rad));
  }
  o.line(0, "output:");
  o.line(1, "every: " + std::to_string(c.output.every));
  o.line(1, "harmonics: " + std::to_string(c.output.harmonics) + "  # < 0: max(10, 2 N_blades)");
  o.line(1, "stations_r_over_R: " + flowVector(c.output.stations_r_over_R));
}

}  // namespace rotorsim
