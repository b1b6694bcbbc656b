// The intrinsic mixed beam at one Gauss point (seed eqs. 6–12; Hodges 2003; Patil & Hodges 2011 for elements
// of any order). States at the point: u, θ (Rodrigues, relative to the element's reference rotation R̄),
// F, M (frame B), P, H (frame B) and their time derivatives.
//
// With R = R(θ) R̄ (active, frame a), C^{aB} = R C^{ab}, [γ;κ] = S[F;M], [V;Ω] = M⁻¹[P;H], w = H(θ)θ̇ + ω a3:
//   fluxes   (force, moment, position, rotation):  C^{aB}F,  C^{aB}M,  u,  θ
//   sources:  force     w×C^{aB}P + C^{aB}Ṗ
//             moment    −C^{aB}(ẽ1+γ̃)F + w×C^{aB}H + C^{aB}Ḣ + C^{aB}(Ṽ P)
//             position  C^{aB}(e1+γ) − C^{ab}e1                       (u' = source)
//             rotation  H⁻ᵀ(θ) R̄ C^{ab} κ                             (θ' = source)
//   velocity rows:  f_P = C^{aB}V − ω×(r0 + u) − u̇,   f_H = H⁻¹(θ)(C^{aB}Ω − ω) − θ̇
// Structural damping (docs/theory.md, "Structural damping"): at a damped point the force and moment fluxes
// and the moment source take the total resultant (F, M)_t = (F, M) + DS (Ḟ, Ṁ) in place of F, M; the strains
// [γ; κ] = S [F; M] stay elastic.
// An element's weak-form row for test function N_k (structure/beam_element_basis.hpp) is
//   Σ_g w_g [dN_k/dξ(ξ_g) flux_g + h N_k(ξ_g) source_g]   (the strong forms (CF)' = source etc., integrated
//   by
// parts), with the boundary values F̂, M̂ (root) and û, θ̂ (tip) closing it; the velocity rows hold at each
// point. For order 1 (N = 1 − ξ, ξ; midpoint rule) these are exactly the seed's element equations. The
// Jacobian is analytic: every rotated vector uses ∂(R v)/∂θ = −(R v)~ H(θ).
#pragma once
#include <array>

#include "rotorsim/math/rodrigues.hpp"
#include "rotorsim/structure/beam_model.hpp"

namespace rotorsim {

template <class T>
struct BeamElementStates {
  Vec3<T> u, th, F, M, P, H;                           // states at the point
  Vec3<T> du, dth, dP, dH;                             // their time derivatives
  Vec3<T> dF = Vec3<T>::Zero(), dM = Vec3<T>::Zero();  // used only at damped points (else F, M algebraic)
};

/// The weak-form rows: force, moment, position (compatibility u'), rotation (compatibility θ').
enum BeamWeakRow { kForce, kMoment, kPosition, kRotation, kWeakRows };
/// The velocity rows at a point.
enum BeamVelocityRow { kFP, kFH, kVelocityRows };
/// Column blocks: the point's state groups.
enum BeamElementCol { kU, kTh, kF, kM, kP, kH, kCols };

template <class T>
struct BeamPointOutputs {
  std::array<Vec3<T>, kWeakRows> flux, source;
  Vec3<T> fP, fH;
};

/// Which flux / source / velocity blocks are structurally nonzero (`damped`: with structural damping, whose
/// D S couples F and M in the fluxes).
constexpr bool beamFluxUsed(int row, int col, bool damped = false) {
  switch (row) {
    case kForce: return col == kTh || col == kF || (damped && col == kM);
    case kMoment: return col == kTh || col == kM || (damped && col == kF);
    case kPosition: return col == kU;
    default: return col == kTh;
  }
}
constexpr bool beamSourceUsed(int row, int col) {
  switch (row) {
    case kForce: return col == kTh || col == kP;
    case kMoment: return col != kU;
    default: return col == kTh || col == kF || col == kM;  // position, rotation
  }
}
constexpr bool beamWeakUsed(int row, int col, bool damped = false) {
  return beamFluxUsed(row, col, damped) || beamSourceUsed(row, col);
}
constexpr bool beamVelocityUsed(int row, int col) {
  return row == kFP ? (col == kU || col == kTh || col == kP || col == kH)
                    : (col == kTh || col == kP || col == kH);
}

/// ∂out/∂x + c ∂out/∂ẋ of every part of BeamPointOutputs (unused blocks are left as they are; the damped
/// flux blocks, force–M and moment–F, are set (zero at an undamped point)).
struct BeamPointJacobian {
  std::array<std::array<Mat3<double>, kCols>, kWeakRows> flux, source;
  std::array<std::array<Mat3<double>, kCols>, kVelocityRows> velocity;
};

/// Residual parts at one point (templated on the scalar for automatic differentiation in tests).
template <class T>
BeamPointOutputs<T> beamPointResidual(const BeamPointProps& p, const Mat3<double>& Rbar,
                                      const BeamElementStates<T>& s, double omega) {
  using V3 = Vec3<T>;
  using M3 = Mat3<T>;
  const M3 Ca = rodrigues::rotation<T>(s.th) * Rbar.cast<T>() * p.Cab.cast<T>();
  const Eigen::Matrix<T, 6, 6> S = p.S.cast<T>(), Mi = p.Minv.cast<T>();
  Eigen::Matrix<T, 6, 1> FM, PH;
  FM << s.F, s.M;
  PH << s.P, s.H;
  const Eigen::Matrix<T, 6, 1> gk = S * FM, VW = Mi * PH;
  const V3 gam = gk.template head<3>(), kap = gk.template tail<3>();
  const V3 Vb = VW.template head<3>(), Wb = VW.template tail<3>();
  const V3 e1(T(1), T(0), T(0));
  const V3 om(T(0), T(0), T(omega));
  const V3 w = rodrigues::H<T>(s.th) * s.dth + om;  // absolute angular velocity of B, frame a
  // the total resultant: (F, M)_t = (F, M) + DS (Ḟ, Ṁ) at a damped point, else (F, M)
  V3 Ft = s.F, Mt = s.M;
  if (p.damped) {
    Eigen::Matrix<T, 6, 1> dFM;
    dFM << s.dF, s.dM;
    const Eigen::Matrix<T, 6, 1> vis = p.DS.cast<T>() * dFM;
    Ft += vis.template head<3>();
    Mt += vis.template tail<3>();
  }
  BeamPointOutputs<T> o;
  o.flux[kForce] = Ca * Ft;
  o.flux[kMoment] = Ca * Mt;
  o.flux[kPosition] = s.u;
  o.flux[kRotation] = s.th;
  o.source[kForce] = w.cross(Ca * s.P) + Ca * s.dP;
  o.source[kMoment] = -(Ca * (e1 + gam).cross(Ft)) + w.cross(Ca * s.H) + Ca * s.dH + Ca * Vb.cross(s.P);
  o.source[kPosition] = Ca * (e1 + gam) - p.Cab.cast<T>() * e1;
  const Mat3<double> RC = Rbar * p.Cab;
  o.source[kRotation] = rodrigues::HinvT<T>(s.th) * (RC.cast<T>() * kap);
  o.fP = Ca * Vb - om.cross(p.r0.cast<T>() + s.u) - s.du;
  o.fH = rodrigues::Hinv<T>(s.th) * (Ca * Wb - om) - s.dth;
  return o;
}

/// Analytic Jacobian ∂out/∂x + c ∂out/∂ẋ of beamPointResidual (double precision).
void beamPointJacobian(const BeamPointProps& p, const Mat3<double>& Rbar, const BeamElementStates<double>& s,
                       double omega, double c, BeamPointJacobian& jac);

}  // namespace rotorsim
