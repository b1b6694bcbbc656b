#include "rotorsim/solve/modal_analysis.hpp"

#include <Spectra/GenEigsSolver.h>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace rotorsim {

namespace {

using Complex = std::complex<double>;

/// The linearised pencil: Jacobian values of A and B on J's pattern, and the differential unknowns d.
struct Pencil {
  int n = 0;
  std::vector<double> a, b;
  std::vector<int> d;
  Eigen::SparseMatrix<double> bd;  // B restricted to the columns d (n × nd)
};

Mode makeMode(Complex s, Eigen::VectorXcd shape) {
  Mode m;
  m.eigenvalue = s;
  m.frequency_hz = std::abs(s.imag()) / (2.0 * M_PI);
  m.damping_ratio = std::abs(s) > 0 ? -s.real() / std::abs(s) : 0.0;
  Eigen::Index imax;
  shape.cwiseAbs().maxCoeff(&imax);
  m.shape = shape / shape(imax);  // largest entry real and 1
  return m;
}

/// The `count` modes nearest the target (all if count ≤ 0), then sorted by |s|.
void selectNearest(std::vector<Mode>& modes, Complex target, int count) {
  auto by = [](Complex c) {
    return
        [c](const Mode& p, const Mode& q) { return std::abs(p.eigenvalue - c) < std::abs(q.eigenvalue - c); };
  };
  std::sort(modes.begin(), modes.end(), by(target));
  if (count > 0 && static_cast<int>(modes.size()) > count) modes.resize(static_cast<std::size_t>(count));
  std::sort(modes.begin(), modes.end(), by(0.0));
}

/// The real shifts tried in turn: A + σB is singular when −σ is an eigenvalue (a rigid-body s = 0 at σ = 0).
std::vector<double> shiftsOf(const ModalOptions& o) { return {o.shift, o.shift + 1.0, o.shift + 10.0}; }

/// Dense reference: T = (A + σB)⁻¹ B column by column, all eigenvalues of T_dd (real σ; the target only
/// selects).
std::vector<Mode> denseModes(const Pencil& p, BlockSparseMatrix& J, SparseLinearSolver& lin,
                             const ModalOptions& o) {
  const int n = p.n, nd = static_cast<int>(p.d.size());
  for (double sigma : shiftsOf(o)) {
    for (std::size_t k = 0; k < p.b.size(); ++k) J.values()[k] = p.a[k] + sigma * p.b[k];
    if (!lin.factor(J)) continue;
    // In the partition (d, a) T = [[T_dd, 0], [T_ad, 0]]: the nonzero eigenvalues are those of T_dd.
    Eigen::MatrixXd T(n, nd);
    Eigen::VectorXd col(n), sol(n);
    bool ok = true;
    for (int j = 0; j < nd && ok; ++j) {
      col = p.bd.col(j);
      ok = lin.solve(col.data(), sol.data()) && sol.allFinite();
      T.col(j) = sol;
    }
    if (!ok) continue;
    Eigen::MatrixXd Tdd(nd, nd);
    for (int i = 0; i < nd; ++i) Tdd.row(i) = T.row(p.d[i]);
    Eigen::EigenSolver<Eigen::MatrixXd> es(Tdd, true);
    if (es.info() != Eigen::Success) throw std::runtime_error("modal analysis: dense eigensolver failed");
    const Eigen::VectorXcd mu = es.eigenvalues();
    const double mu_max = mu.cwiseAbs().maxCoeff();
    std::vector<std::pair<Complex, Eigen::Index>> finite;  // (s, k)
    for (int k = 0; k < nd; ++k) {
      if (std::abs(mu(k)) <= 1e-12 * mu_max) continue;  // infinite eigenvalue of the pencil
      const Complex s = sigma - 1.0 / mu(k);
      if (s.imag() >= 0.0) finite.emplace_back(s, k);  // keep one of each conjugate pair
    }
    const Complex target(0.0, 2.0 * M_PI * o.target_hz);
    std::sort(finite.begin(), finite.end(), [&](const auto& u, const auto& v) {
      return std::abs(u.first - target) < std::abs(v.first - target);
    });
    if (o.count > 0 && static_cast<int>(finite.size()) > o.count)
      finite.resize(static_cast<std::size_t>(o.count));
    std::vector<Mode> out;
    for (const auto& [s, k] : finite)
      out.push_back(makeMode(s, (T * es.eigenvectors().col(k)) / mu(k)));  // x = T x_d / μ
    selectNearest(out, target, 0);
    return out;
  }
  throw std::runtime_error("modal analysis: A + sigma B is singular for every shift tried");
}

/// y = ((A + σB)⁻¹ B x)_d (real σ, size nd), or its complex form for σ = σ_r + iω: the system factored is
/// the real form [[A + σ_r B, −ωB], [ωB, A + σ_r B]] and the operator maps [x_r; x_i] to [y_r; y_i] (2 nd).
class ShiftInvertOp {
public:
  using Scalar = double;
  ShiftInvertOp(const Pencil& p, SparseLinearSolver& lin, bool complex_form)
      : p_(p), lin_(lin), cplx_(complex_form), nd_(static_cast<int>(p.d.size())) {
    const int m = cplx_ ? 2 * p.n : p.n;
    rhs_.setZero(m);
    sol_.setZero(m);
  }
  Eigen::Index rows() const { return cplx_ ? 2 * nd_ : nd_; }
  Eigen::Index cols() const { return rows(); }
  void perform_op(const double* x, double* y) const {
    using Map = Eigen::Map<const Eigen::VectorXd>;
    rhs_.head(p_.n).noalias() = p_.bd * Map(x, nd_);
    if (cplx_) rhs_.tail(p_.n).noalias() = p_.bd * Map(x + nd_, nd_);
    ok_ = lin_.solve(rhs_.data(), sol_.data()) && ok_;
    for (int i = 0; i < nd_; ++i) y[i] = sol_(p_.d[i]);
    if (cplx_)
      for (int i = 0; i < nd_; ++i) y[nd_ + i] = sol_(p_.n + p_.d[i]);
  }
  /// The full T v = (A + σB)⁻¹ B v of a complex v on d (two real solves, or one of the real form).
  Eigen::VectorXcd full(const Eigen::VectorXcd& v) const {
    const int n = p_.n;
    Eigen::VectorXd re(n), im(n);
    if (cplx_) {
      rhs_.head(n) = p_.bd * v.real();
      rhs_.tail(n) = p_.bd * v.imag();
      ok_ = lin_.solve(rhs_.data(), sol_.data()) && ok_;
      re = sol_.head(n);
      im = sol_.tail(n);
    } else {
      rhs_ = p_.bd * v.real();
      ok_ = lin_.solve(rhs_.data(), re.data()) && ok_;
      rhs_ = p_.bd * v.imag();
      ok_ = lin_.solve(rhs_.data(), im.data()) && ok_;
    }
    Eigen::VectorXcd out(n);
    out.real() = re;
    out.imag() = im;
    return out;
  }
  bool ok() const { return ok_; }

private:
  const Pencil& p_;
  SparseLinearSolver& lin_;
  bool cplx_;
  int nd_;
  mutable Eigen::VectorXd rhs_, sol_;
  mutable bool ok_ = true;
};

/// GenEigsSolver that also tells the smallest |θ| among the wanted Ritz values that did not converge.
class Arnoldi : public Spectra::GenEigsSolver<ShiftInvertOp> {
public:
  using Spectra::GenEigsSolver<ShiftInvertOp>::GenEigsSolver;
  double largestUnconverged() const {  // 0 if all converged
    const Eigen::VectorXcd conv = eigenvalues();
    double t = 0.0;
    for (Eigen::Index i = 0; i < m_nev; ++i)
      if (!(conv.array() == m_ritz_val[i]).any()) t = std::max(t, std::abs(m_ritz_val[i]));
    return t;
  }
};

/// Fill the real form of A + σB = (A + σ_r B) + iω B (2n) on the pattern declared by realForm().
void fillRealForm(const Pencil& p, double sr, double w, const std::vector<int>& idx, BlockSparseMatrix& M) {
  const std::size_t nz = p.a.size();
  for (std::size_t k = 0; k < nz; ++k) {
    const double diag = p.a[k] + sr * p.b[k], off = w * p.b[k];
    M.values()[static_cast<std::size_t>(idx[4 * k])] = diag;      // (r, c)
    M.values()[static_cast<std::size_t>(idx[4 * k + 1])] = off;   // (r + n, c)
    M.values()[static_cast<std::size_t>(idx[4 * k + 2])] = -off;  // (r, c + n)
    M.values()[static_cast<std::size_t>(idx[4 * k + 3])] = diag;  // (r + n, c + n)
  }
}

/// The pattern of [[J, J], [J, J]] and, per entry k of J, the indices of its four copies.
std::vector<int> realForm(const BlockSparseMatrix& J, BlockSparseMatrix& M) {
  const int n = J.rows();
  const auto& cp = J.colPtr();
  const auto& ri = J.rowIdx();
  M.resize(2 * n);
  for (int c = 0; c < n; ++c)
    for (int k = cp[c]; k < cp[c + 1]; ++k)
      for (int q = 0; q < 4; ++q) M.declareBlock(ri[k] + (q & 1) * n, c + (q >> 1) * n, 1, 1);
  M.finalize();
  std::vector<int> idx(4 * static_cast<std::size_t>(J.nonZeros()));
  for (int c = 0; c < n; ++c)
    for (int k = cp[c]; k < cp[c + 1]; ++k)
      for (int q = 0; q < 4; ++q)
        idx[4 * static_cast<std::size_t>(k) + static_cast<std::size_t>(q)] =
            M.entryIndex(ri[k] + (q & 1) * n, c + (q >> 1) * n);
  return idx;
}

/// Shift-invert Arnoldi for the count modes nearest σ_t = i 2π target_hz; nothing if it did not converge
/// (reason set) or could not prove it has the nearest ones.
std::optional<std::vector<Mode>> sparseModes(const Pencil& p, BlockSparseMatrix& J, SparseLinearSolver& lin,
                                             const ModalOptions& o, std::string& reason, int& products) {
  const int nd = static_cast<int>(p.d.size());
  const double w = 2.0 * M_PI * o.target_hz;
  const bool cplx = w != 0.0;
  const Complex target(0.0, w);
  BlockSparseMatrix M;
  std::vector<int> idx;
  if (cplx) {
    idx = realForm(J, M);
    lin.analyze(M);
  }
  for (double sr : shiftsOf(o)) {
    const Complex sigma(sr, w);
    bool factored;
    if (cplx) {
      fillRealForm(p, sr, w, idx, M);
      factored = lin.factor(M);
    } else {
      for (std::size_t k = 0; k < p.b.size(); ++k) J.values()[k] = p.a[k] + sr * p.b[k];
      factored = lin.factor(J);
    }
    if (!factored) continue;
    ShiftInvertOp op(p, lin, cplx);
    const int dim = static_cast<int>(op.rows());
    // Ritz values wanted: 2 per conjugate pair (the real form doubles again), a margin of 4 pairs.
    int nev = (cplx ? 2 : 1) * (2 * o.count + 8);
    for (int attempt = 0; attempt < 4; ++attempt) {
      if (nev > dim - 2) break;
      const int ncv = std::min(dim, std::max(2 * nev + 1, nev + 20));
      Arnoldi eigs(op, nev, ncv);
      eigs.init();
      eigs.compute(Spectra::SortRule::LargestMagn, 50, 1e-13);  // converges in 2–3 restarts
      products += static_cast<int>(eigs.num_operations());
      // A Ritz value at the end of the wanted set, close to the next eigenvalue, may not converge: the
      // converged ones are used if they lie well inside it (|μ| > 1.01 × its |θ|).
      const double unconv = eigs.largestUnconverged();
      if (!op.ok() || eigs.eigenvalues().size() == 0) {
        reason = "Arnoldi did not converge (" + std::to_string(eigs.eigenvalues().size()) + " of " +
                 std::to_string(nev) + " Ritz values)";
        return std::nullopt;
      }
      const Eigen::VectorXcd theta = eigs.eigenvalues();
      const Eigen::MatrixXcd vec = eigs.eigenvectors();
      const double mu_max = theta.cwiseAbs().maxCoeff();
      std::vector<Mode> modes;
      double radius =
          unconv > 0.0 ? 1.0 / (1.01 * unconv) : 0.0;  // every mode not found has |s − σ| ≥ radius
      bool all_finite_found = false;
      for (Eigen::Index k = 0; k < theta.size(); ++k) {
        const Complex mu = theta(k);
        if (unconv > 0.0 && std::abs(mu) <= 1.01 * unconv) continue;
        if (std::abs(mu) <= 1e-12 * mu_max) {
          all_finite_found = true;  // infinite eigenvalues reached: every finite one is in
          continue;
        }
        Eigen::VectorXcd v = vec.col(k).head(nd);
        if (cplx) {
          // Ritz vector [a; b] of the real form: [v; −iv] for an eigenvalue μ of T_dd, [v̄; iv̄] for μ̄.
          const Eigen::VectorXcd u = v + Complex(0.0, 1.0) * vec.col(k).tail(nd);
          if (u.norm() < vec.col(k).norm()) continue;  // ‖u‖ = √2 ‖[a; b]‖ for μ, 0 for μ̄
          v = u;
        }
        const Complex s = sigma - 1.0 / mu;
        if (unconv == 0.0) radius = std::max(radius, std::abs(s - sigma));
        if (s.imag() < 0.0) continue;                   // keep one of each conjugate pair
        modes.push_back(makeMode(s, op.full(v) / mu));  // x = T x_d / μ
      }
      if (!op.ok()) {
        reason = "a sparse solve failed";
        return std::nullopt;
      }
      std::sort(modes.begin(), modes.end(), [&](const Mode& a, const Mode& b) {
        return std::abs(a.eigenvalue - target) < std::abs(b.eigenvalue - target);
      });
      // The count nearest σ_t are proven found if the last lies within radius − |σ − σ_t| of σ_t.
      const bool enough = static_cast<int>(modes.size()) >= o.count;
      if (all_finite_found || (enough && std::abs(modes[static_cast<std::size_t>(o.count - 1)].eigenvalue -
                                                  target) <= radius - std::abs(sigma - target))) {
        selectNearest(modes, target, o.count);
        return modes;
      }
      nev *= 2;
    }
    reason = "Arnoldi could not separate the " + std::to_string(o.count) + " nearest modes";
    return std::nullopt;
  }
  throw std::runtime_error("modal analysis: A + sigma B is singular for every shift tried");
}

}  // namespace

ModalResult modalAnalysis(DaeSystem& sys, SparseLinearSolver& lin, double t, const Eigen::VectorXd& x,
                          const ModalOptions& o) {
  const int n = sys.size();
  Eigen::VectorXd r(n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  BlockSparseMatrix& J = sys.jacobian();
  Pencil p;
  p.n = n;
  sys.evaluate(t, x, zero, 0.0, r, true);
  p.a = J.values();
  sys.evaluate(t, x, zero, 1.0, r, true);
  p.b = J.values();
  for (std::size_t k = 0; k < p.b.size(); ++k) p.b[k] -= p.a[k];
  const Eigen::VectorXd& mask = sys.differentialMask();
  for (int k = 0; k < n; ++k)
    if (mask(k) != 0.0) p.d.push_back(k);
  {  // B's columns on d (B has no other nonzero columns)
    const auto& cp = J.colPtr();
    const auto& ri = J.rowIdx();
    std::vector<Eigen::Triplet<double>> tr;
    for (std::size_t j = 0; j < p.d.size(); ++j)
      for (int k = cp[p.d[j]]; k < cp[p.d[j] + 1]; ++k)
        if (p.b[static_cast<std::size_t>(k)] != 0.0)
          tr.emplace_back(ri[k], static_cast<int>(j), p.b[static_cast<std::size_t>(k)]);
    p.bd.resize(n, static_cast<int>(p.d.size()));
    p.bd.setFromTriplets(tr.begin(), tr.end());
  }
  ModalResult res;
  const int nd = static_cast<int>(p.d.size());
  if (o.solver == ModesSpec::Solver::Sparse && o.count > 0) {
    std::string reason;
    if (nd <= 2 * o.count + 20) {
      reason = "only " + std::to_string(nd) + " differential unknowns";
    } else {
      lin.analyze(J);
      if (auto m = sparseModes(p, J, lin, o, reason, res.operator_products)) {
        res.modes = std::move(*m);
        res.sparse = true;
      }
    }
    if (!res.sparse)
      res.warnings.push_back("modes: sparse solver not used (" + reason + "): all modes by the dense solver");
  }
  if (!res.sparse) {
    lin.analyze(J);
    res.modes = denseModes(p, J, lin, o);
  }
  // restore the Jacobian to A and the solver to its pattern (the caller may continue with Newton)
  std::copy(p.a.begin(), p.a.end(), J.values().begin());
  if (res.sparse && o.target_hz != 0.0) lin.analyze(J);
  return res;
}

std::vector<Mode> modalAnalysis(DaeSystem& sys, SparseLinearSolver& lin, double t, const Eigen::VectorXd& x,
                                int max_modes, double shift) {
  ModalOptions o;
  o.count = max_modes;
  o.shift = shift;
  return modalAnalysis(sys, lin, t, x, o).modes;
}

}  // namespace rotorsim
