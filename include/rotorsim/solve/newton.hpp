// Newton–Raphson on F(t, x, c x + b) = 0 (b carries the BDF history; c = b = 0 for steady solves).
// Convergence on the scaled residual ‖F_i / rowScale_i‖∞ ≤ tol. Full Newton refactors every iteration;
// modified Newton keeps the last factorization while the residual contracts by at least `reuse_ratio`
// per iteration, and refactors otherwise. All work vectors are allocated once.
// Validity (docs/theory.md, "Validity checks"): the row scales must be finite, > 0 and invertible to a
// finite, non-zero 1/scale (otherwise a scale of inf would divide any residual down to 0 and "converge");
// a non-finite residual row, Jacobian entry or Newton increment fails the solve, naming the row or unknown.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "rotorsim/assembly/dae_system.hpp"
#include "rotorsim/solve/sparse_linear_solver.hpp"

namespace rotorsim {

struct NewtonOptions {
  double tol = 1e-10;
  int max_iter = 25;
  bool modified = false;      // frozen Jacobian (modified Newton)
  double reuse_ratio = 0.25;  // modified Newton: refactor when ‖r_k+1‖/‖r_k‖ exceeds this
  double divergence = 1e12;   // scaled residual beyond which the iteration is abandoned
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  int factorizations = 0;
  double residual = 0.0;  // final scaled residual
  /// Why it failed; points into the solver's message buffer (valid until its next failure): copy it.
  const char* reason = "";
  int bad_index = -1;  // the row or unknown named by a validity failure (−1: none)
};

struct NewtonTimings {
  double assembly_s = 0.0;
  double factor_s = 0.0;
  double solve_s = 0.0;
};

class NewtonSolver {
public:
  NewtonSolver(DaeSystem& sys, SparseLinearSolver& lin, NewtonOptions opt);
  /// Solve in place. Nothing is allocated here: every work vector is sized in the constructor.
  NewtonResult solve(double t, Eigen::VectorXd& x, double c, const Eigen::VectorXd& b);
  /// Forget the stored factorization (modified Newton starts fresh).
  void invalidate() { have_factor_ = false; }
  const NewtonTimings& timings() const { return timings_; }
  /// Scaled residual per iteration of the last solve (front: the initial residual).
  const std::vector<double>& history() const { return history_; }
  NewtonOptions& options() { return opt_; }
  double scaledNorm(const Eigen::VectorXd& r) const;
  /// Names of the unknowns for failure messages (e.g. MultiBladeSystem::unknownName); default "unknown #i".
  void setUnknownNames(std::function<std::string(int)> names) { names_ = std::move(names); }
  std::string unknownName(int i) const;

private:
  NewtonResult& failValidity(NewtonResult& res, int index, const std::string& what);
  DaeSystem& sys_;
  SparseLinearSolver& lin_;
  NewtonOptions opt_;
  Eigen::VectorXd r_, dx_, xdot_, inv_row_;
  std::vector<double> history_;
  bool have_factor_ = false;
  double factor_c_ = 0.0;
  NewtonTimings timings_;
  int bad_scale_ = -1;  // first row whose scale is unusable (constructor)
  std::function<std::string(int)> names_;
  std::string message_;  // the last validity failure (NewtonResult::reason points here)
};

}  // namespace rotorsim
