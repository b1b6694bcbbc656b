#include "rotorsim/structure/beam_element.hpp"

namespace rotorsim {

void beamElementJacobian(const BeamElementProps& p, const Mat3<double>& Rbar,
                         const BeamElementStates<double>& s, double omega, double c,
                         BeamElementJacobian& jac) {
  using V3 = Vec3<double>;
  using M3 = Mat3<double>;
  namespace rd = rodrigues;
  const double half = p.h / 2.0;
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
  const M3 wt = skew(w);
  const M3 dw_dth = rd::dH_times(s.th, s.dth);  // ∂w/∂θ; ∂w/∂θ̇ = H
  const V3 CF = Ca * s.F, CM = Ca * s.M, CP = Ca * s.P, CH = Ca * s.H;
  const V3 g = e1 + gam;
  const V3 momF = Ca * g.cross(s.F);
  const V3 CVP = Ca * Vb.cross(s.P);
  const M3 Z = M3::Zero();

  // ∂(C^{aB} v)/∂θ = −(C^{aB} v)~ H
  auto rotd = [&](const V3& av) -> M3 { return -skew(av) * Hm; };

  // Force: ∓ C F + half * dynU, dynU = w × CP + C Ṗ
  const M3 dCF_th = rotd(CF), dCF_F = Ca;
  const M3 dDynU_th = wt * rotd(CP) - skew(CP) * dw_dth + rotd(Ca * s.dP) + c * (-skew(CP) * Hm);
  const M3 dDynU_P = wt * Ca + c * Ca;
  // Moment: ∓ C M + half * dynM, dynM = −C (g × F) + w × CH + C Ḣ + C (V × P)
  const M3 dCM_th = rotd(CM), dCM_M = Ca;
  const M3 dDynM_th =
      -rotd(momF) + wt * rotd(CH) - skew(CH) * dw_dth + rotd(Ca * s.dH) + rotd(CVP) + c * (-skew(CH) * Hm);
  const M3 dDynM_F = -Ca * (-skew(s.F) * S11 + skew(g));
  const M3 dDynM_M = -Ca * (-skew(s.F) * S12);
  const M3 dDynM_P = Ca * (-skew(s.P) * MVP + skew(Vb));
  const M3 dDynM_H = wt * Ca + c * Ca + Ca * (-skew(s.P) * MVH);
  // Compatibility u': e = C (e1 + γ) − C^{ab} e1
  const M3 de_th = rotd(Ca * g), de_F = Ca * S11, de_M = Ca * S12;
  // Compatibility θ': aq = HinvT(θ) C^{ab} κ
  const V3 K = p.Cab * kap;
  const M3 daq_th = rd::dHinvT_times(s.th, K), daq_F = HiT * p.Cab * S21, daq_M = HiT * p.Cab * S22;
  // f_P = C V − ω × (r0 + u) − u̇
  const M3 dfP_u = -skew(om) - c * M3::Identity();
  const M3 dfP_th = rotd(Ca * Vb), dfP_P = Ca * MVP, dfP_H = Ca * MVH;
  // f_H = Hinv(θ)(C Ω − ω) − θ̇
  const V3 z = Ca * Wb - om;
  const M3 dfH_th = rd::dHinv_times(s.th, z) + Hi * rotd(Ca * Wb) - c * M3::Identity();
  const M3 dfH_P = Hi * Ca * MWP, dfH_H = Hi * Ca * MWH;

  auto& J = jac.J;
  for (auto& row : J)
    for (auto& b : row) b = Z;
  for (int sgn = -1; sgn <= 1; sgn += 2) {
    const int rf = sgn < 0 ? kForceM : kForceP, rm = sgn < 0 ? kMomentM : kMomentP;
    const int rp = sgn < 0 ? kPosM : kPosP, rr = sgn < 0 ? kRotM : kRotP;
    const double sg = sgn;
    J[rf][kTh] = sg * dCF_th + half * dDynU_th;
    J[rf][kF] = sg * dCF_F;
    J[rf][kP] = half * dDynU_P;
    J[rm][kTh] = sg * dCM_th + half * dDynM_th;
    J[rm][kF] = half * dDynM_F;
    J[rm][kM] = sg * dCM_M + half * dDynM_M;
    J[rm][kP] = half * dDynM_P;
    J[rm][kH] = half * dDynM_H;
    J[rp][kU] = M3::Identity();
    J[rp][kTh] = sg * half * de_th;
    J[rp][kF] = sg * half * de_F;
    J[rp][kM] = sg * half * de_M;
    J[rr][kTh] = M3::Identity() + sg * half * daq_th;
    J[rr][kF] = sg * half * daq_F;
    J[rr][kM] = sg * half * daq_M;
  }
  J[kFP][kU] = dfP_u;
  J[kFP][kTh] = dfP_th;
  J[kFP][kP] = dfP_P;
  J[kFP][kH] = dfP_H;
  J[kFH][kTh] = dfH_th;
  J[kFH][kP] = dfH_P;
  J[kFH][kH] = dfH_H;
}

}  // namespace rotorsim
