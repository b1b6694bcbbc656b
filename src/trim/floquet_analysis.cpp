#include "rotorsim/trim/floquet_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

#include "rotorsim/assembly/beam_mode_kind.hpp"

namespace rotorsim {

namespace {

using cd = std::complex<double>;

/// Index of the harmonic n ∈ [−n_max, n_max] of q (rows: samples at τ_j = (j+1)Δt, columns: coordinates,
/// weights wc) with the largest energy Σ_c wc² |Σ_j q_jc e^{−inΩτ_j}|².
int dominantHarmonic(const Eigen::MatrixXcd& q, const Eigen::VectorXd& wc, double omega_dt, int n_max) {
  double best = -1;
  int arg = 0;
  const auto S = q.rows();
  for (int n = -n_max; n <= n_max; ++n) {
    Eigen::VectorXcd e(S);
    for (Eigen::Index j = 0; j < S; ++j) e(j) = std::polar(1.0, -n * omega_dt * static_cast<double>(j + 1));
    const Eigen::VectorXcd c = q.transpose() * e;
    const double en = c.cwiseProduct(wc.cast<cd>()).squaredNorm();
    if (en > best) {
      best = en;
      arg = n;
    }
  }
  return arg;
}

}  // namespace

FloquetResult floquetAnalysis(RotorMarch& march, const MarchSnapshot& start, const FloquetOptions& opt) {
  FloquetResult res;
  MultiBladeSystem& sys = march.system();
  RevolutionMap map(march);
  const int n = map.size();
  const Eigen::VectorXd& w = map.weights();
  const Eigen::VectorXd z0 = map.pack(start);
  const int S = march.stepsPerRevolution();
  const double T = march.dt() * S;
  const double omega = 2.0 * M_PI / T;
  const double eps = opt.perturbation;
  RevolutionOutputs out;

  // Φv̂ in the weighted coordinates, by central differences of two revolutions
  auto revolutionFrom = [&](const Eigen::VectorXd& z, const RotorMarch::StepObserver& obs) -> bool {
    march.restore(map.unpack(start, z));
    const bool ok = march.revolution(out, obs);
    ++res.revolutions;
    return ok;
  };
  auto apply = [&](const Eigen::VectorXd& v, Eigen::VectorXd& y) -> bool {
    const Eigen::VectorXd dz = eps * v.cwiseQuotient(w);
    if (!revolutionFrom(z0 + dz, {})) return false;
    const Eigen::VectorXd zp = map.pack(march.snapshot());
    if (!revolutionFrom(z0 - dz, {})) return false;
    const Eigen::VectorXd zm = map.pack(march.snapshot());
    y = w.cwiseProduct(zp - zm) / (2.0 * eps);
    return y.allFinite();
  };
  auto fail = [&](const std::string& why) {
    march.restore(start);
    res.reason = why;
    return res;
  };

  const int want = std::max(1, opt.modes);
  const int m_max = std::min(n, opt.max_krylov > 0 ? opt.max_krylov : 4 * want + 20);
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(n, m_max + 1), H = Eigen::MatrixXd::Zero(m_max + 1, m_max);
  {
    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < n; ++i) V(i, 0) = u(gen);
    V.col(0).normalize();
  }
  // converged Ritz pairs of the last check
  struct Ritz {
    cd theta;
    Eigen::VectorXcd y;
    double residual;
  };
  std::vector<Ritz> ritz;
  int m = 0;
  Eigen::VectorXd y(n);
  bool done = false;
  for (int j = 0; j < m_max && !done; ++j) {
    if (!apply(V.col(j), y))
      return fail("a revolution of the Floquet analysis failed: " + march.failure().reason);
    for (int pass = 0; pass < 2; ++pass)  // classical Gram–Schmidt, twice
      for (int i = 0; i <= j; ++i) {
        const double h = V.col(i).dot(y);
        H(i, j) += h;
        y -= h * V.col(i);
      }
    H(j + 1, j) = y.norm();
    m = j + 1;
    const bool invariant = H(j + 1, j) <= 1e-12 * H.topLeftCorner(m, m).norm();
    if (!invariant) V.col(j + 1) = y / H(j + 1, j);
    // Ritz values of H_m, the `want` largest (one of each conjugate pair)
    Eigen::EigenSolver<Eigen::MatrixXd> es(H.topLeftCorner(m, m), true);
    if (es.info() != Eigen::Success) continue;
    std::vector<Ritz> all;
    for (int k = 0; k < m; ++k) {
      const cd th = es.eigenvalues()(k);
      if (th.imag() < 0) continue;
      Eigen::VectorXcd yk = es.eigenvectors().col(k);
      yk.normalize();
      const double r = invariant ? 0.0 : std::abs(H(j + 1, j) * yk(m - 1)) / std::max(std::abs(th), 1e-300);
      all.push_back({th, yk, r});
    }
    std::sort(all.begin(), all.end(),
              [](const Ritz& a, const Ritz& b) { return std::abs(a.theta) > std::abs(b.theta); });
    ritz.clear();
    bool all_converged = true;
    for (const Ritz& r : all) {
      if (static_cast<int>(ritz.size()) >= want || std::abs(r.theta) < opt.min_multiplier) break;
      if (r.residual > opt.tol) all_converged = false;
      ritz.push_back(r);
    }
    done = invariant || (all_converged && m >= std::min(n, 2 * static_cast<int>(ritz.size()) + 2));
  }
  res.krylov_dimension = m;
  if (!done) {
    std::size_t conv = 0;
    for (const Ritz& r : ritz) conv += r.residual <= opt.tol ? 1 : 0;
    return fail("Floquet: " + std::to_string(conv) + " of " + std::to_string(ritz.size()) +
                " multipliers converged to the Ritz residual " + std::to_string(opt.tol) + " in " +
                std::to_string(m) + " Arnoldi steps (raise analysis.floquet.max_krylov or lower modes)");
  }

  // the time history of each mode: base revolution, then the responses to Re and Im of the eigenvector
  const int nd = map.differentialSize();
  const int nb = sys.blades();
  auto record = [&](const Eigen::VectorXd& z, Eigen::MatrixXd& hist) -> bool {
    hist.resize(S, nd);
    return revolutionFrom(z, [&](long step, double, const Eigen::VectorXd& x, const Eigen::VectorXd&) {
      const long j = step - start.step - 1;
      if (j < 0 || j >= S) return;
      for (int k = 0; k < nd; ++k) hist(j, k) = x(map.unknownOf(k));
    });
  };
  Eigen::MatrixXd base, hr, hi;
  if (!record(z0, base)) return fail("the base revolution of the Floquet analysis failed");
  // blade layout: differential unknown k belongs to blade bl[k] at local index loc[k]; MBC needs every
  // blade to have the same differential unknowns
  std::vector<int> bl(static_cast<std::size_t>(nd), -1), loc(static_cast<std::size_t>(nd), -1);
  for (int k = 0; k < nd; ++k) {
    const int i = map.unknownOf(k);
    for (int b = 0; b < nb; ++b)
      if (i >= sys.offset(b) && i < sys.offset(b) + sys.blade(b).size()) {
        bl[static_cast<std::size_t>(k)] = b;
        loc[static_cast<std::size_t>(k)] = i - sys.offset(b);
      }
  }
  std::vector<int> blade0;  // differential unknowns of blade 1 (k indices)
  for (int k = 0; k < nd; ++k)
    if (bl[static_cast<std::size_t>(k)] == 0) blade0.push_back(k);
  std::vector<std::vector<int>> same(blade0.size());  // k of the same local unknown on every blade
  bool mbc_ok = nb > 1;
  for (std::size_t l = 0; l < blade0.size(); ++l) {
    for (int b = 0; b < nb; ++b) {
      int found = -1;
      for (int k = 0; k < nd; ++k)
        if (bl[static_cast<std::size_t>(k)] == b &&
            loc[static_cast<std::size_t>(k)] == loc[static_cast<std::size_t>(blade0[l])])
          found = k;
      if (found < 0) mbc_ok = false;
      same[l].push_back(found);
    }
  }
  const int n_max = std::min(S / 2 - 1, 40);
  const double odt = omega * march.dt();
  const double t0 = static_cast<double>(start.step) * march.dt();
  // Near-degenerate multipliers (identical blades: each blade mode N times, exactly in hover) leave the
  // eigenvectors of a cluster an arbitrary mix. Within a cluster take the combinations of definite blade
  // wavenumber q (blade m's part ∝ e^{2πiqm/N}: q = 0 collective, N/2 differential, 1 and N − 1 the cyclic
  // pair, the rest reactionless): for each q the eigenvectors of G_q = (P_q V_c)ᴴ(P_q V_c), greedily by
  // energy, kept while independent; their multiplier is the Rayleigh quotient cᴴ H c of their Krylov
  // coordinates.
  struct Pick {
    cd theta;
    Eigen::VectorXcd v;  // weighted eigenvector (unit)
    double residual;
  };
  std::vector<Pick> picks;
  const Eigen::MatrixXcd Vm = V.leftCols(m).cast<cd>();
  const Eigen::MatrixXcd Hm = H.topLeftCorner(m, m).cast<cd>();
  for (std::size_t i0 = 0; i0 < ritz.size();) {
    std::size_t i1 = i0 + 1;
    while (i1 < ritz.size() && std::abs(ritz[i1].theta - ritz[i0].theta) <= 1e-5 * std::abs(ritz[i0].theta))
      ++i1;
    const auto k = static_cast<Eigen::Index>(i1 - i0);
    if (k == 1 || !mbc_ok) {
      for (std::size_t i = i0; i < i1; ++i)
        picks.push_back({ritz[i].theta, Vm * ritz[i].y, ritz[i].residual});
    } else {
      Eigen::MatrixXcd C(m, k);
      double res_max = 0;
      for (Eigen::Index j = 0; j < k; ++j) {
        C.col(j) = ritz[i0 + static_cast<std::size_t>(j)].y;
        res_max = std::max(res_max, ritz[i0 + static_cast<std::size_t>(j)].residual);
      }
      const Eigen::MatrixXcd Vc = Vm * C;
      struct Cand {
        double energy;
        Eigen::VectorXcd a;
      };
      std::vector<Cand> cands;
      for (int q = 0; q < nb; ++q) {
        Eigen::MatrixXcd Pq = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(blade0.size()), k);
        for (std::size_t l = 0; l < blade0.size(); ++l)
          for (int b = 0; b < nb; ++b)
            Pq.row(static_cast<Eigen::Index>(l)) +=
                std::polar(1.0 / nb, -2.0 * M_PI * q * b / nb) * Vc.row(same[l][static_cast<std::size_t>(b)]);
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(Pq.adjoint() * Pq);
        for (Eigen::Index j = 0; j < k; ++j) cands.push_back({es.eigenvalues()(j), es.eigenvectors().col(j)});
      }
      std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.energy > b.energy; });
      const Eigen::MatrixXcd Gram = Vc.adjoint() * Vc;
      std::vector<Eigen::VectorXcd> basis;  // Gram-orthonormal coefficient vectors picked so far
      for (const Cand& c : cands) {
        if (static_cast<Eigen::Index>(basis.size()) == k) break;
        Eigen::VectorXcd a = c.a;
        for (const auto& b : basis) a -= (b.adjoint() * Gram * a)(0) * b;
        const double nrm = std::sqrt(std::abs((a.adjoint() * Gram * a)(0)));
        if (nrm < 0.3 * std::sqrt(std::abs((c.a.adjoint() * Gram * c.a)(0)))) continue;  // not independent
        basis.push_back(a / nrm);
        const Eigen::VectorXcd cc = C * c.a;
        const cd theta = (cc.adjoint() * Hm * cc)(0) / cc.squaredNorm();
        picks.push_back({theta, Vc * c.a, res_max});
      }
    }
    i0 = i1;
  }
  for (const Pick& r : picks) {
    FloquetMode md;
    md.multiplier = r.theta;
    md.residual = r.residual;
    Eigen::VectorXcd v = r.v;  // weighted eigenvector
    Eigen::Index imax;
    v.cwiseAbs().maxCoeff(&imax);
    v *= std::abs(v(imax)) / v(imax);
    v.normalize();
    const bool real_mode = std::abs(r.theta.imag()) <= 1e-12 * std::abs(r.theta);
    if (!record(z0 + eps * v.real().cwiseQuotient(w), hr)) return fail("a Floquet mode revolution failed");
    if (!real_mode && !record(z0 + eps * v.imag().cwiseQuotient(w), hi))
      return fail("a Floquet mode revolution failed");
    const cd s0 = std::log(r.theta) / T;
    Eigen::MatrixXcd q(S, nd);
    for (int j = 0; j < S; ++j) {
      const cd e = std::exp(-s0 * (static_cast<double>(j + 1) * march.dt()));
      for (int k = 0; k < nd; ++k) {
        const cd yv((hr(j, k) - base(j, k)) / eps, real_mode ? 0.0 : (hi(j, k) - base(j, k)) / eps);
        q(j, k) = yv * e;
      }
    }
    // rotating frame: the blades' own unknowns
    std::vector<int> rot_cols, fixed_cols;
    for (int k = 0; k < nd; ++k) (bl[static_cast<std::size_t>(k)] >= 0 ? rot_cols : fixed_cols).push_back(k);
    auto columns = [&](const std::vector<int>& cols, Eigen::MatrixXcd& out_q, Eigen::VectorXd& out_w) {
      out_q.resize(S, static_cast<Eigen::Index>(cols.size()));
      out_w.resize(static_cast<Eigen::Index>(cols.size()));
      for (std::size_t c = 0; c < cols.size(); ++c) {
        out_q.col(static_cast<Eigen::Index>(c)) = q.col(cols[c]);
        out_w(static_cast<Eigen::Index>(c)) = w(cols[c]);
      }
    };
    Eigen::MatrixXcd qr;
    Eigen::VectorXd wr;
    columns(rot_cols, qr, wr);
    const int k_rot = dominantHarmonic(qr, wr, odt, n_max);
    md.exponent = s0 + cd(0.0, k_rot * omega);
    if (md.exponent.imag() < 0) md.exponent = std::conj(md.exponent);
    md.frequency_hz = md.exponent.imag() / (2.0 * M_PI);
    md.damping_ratio = std::abs(md.exponent) > 0 ? -md.exponent.real() / std::abs(md.exponent) : 0.0;
    md.fixed_frequency_hz = md.frequency_hz;
    md.mbc = "blade";
    // the blade with the largest share names the kind
    std::vector<double> share(static_cast<std::size_t>(nb), 0.0);
    for (std::size_t c = 0; c < rot_cols.size(); ++c)
      share[static_cast<std::size_t>(bl[static_cast<std::size_t>(rot_cols[c])])] +=
          qr.col(static_cast<Eigen::Index>(c)).squaredNorm() * wr(static_cast<Eigen::Index>(c)) *
          wr(static_cast<Eigen::Index>(c));
    const int bmax = static_cast<int>(std::max_element(share.begin(), share.end()) - share.begin());
    {
      Eigen::VectorXcd shape = Eigen::VectorXcd::Zero(sys.blade(bmax).size());
      for (int k = 0; k < nd; ++k)
        if (bl[static_cast<std::size_t>(k)] == bmax) shape(loc[static_cast<std::size_t>(k)]) = v(k) / w(k);
      md.kind = beamModeKind(sys.blade(bmax), sys.part(start.x, bmax), shape);
    }
    if (mbc_ok) {
      // multiblade coordinates of every local unknown: groups 0 (collective), 1 … nc (cyclic), nc+1
      // (differential)
      const int nc = (nb - 1) / 2;
      const bool even = nb % 2 == 0;
      const int groups = 1 + nc + (even ? 1 : 0);
      const auto L = static_cast<Eigen::Index>(blade0.size());
      std::vector<Eigen::MatrixXcd> g(static_cast<std::size_t>(groups));
      for (int gi = 0; gi < groups; ++gi)
        g[static_cast<std::size_t>(gi)] = Eigen::MatrixXcd::Zero(S, (gi >= 1 && gi <= nc) ? 2 * L : L);
      for (int j = 0; j < S; ++j) {
        const double t = t0 + static_cast<double>(j + 1) * march.dt();
        for (Eigen::Index l = 0; l < L; ++l)
          for (int b = 0; b < nb; ++b) {
            const cd yv = q(j, same[static_cast<std::size_t>(l)][static_cast<std::size_t>(b)]);
            const double psi = sys.blade(b).bladeAzimuth(t);
            g[0](j, l) += yv / double(nb);
            for (int c = 1; c <= nc; ++c) {
              g[static_cast<std::size_t>(c)](j, 2 * l) += 2.0 / nb * std::cos(c * psi) * yv;
              g[static_cast<std::size_t>(c)](j, 2 * l + 1) += 2.0 / nb * std::sin(c * psi) * yv;
            }
            if (even) g[static_cast<std::size_t>(groups - 1)](j, l) += (b % 2 == 0 ? 1.0 : -1.0) / nb * yv;
          }
      }
      Eigen::VectorXd wl(L);
      for (Eigen::Index l = 0; l < L; ++l) wl(l) = w(blade0[static_cast<std::size_t>(l)]);
      int gbest = 0;
      double ebest = -1;
      for (int gi = 0; gi < groups; ++gi) {
        const Eigen::VectorXd wg =
            (gi >= 1 && gi <= nc) ? Eigen::VectorXd(wl.replicate(1, 2).transpose().reshaped()) : wl;
        const double e = (g[static_cast<std::size_t>(gi)] * wg.cast<cd>().asDiagonal()).squaredNorm();
        if (e > ebest) {
          ebest = e;
          gbest = gi;
        }
      }
      const Eigen::VectorXd wg =
          (gbest >= 1 && gbest <= nc) ? Eigen::VectorXd(wl.replicate(1, 2).transpose().reshaped()) : wl;
      const int k_fix = dominantHarmonic(g[static_cast<std::size_t>(gbest)], wg, odt, n_max);
      cd sf = s0 + cd(0.0, k_fix * omega);
      md.fixed_frequency_hz = std::abs(sf.imag()) / (2.0 * M_PI);
      if (gbest == 0)
        md.mbc = "collective";
      else if (even && gbest == groups - 1)
        md.mbc = "differential";
      else if (gbest == 1)
        md.mbc = md.fixed_frequency_hz > md.frequency_hz ? "cyclic_progressive" : "cyclic_regressive";
      else
        md.mbc = "reactionless";
    }
    res.modes.push_back(md);
  }
  std::sort(res.modes.begin(), res.modes.end(), [](const FloquetMode& a, const FloquetMode& b) {
    return std::abs(a.exponent) < std::abs(b.exponent);
  });
  march.restore(start);
  res.ok = true;
  return res;
}

}  // namespace rotorsim
