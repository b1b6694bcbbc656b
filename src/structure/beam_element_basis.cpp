#include "rotorsim/structure/beam_element_basis.hpp"

#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace rotorsim {

namespace {

/// Legendre P_n(x) and P_n'(x) by the three-term recurrence.
void legendre(int n, double x, double& p, double& dp) {
  double p0 = 1.0, p1 = x;
  if (n == 0) {
    p = 1.0;
    dp = 0.0;
    return;
  }
  for (int k = 2; k <= n; ++k) {
    const double pk = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = pk;
  }
  p = p1;
  dp = n * (x * p1 - p0) / (x * x - 1.0);
}

/// Gauss–Lobatto points on [0, 1]: the ends and the roots of P_p' (p + 1 points, ascending).
std::vector<double> lobattoPoints(int p) {
  std::vector<double> z(static_cast<std::size_t>(p + 1));
  z.front() = 0.0;
  z.back() = 1.0;
  for (int k = 1; k < p; ++k) {
    // Newton on P_p'(x) = 0 from the Chebyshev–Gauss–Lobatto guess; P_p'' from the Legendre ODE.
    double x = -std::cos(M_PI * k / p);
    for (int it = 0; it < 100; ++it) {
      double P, dP;
      legendre(p, x, P, dP);
      const double d2P = (2.0 * x * dP - p * (p + 1.0) * P) / (1.0 - x * x);
      const double dx = dP / d2P;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    z[static_cast<std::size_t>(k)] = 0.5 * (1.0 + x);
  }
  return z;
}

double lagrange(const std::vector<double>& z, int k, double x) {
  double v = 1.0;
  for (std::size_t j = 0; j < z.size(); ++j)
    if (static_cast<int>(j) != k) v *= (x - z[j]) / (z[static_cast<std::size_t>(k)] - z[j]);
  return v;
}

double lagrangeDerivative(const std::vector<double>& z, int k, double x) {
  double s = 0.0;
  const double zk = z[static_cast<std::size_t>(k)];
  for (std::size_t m = 0; m < z.size(); ++m) {
    if (static_cast<int>(m) == k) continue;
    double term = 1.0 / (zk - z[m]);
    for (std::size_t j = 0; j < z.size(); ++j)
      if (static_cast<int>(j) != k && j != m) term *= (x - z[j]) / (zk - z[j]);
    s += term;
  }
  return s;
}

}  // namespace

void gaussLegendreRule(int n, std::vector<double>& xi, std::vector<double>& w) {
  xi.assign(static_cast<std::size_t>(n), 0.0);
  w.assign(static_cast<std::size_t>(n), 0.0);
  if (n == 1) {  // the midpoint rule, exactly
    xi[0] = 0.5;
    w[0] = 1.0;
    return;
  }
  if (n == 2) {  // exactly the seed's two-point rule
    const double g = 0.5 / std::sqrt(3.0);
    xi = {0.5 - g, 0.5 + g};
    w = {0.5, 0.5};
    return;
  }
  for (int k = 0; k < n; ++k) {
    double x = -std::cos(M_PI * (k + 0.75) / (n + 0.5));  // ascending
    double P = 0.0, dP = 1.0;
    for (int it = 0; it < 100; ++it) {
      legendre(n, x, P, dP);
      const double dx = P / dP;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    legendre(n, x, P, dP);
    xi[static_cast<std::size_t>(k)] = 0.5 * (1.0 + x);
    w[static_cast<std::size_t>(k)] = 1.0 / ((1.0 - x * x) * dP * dP);  // 2/((1−x²)P'²) on [−1,1], halved
  }
}

BeamElementBasis::BeamElementBasis(int order) : p_(order) {
  if (order < 1 || order > kMaxOrder)
    throw std::invalid_argument("beam element order must be in [1, " + std::to_string(kMaxOrder) + "]");
  gaussLegendreRule(p_, xi_, w_);
  lobatto_ = lobattoPoints(p_);
  n_.resize(static_cast<std::size_t>((p_ + 1) * p_));
  dn_.resize(n_.size());
  for (int k = 0; k <= p_; ++k)
    for (int g = 0; g < p_; ++g) {
      n_[static_cast<std::size_t>(k * p_ + g)] = lagrange(lobatto_, k, xi_[static_cast<std::size_t>(g)]);
      dn_[static_cast<std::size_t>(k * p_ + g)] =
          lagrangeDerivative(lobatto_, k, xi_[static_cast<std::size_t>(g)]);
    }
}

void BeamElementBasis::trialAt(double xi, double* out) const {
  for (int g = 0; g < p_; ++g) out[g] = lagrange(xi_, g, xi);
}

void BeamElementBasis::testAt(double xi, double* out) const {
  for (int k = 0; k <= p_; ++k) out[k] = lagrange(lobatto_, k, xi);
}

const BeamElementBasis& beamElementBasis(int order) {
  static std::array<std::unique_ptr<BeamElementBasis>, BeamElementBasis::kMaxOrder + 1> cache;
  static std::mutex mutex;
  if (order < 1 || order > BeamElementBasis::kMaxOrder)
    throw std::invalid_argument("beam element order must be in [1, " +
                                std::to_string(BeamElementBasis::kMaxOrder) + "]");
  std::lock_guard<std::mutex> lock(mutex);
  auto& b = cache[static_cast<std::size_t>(order)];
  if (!b) b = std::make_unique<BeamElementBasis>(order);
  return *b;
}

}  // namespace rotorsim
