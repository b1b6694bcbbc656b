// analysis.type periodic | trim (CASE_FORMAT.md): the periodic march, wind-tunnel trim, and the outputs of
// the final revolution (re-marched from its starting snapshot with every writer on, so the files and the
// trim figures come from the same revolution bit for bit).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>

#include "output_writers.hpp"
#include "periodic_run.hpp"
#include "rotorsim/io/resolved_case_writer.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/solve/steady_solver.hpp"
#include "rotorsim/trim/harmonic_analysis.hpp"
#include "rotorsim/trim/periodic_solver.hpp"
#include "rotorsim/trim/rotor_march.hpp"
#include "rotorsim/trim/wind_tunnel_trim.hpp"

namespace rotorsim::detail {

namespace {

constexpr double kDeg = M_PI / 180.0;

const char* controlName(TrimSpec::Control c) {
  switch (c) {
    case TrimSpec::Control::Collective: return "collective_deg";
    case TrimSpec::Control::CyclicCos: return "cyclic_cos_deg";
    case TrimSpec::Control::CyclicSin: return "cyclic_sin_deg";
    case TrimSpec::Control::Height: return "height_m";
    case TrimSpec::Control::TiltCos: return "tilt_cos_deg";
    case TrimSpec::Control::TiltSin: return "tilt_sin_deg";
  }
  return "";
}

const char* targetName(TrimSpec::Target t) {
  switch (t) {
    case TrimSpec::Target::CT_over_sigma: return "CT_over_sigma";
    case TrimSpec::Target::Beta1c: return "beta_1c_deg";
    case TrimSpec::Target::Beta1s: return "beta_1s_deg";
  }
  return "";
}
double targetDisplay(TrimSpec::Target t) { return t == TrimSpec::Target::CT_over_sigma ? 1.0 : 1.0 / kDeg; }
double targetValue(TrimSpec::Target t, const RevolutionOutputs& o) {
  switch (t) {
    case TrimSpec::Target::CT_over_sigma: return o.CT_over_sigma;
    case TrimSpec::Target::Beta1c: return o.beta1c;
    case TrimSpec::Target::Beta1s: return o.beta1s;
  }
  return 0.0;
}

/// The three control values of the drive's mode (θ0, θ1c, θ1s or h, α_c, α_s), SI.
Eigen::Vector3d driveControls(const PitchLinkDrive& d) {
  return d.mode == PitchLinkDrive::Mode::Controls ? Eigen::Vector3d(d.theta0, d.theta1c, d.theta1s)
                                                  : Eigen::Vector3d(d.height, d.tilt_c, d.tilt_s);
}
int controlSlot(TrimSpec::Control c) {
  switch (c) {
    case TrimSpec::Control::Collective:
    case TrimSpec::Control::Height: return 0;
    case TrimSpec::Control::CyclicCos:
    case TrimSpec::Control::TiltCos: return 1;
    default: return 2;
  }
}

/// The periodic tolerances of the case (under trim: a tenth of the trim tolerances unless given).
PeriodicOptions periodicOptions(const CaseSpec& spec) {
  const PeriodicSpec& p = spec.analysis.periodic;
  const bool trimming = spec.analysis.type == AnalysisSpec::Type::Trim;
  PeriodicOptions o;
  o.tol_state = p.tol_state;
  o.tol_CT_over_sigma =
      trimming && !p.tol_CT_over_sigma_given ? 0.1 * spec.trim.tol_CT_over_sigma : p.tol_CT_over_sigma;
  o.tol_beta_rad = trimming && !p.tol_beta_given ? 0.1 * spec.trim.tol_beta_rad : p.tol_beta_rad;
  o.min_revolutions = p.min_revolutions;
  o.max_revolutions = p.max_revolutions;
  return o;
}

/// The trim iteration's settings from the case; c0 = the drive's current values of the trimmed controls.
/// The swashplate form moves the link's lower end: Δz ≈ h·Δθ (height, h the horn arm), r_C·Δα (tilts), so
/// its steps are the pitch steps converted through the horn arm.
TrimOptions trimOptions(const TrimSpec& ts, const PitchLinkDrive& d0, Eigen::VectorXd& c0) {
  const auto nt = static_cast<Eigen::Index>(ts.targets.size());
  const double arm = (d0.horn_arm - d0.horn_arm.dot(d0.pitch_axis) * d0.pitch_axis).norm();
  const double rc = std::hypot(d0.C0(0), d0.C0(1));
  TrimOptions o;
  o.targets.resize(nt);
  o.tol.resize(nt);
  o.target_display_scale.resize(nt);
  o.perturbation.resize(nt);
  o.max_step.resize(nt);
  c0.resize(nt);
  const Eigen::Vector3d cur = driveControls(d0);
  for (Eigen::Index e = 0; e < nt; ++e) {
    const auto i = static_cast<std::size_t>(e);
    o.targets(e) = ts.target_values[i];
    o.tol(e) = ts.targets[i] == TrimSpec::Target::CT_over_sigma ? ts.tol_CT_over_sigma : ts.tol_beta_rad;
    o.target_display_scale(e) = targetDisplay(ts.targets[i]);
    o.target_names.emplace_back(targetName(ts.targets[i]));
    const TrimSpec::Control c = ts.controls[i];
    o.control_names.emplace_back(controlName(c));
    const double per_rad = c == TrimSpec::Control::Height                                       ? arm
                           : c == TrimSpec::Control::TiltCos || c == TrimSpec::Control::TiltSin ? arm / rc
                                                                                                : 1.0;
    o.perturbation(e) = ts.perturbation_rad * per_rad;
    o.max_step(e) = ts.max_step_rad * per_rad;
    c0(e) = cur(controlSlot(c));
  }
  o.max_iter = ts.max_iter;
  return o;
}

/// trim.csv's columns (CASE_FORMAT.md): the three controls of the drive's form, the achieved outputs, one
/// target column per target, the residual and whether the Jacobian was rebuilt.
std::vector<std::string> trimColumns(const TrimSpec& ts, bool swash) {
  std::vector<std::string> cols{"iteration", "revolutions"};
  const char* plain[3] = {"collective_deg", "cyclic_cos_deg", "cyclic_sin_deg"};
  const char* sw[3] = {"height_m", "tilt_cos_deg", "tilt_sin_deg"};
  for (int k = 0; k < 3; ++k) cols.emplace_back(swash ? sw[k] : plain[k]);
  for (const char* q : {"CT_over_sigma", "beta_0_deg", "beta_1c_deg", "beta_1s_deg"}) cols.emplace_back(q);
  for (TrimSpec::Target t : ts.targets) cols.push_back(std::string("target_") + targetName(t));
  cols.emplace_back("residual_norm");
  cols.emplace_back("jacobian_rebuilt");
  return cols;
}

/// The rotor as a trim plant: controls → periodic solution, warm-started from the current march state.
class RotorTrimPlant final : public TrimPlant {
public:
  RotorTrimPlant(RotorMarch& march, const PeriodicOptions& popt, const TrimSpec& trim,
                 std::function<void(int, const RevolutionOutputs&)> on_rev)
      : march_(march), popt_(popt), trim_(trim), on_rev_(std::move(on_rev)) {}

  void setControls(const Eigen::VectorXd& c) {
    MultiBladeSystem& sys = march_.system();
    for (int m = 0; m < sys.blades(); ++m) {
      PitchLinkDrive* d = sys.blade(m).pitchDrive();
      Eigen::Vector3d v = driveControls(*d);
      for (std::size_t j = 0; j < trim_.controls.size(); ++j)
        v(controlSlot(trim_.controls[j])) = c(static_cast<Eigen::Index>(j));
      if (d->mode == PitchLinkDrive::Mode::Controls) {
        d->theta0 = v(0);
        d->theta1c = v(1);
        d->theta1s = v(2);
      } else {
        d->height = v(0);
        d->tilt_c = v(1);
        d->tilt_s = v(2);
      }
    }
    controls_ = c;
  }

  bool periodicSolution(const Eigen::VectorXd& c, Eigen::VectorXd& y, std::string& why) override {
    // New controls are blended in over the first revolution, g = 3s² − 2s³ (s = time fraction): a step
    // would ring the lightly damped torsion and feathering modes.
    const Eigen::VectorXd from = controls_.size() == c.size() ? controls_ : c;
    const double t0 = march_.time(), T = march_.dt() * march_.stepsPerRevolution();
    march_.setBeforeStep([this, from, c, t0, T](double t) {
      const double s = std::clamp((t - t0) / T, 0.0, 1.0);
      setControls(from + (3 * s * s - 2 * s * s * s) * (c - from));
    });
    last_ = solvePeriodic(march_, popt_, [&](int k, const RevolutionOutputs& o) {
      if (on_rev_) on_rev_(k, o);
    });
    march_.setBeforeStep({});
    setControls(c);
    y.resize(static_cast<Eigen::Index>(trim_.targets.size()));
    for (std::size_t i = 0; i < trim_.targets.size(); ++i)
      y(static_cast<Eigen::Index>(i)) = targetValue(trim_.targets[i], last_.last);
    if (last_.step_failed) {
      why = last_.reason;
      return false;
    }
    if (!last_.converged) ++not_periodic_;  // used anyway: the trim residual judges it
    return true;
  }
  void save(Slot s) override {
    Saved& v = slot(s);
    v.march = march_.snapshot();
    v.result = last_;
    v.controls = controls_;
  }
  void restore(Slot s) override {
    const Saved& v = slot(s);
    march_.restore(v.march);
    last_ = v.result;
    setControls(v.controls);
  }
  const PeriodicResult& last() const { return last_; }
  /// Periodic solutions that reached max_revolutions (used as they were: the trim residual judges them).
  int notPeriodic() const { return not_periodic_; }

private:
  struct Saved {
    MarchSnapshot march;
    PeriodicResult result;
    Eigen::VectorXd controls;
  };
  Saved& slot(Slot s) { return s == Slot::Base ? base_ : best_; }
  RotorMarch& march_;
  PeriodicOptions popt_;
  const TrimSpec& trim_;
  std::function<void(int, const RevolutionOutputs&)> on_rev_;
  PeriodicResult last_;
  Eigen::VectorXd controls_;
  Saved base_, best_;
  int not_periodic_ = 0;
};

/// Every row of the per-step files also feeds the harmonic analysis: quantity FILE.COLUMN, with the radial
/// station appended for the files with one row per station (stations, span, airloads: "@r/R=0.7").
void writeHarmonicSinks(Outputs& out, AeroOutputs* aout, HarmonicCollector& coll, int blades, double radius) {
  auto sink = [&coll, blades, radius](const CsvWriter& w, const double* v, int ints) {
    const std::string stem = std::filesystem::path(w.path()).stem().string();
    const auto& cols = w.columns();
    const int blade = ints >= 1 ? static_cast<int>(std::llround(v[2])) : 0;
    const double psi = v[1] * kDeg + (blade >= 1 ? 2.0 * M_PI * (blade - 1) / blades : 0.0);
    std::size_t first = static_cast<std::size_t>(2 + ints);
    double station = -1.0;                           // r/R of a per-station row
    if (stem == "stations" || stem == "airloads") {  // columns r_m, r_over_R or r_over_R, r_m name it
      station = stem == "stations" ? v[3] : v[4];
      first = 5;
    } else if (stem == "span") {  // blade, element, then r_m
      station = v[4] / radius;
      first = 5;
    }
    std::string suffix;
    if (station >= 0.0) {
      char b[32];
      std::snprintf(b, sizeof b, "@r/R=%.4g", station);
      suffix = b;
    }
    for (std::size_t i = first; i < cols.size(); ++i)
      coll.add(stem + "." + cols[i] + suffix, blade, psi, v[i]);
  };
  for (CsvWriter* w : out.writers()) w->setSink(sink);
  if (aout)
    for (CsvWriter* w : {&aout->air, &aout->rotor, &aout->inflow}) w->setSink(sink);
}

}  // namespace

RunSummary runPeriodic(const CaseSpec& spec, const std::string& outdir, bool show_progress) {
  const auto t_start = std::chrono::steady_clock::now();
  RunSummary sum;
  const auto& an = spec.analysis;
  const bool trimming = an.type == AnalysisSpec::Type::Trim;
  const auto rotor = makeRotor(spec, spec.rotor.omega_rad_s);
  MultiBladeSystem& sys = *rotor;
  auto lin = makeSolver(an.linear_solver);
  NewtonOptions nopt;
  nopt.tol = an.newton.tol;
  nopt.max_iter = an.newton.max_iter;
  nopt.modified = false;  // the steady start uses full Newton
  NewtonSolver newton(sys, *lin, nopt);
  const bool modified = an.jacobian_update == AnalysisSpec::JacobianUpdate::Modified;
  std::unique_ptr<RotorAerodynamics> aero;
  if (spec.rotor.aero.enabled) {
    aero = std::make_unique<RotorAerodynamics>(spec.rotor, spec.flight, sys);
    std::ofstream af(outdir + "/airfoil_used.csv");
    aero->writeAirfoils(af);
  }
  const int nb = sys.blades();
  const int S = an.steps_per_rev;

  const PeriodicOptions popt = periodicOptions(spec);

  std::string reason;
  bool failed = false;
  SteadyResult steady;
  std::string coupled_reason;
  Eigen::VectorXd x = sys.undeformedState(0.0, false);
  if (an.initial_state == AnalysisSpec::InitialState::Steady) {
    steady = steadyStart(an, sys, aero.get(), newton, x, coupled_reason);
    if (!steady.converged) {
      failed = true;
      reason = std::string("steady start failed: ") + steady.reason;
    }
  }
  sum.newton_iterations += steady.newton_iterations;

  RotorMarch march(sys, newton, aero.get(), S, an.dt_s, modified);
  march.start(x);

  // revolutions.csv: every revolution marched (all periodic solutions, finite differences included)
  CsvWriter revs(outdir + "/revolutions.csv", {"revolution", "time_s", "solution", "CT_over_sigma",
                                               "beta_0_deg", "beta_1c_deg", "beta_1s_deg", "state_change"});
  long rev_count = 0;
  int solution = 1;
  auto on_rev = [&](int k, const RevolutionOutputs& o) {
    ++rev_count;
    const double v[8] = {double(rev_count), march.time(),    double(solution), o.CT_over_sigma,
                         o.beta0 / kDeg,    o.beta1c / kDeg, o.beta1s / kDeg,  o.state_change};
    revs.row(v, 0);
    revs.flush();
    if (show_progress)
      std::fprintf(
          stderr,
          "\r%s: solution %d, revolution %d (%ld in all): CT/sigma %.6f, beta1c %.4f, beta1s %.4f deg  ",
          spec.name.c_str(), solution, k, rev_count, o.CT_over_sigma, o.beta1c / kDeg, o.beta1s / kDeg);
  };

  PeriodicResult final_periodic;
  TrimResult trim_result;
  std::unique_ptr<RotorTrimPlant> plant;
  std::unique_ptr<CsvWriter> trim_csv;
  TrimOptions topt;
  const std::size_t nt = spec.trim.targets.size();
  try {
    if (!failed && !trimming) {
      final_periodic = solvePeriodic(march, popt, on_rev);
      if (final_periodic.step_failed || !final_periodic.converged) {
        failed = true;
        reason = final_periodic.reason;
      }
    } else if (!failed && !sys.blade(0).pitchDrive()) {
      failed = true;
      reason = "trim needs a pitch link (rotor.control with a pitch hinge in rotor.root.hinges)";
    } else if (!failed) {
      const TrimSpec& ts = spec.trim;
      const PitchLinkDrive& d0 = *sys.blade(0).pitchDrive();
      Eigen::VectorXd c0;
      topt = trimOptions(ts, d0, c0);
      const bool swash = d0.mode == PitchLinkDrive::Mode::Swashplate;
      trim_csv = std::make_unique<CsvWriter>(outdir + "/trim.csv", trimColumns(ts, swash));
      plant = std::make_unique<RotorTrimPlant>(march, popt, ts, on_rev);
      trim_result = solveTrim(*plant, c0, topt, [&](const TrimIteration& it) {
        const PeriodicResult& p = plant->last();
        const Eigen::Vector3d cv = driveControls(*sys.blade(0).pitchDrive());
        std::vector<double> v{double(it.iteration), double(rev_count)};
        for (int k = 0; k < 3; ++k) v.push_back(cv(k) * (swash && k == 0 ? 1.0 : 1.0 / kDeg));
        for (double q :
             {p.last.CT_over_sigma, p.last.beta0 / kDeg, p.last.beta1c / kDeg, p.last.beta1s / kDeg})
          v.push_back(q);
        for (std::size_t i = 0; i < nt; ++i) v.push_back(ts.target_values[i] * targetDisplay(ts.targets[i]));
        v.push_back(it.residual_norm);
        v.push_back(it.jacobian_rebuilt ? 1.0 : 0.0);
        trim_csv->row(v.data(), 0);
        trim_csv->flush();
        ++solution;
      });
      // `solution` counts accepted points only; the finite-difference solutions share its number
      final_periodic = plant->last();
      sum.trim_iterations = trim_result.iterations;
      if (!trim_result.converged) {
        failed = true;
        reason = trim_result.reason;
      }
    }
  } catch (const std::exception& e) {
    failed = true;
    reason = e.what();
  }
  if (show_progress) std::fprintf(stderr, "\n");

  // Output pass: re-march the final (or best) revolution from its start with every writer on.
  const bool have_revolution = final_periodic.revolutions > 0 && !final_periodic.step_failed;
  const int n_max = spec.output.harmonics > 0 ? spec.output.harmonics : std::max(10, 2 * nb);
  HarmonicCollector coll(n_max);
  double link_mean = 0, link_half_pp = 0;
  bool have_link = false;
  RevolutionOutputs check;
  if (have_revolution) {
    try {
      Outputs out(outdir, spec.rotor.root == RotorSpec::Root::Articulated, spec.rotor.control.enabled,
                  spec.rotor.clockwise, spec.output.stations_r_over_R, spec.rotor.radius_m);
      if (spec.rotor.control.servos) out.enableServos(outdir);
      std::unique_ptr<AeroOutputs> aout;
      if (aero) aout = std::make_unique<AeroOutputs>(outdir);
      writeHarmonicSinks(out, aout.get(), coll, nb, spec.rotor.radius_m);
      march.restore(final_periodic.start_of_last);
      const int every = std::max(1, spec.output.every);
      const long first = march.step();
      march.revolution(
          check,
          [&](long n, double t, const Eigen::VectorXd& xs, const Eigen::VectorXd& xd) {
            const bool row = (n - first) % every == 0 || n - first == S;
            out.setFileOutput(row);
            out.write(sys, t, xs, xd);
            if (aout) {
              aout->setFileOutput(row);
              aout->write(*aero, sys, t);
            }
            for (int m = 0; m < nb; ++m)
              coll.add("beta_deg", m + 1, sys.blade(m).bladeAzimuth(t),
                       bladeFlapping(sys.blade(m), sys.part(xs, m)) / kDeg);
            if (aero) coll.add("CT_over_sigma", 0, sys.blade(0).azimuth(t), aero->totals().CT_over_sigma);
          },
          true);
      out.flush();
      coll.write(outdir + "/harmonics.csv");
      if (const auto* lf = coll.samples("pitch_link.force_N", 1)) {
        double lo = lf->front(), hi = lf->front(), s = 0;
        for (double v : *lf) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
          s += v;
        }
        link_mean = s / static_cast<double>(lf->size());
        link_half_pp = 0.5 * (hi - lo);
        have_link = true;
      }
    } catch (const std::exception& e) {
      failed = true;
      reason = e.what();
    }
  }
  const MarchStatistics& st = march.statistics();
  sum.ok = !failed;
  sum.exit_code = failed ? 3 : 0;
  sum.reason = reason;
  sum.steps = st.steps;
  sum.newton_iterations += st.newton_iterations;
  sum.revolutions = st.revolutions;
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  std::ofstream y(outdir + "/run.yaml");
  writeRunStatus(y, failed, reason);
  if (failed) {
    y << "failure:\n";
    if (final_periodic.step_failed) {
      const Bdf2Result& f = march.failure();
      y << "  step: " << f.failed_step << "\n  time_s: " << f.failed_time
        << "\n  residual_norm: " << f.failed_residual
        << "\n  residual_norm_definition: \"max |F_i| / scale_i (scaled inf-norm)\"\n";
    }
    y << "  results: \""
      << (have_revolution ? "the output files hold the best revolution reached (see periodic/trim)"
                          : "no revolution completed")
      << "\"\n";
  }
  writeRunHeader(y, spec, sum.wall_time_s, sys, *lin, modified, "march; the steady start uses full Newton");
  y << "  steady:\n    load_steps: " << steady.load_steps
    << "\n    newton_iterations: " << steady.newton_iterations << "\n";
  y << "  march:\n    revolutions: " << st.revolutions << "\n    steps: " << st.steps
    << "\n    newton_iterations: " << st.newton_iterations << "\n    newton_iterations_mean_per_step: "
    << (st.steps ? double(st.newton_iterations) / double(st.steps) : 0.0)
    << "\n    newton_iterations_max_per_step: " << st.max_iterations_per_step
    << "\n    factorizations: " << st.factorizations << "\n";
  y << "  timings_s:\n    assembly: " << newton.timings().assembly_s
    << "\n    factorization: " << newton.timings().factor_s << "\n    solve: " << newton.timings().solve_s
    << "\n    airloads: " << st.airloads_s << "\n    inflow: " << st.inflow_s << "\n";
  y << "periodic:\n";
  y << "  converged: " << (final_periodic.converged ? "true" : "false") << "\n";
  y << "  revolutions: " << final_periodic.revolutions << "  # of the final periodic solution\n";
  y << "  steps_per_rev: " << S << "\n";
  y << "  tolerances: {state: " << popt.tol_state << ", CT_over_sigma: " << popt.tol_CT_over_sigma
    << ", beta_deg: " << popt.tol_beta_rad / kDeg << "}\n";
  y << "  last_change: {state: " << final_periodic.change.state_change
    << ", CT_over_sigma: " << final_periodic.change.CT_over_sigma
    << ", beta_0_deg: " << final_periodic.change.beta0 / kDeg
    << ", beta_1c_deg: " << final_periodic.change.beta1c / kDeg
    << ", beta_1s_deg: " << final_periodic.change.beta1s / kDeg << "}\n";
  const RevolutionOutputs& fo = final_periodic.last;
  y << "  CT_over_sigma: " << fo.CT_over_sigma << "\n  beta_0_deg: " << fo.beta0 / kDeg
    << "\n  beta_1c_deg: " << fo.beta1c / kDeg << "\n  beta_1s_deg: " << fo.beta1s / kDeg << "\n";
  if (have_revolution)
    y << "  output_pass_reproduces: "
      << (check.CT_over_sigma == fo.CT_over_sigma && check.beta1c == fo.beta1c && check.beta1s == fo.beta1s
              ? "true"
              : "false")
      << "  # the re-marched output revolution equals the one the figures come from, bit for bit\n";
  if (have_link)
    y << "  pitch_link_force_N: {blade: 1, mean: " << link_mean << ", half_peak_to_peak: " << link_half_pp
      << "}\n";
  if (have_revolution) {
    y << "  hub_loads_fixed_frame_N_per_rev:  # amplitude of the N/rev harmonic, frame H\n";
    for (const char* q : {"Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"}) {
      const HarmonicCoefficients h = coll.coefficients(std::string("hub_loads.") + q, 0);
      if (nb <= n_max && !h.cos.empty())
        y << "    " << q << ": "
          << std::hypot(h.cos[static_cast<std::size_t>(nb)], h.sin[static_cast<std::size_t>(nb)]) << "\n";
    }
  }
  if (trimming && plant) {
    const PitchLinkDrive& d = *sys.blade(0).pitchDrive();
    const Eigen::Vector3d cv = driveControls(d);
    const bool swash = d.mode == PitchLinkDrive::Mode::Swashplate;
    y << "trim:\n  converged: " << (trim_result.converged ? "true" : "false") << "\n";
    y << "  iterations: " << trim_result.iterations << "\n  best_iteration: " << trim_result.best.iteration
      << "\n  periodic_solutions: " << trim_result.periodic_solutions
      << "\n  jacobian_builds: " << trim_result.jacobian_builds
      << "\n  periodic_solutions_at_max_revolutions: " << plant->notPeriodic()
      << "\n  revolutions: " << st.revolutions << "\n  residual_norm: " << trim_result.best.residual_norm
      << "  # max |achieved - target| / tol\n";
    y << "  controls:\n";
    if (swash)
      y << "    height_m: " << cv(0) << "\n    tilt_cos_deg: " << cv(1) / kDeg
        << "\n    tilt_sin_deg: " << cv(2) / kDeg << "\n";
    else
      y << "    collective_deg: " << cv(0) / kDeg << "\n    cyclic_cos_deg: " << cv(1) / kDeg
        << "\n    cyclic_sin_deg: " << cv(2) / kDeg << "\n";
    y << "  targets:\n";
    for (std::size_t i = 0; i < nt; ++i) {
      const double s = targetDisplay(spec.trim.targets[i]);
      y << "    " << targetName(spec.trim.targets[i]) << ": {target: " << spec.trim.target_values[i] * s
        << ", achieved: " << targetValue(spec.trim.targets[i], fo) * s
        << ", tol: " << topt.tol(static_cast<Eigen::Index>(i)) * s << "}\n";
    }
    if (trim_result.jacobian.size() > 0) {
      y << "  jacobian:  # d(target)/d(control), SI (rad, m), rows as targets, columns as controls\n";
      for (Eigen::Index i = 0; i < trim_result.jacobian.rows(); ++i) {
        y << "    - [";
        for (Eigen::Index j = 0; j < trim_result.jacobian.cols(); ++j)
          y << (j ? ", " : "") << trim_result.jacobian(i, j);
        y << "]\n";
      }
    }
  }
  writeConventions(y);
  y << "  harmonics: \"x = x0 + sum(xnc cos n psi + xns sin n psi); blade quantities on the blade's own "
       "azimuth "
       "psi_m, rotor and hub quantities on the rotor azimuth; phase_deg = atan2(sin, cos)\"\n";
  y << "  flapping: \"beta from the flap hinge angle (tip-equivalent atan2(z_tip, r_tip) without a flap "
       "hinge), "
       "averaged over the blades; beta1c > 0 tip-path plane tilted forward, beta1s > 0 toward psi = 270 "
       "deg\"\n";
  y << "input:\n";
  writeResolvedCase(y, spec);
  return sum;
}

}  // namespace rotorsim::detail
