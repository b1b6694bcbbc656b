#include "rotorsim/inflow/peters_he_matrices.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace rotorsim::peters_he {

namespace {
constexpr double kPi = 3.141592653589793;
}

double doubleFactorial(int n) {
  if (n < -1) throw std::invalid_argument("doubleFactorial: n < -1");
  double f = 1.0;
  for (int k = n; k > 1; k -= 2) f *= k;
  return f;
}

double H(int n, int m) {
  return doubleFactorial(n + m - 1) * doubleFactorial(n - m - 1) /
         (doubleFactorial(n + m) * doubleFactorial(n - m));
}

double gamma(int r, int j, int m, int n) {
  const double hh = std::sqrt(H(n, m) * H(j, r));
  if ((r + m) % 2 == 0) {
    const double sgn = ((n + j - 2 * r) / 2) % 2 == 0 ? 1.0 : -1.0;
    const double d = static_cast<double>(n - j);
    return sgn * 2.0 * std::sqrt((2.0 * n + 1.0) * (2.0 * j + 1.0)) /
           (hh * (n + j) * (n + j + 2.0) * (d * d - 1.0));
  }
  if (std::abs(j - n) != 1) return 0.0;
  return 0.5 * kPi * (r > m ? 1.0 : -1.0) / (hh * std::sqrt((2.0 * n + 1.0) * (2.0 * j + 1.0)));
}

double skewFactor(int r, int m, bool sine, double X, double* dX) {
  // X^k and its derivative, with 0^0 = 1
  auto pw = [X](int k, double& d) {
    d = k == 0 ? 0.0 : k * std::pow(X, k - 1);
    return k == 0 ? 1.0 : std::pow(X, k);
  };
  double da, db;
  const double a = pw(std::abs(m - r), da);
  if (r == 0) {
    if (dX) *dX = da;
    return a;
  }
  const double sgn = (std::min(r, m) % 2 == 0 ? 1.0 : -1.0) * (sine ? -1.0 : 1.0);
  const double b = pw(m + r, db);
  if (dX) *dX = da + sgn * db;
  return a + sgn * b;
}

Eigen::VectorXd shapeCoefficients(int r, int j) {
  if (r < 0 || j <= r || (j + r) % 2 == 0)
    throw std::invalid_argument("shapeCoefficients: need j > r, j + r odd");
  Eigen::VectorXd c = Eigen::VectorXd::Zero(j);
  const double norm = std::sqrt((2.0 * j + 1.0) * H(j, r));
  for (int q = r; q <= j - 1; q += 2) {
    const double sgn = ((q - r) / 2) % 2 == 0 ? 1.0 : -1.0;
    c(q) = norm * sgn * doubleFactorial(j + q) /
           (doubleFactorial(q - r) * doubleFactorial(q + r) * doubleFactorial(j - q - 1));
  }
  return c;
}

double shape(int r, int j, double rbar) {
  const Eigen::VectorXd c = shapeCoefficients(r, j);
  double s = 0.0;
  for (int q = static_cast<int>(c.size()) - 1; q >= 0; --q) s = s * rbar + c(q);
  return s;
}

}  // namespace rotorsim::peters_he
