#include "rotorsim/simulation/simulation.hpp"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include "output_writers.hpp"
#include "periodic_run.hpp"
#include "rotorsim/assembly/beam_mode_kind.hpp"
#include "rotorsim/assembly/beam_system.hpp"
#include "rotorsim/assembly/multi_blade_system.hpp"
#include "rotorsim/coupling/rotor_aerodynamics.hpp"
#include "rotorsim/io/csv_writer.hpp"
#include "rotorsim/io/resolved_case_writer.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/solve/modal_analysis.hpp"
#include "rotorsim/solve/steady_solver.hpp"
#include "rotorsim/time/bdf2.hpp"
#include "rotorsim/time/ida_integrator.hpp"

namespace rotorsim {

namespace {

using namespace detail;

struct ModalRun {
  bool ok = false;
  std::string reason;
  Eigen::VectorXd x;
  std::vector<Mode> modes;
  std::vector<const char*> kinds;
};

ModalRun modalAtOmega(const CaseSpec& spec, double omega) {
  ModalRun mr;
  CaseSpec one = spec;  // blades decouple (fixed hub, prescribed swashplate): blade 1 carries every mode
  one.rotor.blades = 1;
  one.rotor.omega_time_function = TimeFunction{};
  const auto rotor = makeRotor(one, omega);
  BeamSystem& sys = rotor->blade(0);
  auto lin = makeSolver(spec.analysis.linear_solver);
  NewtonOptions no;
  no.tol = spec.analysis.newton.tol;
  no.max_iter = spec.analysis.newton.max_iter;
  NewtonSolver newton(sys, *lin, no);
  mr.x = sys.undeformedState(0.0, true);
  SteadyOptions so;
  so.min_fraction = spec.analysis.continuation_min_fraction;
  so.max_steps = spec.analysis.continuation_max_steps;
  const SteadyResult st = solveSteady(sys, newton, 0.0, mr.x, so);
  if (!st.converged) {
    mr.reason = "steady solve at omega = " + std::to_string(omega) + " rad/s failed: " + st.reason;
    return mr;
  }
  mr.modes = modalAnalysis(sys, *lin, 0.0, mr.x, spec.analysis.modes.count);
  for (const auto& m : mr.modes) mr.kinds.push_back(beamModeKind(sys, mr.x, m.shape));
  mr.ok = true;
  return mr;
}

bool finite(double v) { return std::isfinite(v); }

/// modes.csv, mode_shapes.csv and the fan plot (CASE_FORMAT.md: mode, frequency_hz, frequency_per_rev,
/// damping_ratio, kind; per rev is 0 when Ω = 0).
RunSummary runModes(const CaseSpec& spec, const std::string& outdir) {
  if (spec.rotor.control.servos)  // modalAtOmega takes blade 1 alone: only valid while the blades decouple
    throw std::runtime_error(
        "modes: a servo swashplate couples the blades; the modes analysis takes blade 1 "
        "alone (prescribed swashplate) and does not support servos yet");
  RunSummary sum;
  const double omega = spec.rotor.omega_rad_s;
  const ModalRun nominal = modalAtOmega(spec, omega);
  if (!nominal.ok) {
    sum.exit_code = 3;
    sum.reason = nominal.reason;
    return sum;
  }
  {
    CaseSpec one = spec;
    one.rotor.blades = 1;
    one.rotor.omega_time_function = TimeFunction{};
    const auto rotor = makeRotor(one, omega);
    Outputs out(outdir, spec.rotor.root == RotorSpec::Root::Articulated, spec.rotor.control.enabled,
                spec.rotor.clockwise);  // the steady state the modes are taken about
    if (spec.rotor.control.servos) out.enableServos(outdir);
    out.write(*rotor, 0.0, nominal.x, Eigen::VectorXd::Zero(nominal.x.size()));
  }
  auto writeModes = [&](std::FILE* f, const ModalRun& mr, double om, bool with_omega) {
    for (std::size_t k = 0; k < mr.modes.size(); ++k) {
      const auto& m = mr.modes[k];
      const double per_rev = om > 0 ? 2.0 * M_PI * m.frequency_hz / om : 0.0;
      const double vals[5] = {m.frequency_hz, per_rev, m.damping_ratio, m.eigenvalue.real(),
                              m.eigenvalue.imag()};
      for (double v : vals)
        if (!finite(v)) throw NonFiniteOutput("non-finite modal result");
      if (with_omega) std::fprintf(f, "%.12g,%.12g,", om, om * 30.0 / M_PI);
      std::fprintf(f, "%zu,%.12g,%.12g,%.6g,%s,%.12g,%.12g,%.12g\n", k + 1, vals[0], vals[1], vals[2],
                   mr.kinds[k], std::abs(m.eigenvalue) / (2.0 * M_PI), vals[3], vals[4]);
    }
  };
  const char* header =
      "mode,frequency_hz,frequency_per_rev,damping_ratio,kind,natural_frequency_hz,real_1_s,imag_rad_s\n";
  std::FILE* f = std::fopen((outdir + "/modes.csv").c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + outdir + "/modes.csv");
  std::fputs(header, f);
  writeModes(f, nominal, omega, false);
  std::fclose(f);
  // Mode shapes: element-centre u and rotation parameters (real part, largest unknown = 1).
  f = std::fopen((outdir + "/mode_shapes.csv").c_str(), "w");
  std::fputs("mode,element,r_m,u1_m,u2_m,u3_m,rot1,rot2,rot3\n", f);
  const BeamModel model = buildBeamModel(spec.rotor.blade, spec.rotor.precone_rad);
  for (std::size_t k = 0; k < nominal.modes.size(); ++k) {
    const auto& sh = nominal.modes[k].shape;
    double umax = 0;
    for (int i = 0; i < model.n; ++i)
      umax = std::max(umax, sh.segment<3>(BeamSystem::elementState(i, 0)).cwiseAbs().maxCoeff());
    for (int i = 0; i < model.n; ++i) {
      const int o = BeamSystem::elementState(i, 0);
      const double sc = umax > 0 ? 1.0 / umax : 1.0;
      std::fprintf(f, "%zu,%d,%.12g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", k + 1, i + 1, model.el[i].r_centre,
                   sc * sh(o).real(), sc * sh(o + 1).real(), sc * sh(o + 2).real(), sc * sh(o + 3).real(),
                   sc * sh(o + 4).real(), sc * sh(o + 5).real());
    }
  }
  std::fclose(f);
  if (!spec.analysis.modes.omega_sweep_rad_s.empty()) {
    f = std::fopen((outdir + "/fan_plot.csv").c_str(), "w");
    std::fprintf(f, "omega_rad_s,omega_rpm,%s", header);
    for (double om : spec.analysis.modes.omega_sweep_rad_s) {
      const ModalRun mr = modalAtOmega(spec, om);
      if (!mr.ok) {
        std::fclose(f);
        sum.exit_code = 3;
        sum.reason = mr.reason;
        return sum;
      }
      writeModes(f, mr, om, true);
    }
    std::fclose(f);
  }
  sum.ok = true;
  return sum;
}

}  // namespace

RunSummary runCase(const CaseSpec& spec, const std::string& outdir, bool show_progress) {
  namespace fs = std::filesystem;
  const auto t_start = std::chrono::steady_clock::now();
  fs::create_directories(outdir);
  RunSummary sum;
  if (spec.analysis.type == AnalysisSpec::Type::Periodic || spec.analysis.type == AnalysisSpec::Type::Trim)
    return detail::runPeriodic(spec, outdir, show_progress);
  if (spec.analysis.type == AnalysisSpec::Type::Modes) {
    try {
      sum = runModes(spec, outdir);
    } catch (const std::exception& e) {
      sum.ok = false;
      sum.exit_code = 3;
      sum.reason = e.what();
    }
    sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    std::ofstream y(outdir + "/run.yaml");
    y << "status: " << (sum.ok ? "complete" : "failed") << "\n";
    y << "reason: " << yamlString(sum.reason) << "\n";
    y << "code_version: " << yamlString(ROTORSIM_VERSION) << "\n";
    y << "case_file: " << yamlString(spec.file) << "\n";
    y << "wall_time_s: " << sum.wall_time_s << "\n";
    y << "modal_method: \"shift-invert of the linearised pencil A x = -s B x about the steady state; "
         "infinite "
         "eigenvalues (algebraic rows) dropped\"\n";
    y << "input:\n";
    writeResolvedCase(y, spec);
    return sum;
  }

  const auto& an = spec.analysis;
  const auto rotor = makeRotor(spec, spec.rotor.omega_rad_s);
  MultiBladeSystem& sys = *rotor;
  auto lin = makeSolver(an.linear_solver);
  NewtonOptions nopt;
  nopt.tol = an.newton.tol;
  nopt.max_iter = an.newton.max_iter;
  // The steady solve (continuation) always uses full Newton: quadratic convergence decides its step sizes.
  const bool modified = an.jacobian_update == AnalysisSpec::JacobianUpdate::Modified;
  nopt.modified = false;
  NewtonSolver newton(sys, *lin, nopt);
  Outputs out(outdir, spec.rotor.root == RotorSpec::Root::Articulated, spec.rotor.control.enabled,
              spec.rotor.clockwise, spec.output.stations_r_over_R, spec.rotor.radius_m);
  if (spec.rotor.control.servos) out.enableServos(outdir);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.size());
  std::unique_ptr<RotorAerodynamics> aero;
  std::unique_ptr<AeroOutputs> aout;
  std::string coupled_reason;
  if (spec.rotor.aero.enabled) {
    aero = std::make_unique<RotorAerodynamics>(spec.rotor, spec.flight, sys);
    aout = std::make_unique<AeroOutputs>(outdir);
    std::ofstream af(outdir + "/airfoil_used.csv");  // the table actually used (CONVENTIONS.md)
    aero->writeAirfoils(af);
  }
  Eigen::VectorXd x_prev;  // for the output's rates (dampers): backward difference of the last step

  SteadyResult steady;
  Bdf2Result tr;
  IdaResult ida;
  bool ida_used = false;
  bool failed = false;
  long fail_step = 0;
  double fail_time = 0.0, fail_res = 0.0;
  std::string reason;
  long output_rows = 0;
  const int every = std::max(1, spec.output.every);

  Eigen::VectorXd x = sys.undeformedState(0.0, false);
  try {
    const bool need_steady =
        an.type == AnalysisSpec::Type::Static || an.initial_state == AnalysisSpec::InitialState::Steady;
    if (need_steady) {
      steady = steadyStart(an, sys, aero.get(), newton, x, coupled_reason);
      sum.newton_iterations += steady.newton_iterations;
      if (!steady.converged) {
        failed = true;
        fail_step = 0;
        fail_time = 0.0;
        fail_res = steady.residual;
        reason = std::string("steady solve failed at load fraction ") + std::to_string(steady.lambda) + ": " +
                 steady.reason;
      }
    }
    if (!failed) {
      if (aero) {
        aero->computeLoads(0.0, x, true);
        aout->write(*aero, sys, 0.0);
      }
      out.write(sys, 0.0, x, zero);
      ++output_rows;
      out.flush();
    }
    if (!failed && an.type == AnalysisSpec::Type::Transient &&
        an.integrator == AnalysisSpec::Integrator::Ida) {
      if (aero)
        throw std::runtime_error(
            "the IDA integrator does not take the loosely coupled airloads yet: use bdf2");
      IdaOptions io;
      io.rtol = an.ida.rtol;
      io.atol = an.ida.atol;
      io.max_order = an.ida.max_order;
      io.t_end = an.t_end_s;
      io.output_dt = an.dt_s * every;
      io.calc_ic = an.ida.calc_ic;
      io.error_mask = sys.errorControlMask();
      io.linear = an.ida.linear == IdaSpec::Linear::Project ? IdaOptions::Linear::Project
                                                            : IdaOptions::Linear::SundialsKlu;
      ida_used = true;
      ida = integrateIda(sys, *lin, x, io, [&](long, double t, const Eigen::VectorXd& xs) {
        out.write(sys, t, xs, zero);
        ++output_rows;
        return true;
      });
      sum.steps = ida.stats.steps;
      if (!ida.completed) {
        failed = true;
        fail_step = ida.stats.steps;
        fail_time = ida.t_reached;
        fail_res = ida.residual_at_failure;
        reason = ida.reason;
      }
    } else if (!failed && an.type == AnalysisSpec::Type::Transient) {
      newton.invalidate();
      newton.options().modified = modified;
      Bdf2Options bo;
      bo.dt = an.dt_s;
      bo.t_end = an.t_end_s;
      if (aero)  // loose coupling: inflow states advanced with the loads of the last converged step,
                 // airloads at the prediction
        bo.before_step = [&](double t, const Eigen::VectorXd& xp) {
          aero->advanceInflow(an.dt_s);
          aero->computeLoads(t, xp);
        };
      const long nsteps = static_cast<long>(std::llround(an.t_end_s / an.dt_s));
      long last_pct = -1;
      x_prev = x;
      Eigen::VectorXd xdot_out = zero;
      tr = integrateBdf2(sys, newton, x, bo, [&](long n, double t, const Eigen::VectorXd& xs) {
        const bool row = n % every == 0 || n == nsteps;
        // airloads of the converged state: outputs, and the totals the next inflow update uses
        if (aero) aero->computeLoads(t, xs, row);
        if (row) {
          xdot_out = (xs - x_prev) / an.dt_s;  // for the damper terms of the link force output only
          out.write(sys, t, xs, xdot_out);
          if (aero) aout->write(*aero, sys, t);
          ++output_rows;
        }
        x_prev = xs;
        if (show_progress) {
          const long pct = 100 * n / std::max(1L, nsteps);
          if (pct != last_pct) {
            std::fprintf(stderr, "\r%s: t = %.4f s (%ld%%)", spec.name.c_str(), t, pct);
            last_pct = pct;
          }
        }
        return true;
      });
      if (show_progress) std::fprintf(stderr, "\n");
      sum.newton_iterations += tr.newton_iterations;
      sum.steps = tr.steps;
      if (!tr.completed) {
        failed = true;
        fail_step = tr.failed_step;
        fail_time = tr.failed_time;
        fail_res = tr.failed_residual;
        reason = "Newton failed at step " + std::to_string(tr.failed_step) +
                 ", t = " + std::to_string(tr.failed_time) + " s: " + tr.reason;
      }
    }
  } catch (const NonFiniteOutput& e) {
    failed = true;
    reason = e.what();
  }
  out.flush();

  sum.ok = !failed;
  sum.exit_code = failed ? 3 : 0;
  sum.reason = reason;
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  std::ofstream y(outdir + "/run.yaml");
  writeRunStatus(y, failed, reason);
  if (failed) {
    y << "failure:\n  step: " << fail_step << "\n  time_s: " << fail_time << "\n  residual_norm: " << fail_res
      << "\n  residual_norm_definition: \"max |F_i| / scale_i (scaled inf-norm)\"\n"
      << "  results: \"rows written before the failure are complete and valid\"\n";
  }
  writeRunHeader(y, spec, sum.wall_time_s, sys, *lin, modified,
                 "transient; the steady solve uses full Newton");
  y << "  steady:\n    load_steps: " << steady.load_steps << "\n    rejected_steps: " << steady.rejected_steps
    << "\n    newton_iterations: " << steady.newton_iterations << "\n";
  y << "  transient:\n    steps: " << tr.steps << "\n    newton_iterations: " << tr.newton_iterations
    << "\n    newton_iterations_max_per_step: " << tr.max_iterations_per_step
    << "\n    newton_iterations_mean_per_step: "
    << (tr.steps ? double(tr.newton_iterations) / double(tr.steps) : 0.0)
    << "\n    factorizations: " << tr.factorizations << "\n";
  if (ida_used) {
    const auto& st = ida.stats;
    y << "  ida:\n    steps: " << st.steps << "\n    residual_evaluations: " << st.residual_evals
      << "\n    jacobian_evaluations: " << st.jacobian_evals << "\n    linear_setups: " << st.linear_setups
      << "\n    error_test_failures: " << st.error_test_failures
      << "\n    nonlinear_iterations: " << st.nonlinear_iterations
      << "\n    nonlinear_failures: " << st.nonlinear_failures << "\n    last_order: " << st.last_order
      << "\n    last_step_s: " << st.last_step << "\n";
  }
  y << "  output_rows: " << output_rows << "\n";
  y << "  timings_s:\n    assembly: " << newton.timings().assembly_s
    << "\n    factorization: " << newton.timings().factor_s << "\n    solve: " << newton.timings().solve_s
    << "\n";
  if (out.clipped)
    y << "warnings:\n  - \"a rotation within 1e-12 of 180 degrees: Rodrigues parameters clipped in the "
         "output\"\n";
  writeConventions(y);
  y << "input:\n";
  writeResolvedCase(y, spec);
  return sum;
}

}  // namespace rotorsim
