#include "rotorsim/solve/modal_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotorsim {

std::vector<Mode> modalAnalysis(DaeSystem& sys, SparseLinearSolver& lin, double t, const Eigen::VectorXd& x,
                                int max_modes, double shift) {
  const int n = sys.size();
  Eigen::VectorXd r(n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  BlockSparseMatrix& J = sys.jacobian();
  sys.evaluate(t, x, zero, 0.0, r, true);
  const std::vector<double> a = J.values();
  sys.evaluate(t, x, zero, 1.0, r, true);
  std::vector<double> b = J.values();
  for (std::size_t k = 0; k < b.size(); ++k) b[k] -= a[k];
  // A + σB into the Jacobian's value array, factor.
  lin.analyze(J);
  for (double sigma : {shift, shift + 1.0, shift + 10.0}) {
    for (std::size_t k = 0; k < b.size(); ++k) J.values()[k] = a[k] + sigma * b[k];
    if (!lin.factor(J)) continue;
    // T = (A + σB)⁻¹ B, column by column. B has nonzero columns only for the differential unknowns d, so
    // in the partition (d, a) T = [[T_dd, 0], [T_ad, 0]]: the nonzero eigenvalues are those of T_dd, and
    // an eigenvector (x_d) extends by x_a = T_ad x_d / μ.
    const Eigen::VectorXd& mask = sys.differentialMask();
    std::vector<int> d;
    for (int k = 0; k < n; ++k)
      if (mask(k) != 0.0) d.push_back(k);
    const int nd = static_cast<int>(d.size());
    Eigen::MatrixXd T(n, nd);
    Eigen::VectorXd col(n), sol(n);
    const auto& cp = J.colPtr();
    const auto& ri = J.rowIdx();
    bool ok = true;
    for (int j = 0; j < nd && ok; ++j) {
      col.setZero();
      for (int k = cp[d[j]]; k < cp[d[j] + 1]; ++k) col(ri[k]) = b[k];
      ok = lin.solve(col.data(), sol.data()) && sol.allFinite();
      T.col(j) = sol;
    }
    if (!ok) continue;
    Eigen::MatrixXd Tdd(nd, nd);
    for (int i = 0; i < nd; ++i) Tdd.row(i) = T.row(d[i]);
    Eigen::EigenSolver<Eigen::MatrixXd> es(Tdd, true);
    if (es.info() != Eigen::Success) throw std::runtime_error("modal analysis: dense eigensolver failed");
    const Eigen::VectorXcd mu = es.eigenvalues();
    const double mu_max = mu.cwiseAbs().maxCoeff();
    std::vector<Mode> modes;
    for (int k = 0; k < nd; ++k) {
      if (std::abs(mu(k)) <= 1e-12 * mu_max) continue;  // infinite eigenvalue of the pencil
      const std::complex<double> s = sigma - 1.0 / mu(k);
      if (s.imag() < 0.0) continue;  // keep one of each conjugate pair
      Mode m;
      m.eigenvalue = s;
      m.frequency_hz = std::abs(s.imag()) / (2.0 * M_PI);
      m.damping_ratio = std::abs(s) > 0 ? -s.real() / std::abs(s) : 0.0;
      m.shape = (T.cast<std::complex<double>>() * es.eigenvectors().col(k)) / mu(k);  // full x = T x_d / μ
      Eigen::Index imax;
      m.shape.cwiseAbs().maxCoeff(&imax);
      m.shape /= m.shape(imax);
      modes.push_back(std::move(m));
    }
    std::sort(modes.begin(), modes.end(),
              [](const Mode& p, const Mode& q) { return std::abs(p.eigenvalue) < std::abs(q.eigenvalue); });
    if (max_modes > 0 && static_cast<int>(modes.size()) > max_modes)
      modes.resize(static_cast<std::size_t>(max_modes));
    // restore the Jacobian to A (the caller may continue with Newton)
    std::copy(a.begin(), a.end(), J.values().begin());
    return modes;
  }
  throw std::runtime_error("modal analysis: A + sigma B is singular for every shift tried");
}

}  // namespace rotorsim
