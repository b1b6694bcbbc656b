// SUNDIALS IDA (variable-order, variable-step BDF, orders 1–5) on the same DaeSystem as BDF2: residual
// F(t, X, Ẋ) and the one Jacobian form ∂F/∂X + cj ∂F/∂Ẋ with IDA's cj. Only src/ida_integrator.cpp sees
// SUNDIALS; this header needs Eigen and the standard library.
//
// Linear algebra (IdaOptions::Linear):
//   Project      a custom SUNLINEARSOLVER_DIRECT object whose setup factors sys.jacobian() with the caller's
//                SparseLinearSolver (KLU or UMFPACK wrapper) and whose solve calls its solve: the same path
//                as BDF2's Newton. IDA rescales the solution by 2/(1 + cj/cj_setup) when it reuses a lagged
//                factorization (SUNDIALS docs, "IDA SUNLinearSolver interface", "Lagged matrix information").
//   SundialsKlu  SUNDIALS' SUNLinSol_KLU on a SUNSparseMatrix (CSC, 64-bit indices) copied from
//                sys.jacobian() at each Jacobian evaluation (same pattern, so KLU analyses it once).
//
// Rotations: IDA owns the solution history (its divided differences), so DaeSystem::acceptState
// (rotation-reference rebasing) is never called. The relative rotation parameters must therefore stay within
// the chart's safe range for the whole run: |θ| ≤ 2 tan(60°), i.e. RELATIVE ROTATIONS BELOW 120° from the
// references the system holds at t = 0. The state is checked (DaeSystem::stateAcceptable) at every output; if
// it fails, the run stops with completed = false and a reason naming the 120° limit. Use BDF2 for motions
// that rotate sections further (e.g. the full-circle roll-up).
//
// Measured on the seed's beam (tests/verification/test_ida_vs_bdf2.cpp, bench/bench_ida.cpp), hence defaults:
// - max_order = 2. The discretized beam has undamped modes up to ~7e5 rad/s. BDF3–5 are not A-stable
//   (stability regions miss a sliver along the imaginary axis), so IDA at orders 3–5 is stability-limited to
//   steps ~1e-6 s (order 5: ~1e6 steps per simulated second); orders 1–2 are A-stable.
// - error_mask. With shear-rigid sections (K22 = K33 = 1e20) the shear forces act as Lagrange multipliers of
//   a position-level constraint, the momenta P, H as index-2 variables. Left in the error test (the default:
//   all differential unknowns), any step-size cut makes their error estimates grow like 1/h and IDA fails
//   (IDA_ERR_FAIL, h → 1e-10) at rtol ≤ 1e-6. Controlling the local error of u and θ only (mask 1 on the
//   element u, θ unknowns, 0 elsewhere) is robust from rtol 1e-4 to 1e-10.
// - atol = rtol: atol is scaled by colScale (the unknowns' characteristic sizes), so atol = rtol bounds the
//   errors of near-zero unknowns at rtol × their characteristic size; atol = 1e-2 rtol costs ~5x the steps.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <string>

#include "rotorsim/assembly/dae_system.hpp"
#include "rotorsim/solve/sparse_linear_solver.hpp"
#include "rotorsim/time/time_integrator.hpp"

namespace rotorsim {

struct IdaOptions {
  double rtol = 1e-6;
  double atol = 1e-6;  // scaled per unknown: atol_i = atol * sys.colScale()_i
  int max_order = 2;   // 1..5 (see above: 2 for undamped structures)
  double t_end = 1.0;
  double output_dt = 1e-3;  // outputs at t = k output_dt, k = 1, 2, … (and at t_end if it is off that grid)
  double max_step = 0.0;    // 0: no limit
  int max_num_steps = 100000;  // IDA's mxstep: steps allowed between two consecutive outputs
  bool calc_ic = false;  // IDACalcIC(IDA_YA_YDP_INIT): x holds the differential unknowns (differentialMask
                         // 1), IDA computes the algebraic ones and Ẋ; otherwise (x, Ẋ = 0) must be consistent
  // Unknowns in IDA's local error test (1) or not (0); empty: sys.differentialMask(). For BeamSystem use 1 on
  // pointState(k, 0) and pointState(k, 1) (u, θ) of every point (see above). Algebraic unknowns and
  // masked-out ones still take part in the Newton convergence test.
  Eigen::VectorXd error_mask;
  enum class Linear { Project, SundialsKlu } linear = Linear::Project;
};

struct IdaStats {
  long steps = 0;
  long residual_evals = 0;  // IDA's count (excludes the residuals that come with each Jacobian evaluation)
  long jacobian_evals = 0;
  long linear_setups = 0;  // factorizations
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;
  int last_order = 0;
  double last_step = 0.0;
};

struct IdaResult {
  bool completed = false;
  double t_reached = 0.0;  // time of the state left in x
  long outputs = 0;        // on_output calls made
  IdaStats stats;
  std::string reason;  // on failure: "IDA: <flag name>: <IDA's message> (t reached = …)" or the 120° limit
  double residual_at_failure = 0.0;  // scaled ‖F_i / rowScale_i‖∞ of the last residual IDA evaluated
};

/// IDA as a TimeIntegrator: step() calls IDASolve to the next multiple of Δt (IDA keeps its own variable
/// steps and order in between and interpolates); init() creates IDA, or re-initialises it (IDAReInit) at a
/// snapshot (x, ẋ) — so a march resumed from a snapshot repeats bit for bit. predict() is x + Δt ẋ.
/// opt.t_end is not used; opt.output_dt bounds IDACalcIC's first step.
class IdaStepper final : public TimeIntegrator {
public:
  IdaStepper(DaeSystem& sys, SparseLinearSolver& lin, const IdaOptions& opt, double dt);
  ~IdaStepper() override;
  const char* name() const override { return "ida"; }
  void init(long step, const Eigen::VectorXd& x, const Eigen::VectorXd& x_previous,
            const Eigen::VectorXd& xdot) override;
  void predict(Eigen::VectorXd& xp) const override;
  bool step() override;
  /// Advance to any time t (off the Δt grid: integrateIda's last output).
  bool stepTo(double t);
  const Eigen::VectorXd& state() const override;
  const Eigen::VectorXd& rate() const override;
  const Eigen::VectorXd& previous() const override;
  const IntegratorStatistics& statistics() const override { return stats_; }
  const IdaStats& idaStatistics() const { return ida_stats_; }
  double reachedTime() const;

private:
  void refreshStatistics();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool ok_ = false;
  IntegratorStatistics stats_;
  IdaStats ida_stats_;
};

/// Integrates from (0, x) to opt.t_end. x on entry: a consistent state at t = 0 with Ẋ = 0 (e.g. the steady
/// solution), or, with opt.calc_ic, one whose differential part is the wanted initial condition. With
/// Linear::Project `lin` is analysed here and its factorization overwritten (a NewtonSolver sharing it must
/// invalidate() afterwards); SundialsKlu does not use it. At each output k (t = k output_dt) `on_output(k, t,
/// x)` is called; it may return false to stop. On return x holds the state at t_reached: on an IDA failure
/// the last state IDA reached, on the 120° stop the state that failed the check.
IdaResult integrateIda(DaeSystem& sys, SparseLinearSolver& lin, Eigen::VectorXd& x, const IdaOptions& opt,
                       const std::function<bool(long k, double t, const Eigen::VectorXd& x)>& on_output);

}  // namespace rotorsim
