// UMFPACK wrapper: the only file that includes umfpack.h.
#include <umfpack.h>

#include <stdexcept>
#include <vector>

#include "rotorsim/solve/sparse_linear_solver.hpp"

namespace rotorsim {
namespace {

class UmfpackSolver final : public SparseLinearSolver {
public:
  UmfpackSolver() {
    umfpack_di_defaults(control_);
    control_[UMFPACK_IRSTEP] = 0;  // no iterative refinement: several times faster solves (DEPENDENCIES.md)
  }
  ~UmfpackSolver() override {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
  }
  void analyze(const BlockSparseMatrix& a) override {
    if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
    n_ = a.rows();
    const int st = umfpack_di_symbolic(n_, n_, a.colPtr().data(), a.rowIdx().data(), a.values().data(),
                                       &symbolic_, control_, info_);
    if (st != UMFPACK_OK)
      throw std::runtime_error("UMFPACK symbolic analysis failed, status " + std::to_string(st));
    wi_.resize(n_);
    w_.resize(n_);
  }
  bool factor(const BlockSparseMatrix& a) override {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    const int st = umfpack_di_numeric(a.colPtr().data(), a.rowIdx().data(), a.values().data(), symbolic_,
                                      &numeric_, control_, info_);
    ap_ = a.colPtr().data();
    ai_ = a.rowIdx().data();
    ax_ = a.values().data();
    return st == UMFPACK_OK;
  }
  bool solve(const double* b, double* x) override {
    const int st =
        umfpack_di_wsolve(UMFPACK_A, ap_, ai_, ax_, x, b, numeric_, control_, info_, wi_.data(), w_.data());
    return st == UMFPACK_OK;
  }
  std::string name() const override { return "umfpack"; }

private:
  int n_ = 0;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  double control_[UMFPACK_CONTROL];
  double info_[UMFPACK_INFO];
  std::vector<int> wi_;
  std::vector<double> w_;
  const int* ap_ = nullptr;
  const int* ai_ = nullptr;
  const double* ax_ = nullptr;
};

}  // namespace

std::unique_ptr<SparseLinearSolver> makeUmfpackSolver() { return std::make_unique<UmfpackSolver>(); }

}  // namespace rotorsim
