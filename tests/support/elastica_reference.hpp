// Independent reference for the cantilever elastica under a dead tip load P normal to the undeformed axis
// (inextensible, unshearable; ../shared/reference §2 gives the same problem to 5 digits): the tangent angle
// obeys EI θ'' = −P cos θ, θ(0) = 0, θ'(L) = 0, with x' = cos θ, w' = sin θ. Solved by shooting on θ'(0)
// (bisection) with classical RK4 over 20000 steps: truncation ~1e-15, far below any tolerance used.
#pragma once
#include <array>
#include <cmath>

namespace rotorsim::test {

struct ElasticaTip {
  double w_over_L = 0, shortening_over_L = 0, angle_rad = 0, root_moment_over_PL = 0;
};

inline ElasticaTip elasticaReference(double k /* P L² / EI */) {
  // nondimensional: s ∈ [0, 1], θ'' = −k cos θ
  auto integrate = [k](double kappa0, std::array<double, 4>& end) {
    std::array<double, 4> y{0.0, kappa0, 0.0, 0.0};  // θ, θ', x, w
    const int n = 20000;
    const double h = 1.0 / n;
    auto f = [k](const std::array<double, 4>& s) {
      return std::array<double, 4>{s[1], -k * std::cos(s[0]), std::cos(s[0]), std::sin(s[0])};
    };
    for (int i = 0; i < n; ++i) {
      std::array<double, 4> a = f(y), b, c, d, t;
      for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * h * a[j];
      b = f(t);
      for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * h * b[j];
      c = f(t);
      for (int j = 0; j < 4; ++j) t[j] = y[j] + h * c[j];
      d = f(t);
      for (int j = 0; j < 4; ++j) y[j] += h / 6.0 * (a[j] + 2 * b[j] + 2 * c[j] + d[j]);
    }
    end = y;
    return y[1];  // θ'(1), to vanish
  };
  // θ'(1) is −k at κ0 = 0 and ≥ 0 at κ0 = k (|θ''| ≤ k): bisection on [0, k], then the tip of that root
  std::array<double, 4> end{};
  double lo = 0.0, hi = k;
  for (int it = 0; it < 64; ++it) {
    const double mid = 0.5 * (lo + hi);
    (integrate(mid, end) < 0.0 ? lo : hi) = mid;
  }
  const double k1 = 0.5 * (lo + hi);
  integrate(k1, end);
  ElasticaTip t;
  t.angle_rad = end[0];
  t.shortening_over_L = 1.0 - end[2];
  t.w_over_L = end[3];
  t.root_moment_over_PL = k1 / k;  // EI θ'(0) / (P L)
  return t;
}

}  // namespace rotorsim::test
