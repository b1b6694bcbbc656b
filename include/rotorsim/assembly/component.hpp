// Component: a part of a system that owns a slice of unknowns (possibly empty) and the equations with the
// same indices, plus the Jacobian blocks it writes, of its own size (1×1, 3×1, 1×3, …). The host system
// (BeamSystem for the hub parts of a blade) lays components out once through the UnknownMap, lets each
// declare its blocks once, binds their handles after the pattern is finalized, and calls evaluate every
// residual / Jacobian evaluation. evaluate adds rows of r and blocks of jac (already zeroed) through the
// precomputed handles and must not allocate. The Jacobian form is the one of DaeSystem: ∂F/∂x + c ∂F/∂ẋ.
#pragma once
#include <Eigen/Dense>
#include <string>

#include "rotorsim/assembly/block_sparse_matrix.hpp"
#include "rotorsim/assembly/unknown_map.hpp"
#include "rotorsim/hub/hinge_chain.hpp"

namespace rotorsim {

/// Characteristic sizes of the host system (its force and length scales), for the components' row and
/// column scales.
struct ComponentScales {
  double force = 1.0;
  double length = 1.0;
};

/// Where a blade-root component connects to its beam: the beam's root load unknowns F̂, M̂ and the root
/// node's position and rotation equations (3 each; the clamp or the hinge chain closes them).
struct BladeRootPorts {
  int root_force = 0, root_moment = 3;
  int root_position_row = 6, root_rotation_row = 9;
};

/// A blade's connection to a rotor-level swashplate with unknowns s = (h, α_c, α_s) (heave and tilts in
/// frame H): the rotor sets s, ṡ before each blade evaluation; the blade's hub components write the
/// derivatives of their rows with respect to s (the coupling blocks) and the link's generalized force on
/// the plate Q = T e_z g(ψ_C) with its derivatives, which the rotor-level swashplate component reads.
struct SwashplatePort {
  bool active = false;
  Eigen::Vector3d s = Eigen::Vector3d::Zero(), sdot = Eigen::Vector3d::Zero();
  // layout in the blade (filled by the components at layout time)
  int hinge_row = -1, n_hinges = 0;  // hinge angle unknowns / moment equations
  int link_row = -1;                 // link tension unknown / link equation
  // written at each evaluation with want_jacobian (∂/∂s + c ∂/∂ṡ)
  Eigen::Matrix<double, kMaxHinges, 3> dhinge_ds = Eigen::Matrix<double, kMaxHinges, 3>::Zero();
  Eigen::Matrix<double, 1, 3> dlink_ds = Eigen::Matrix<double, 1, 3>::Zero();
  // written at each evaluation: generalized force of the link on the plate and its derivatives
  Eigen::Vector3d Q = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, kMaxHinges> dQ_dq = Eigen::Matrix<double, 3, kMaxHinges>::Zero();
  Eigen::Vector3d dQ_dT = Eigen::Vector3d::Zero();
  Eigen::Matrix3d dQ_ds = Eigen::Matrix3d::Zero();
};

/// The state of one evaluation as a blade component sees it.
struct ComponentContext {
  double t = 0.0;
  double omega = 0.0;                                  // spin rate Ω(t)
  double psi = 0.0;                                    // the blade's azimuth ψ_m
  double c = 0.0;                                      // Jacobian form ∂F/∂x + c ∂F/∂ẋ
  Eigen::Vector3d rel_root = Eigen::Vector3d::Zero();  // param(R̄_0ᵀ): root element's reference
  bool want_jacobian = false;
};

class Component {
public:
  virtual ~Component() = default;
  virtual std::string name() const = 0;
  /// Append own slices to the map and fill their names, scales and masks.
  virtual void layout(UnknownMap& map, const ComponentScales& scales) = 0;
  /// Declare own Jacobian blocks (once, before finalize).
  virtual void declarePattern(BlockSparseMatrix& jac) const = 0;
  /// Precompute the handles of the declared blocks (once, after finalize).
  virtual void bindHandles(const BlockSparseMatrix& jac) = 0;
  /// Add own residual rows (and Jacobian blocks if ctx.want_jacobian). Must not allocate.
  virtual void evaluate(const ComponentContext& ctx, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot,
                        Eigen::VectorXd& r, BlockSparseMatrix& jac) = 0;
};

}  // namespace rotorsim
