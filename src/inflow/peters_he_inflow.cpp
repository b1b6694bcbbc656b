#include "rotorsim/inflow/peters_he_inflow.hpp"

#include <cmath>
#include <stdexcept>

#include "rotorsim/inflow/momentum_inflow.hpp"
#include "rotorsim/inflow/peters_he_matrices.hpp"

namespace rotorsim {

namespace {
constexpr double kPi = 3.141592653589793;
constexpr double kSqrt3 = 1.7320508075688772;

// Gauss–Jordan inverse with partial pivoting on preallocated storage (work is overwritten).
bool invert(const Eigen::MatrixXd& A, Eigen::MatrixXd& work, Eigen::MatrixXd& inv) {
  const Eigen::Index n = A.rows();
  work = A;
  inv.setIdentity();
  for (Eigen::Index c = 0; c < n; ++c) {
    Eigen::Index p = c;
    for (Eigen::Index r = c + 1; r < n; ++r)
      if (std::abs(work(r, c)) > std::abs(work(p, c))) p = r;
    if (work(p, c) == 0.0) return false;
    if (p != c) {
      work.row(p).swap(work.row(c));
      inv.row(p).swap(inv.row(c));
    }
    const double d = 1.0 / work(c, c);
    work.row(c) *= d;
    inv.row(c) *= d;
    for (Eigen::Index r = 0; r < n; ++r) {
      if (r == c) continue;
      const double f = work(r, c);
      if (f == 0.0) continue;
      work.row(r) -= f * work.row(c);
      inv.row(r) -= f * inv.row(c);
    }
  }
  return true;
}

// Solves A x = b in place (A overwritten, b becomes x) by Gaussian elimination with partial pivoting.
bool solveInPlace(Eigen::MatrixXd& A, Eigen::VectorXd& b) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index c = 0; c < n; ++c) {
    Eigen::Index p = c;
    for (Eigen::Index r = c + 1; r < n; ++r)
      if (std::abs(A(r, c)) > std::abs(A(p, c))) p = r;
    if (A(p, c) == 0.0) return false;
    if (p != c) {
      A.row(p).swap(A.row(c));
      std::swap(b(p), b(c));
    }
    for (Eigen::Index r = c + 1; r < n; ++r) {
      const double f = A(r, c) / A(c, c);
      if (f == 0.0) continue;
      A.row(r).tail(n - c) -= f * A.row(c).tail(n - c);
      b(r) -= f * b(c);
    }
  }
  for (Eigen::Index r = n - 1; r >= 0; --r) {
    double s = b(r);
    for (Eigen::Index c = r + 1; c < n; ++c) s -= A(r, c) * b(c);
    b(r) = s / A(r, r);
  }
  return true;
}
}  // namespace

PetersHeInflow::PetersHeInflow(const PetersHeOptions& o) : opt_(o) {
  if (o.max_harmonic < 0 || o.max_power < o.max_harmonic)
    throw std::invalid_argument("PetersHeInflow: need 0 <= max_harmonic <= max_power");
  for (int pass = 0; pass < 2; ++pass)
    for (int r = pass; r <= o.max_harmonic; ++r)
      for (int j = r + 1; j <= o.max_power + 1; j += 2) {
        harm_.push_back(r);
        rad_.push_back(j);
        sine_.push_back(static_cast<char>(pass));
        if (pass == 0) ++nc_;
      }
  n_ = static_cast<int>(harm_.size());
  const int nq = o.max_power + 1;
  K_.resize(n_);
  Gamma_ = Eigen::MatrixXd::Zero(n_, n_);
  sgnB_ = Eigen::MatrixXd::Zero(n_, n_);
  expA_ = Eigen::MatrixXi::Zero(n_, n_);
  expB_ = Eigen::MatrixXi::Zero(n_, n_);
  shape_ = Eigen::MatrixXd::Zero(n_, nq);
  B_ = Eigen::MatrixXd::Zero(n_, 3);
  for (int i = 0; i < n_; ++i) {
    const int r = harmonic(i), j = radial(i);
    K_(i) = peters_he::apparentMass(j, r);
    shape_.row(i).head(j) = peters_he::shapeCoefficients(r, j).transpose();
    for (int k = 0; k < n_; ++k) {
      if (isSine(i) != isSine(k)) continue;
      const int m = harmonic(k), nn = radial(k);
      Gamma_(i, k) = peters_he::gamma(r, j, m, nn);
      expA_(i, k) = std::abs(m - r);
      expB_(i, k) = m + r;
      if (r > 0) sgnB_(i, k) = (std::min(r, m) % 2 == 0 ? 1.0 : -1.0) * (isSine(i) ? -1.0 : 1.0);
    }
    // totals: uniform thrust pressure C_T; moment pressures 4 C_L r̄ sin ψ and −4 C_M r̄ cos ψ (C = M/(ρπR⁵Ω²))
    const bool use = o.totals == PetersHeOptions::Totals::UniformLinear || j == r + 1;
    if (!use) continue;
    if (r == 0) {
      for (int q = 0; q < j; ++q) B_(i, 0) += shape_(i, q) / (q + 2.0);
    } else if (r == 1) {
      double s = 0.0;
      for (int q = 0; q < j; ++q) s += shape_(i, q) / (q + 3.0);
      if (isSine(i))
        B_(i, 1) = 4.0 * s;
      else
        B_(i, 2) = -4.0 * s;
    }
  }
  pow_ = Eigen::VectorXd::Zero(
      std::max(expA_.size() ? expA_.maxCoeff() : 0, expB_.size() ? expB_.maxCoeff() : 0) + 1);
  int max_r = 0;
  for (int i = 0; i < n_; ++i) max_r = std::max(max_r, harmonic(i));
  cos_ = Eigen::VectorXd::Ones(max_r + 1);
  sin_ = Eigen::VectorXd::Zero(max_r + 1);
  x_ = State::Zero(n_);
  tau_ = Eigen::VectorXd::Zero(n_);
  tau_prev_ = tau_;
  tauw_ = tau_;
  L_ = Eigen::MatrixXd::Zero(n_, n_);
  dL_ = L_;
  Linv_ = L_;
  work_ = L_;
  J_ = L_;
  y_ = tau_;
  z_ = tau_;
  w_ = tau_;
  g_ = tau_;
  g0_ = tau_;
  x0_ = tau_;
  dx_ = tau_;
  res_ = tau_;
  xt_ = tau_;
}

int PetersHeInflow::index(int r, int j, bool sine) const {
  for (int i = 0; i < n_; ++i)
    if (harmonic(i) == r && radial(i) == j && isSine(i) == sine) return i;
  return -1;
}

void PetersHeInflow::lMatrix(double X, Matrix& L, Matrix* dL) const {
  if (L.rows() != n_ || L.cols() != n_) L.resize(n_, n_);
  if (dL && (dL->rows() != n_ || dL->cols() != n_)) dL->resize(n_, n_);
  for (Eigen::Index k = 1; k < pow_.size(); ++k) pow_(k) = std::pow(X, static_cast<int>(k));
  auto pw = [this](int k) { return k == 0 ? 1.0 : pow_(k); };
  auto dpw = [this](int k) { return k == 0 ? 0.0 : k * (k == 1 ? 1.0 : pow_(k - 1)); };
  for (int i = 0; i < n_; ++i)
    for (int k = 0; k < n_; ++k) {
      const double G = Gamma_(i, k);
      if (G == 0.0) {
        L(i, k) = 0.0;
        if (dL) (*dL)(i, k) = 0.0;
        continue;
      }
      const int a = expA_(i, k), b = expB_(i, k);
      const double s = sgnB_(i, k);
      L(i, k) = G * (pw(a) + s * pw(b));
      if (dL) (*dL)(i, k) = G * (dpw(a) + s * dpw(b));
    }
}

void PetersHeInflow::loadsFromTotals(const InflowInput& in, Eigen::VectorXd& tau) const {
  if (tau.size() != n_) tau.resize(n_);
  tau.noalias() = B_ * Eigen::Vector3d(in.CT, in.CL, in.CM);
}

double PetersHeInflow::shapeValue(int i, double rbar) const {
  double s = 0.0;
  for (Eigen::Index q = shape_.cols() - 1; q >= 0; --q) s = s * rbar + shape_(i, q);
  return s;
}

void PetersHeInflow::trig(double psi) const {
  for (Eigen::Index r = 1; r < cos_.size(); ++r) {
    cos_(r) = std::cos(static_cast<int>(r) * psi);
    sin_(r) = std::sin(static_cast<int>(r) * psi);
  }
}

void PetersHeInflow::addSectionLoad(double rbar, double psi, double lift_dr, Eigen::VectorXd& tau) const {
  trig(psi);
  for (int i = 0; i < n_; ++i) {
    const int r = harmonic(i);
    const double a = r == 0 ? 1.0 / (2.0 * kPi) : 1.0 / kPi;
    const double t = r == 0 ? 1.0 : (isSine(i) ? sin_(r) : cos_(r));
    tau(i) += a * lift_dr * shapeValue(i, rbar) * t;
  }
}

double PetersHeInflow::massFlowFactor(int i) const {
  if (i == 0) return 1.0;
  return (opt_.mean_mass_flow_all_axisymmetric && harmonic(i) == 0) ? 1.0 : 0.0;
}

void PetersHeInflow::rhs(const State& x, const InflowInput& in, const Eigen::VectorXd& tau, State& g,
                         Matrix* dg_dx) {
  const DiskFlow f = flow(x, in);
  lMatrix(f.X, L_, &dL_);
  invert(L_, work_, Linv_);
  y_.noalias() = Linv_ * x;
  if (g.size() != n_) g.resize(n_);
  for (int i = 0; i < n_; ++i) {
    const double c = massFlowFactor(i), Vi = c * f.VT + (1.0 - c) * f.V;
    g(i) = Vi * y_(i) - 0.5 * tau(i);
  }
  if (!dg_dx) return;
  Matrix& J = *dg_dx;
  if (J.rows() != n_ || J.cols() != n_) J.resize(n_, n_);
  z_.noalias() = dL_ * y_;
  w_.noalias() = Linv_ * z_;  // d(L⁻¹x)/dX = −w
  for (int i = 0; i < n_; ++i) {
    const double c = massFlowFactor(i), Vi = c * f.VT + (1.0 - c) * f.V, dVi = c * f.dVT + (1.0 - c) * f.dV;
    J.row(i) = Vi * Linv_.row(i);
    J(i, 0) += kSqrt3 * (dVi * y_(i) - Vi * f.dX * w_(i));
  }
}

void PetersHeInflow::residual(const State& x, const State& xdot, const InflowInput& in,
                              const Eigen::VectorXd& tau, State& r) {
  rhs(x, in, tau, r);
  r.array() += K_.array() * xdot.array() / in.omega;
}

void PetersHeInflow::residual(const State& x, const State& xdot, const InflowInput& in, State& r) {
  loadsFromTotals(in, tauw_);
  residual(x, xdot, in, tauw_, r);
}

void PetersHeInflow::jacobian(const State& x, const InflowInput& in, Matrix& dr_dx, Matrix& dr_dxdot) {
  tauw_.setZero();  // ∂g/∂x does not depend on τ
  rhs(x, in, tauw_, g_, &dr_dx);
  if (dr_dxdot.rows() != n_ || dr_dxdot.cols() != n_) dr_dxdot.resize(n_, n_);
  dr_dxdot.setZero();
  dr_dxdot.diagonal() = K_ / in.omega;
}

bool PetersHeInflow::init(const InflowInput& in) {
  loadsFromTotals(in, tauw_);
  return init(in, tauw_);
}

bool PetersHeInflow::init(const InflowInput& in, const Eigen::VectorXd& tau) {
  if (!(in.omega > 0.0)) throw std::invalid_argument("PetersHeInflow: omega must be > 0");
  x_.setZero();
  return steady(in, tau);
}

bool PetersHeInflow::steady(const InflowInput& in) {
  loadsFromTotals(in, tauw_);
  return steady(in, tauw_);
}

bool PetersHeInflow::steady(const InflowInput& in, const Eigen::VectorXd& tau) {
  in_ = in;
  tau_ = tau;
  if (x_(0) * tau(0) > 0.0 && solveSteady(in, tau)) return true;
  // Glauert start: the mean state from momentum theory with the thrust that loads α_1^0, the others zero
  const double ct = 2.0 * tau(0) / kSqrt3;
  const MomentumSolution m = solveGlauert(ct, in.mu, in.lambda_free, std::sqrt(0.5 * std::abs(ct)));
  x_.setZero();
  x_(0) = m.lambda_id / kSqrt3;
  return solveSteady(in, tau);
}

bool PetersHeInflow::solveSteady(const InflowInput& in, const Eigen::VectorXd& tau) {
  rhs(x_, in, tau, g_, &J_);
  for (int it = 0; it < opt_.max_newton_iterations; ++it) {
    work_ = J_;
    dx_ = -g_;
    if (!solveInPlace(work_, dx_)) return false;
    const double g0 = g_.norm();
    double a = 1.0;
    for (int k = 0; k < 30; ++k, a *= 0.5) {  // backtracking on |g|
      xt_ = x_ + a * dx_;
      rhs(xt_, in, tau, g_, &J_);
      if (g_.norm() <= (1.0 - 1e-4 * a) * g0 || g0 == 0.0) break;
    }
    x_ = xt_;
    if (a * dx_.lpNorm<Eigen::Infinity>() <= opt_.newton_tolerance * (1.0 + x_.lpNorm<Eigen::Infinity>()))
      return true;
  }
  return false;
}

bool PetersHeInflow::updateStates(double dt, const InflowInput& in) {
  loadsFromTotals(in, tauw_);
  return updateStates(dt, in, tauw_);
}

bool PetersHeInflow::updateStates(double dt, const InflowInput& in, const Eigen::VectorXd& tau) {
  if (!(in.omega > 0.0)) throw std::invalid_argument("PetersHeInflow: omega must be > 0");
  const bool ok = step(dt, in, tau);
  in_ = in;
  tau_ = tau;
  return ok;
}

bool PetersHeInflow::step(double dt, const InflowInput& in, const Eigen::VectorXd& tau) {
  const double th = opt_.integration == TimeIntegration::Trapezoidal ? 0.5 : 1.0;
  rhs(x_, in_, tau_, g0_);
  x0_ = x_;
  for (int it = 0; it < opt_.max_newton_iterations; ++it) {
    rhs(x_, in, tau, g_, &J_);
    res_ = th * in.omega * g_ + (1.0 - th) * in_.omega * g0_;
    res_.array() += K_.array() * (x_ - x0_).array() / dt;
    work_ = th * in.omega * J_;
    work_.diagonal() += K_ / dt;
    dx_ = -res_;
    if (!solveInPlace(work_, dx_)) return false;
    x_ += dx_;
    if (dx_.lpNorm<Eigen::Infinity>() <= opt_.newton_tolerance * (1.0 + x_.lpNorm<Eigen::Infinity>()))
      return true;
  }
  return false;
}

double PetersHeInflow::inflow(const State& x, double rbar, double psi) const {
  trig(psi);
  double s = 0.0;
  for (int i = 0; i < n_; ++i) {
    const int r = harmonic(i);
    const double t = r == 0 ? 1.0 : (isSine(i) ? sin_(r) : cos_(r));
    s += shapeValue(i, rbar) * t * x(i);
  }
  return s;
}

void PetersHeInflow::inflowGradient(double rbar, double psi, State& g) const {
  if (g.size() != n_) g.resize(n_);
  trig(psi);
  for (int i = 0; i < n_; ++i) {
    const int r = harmonic(i);
    g(i) = shapeValue(i, rbar) * (r == 0 ? 1.0 : (isSine(i) ? sin_(r) : cos_(r)));
  }
}

}  // namespace rotorsim
