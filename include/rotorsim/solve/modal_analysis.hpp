// Modal analysis about a steady state: linearise F(X, Ẋ) = 0 as A x + B ẋ = 0 with A = ∂F/∂X, B = ∂F/∂Ẋ
// (the same Jacobian blocks: A = J(c = 0), B = J(c = 1) − J(c = 0)), and solve A x = −s B x.
// The mixed formulation's algebraic rows (F, M and the boundary unknowns have no time derivative) make B
// singular: the pencil has infinite eigenvalues. Shift-invert removes them cleanly: with the sparse LU of
// (A + σB), T = (A + σB)⁻¹ B has eigenvalues μ = 1/(σ − s); infinite s map to μ = 0 and are dropped
// (|μ| ≤ 1e-12 max|μ|), finite ones come back as s = σ − 1/μ. B has nonzero columns only on the
// differential unknowns d, so the nonzero μ are those of T_dd and an eigenvector extends by x = T x_d / μ.
//   dense:  T_dd formed column by column with the project's sparse LU, all its eigenvalues by a dense real
//           eigensolver (the reference; sizes up to a few thousand).
//   sparse: shift-invert Arnoldi (Spectra::GenEigsSolver, largest |μ|, i.e. s nearest σ) on the operator
//           x_d ↦ ((A + σB)⁻¹ B x_d)_d, one sparse solve per product. A target frequency f gives the complex
//           shift σ = i 2πf: (A + σB) is factored in its real form [[A, −ωB], [ωB, A]] and Arnoldi runs on
//           the real form of the complex T_dd (eigenvalues μ and μ̄; the μ of T_dd is the one whose Ritz
//           vector [a; b] has a + i b ≠ 0). Falls back to dense (with a warning) if Arnoldi does not
//           converge or T_dd is small (≤ 2k + 20).
// Either way: one mode per conjugate pair (Im s ≥ 0), the `count` nearest σ, sorted by |s|.
#pragma once
#include <complex>
#include <string>
#include <vector>

#include "rotorsim/assembly/dae_system.hpp"
#include "rotorsim/model/analysis_settings.hpp"
#include "rotorsim/solve/sparse_linear_solver.hpp"

namespace rotorsim {

struct Mode {
  std::complex<double> eigenvalue;  // s (1/s): x(t) = x̂ e^{s t}
  double frequency_hz = 0.0;        // |Im s| / 2π
  double damping_ratio = 0.0;       // −Re s / |s|
  Eigen::VectorXcd shape;           // eigenvector in the system's unknowns, largest entry real and 1
};

struct ModalOptions {
  int count = 0;  // modes wanted; ≤ 0: all (dense)
  ModesSpec::Solver solver = ModesSpec::Solver::Sparse;
  double shift = 0.0;      // real part of σ (tried again at +1 and +10 if A + σB is singular)
  double target_hz = 0.0;  // Im σ = 2π target_hz
};

struct ModalResult {
  std::vector<Mode> modes;
  bool sparse = false;                // the sparse solver produced the modes
  int operator_products = 0;          // sparse: Arnoldi operator applications
  std::vector<std::string> warnings;  // e.g. the fallback to dense
};

/// The options.count finite modes nearest the shift (all if count ≤ 0), one per conjugate pair, by |s|.
ModalResult modalAnalysis(DaeSystem& sys, SparseLinearSolver& lin, double t, const Eigen::VectorXd& x,
                          const ModalOptions& options);

/// The same with the default (sparse) solver; `max_modes` ≤ 0 keeps all (dense).
std::vector<Mode> modalAnalysis(DaeSystem& sys, SparseLinearSolver& lin, double t, const Eigen::VectorXd& x,
                                int max_modes = 0, double shift = 0.0);

}  // namespace rotorsim
