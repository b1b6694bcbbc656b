#include "rotorsim/assembly/servo_swashplate_component.hpp"

#include <stdexcept>

namespace rotorsim {

void ServoSwashplateComponent::connect(std::vector<BeamSystem*> blades, std::vector<int> offsets) {
  for (BeamSystem* b : blades)
    if (!b->pitchDrive() || b->pitchDrive()->mode != PitchLinkDrive::Mode::Swashplate)
      throw std::invalid_argument(
          "servo swashplate: every blade needs a pitch link driven in the swashplate form (height and "
          "tilts)");
  blades_ = std::move(blades);
  offsets_ = std::move(offsets);
  for (BeamSystem* b : blades_) b->connectSwashplate();
}

Eigen::Vector3d ServoSwashplateComponent::command() const {
  const PitchLinkDrive& d = *blades_.front()->pitchDrive();
  return Eigen::Vector3d(d.height, d.tilt_c, d.tilt_s);
}

void ServoSwashplateComponent::layout(UnknownMap& map, const ComponentScales& scales) {
  off_ = map.add("swashplate", 3, {"swashplate heave", "swashplate tilt_c", "swashplate tilt_s"});
  const double r = servos_.radius;
  map.rowScale()(off_) = scales.force;
  map.rowScale().segment<2>(off_ + 1).setConstant(scales.force * r);
  map.colScale()(off_) = r;
  map.colScale().segment<2>(off_ + 1).setConstant(1.0);
  // ṡ enters through the servo dampers and through the lower ends' velocity in damped links
  bool differential = servos_.damping != 0.0;
  for (const BeamSystem* b : blades_) differential = differential || b->articulatedRoot()->c_pl != 0.0;
  map.differentialMask().segment<3>(off_).setConstant(differential ? 1.0 : 0.0);
  map.errorControlMask().segment<3>(off_).setConstant(differential ? 1.0 : 0.0);
}

void ServoSwashplateComponent::declarePattern(BlockSparseMatrix& jac) const {
  jac.declareBlock(off_, off_, 3, 3);
  for (std::size_t m = 0; m < blades_.size(); ++m) {
    const SwashplatePort& p = blades_[m]->swashplatePort();
    const int o = offsets_[m];
    if (p.n_hinges > 0) {
      jac.declareBlock(o + p.hinge_row, off_, p.n_hinges, 3);
      jac.declareBlock(off_, o + p.hinge_row, 3, p.n_hinges);
    }
    jac.declareBlock(o + p.link_row, off_, 1, 3);
    jac.declareBlock(off_, o + p.link_row, 3, 1);
  }
}

void ServoSwashplateComponent::bindHandles(const BlockSparseMatrix& jac) {
  h_ss_ = jac.blockHandle<3>(off_, off_, 3, 3);
  bh_.resize(blades_.size());
  for (std::size_t m = 0; m < blades_.size(); ++m) {
    const SwashplatePort& p = blades_[m]->swashplatePort();
    const int o = offsets_[m];
    if (p.n_hinges > 0) {
      bh_[m].hinge_s = jac.blockHandle<3>(o + p.hinge_row, off_, p.n_hinges, 3);
      bh_[m].s_q = jac.blockHandle<3>(off_, o + p.hinge_row, 3, p.n_hinges);
    }
    bh_[m].link_s = jac.blockHandle<3>(o + p.link_row, off_, 1, 3);
    bh_[m].s_T = jac.blockHandle<1>(off_, o + p.link_row, 3, 1);
  }
}

void ServoSwashplateComponent::evaluate(const ComponentContext& ctx, const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& xdot, Eigen::VectorXd& r,
                                        BlockSparseMatrix& jac) {
  Eigen::Vector3d Q = Eigen::Vector3d::Zero();
  for (const BeamSystem* b : blades_) Q += b->swashplatePort().Q;
  r.segment<3>(off_) += servos_.residual(x.segment<3>(off_), xdot.segment<3>(off_), command(), Q);
  if (!ctx.want_jacobian) return;
  Eigen::Matrix3d Jss = servos_.stiffnessMatrix() + ctx.c * servos_.dampingMatrix();
  for (std::size_t m = 0; m < blades_.size(); ++m) {
    const SwashplatePort& p = blades_[m]->swashplatePort();
    Jss -= p.dQ_ds;
    if (p.n_hinges > 0) {
      jac.add(bh_[m].hinge_s, p.dhinge_ds);
      jac.add(bh_[m].s_q, -p.dQ_dq);
    }
    jac.add(bh_[m].link_s, p.dlink_ds);
    jac.add(bh_[m].s_T, -p.dQ_dT);
  }
  jac.add(h_ss_, Jss);
}

}  // namespace rotorsim
