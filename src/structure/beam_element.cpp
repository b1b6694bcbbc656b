#include "rotorsim/structure/beam_element.hpp"

namespace rotorsim {

void beamPointJacobian(const BeamPointProps& p, const Mat3<double>& Rbar, const BeamElementStates<double>& s,
                       double omega, double c, BeamPointJacobian& jac) {
  using V3 = Vec3<double>;
  using M3 = Mat3<double>;
  namespace rd = rodrigues;
  const M3 Ca = rd::rotation<double>(s.th) * Rbar * p.Cab;
  const M3 Hm = rd::H<double>(s.th);
  const M3 Hi = rd::Hinv<double>(s.th);
  const M3 HiT = rd::HinvT<double>(s.th);
  const M3 S11 = p.S.topLeftCorner<3, 3>(), S12 = p.S.topRightCorner<3, 3>();
  const M3 S21 = p.S.bottomLeftCorner<3, 3>(), S22 = p.S.bottomRightCorner<3, 3>();
  const M3 MVP = p.Minv.topLeftCorner<3, 3>(), MVH = p.Minv.topRightCorner<3, 3>();
  const M3 MWP = p.Minv.bottomLeftCorner<3, 3>(), MWH = p.Minv.bottomRightCorner<3, 3>();
  const V3 gam = S11 * s.F + S12 * s.M, kap = S21 * s.F + S22 * s.M;
  const V3 Vb = MVP * s.P + MVH * s.H, Wb = MWP * s.P + MWH * s.H;
  const V3 e1 = V3::UnitX();
  const V3 om(0.0, 0.0, omega);
  const V3 w = Hm * s.dth + om;
  // the total resultant (F, M)_t = (F, M) + DS (Ḟ, Ṁ) (damped points; else F, M)
  V3 Ft = s.F, Mt = s.M;
  if (p.damped) {
    Ft += p.DS.topLeftCorner<3, 3>() * s.dF + p.DS.topRightCorner<3, 3>() * s.dM;
    Mt += p.DS.bottomLeftCorner<3, 3>() * s.dF + p.DS.bottomRightCorner<3, 3>() * s.dM;
  }
  const M3 wt = skew(w);
  const M3 dw_dth = rd::dH_times(s.th, s.dth);  // ∂w/∂θ; ∂w/∂θ̇ = H
  const V3 CF = Ca * Ft, CM = Ca * Mt, CP = Ca * s.P, CH = Ca * s.H;
  const V3 g = e1 + gam;
  const V3 momF = Ca * g.cross(Ft);
  const V3 CVP = Ca * Vb.cross(s.P);
  const M3 I = M3::Identity();

  // ∂(C^{aB} v)/∂θ = −(C^{aB} v)~ H
  auto rotd = [&](const V3& av) -> M3 { return -skew(av) * Hm; };

  auto& fx = jac.flux;
  auto& sr = jac.source;
  auto& ve = jac.velocity;
  // Fluxes: C F, C M, u, θ
  fx[kForce][kTh] = rotd(CF);
  fx[kForce][kF] = Ca;
  fx[kMoment][kTh] = rotd(CM);
  fx[kMoment][kM] = Ca;
  fx[kForce][kM].setZero();
  fx[kMoment][kF].setZero();
  // damped: ∂(C F_t)/∂(F, M) = C (Δ + c DS11, c DS12), ∂(C M_t)/∂(F, M) = C (c DS21, Δ + c DS22)
  M3 cD11 = M3::Zero(), cD12 = M3::Zero(), cD21 = M3::Zero(), cD22 = M3::Zero();
  if (p.damped) {
    cD11 = c * p.DS.topLeftCorner<3, 3>();
    cD12 = c * p.DS.topRightCorner<3, 3>();
    cD21 = c * p.DS.bottomLeftCorner<3, 3>();
    cD22 = c * p.DS.bottomRightCorner<3, 3>();
    fx[kForce][kF] = Ca * (I + cD11);
    fx[kForce][kM] = Ca * cD12;
    fx[kMoment][kF] = Ca * cD21;
    fx[kMoment][kM] = Ca * (I + cD22);
  }
  fx[kPosition][kU] = I;
  fx[kRotation][kTh] = I;
  // Force source: w × CP + C Ṗ
  sr[kForce][kTh] = wt * rotd(CP) - skew(CP) * dw_dth + rotd(Ca * s.dP) + c * (-skew(CP) * Hm);
  sr[kForce][kP] = wt * Ca + c * Ca;
  // Moment source: −C (g × F) + w × CH + C Ḣ + C (V × P)
  sr[kMoment][kTh] =
      -rotd(momF) + wt * rotd(CH) - skew(CH) * dw_dth + rotd(Ca * s.dH) + rotd(CVP) + c * (-skew(CH) * Hm);
  if (!p.damped) {
    sr[kMoment][kF] = -Ca * (-skew(s.F) * S11 + skew(g));
    sr[kMoment][kM] = -Ca * (-skew(s.F) * S12);
  } else {  // −C (g × F_t): ∂/∂F = −C (−F_t~ S11 + g~ (Δ + c DS11)), ∂/∂M = −C (−F_t~ S12 + g~ c DS12)
    sr[kMoment][kF] = -Ca * (-skew(Ft) * S11 + skew(g) * (I + cD11));
    sr[kMoment][kM] = -Ca * (-skew(Ft) * S12 + skew(g) * cD12);
  }
  sr[kMoment][kP] = Ca * (-skew(s.P) * MVP + skew(Vb));
  sr[kMoment][kH] = wt * Ca + c * Ca + Ca * (-skew(s.P) * MVH);
  // Position source: C (e1 + γ) − C^{ab} e1
  sr[kPosition][kTh] = rotd(Ca * g);
  sr[kPosition][kF] = Ca * S11;
  sr[kPosition][kM] = Ca * S12;
  // Rotation source: H⁻ᵀ(θ) R̄ C^{ab} κ
  const M3 RC = Rbar * p.Cab;
  sr[kRotation][kTh] = rd::dHinvT_times(s.th, RC * kap);
  sr[kRotation][kF] = HiT * RC * S21;
  sr[kRotation][kM] = HiT * RC * S22;
  // f_P = C V − ω × (r0 + u) − u̇
  ve[kFP][kU] = -skew(om) - c * I;
  ve[kFP][kTh] = rotd(Ca * Vb);
  ve[kFP][kP] = Ca * MVP;
  ve[kFP][kH] = Ca * MVH;
  // f_H = Hinv(θ)(C Ω − ω) − θ̇
  ve[kFH][kTh] = rd::dHinv_times(s.th, Ca * Wb - om) + Hi * rotd(Ca * Wb) - c * I;
  ve[kFH][kP] = Hi * Ca * MWP;
  ve[kFH][kH] = Hi * Ca * MWH;
}

}  // namespace rotorsim
