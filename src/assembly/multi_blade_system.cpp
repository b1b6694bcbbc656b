#include "rotorsim/assembly/multi_blade_system.hpp"

#include <algorithm>

namespace rotorsim {

MultiBladeSystem::MultiBladeSystem(std::vector<std::unique_ptr<BeamSystem>> parts_in)
    : blades_(std::move(parts_in)) {
  std::vector<const BlockSparseMatrix*> parts;
  int nz = 0;
  for (auto& b : blades_) {
    offsets_.push_back(size_);
    nz_offsets_.push_back(nz);
    size_ += b->size();
    nz += b->jacobian().nonZeros();
    parts.push_back(&b->jacobian());
    xb_.emplace_back(Eigen::VectorXd::Zero(b->size()));
    xdb_.emplace_back(Eigen::VectorXd::Zero(b->size()));
    rb_.emplace_back(Eigen::VectorXd::Zero(b->size()));
    hb_.emplace_back(2, Eigen::VectorXd::Zero(b->size()));
    hbp_.emplace_back();
  }
  jac_.assignBlockDiagonal(parts);
  row_scale_.resize(size_);
  col_scale_.resize(size_);
  mask_.resize(size_);
  error_mask_.resize(size_);
  for (int m = 0; m < blades(); ++m) {
    row_scale_.segment(offset(m), blade(m).size()) = blade(m).rowScale();
    col_scale_.segment(offset(m), blade(m).size()) = blade(m).colScale();
    mask_.segment(offset(m), blade(m).size()) = blade(m).differentialMask();
    error_mask_.segment(offset(m), blade(m).size()) = blade(m).errorControlMask();
  }
}

void MultiBladeSystem::evaluate(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double c,
                                Eigen::VectorXd& r, bool want_jacobian) {
  for (int m = 0; m < blades(); ++m) {
    const int o = offset(m), n = blade(m).size();
    auto& xb = xb_[static_cast<std::size_t>(m)];
    auto& xdb = xdb_[static_cast<std::size_t>(m)];
    auto& rb = rb_[static_cast<std::size_t>(m)];
    xb = x.segment(o, n);
    xdb = xdot.segment(o, n);
    blade(m).evaluate(t, xb, xdb, c, rb, want_jacobian);
    r.segment(o, n) = rb;
    if (want_jacobian) {
      const auto& v = blade(m).jacobian().values();
      std::copy(v.begin(), v.end(), jac_.values().begin() + nz_offsets_[static_cast<std::size_t>(m)]);
    }
  }
}

void MultiBladeSystem::setContinuation(double lambda) {
  for (auto& b : blades_) b->setContinuation(lambda);
}

void MultiBladeSystem::acceptState(Eigen::VectorXd& x, const std::vector<Eigen::VectorXd*>& history) {
  for (int m = 0; m < blades(); ++m) {
    const int o = offset(m), n = blade(m).size();
    auto& xb = xb_[static_cast<std::size_t>(m)];
    auto& hb = hb_[static_cast<std::size_t>(m)];
    auto& hp = hbp_[static_cast<std::size_t>(m)];
    if (hb.size() < history.size()) hb.resize(history.size(), Eigen::VectorXd::Zero(n));
    hp.clear();
    for (std::size_t k = 0; k < history.size(); ++k) {
      hb[k] = history[k]->segment(o, n);
      hp.push_back(&hb[k]);
    }
    xb = x.segment(o, n);
    blade(m).acceptState(xb, hp);
    x.segment(o, n) = xb;
    for (std::size_t k = 0; k < history.size(); ++k) history[k]->segment(o, n) = hb[k];
  }
}

bool MultiBladeSystem::stateAcceptable(const Eigen::VectorXd& x) const {
  for (int m = 0; m < blades(); ++m)
    if (!blade(m).stateAcceptable(x.segment(offset(m), blade(m).size()))) return false;
  return true;
}

Eigen::VectorXd MultiBladeSystem::undeformedState(double t, bool centrifugal_tension) const {
  Eigen::VectorXd x(size_);
  for (int m = 0; m < blades(); ++m)
    x.segment(offset(m), blade(m).size()) = blade(m).undeformedState(t, centrifugal_tension);
  return x;
}

}  // namespace rotorsim
