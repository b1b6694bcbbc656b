#include "rotorsim/assembly/multi_blade_system.hpp"

#include <algorithm>

namespace rotorsim {

MultiBladeSystem::MultiBladeSystem(std::vector<std::unique_ptr<BeamSystem>> parts_in,
                                   std::unique_ptr<ServoSwashplateComponent> swashplate)
    : blades_(std::move(parts_in)), plate_(std::move(swashplate)) {
  for (int m = 0; m < blades(); ++m) {
    const BeamSystem& b = blade(m);
    const int o = map_.add("blade " + std::to_string(m + 1), b.size());
    offsets_.push_back(o);
    map_.rowScale().segment(o, b.size()) = b.rowScale();
    map_.colScale().segment(o, b.size()) = b.colScale();
    map_.differentialMask().segment(o, b.size()) = b.differentialMask();
    map_.errorControlMask().segment(o, b.size()) = b.errorControlMask();
    xb_.emplace_back(Eigen::VectorXd::Zero(b.size()));
    xdb_.emplace_back(Eigen::VectorXd::Zero(b.size()));
    rb_.emplace_back(Eigen::VectorXd::Zero(b.size()));
    hb_.emplace_back(2, Eigen::VectorXd::Zero(b.size()));
    hbp_.emplace_back();
  }
  blades_end_ = map_.size();
  if (plate_) {
    std::vector<BeamSystem*> bs;
    for (auto& b : blades_) bs.push_back(b.get());
    plate_->connect(bs, offsets_);
    ComponentScales sc;
    sc.force = blade(0).rowScale()(blade(0).linkTension());
    sc.length = blade(0).model().length;
    plate_->layout(map_, sc);
  }
  size_ = map_.size();
  // Pattern: every blade's entries at its offset, then the rotor-level components' blocks.
  jac_.resize(size_);
  for (int m = 0; m < blades(); ++m) {
    const BlockSparseMatrix& bj = blade(m).jacobian();
    for (int c = 0; c < bj.rows(); ++c)
      for (int k = bj.colPtr()[c]; k < bj.colPtr()[c + 1]; ++k)
        jac_.declareBlock(offset(m) + bj.rowIdx()[k], offset(m) + c, 1, 1);
  }
  if (plate_) plate_->declarePattern(jac_);
  jac_.finalize();
  if (plate_) plate_->bindHandles(jac_);
  for (int m = 0; m < blades(); ++m) {
    const BlockSparseMatrix& bj = blade(m).jacobian();
    std::vector<int> d(bj.values().size());
    for (int c = 0; c < bj.rows(); ++c)
      for (int k = bj.colPtr()[c]; k < bj.colPtr()[c + 1]; ++k)
        d[static_cast<std::size_t>(k)] = jac_.entryIndex(offset(m) + bj.rowIdx()[k], offset(m) + c);
    dest_.push_back(std::move(d));
  }
}

void MultiBladeSystem::evaluate(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double c,
                                Eigen::VectorXd& r, bool want_jacobian) {
  if (want_jacobian && plate_) jac_.setZero();
  for (int m = 0; m < blades(); ++m) {
    const int o = offset(m), n = blade(m).size();
    auto& xb = xb_[static_cast<std::size_t>(m)];
    auto& xdb = xdb_[static_cast<std::size_t>(m)];
    auto& rb = rb_[static_cast<std::size_t>(m)];
    xb = x.segment(o, n);
    xdb = xdot.segment(o, n);
    if (plate_) blade(m).setSwashplateState(plate_->state(x), plate_->state(xdot));
    blade(m).evaluate(t, xb, xdb, c, rb, want_jacobian);
    r.segment(o, n) = rb;
    if (want_jacobian) {
      const auto& v = blade(m).jacobian().values();
      const auto& d = dest_[static_cast<std::size_t>(m)];
      std::vector<double>& g = jac_.values();
      for (std::size_t k = 0; k < v.size(); ++k) g[static_cast<std::size_t>(d[k])] = v[k];
    }
  }
  if (plate_) {
    r.segment(blades_end_, size_ - blades_end_).setZero();
    ComponentContext ctx;
    ctx.t = t;
    ctx.omega = blade(0).omega(t);
    ctx.psi = blade(0).azimuth(t);
    ctx.c = c;
    ctx.want_jacobian = want_jacobian;
    plate_->evaluate(ctx, x, xdot, r, jac_);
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
  Eigen::VectorXd x = Eigen::VectorXd::Zero(size_);
  for (int m = 0; m < blades(); ++m)
    x.segment(offset(m), blade(m).size()) = blade(m).undeformedState(t, centrifugal_tension);
  if (plate_) x.segment<3>(plate_->offset()) = plate_->command();  // the rigid plate's position
  return x;
}

}  // namespace rotorsim
