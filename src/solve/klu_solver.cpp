// KLU wrapper: the only file that includes klu.h. klu_refactor reuses the pivot sequence of the first
// factorization; if the reciprocal pivot growth says it went bad, it factors afresh.
#include <klu.h>

#include <cstring>
#include <stdexcept>

#include "rotorsim/solve/sparse_linear_solver.hpp"

namespace rotorsim {
namespace {

class KluSolver final : public SparseLinearSolver {
public:
  KluSolver() { klu_defaults(&common_); }
  ~KluSolver() override { release(); }
  void analyze(const BlockSparseMatrix& a) override {
    release();
    n_ = a.rows();
    symbolic_ =
        klu_analyze(n_, const_cast<int*>(a.colPtr().data()), const_cast<int*>(a.rowIdx().data()), &common_);
    if (!symbolic_)
      throw std::runtime_error("KLU symbolic analysis failed, status " + std::to_string(common_.status));
  }
  bool factor(const BlockSparseMatrix& a) override {
    int* ap = const_cast<int*>(a.colPtr().data());
    int* ai = const_cast<int*>(a.rowIdx().data());
    double* ax = const_cast<double*>(a.values().data());
    if (numeric_) {
      if (klu_refactor(ap, ai, ax, symbolic_, numeric_, &common_) &&
          klu_rgrowth(ap, ai, ax, symbolic_, numeric_, &common_) && common_.rgrowth > 1e-10)
        return true;
      klu_free_numeric(&numeric_, &common_);
    }
    numeric_ = klu_factor(ap, ai, ax, symbolic_, &common_);
    return numeric_ != nullptr && common_.status == KLU_OK;
  }
  bool solve(const double* b, double* x) override {
    std::memcpy(x, b, sizeof(double) * static_cast<std::size_t>(n_));
    return klu_solve(symbolic_, numeric_, n_, 1, x, &common_) != 0;
  }
  std::string name() const override { return "klu"; }

private:
  void release() {
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
  }
  int n_ = 0;
  klu_common common_;
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
};

}  // namespace

std::unique_ptr<SparseLinearSolver> makeKluSolver() { return std::make_unique<KluSolver>(); }

}  // namespace rotorsim
