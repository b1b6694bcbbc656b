#include "rotorsim/inflow/pitt_peters_inflow.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "rotorsim/inflow/momentum_inflow.hpp"

namespace rotorsim {

namespace {
constexpr double kPi = 3.141592653589793;
constexpr double kSkew = 15.0 * kPi / 64.0;
}  // namespace

PittPetersInflow::Matrix PittPetersInflow::apparentMass() {
  return Eigen::Vector3d(8.0 / (3.0 * kPi), 16.0 / (45.0 * kPi), 16.0 / (45.0 * kPi)).asDiagonal();
}

PittPetersInflow::Matrix PittPetersInflow::lMatrix(double X) {
  Matrix L;
  L << 0.5, 0.0, -kSkew * X, 0.0, 2.0 * (1.0 + X * X), 0.0, kSkew * X, 0.0, 2.0 * (1.0 - X * X);
  return L;
}

PittPetersInflow::Matrix PittPetersInflow::lMatrixDerivative(double X) {
  Matrix d;
  d << 0.0, 0.0, -kSkew, 0.0, 4.0 * X, 0.0, kSkew, 0.0, -4.0 * X;
  return d;
}

PittPetersInflow::LoadMatrix PittPetersInflow::loadJacobian() {
  return Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
}

void PittPetersInflow::rhs(const State& x, const InflowInput& in, State& g, Matrix* dg_dx) const {
  const DiskFlow f = flow(x, in);
  const Matrix Linv = lMatrix(f.X).inverse();
  const Eigen::Vector3d Vd(f.VT, f.V, f.V);
  const State y = Linv * x;
  g = Vd.cwiseProduct(y) - loads(in);
  if (dg_dx) {
    *dg_dx = Vd.asDiagonal() * Linv;
    // d/dν0 of V (diagonal) and of L⁻¹ = −L⁻¹ (dL/dX) L⁻¹ dX/dν0
    const State dy = -(Linv * (lMatrixDerivative(f.X) * y)) * f.dX;
    dg_dx->col(0) += Eigen::Vector3d(f.dVT, f.dV, f.dV).cwiseProduct(y) + Vd.cwiseProduct(dy);
  }
}

void PittPetersInflow::residual(const State& x, const State& xdot, const InflowInput& in, State& r) const {
  rhs(x, in, r);
  r += apparentMass() * xdot / in.omega;
}

void PittPetersInflow::jacobian(const State& x, const InflowInput& in, Matrix& dr_dx,
                                Matrix& dr_dxdot) const {
  State g;
  rhs(x, in, g, &dr_dx);
  dr_dxdot = apparentMass() / in.omega;
}

double PittPetersInflow::inflow(const State& x, double rbar, double psi) {
  return x(0) + rbar * (x(1) * std::sin(psi) + x(2) * std::cos(psi));
}

PittPetersInflow::State PittPetersInflow::inflowGradient(double rbar, double psi) {
  return State(1.0, rbar * std::sin(psi), rbar * std::cos(psi));
}

bool PittPetersInflow::init(const InflowInput& in) {
  if (!(in.omega > 0.0)) throw std::invalid_argument("PittPetersInflow: omega must be > 0");
  x_.setZero();
  in_ = in;
  return steady(in);
}

bool PittPetersInflow::steady(const InflowInput& in) {
  in_ = in;
  auto solve = [&](State x) {
    State g;
    Matrix J;
    rhs(x, in, g, &J);
    for (int it = 0; it < opt_.max_newton_iterations; ++it) {
      const State dx = J.partialPivLu().solve(-g);
      // backtracking on |g| keeps the iteration out of the V_T → 0 corner
      const double g0 = g.norm();
      double a = 1.0;
      State xt;
      for (int k = 0; k < 30; ++k, a *= 0.5) {
        xt = x + a * dx;
        rhs(xt, in, g, &J);
        if (g.norm() <= (1.0 - 1e-4 * a) * g0 || g0 == 0.0) break;
      }
      x = xt;
      if ((a * dx).lpNorm<Eigen::Infinity>() <= opt_.newton_tolerance * (1.0 + x.lpNorm<Eigen::Infinity>())) {
        x_ = x;
        return true;
      }
    }
    x_ = x;
    return false;
  };
  if (solve(x_)) return true;
  // Glauert start: mean inflow from momentum theory, cyclic states zero
  const MomentumSolution m = solveGlauert(in.CT, in.mu, in.lambda_free, std::sqrt(0.5 * std::abs(in.CT)));
  return solve(State(m.lambda_id, 0.0, 0.0));
}

bool PittPetersInflow::updateStates(double dt, const InflowInput& in) {
  if (!(in.omega > 0.0)) throw std::invalid_argument("PittPetersInflow: omega must be > 0");
  const bool ok = newtonStep(dt, in);
  in_ = in;
  return ok;
}

bool PittPetersInflow::newtonStep(double dt, const InflowInput& in) {
  const Matrix M = apparentMass();
  const double th = opt_.integration == TimeIntegration::Trapezoidal ? 0.5 : 1.0;
  State g0;
  rhs(x_, in_, g0);
  const State x0 = x_;
  State x = x0, g;
  Matrix J;
  for (int it = 0; it < opt_.max_newton_iterations; ++it) {
    rhs(x, in, g, &J);
    const State res = M * (x - x0) / dt + th * in.omega * g + (1.0 - th) * in_.omega * g0;
    const Matrix A = M / dt + th * in.omega * J;
    const State dx = A.partialPivLu().solve(-res);
    x += dx;
    if (dx.lpNorm<Eigen::Infinity>() <= opt_.newton_tolerance * (1.0 + x.lpNorm<Eigen::Infinity>())) {
      x_ = x;
      return true;
    }
  }
  x_ = x;
  return false;
}

}  // namespace rotorsim
