// IDA integrator: the only file that includes SUNDIALS headers (6.4 API: every object hangs off a
// SUNContext).
//
// Linear-solver contract (SUNDIALS 6.4 docs: "IDA SUNLinearSolver interface" and its "Lagged matrix
// information"; "SUNMatrix functions used by IDA"; SUNLinSol API "Implementing a custom SUNLinearSolver
// module"). Both paths are matrix-based (SUNLINEARSOLVER_DIRECT with a SUNMatrix), so IDALS
//   - calls SUNMatZero and then our IDALsJacFn with the current (t, cj, y, y'): it fills sys.jacobian() =
//     ∂F/∂y + cj ∂F/∂y' (and, for SUNDIALS' KLU, copies it into the SUNSparseMatrix);
//   - calls SUNLinSolSetup (factor) right after, and SUNLinSolSolve(A, x, b) for J x = b;
//   - scales x by 2/(1 + cj/cj_setup) itself when the factorization is lagged (cjratio ≠ 1).
// (A SUNLINEARSOLVER_MATRIX_EMBEDDED solver gets neither: IDALS turns solution scaling off for it and it must
// fetch t, y, y', cj through IDAGetCurrent*; the matrix-based form receives them as arguments, in IDACalcIC
// too.) The Project path's SUNMatrix is an empty shell of type SUNMATRIX_CUSTOM: IDA only calls getid and
// zero on it; the numbers live in sys.jacobian().
#include "rotorsim/time/ida_integrator.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <vector>

namespace rotorsim {
namespace {

static_assert(sizeof(realtype) == sizeof(double), "SUNDIALS must be built in double precision");

// State shared with the C callbacks through IDA's user_data (and the custom objects' content).
struct Workspace {
  Workspace(DaeSystem& s, SparseLinearSolver& l) : sys(s), lin(l) {
    const int n = sys.size();
    y.setZero(n);
    yp.setZero(n);
    r.setZero(n);
    inv_row = sys.rowScale().cwiseInverse();
  }
  DaeSystem& sys;
  SparseLinearSolver& lin;
  Eigen::VectorXd y, yp, r, inv_row;         // DaeSystem works on Eigen vectors: IDA's are copied in and out
  std::vector<sunindextype> colptr, rowidx;  // SundialsKlu: the int pattern as 64-bit indices, copied once
  double last_residual = 0.0;                // scaled ‖F/rowScale‖∞ of the last residual evaluated
  std::string message;                       // IDA's last error message (error handler)
  std::string callback_error;                // an exception caught inside a callback
  long last_ls_flag = 0;

  void load(const N_Vector yy, const N_Vector ypv) {
    const Eigen::Index n = y.size();
    y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yy), n);
    yp = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(ypv), n);
  }
  double scaledNorm() const {
    double m = 0.0;
    for (Eigen::Index i = 0; i < r.size(); ++i) {
      const double v = std::abs(r(i) * inv_row(i));
      if (!(v <= m)) m = v;  // propagates NaN
    }
    return m;
  }
};

// Return codes: 0 success, > 0 recoverable (IDA retries with a smaller step), < 0 fatal.
int residualFn(realtype t, N_Vector yy, N_Vector ypv, N_Vector rr, void* user) {
  auto& w = *static_cast<Workspace*>(user);
  try {
    w.load(yy, ypv);
    w.sys.evaluate(t, w.y, w.yp, 0.0, w.r, false);
  } catch (const std::exception& e) {
    w.callback_error = e.what();
    return -1;
  }
  std::memcpy(N_VGetArrayPointer(rr), w.r.data(), sizeof(double) * static_cast<std::size_t>(w.r.size()));
  w.last_residual = w.scaledNorm();
  return std::isfinite(w.last_residual) ? 0 : 1;
}

int jacobianFn(realtype t, realtype cj, N_Vector yy, N_Vector ypv, N_Vector /*r*/, SUNMatrix J, void* user,
               N_Vector, N_Vector, N_Vector) {
  auto& w = *static_cast<Workspace*>(user);
  try {
    w.load(yy, ypv);
    w.sys.evaluate(t, w.y, w.yp, cj, w.r, true);
  } catch (const std::exception& e) {
    w.callback_error = e.what();
    return -1;
  }
  if (SUNMatGetID(J) == SUNMATRIX_SPARSE) {
    // SUNMatZero_Sparse cleared the pattern too: restore it (same pattern every time, so KLU analyses once).
    const auto& vals = w.sys.jacobian().values();
    std::copy(w.colptr.begin(), w.colptr.end(), SUNSparseMatrix_IndexPointers(J));
    std::copy(w.rowidx.begin(), w.rowidx.end(), SUNSparseMatrix_IndexValues(J));
    std::copy(vals.begin(), vals.end(), SUNSparseMatrix_Data(J));
  }
  for (Eigen::Index i = 0; i < w.r.size(); ++i)
    if (!std::isfinite(w.r(i))) return 1;
  return 0;
}

void errorHandler(int code, const char* /*module*/, const char* /*function*/, char* msg, void* user) {
  if (code == IDA_WARNING) return;  // warnings are not failures; IDA's return flags tell the rest
  static_cast<Workspace*>(user)->message = msg ? msg : "";
}

// ---- The Project path: an empty custom SUNMatrix and a direct SUNLinearSolver on SparseLinearSolver ----
SUNMatrix_ID shellGetId(SUNMatrix) { return SUNMATRIX_CUSTOM; }
int shellZero(SUNMatrix) { return 0; }  // DaeSystem::evaluate overwrites every value of sys.jacobian()
void shellDestroy(SUNMatrix A) {
  A->content = nullptr;  // not owned
  SUNMatFreeEmpty(A);
}

SUNMatrix makeShellMatrix(SUNContext ctx, Workspace* w) {
  SUNMatrix A = SUNMatNewEmpty(ctx);
  if (!A) return nullptr;
  A->content = w;
  A->ops->getid = shellGetId;
  A->ops->zero = shellZero;
  A->ops->destroy = shellDestroy;
  return A;
}

Workspace& ws(SUNLinearSolver S) { return *static_cast<Workspace*>(S->content); }
SUNLinearSolver_Type lsGetType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID lsGetId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int lsInitialize(SUNLinearSolver) { return SUNLS_SUCCESS; }
int lsSetup(SUNLinearSolver S, SUNMatrix) {
  Workspace& w = ws(S);
  try {
    w.last_ls_flag = w.lin.factor(w.sys.jacobian()) ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;  // > 0: recoverable
  } catch (const std::exception& e) {
    w.callback_error = e.what();
    w.last_ls_flag = SUNLS_PACKAGE_FAIL_UNREC;
  }
  return static_cast<int>(w.last_ls_flag);
}
int lsSolve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype /*tol: direct solve*/) {
  Workspace& w = ws(S);
  w.last_ls_flag =
      w.lin.solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x)) ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_REC;
  return static_cast<int>(w.last_ls_flag);
}
sunindextype lsLastFlag(SUNLinearSolver S) { return ws(S).last_ls_flag; }
int lsFree(SUNLinearSolver S) {
  S->content = nullptr;  // not owned
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

SUNLinearSolver makeProjectSolver(SUNContext ctx, Workspace* w) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->content = w;
  S->ops->gettype = lsGetType;
  S->ops->getid = lsGetId;
  S->ops->initialize = lsInitialize;
  S->ops->setup = lsSetup;
  S->ops->solve = lsSolve;
  S->ops->lastflag = lsLastFlag;
  S->ops->free = lsFree;
  return S;
}

// Owns every SUNDIALS object of one run; frees in reverse order of creation.
struct Handles {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, yp = nullptr, atol = nullptr, id = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  Handles() = default;
  Handles(const Handles&) = delete;
  Handles& operator=(const Handles&) = delete;
  ~Handles() {
    if (mem) IDAFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    for (N_Vector v : {id, atol, yp, y})
      if (v) N_VDestroy(v);
    if (ctx) SUNContext_Free(&ctx);
  }
};

std::string flagName(int flag) {
  char* s = IDAGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string out = s ? s : "IDA_UNKNOWN";
  std::free(s);
  return out;
}

std::string fmtTime(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g s", t);
  return buf;
}

void collectStats(void* mem, IdaStats& s) {
  long v = 0;
  if (IDAGetNumSteps(mem, &v) == IDA_SUCCESS) s.steps = v;
  if (IDAGetNumResEvals(mem, &v) == IDA_SUCCESS) s.residual_evals = v;
  if (IDAGetNumJacEvals(mem, &v) == IDA_SUCCESS) s.jacobian_evals = v;
  if (IDAGetNumLinSolvSetups(mem, &v) == IDA_SUCCESS) s.linear_setups = v;
  if (IDAGetNumErrTestFails(mem, &v) == IDA_SUCCESS) s.error_test_failures = v;
  if (IDAGetNumNonlinSolvIters(mem, &v) == IDA_SUCCESS) s.nonlinear_iterations = v;
  if (IDAGetNumNonlinSolvConvFails(mem, &v) == IDA_SUCCESS) s.nonlinear_failures = v;
  int q = 0;
  if (IDAGetLastOrder(mem, &q) == IDA_SUCCESS) s.last_order = q;
  realtype h = 0;
  if (IDAGetLastStep(mem, &h) == IDA_SUCCESS) s.last_step = h;
}

}  // namespace

// --------------------------------------------------------------------------------------------- stepper --

struct IdaStepper::Impl {
  Impl(DaeSystem& s, SparseLinearSolver& l, const IdaOptions& o) : sys(s), lin(l), opt(o), w(s, l) {}
  DaeSystem& sys;
  SparseLinearSolver& lin;
  IdaOptions opt;
  Workspace w;
  Handles h;
  bool initialised = false;
  std::string setup_error;
  Eigen::VectorXd x, xdot, xprev;
  double t = 0.0;

  bool setupFailed(const char* what, int flag) {
    setup_error = std::string("IDA set-up: ") + what + " failed (" + flagName(flag) + ")";
    return false;
  }
  /// Creates IDA at (t0, x0, ẋ0), or re-initialises it there (IDAReInit: the history starts anew).
  bool start(double t0, const Eigen::VectorXd& x0, const Eigen::VectorXd& xd0) {
    const int n = sys.size();
    if (x0.size() != n) {
      setup_error = "IDA: state size does not match the system";
      return false;
    }
    if (!(opt.output_dt > 0.0) || opt.max_order < 1 || opt.max_order > 5 ||
        (opt.error_mask.size() != 0 && opt.error_mask.size() != n)) {
      setup_error =
          "IDA: invalid options (need t_end > 0, output_dt > 0, 1 <= max_order <= 5, error_mask empty "
          "or of the system's size)";
      return false;
    }
    // An infinite scale would make every error test and residual norm pass (atol = inf, F/inf = 0).
    for (int i = 0; i < n; ++i) {
      const double rs = sys.rowScale()(i), cs = sys.colScale()(i);
      if (!(std::isfinite(rs) && rs > 0.0 && std::isfinite(1.0 / rs) && std::isfinite(cs) && cs > 0.0 &&
            std::isfinite(opt.atol * cs))) {
        setup_error = "IDA: the scale of unknown #" + std::to_string(i) +
                      " is not a finite positive number, so the error test cannot be judged";
        return false;
      }
    }
    if (!x0.allFinite() || (xd0.size() == n && !xd0.allFinite())) {
      setup_error = "IDA: the start state is not finite";
      return false;
    }
    t = t0;
    x = x0;
    xprev = x0;
    xdot = xd0.size() == n ? xd0 : Eigen::VectorXd::Zero(n);
    if (initialised) {
      Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(h.y), n) = x;
      Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(h.yp), n) = xdot;
      int flag = IDAReInit(h.mem, t0, h.y, h.yp);
      if (flag < 0) return setupFailed("IDAReInit", flag);
      return true;
    }
    if (SUNContext_Create(nullptr, &h.ctx) != 0) return setupFailed("SUNContext_Create", IDA_MEM_FAIL);
    h.y = N_VNew_Serial(n, h.ctx);
    h.yp = N_VNew_Serial(n, h.ctx);
    h.atol = N_VNew_Serial(n, h.ctx);
    if (!h.y || !h.yp || !h.atol) return setupFailed("N_VNew_Serial", IDA_MEM_FAIL);
    Eigen::Map<Eigen::VectorXd> yv(N_VGetArrayPointer(h.y), n), ypv(N_VGetArrayPointer(h.yp), n),
        atolv(N_VGetArrayPointer(h.atol), n);
    yv = x;
    ypv = xdot;
    atolv = opt.atol * sys.colScale();

    h.mem = IDACreate(h.ctx);
    if (!h.mem) return setupFailed("IDACreate", IDA_MEM_FAIL);
    int flag;
    if ((flag = IDASetErrHandlerFn(h.mem, errorHandler, &w)) < 0)
      return setupFailed("IDASetErrHandlerFn", flag);
    if ((flag = IDAInit(h.mem, residualFn, t0, h.y, h.yp)) < 0) return setupFailed("IDAInit", flag);
    if ((flag = IDASetUserData(h.mem, &w)) < 0) return setupFailed("IDASetUserData", flag);
    if ((flag = IDASVtolerances(h.mem, opt.rtol, h.atol)) < 0) return setupFailed("IDASVtolerances", flag);
    if ((flag = IDASetMaxOrd(h.mem, opt.max_order)) < 0) return setupFailed("IDASetMaxOrd", flag);
    if ((flag = IDASetMaxNumSteps(h.mem, opt.max_num_steps)) < 0)
      return setupFailed("IDASetMaxNumSteps", flag);
    if (opt.max_step > 0 && (flag = IDASetMaxStep(h.mem, opt.max_step)) < 0)
      return setupFailed("IDASetMaxStep", flag);

    const BlockSparseMatrix& jac = sys.jacobian();
    if (opt.linear == IdaOptions::Linear::Project) {
      lin.analyze(jac);
      h.A = makeShellMatrix(h.ctx, &w);
      h.LS = makeProjectSolver(h.ctx, &w);
    } else {
      w.colptr.assign(jac.colPtr().begin(), jac.colPtr().end());
      w.rowidx.assign(jac.rowIdx().begin(), jac.rowIdx().end());
      h.A = SUNSparseMatrix(n, n, jac.nonZeros(), CSC_MAT, h.ctx);
      if (h.A) h.LS = SUNLinSol_KLU(h.y, h.A, h.ctx);
    }
    if (!h.A || !h.LS) return setupFailed("linear solver creation", IDA_MEM_FAIL);
    if ((flag = IDASetLinearSolver(h.mem, h.LS, h.A)) < 0) return setupFailed("IDASetLinearSolver", flag);
    if ((flag = IDASetJacFn(h.mem, jacobianFn)) < 0) return setupFailed("IDASetJacFn", flag);

    // id vector: the differential unknowns for IDACalcIC, then the unknowns in the local error test (IDASetId
    // documents both uses; IDASetSuppressAlg drops the id = 0 ones from the error test only).
    h.id = N_VNew_Serial(n, h.ctx);
    if (!h.id) return setupFailed("N_VNew_Serial", IDA_MEM_FAIL);
    Eigen::Map<Eigen::VectorXd> idv(N_VGetArrayPointer(h.id), n);
    if (opt.calc_ic) {
      idv = sys.differentialMask();
      if ((flag = IDASetId(h.mem, h.id)) < 0) return setupFailed("IDASetId", flag);
      if ((flag = IDACalcIC(h.mem, IDA_YA_YDP_INIT, std::min(opt.output_dt, opt.t_end))) < 0) {
        failure(flag, t0);
        return false;
      }
      if ((flag = IDAGetConsistentIC(h.mem, h.y, h.yp)) < 0) return setupFailed("IDAGetConsistentIC", flag);
      x = yv;
      xdot = ypv;
      xprev = x;
    }
    idv = opt.error_mask.size() == n ? opt.error_mask : sys.differentialMask();
    if ((flag = IDASetId(h.mem, h.id)) < 0) return setupFailed("IDASetId", flag);
    if ((flag = IDASetSuppressAlg(h.mem, SUNTRUE)) < 0) return setupFailed("IDASetSuppressAlg", flag);
    initialised = true;
    return true;
  }

  StepFailure fail;
  void failure(int f, double tr) {
    fail.reason = "IDA: " + flagName(f) + ": " + (w.callback_error.empty() ? w.message : w.callback_error) +
                  " (t reached = " + fmtTime(tr) + ")";
    fail.residual_norm = w.last_residual;
    fail.time_s = tr;
  }

  // No IDASetStopTime: IDA may step past tout and interpolate back (the residual is defined there). With a
  // stop time, a seed-beam run failed 1e-6 s before t_end (IDA_CONV_FAIL at h = 2e-15, cj ~ 1e15). Under
  // loose coupling the loads set before a call therefore act from IDA's internal time onwards.
  bool advanceTo(double tout) {
    const int n = sys.size();
    double tret = t;
    const int flag = IDASolve(h.mem, tout, &tret, h.y, h.yp, IDA_NORMAL);
    xprev = x;
    x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(h.y), n);  // on failure: the last time reached
    xdot = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(h.yp), n);
    t = tret;
    if (flag < 0) {
      failure(flag, tret);
      return false;
    }
    if (!sys.stateAcceptable(x)) {
      fail.reason =
          "IDA: a relative rotation exceeded 120 degrees (|theta| > 2 tan 60deg) at t = " + fmtTime(tret) +
          "; IDA cannot rebase rotation references: use BDF2 for rotations this large";
      fail.residual_norm = w.last_residual;
      fail.time_s = tret;
      return false;
    }
    return true;
  }
};

IdaStepper::IdaStepper(DaeSystem& sys, SparseLinearSolver& lin, const IdaOptions& opt, double dt)
    : TimeIntegrator(dt), impl_(std::make_unique<Impl>(sys, lin, opt)) {}

IdaStepper::~IdaStepper() = default;

void IdaStepper::init(long step, const Eigen::VectorXd& x, const Eigen::VectorXd& /*x_previous*/,
                      const Eigen::VectorXd& xdot) {
  step_ = step;
  failure_ = StepFailure{};
  impl_->fail = StepFailure{};
  ok_ = impl_->start(time(), x, xdot);
  if (impl_->h.mem) refreshStatistics();  // IDAReInit restarts IDA's counters
  if (!ok_) {
    failure_.reason = impl_->setup_error.empty() ? impl_->fail.reason : impl_->setup_error;
    failure_.step = step;
    failure_.time_s = time();
  }
}

void IdaStepper::predict(Eigen::VectorXd& xp) const { xp = impl_->x + dt_ * impl_->xdot; }

bool IdaStepper::step() {
  if (!ok_) return false;
  const long n = step_ + 1;
  if (!stepTo(static_cast<double>(n) * dt_)) {
    failure_.step = n;
    return false;
  }
  step_ = n;
  return true;
}

bool IdaStepper::stepTo(double t) {
  if (!ok_) return false;
  const bool ok = impl_->advanceTo(t);
  refreshStatistics();
  if (!ok) {
    const long n = step_;
    failure_ = impl_->fail;
    failure_.step = n + 1;
  }
  return ok;
}

void IdaStepper::refreshStatistics() {
  collectStats(impl_->h.mem, ida_stats_);
  stats_.steps = ida_stats_.steps;
  stats_.newton_iterations = ida_stats_.nonlinear_iterations;
  stats_.factorizations = ida_stats_.linear_setups;
  stats_.residual_evaluations = ida_stats_.residual_evals;
  stats_.jacobian_evaluations = ida_stats_.jacobian_evals;
  stats_.error_test_failures = ida_stats_.error_test_failures;
  stats_.nonlinear_failures = ida_stats_.nonlinear_failures;
  stats_.last_order = ida_stats_.last_order;
  stats_.last_step_s = ida_stats_.last_step;
}

const Eigen::VectorXd& IdaStepper::state() const { return impl_->x; }
const Eigen::VectorXd& IdaStepper::rate() const { return impl_->xdot; }
const Eigen::VectorXd& IdaStepper::previous() const { return impl_->xprev; }
double IdaStepper::reachedTime() const { return impl_->t; }

// ----------------------------------------------------------------------------------------- integrateIda --

IdaResult integrateIda(DaeSystem& sys, SparseLinearSolver& lin, Eigen::VectorXd& x, const IdaOptions& opt,
                       const std::function<bool(long, double, const Eigen::VectorXd&)>& on_output) {
  IdaResult res;
  if (!(opt.t_end > 0.0)) {
    res.reason =
        "IDA: invalid options (need t_end > 0, output_dt > 0, 1 <= max_order <= 5, error_mask empty "
        "or of the system's size)";
    return res;
  }
  IdaStepper ida(sys, lin, opt, opt.output_dt);
  ida.init(0, x, x, Eigen::VectorXd());
  if (!ida.failure().reason.empty()) {
    res.reason = ida.failure().reason;
    res.residual_at_failure = ida.failure().residual_norm;
    res.stats = ida.idaStatistics();
    return res;
  }
  x = ida.state();
  // Output grid: t_k = k output_dt up to t_end (within a relative 1e-9), plus t_end if it is off the grid.
  const long k_grid = static_cast<long>(std::floor(opt.t_end / opt.output_dt * (1.0 + 1e-9)));
  const bool extra_end = opt.t_end - k_grid * opt.output_dt > 1e-9 * opt.t_end;
  const long k_last = k_grid + (extra_end ? 1 : 0);
  for (long k = 1; k <= k_last; ++k) {
    const double tout = (k > k_grid) ? opt.t_end : std::min(opt.t_end, k * opt.output_dt);
    const bool ok = ida.stepTo(tout);
    x = ida.state();
    res.t_reached = ida.reachedTime();
    if (!ok) {
      res.reason = ida.failure().reason;
      res.residual_at_failure = ida.failure().residual_norm;
      break;
    }
    ++res.outputs;
    if (on_output && !on_output(k, res.t_reached, x)) {
      res.reason = "output failed";
      break;
    }
    if (k == k_last) res.completed = true;
  }
  res.stats = ida.idaStatistics();
  return res;
}

}  // namespace rotorsim
