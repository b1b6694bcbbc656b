// ArticulatedRoot: the hinge chain, pitch horn and pitch link at a blade root, as extra unknowns of the
// blade system: hinge angles q (one slot per hinge, up to 3) and the link tension T.
// Equations (massless cuff between the hinges and the beam root; seed §III):
//   hinge k:  w_k · [M̂ + (r_root − c_k) × F̂ + (r_P − c_k) × f_link] − K_k q_k − C_k q̇_k = 0
//             (the horn term only for hinges inboard of the horn's body; f_link = −T e on the horn)
//   link:     T − k_pl E − c_pl Ė = 0
//   beam root position / rotation (replacing the clamp): û_root = r_root(q) − X_root, R_root = Q_n(q).
// F̂, M̂ are the beam's internal force and moment at its root (frame a). Unused hinge slots (k ≥ n_hinges)
// give q_k, unused by the assembly (the hinge chain owns n_hinges unknowns). Templated on the scalar: the
// hub rows of the Jacobian come from forward-mode AD of this function (exact, no allocation with
// fixed-size derivatives), also with respect to the link's lower end C (a swashplate's unknowns).
#pragma once
#include "rotorsim/control/pitch_link.hpp"
#include "rotorsim/hub/hinge_chain.hpp"
#include "rotorsim/math/rodrigues.hpp"

namespace rotorsim {

struct ArticulatedRoot {
  int n_hinges = 0;
  std::array<Hinge, kMaxHinges> hinges;
  Eigen::Vector3d root_point = Eigen::Vector3d::Zero();  // X_root: undeformed beam root, frame a
  bool has_link = false;
  int horn_body = 0;                                     // the horn rides on the body outboard of this hinge
  Eigen::Vector3d horn_point = Eigen::Vector3d::Zero();  // X_P, undeformed, frame a
  double k_pl = 0.0, c_pl = 0.0, l_pl = 0.0;
  PitchLinkDrive drive;

  /// Slot of the pitch bearing (1-based), 0 if none.
  int pitchSlot() const {
    for (int k = 0; k < n_hinges; ++k)
      if (hinges[static_cast<std::size_t>(k)].kind == Hinge::Kind::Pitch) return k + 1;
    return 0;
  }
};

template <class T>
struct ArticulatedRootResidual {
  Vec3<T> u_root;              // displacement of the beam root
  Vec3<T> rot_root;            // Rodrigues parameters of R_root
  Vec3<T> hinge;               // hinge moment equations (padded)
  T link;                      // link constitutive equation (T itself if there is no link)
  T elongation;                // E
  Vec3<T> f_link;              // force of the link on the horn
  Vec3<T> e;                   // unit vector of the link from its lower end C to the horn point P
  Vec3<T> r_P;                 // current horn point
  Vec3<T> moment_about_hinge;  // w_k · [M̂ + (r_root − c_k) × F̂] per slot (the blade's moment, no link)
};

template <class T>
ArticulatedRootResidual<T> articulatedRootResidual(const ArticulatedRoot& a,
                                                   const std::array<T, kMaxHinges>& q,
                                                   const std::array<T, kMaxHinges>& qd, const T& tension,
                                                   const Vec3<T>& F, const Vec3<T>& M, const Vec3<T>& C,
                                                   const Vec3<T>& Cdot) {
  using std::sqrt;
  ArticulatedRootResidual<T> r;
  const HingePose<T> p = hingePose<T>(a.hinges, a.n_hinges, q);
  const Vec3<T> r_root = bodyPoint<T>(p, a.hinges, a.n_hinges, a.root_point);
  r.u_root = r_root - a.root_point.cast<T>();
  const Mat3<T>& Q = p.Q[a.n_hinges];
  // Cayley map: θ = 2 axial(Q − Qᵀ)/(1 + tr Q) (hinge rotations stay far from 180°)
  r.rot_root << Q(2, 1) - Q(1, 2), Q(0, 2) - Q(2, 0), Q(1, 0) - Q(0, 1);
  r.rot_root *= T(2) / (T(1) + Q.trace());
  r.f_link.setZero();
  r.elongation = T(0);
  r.r_P.setZero();
  r.e.setZero();
  if (a.has_link) {
    r.r_P = bodyPoint<T>(p, a.hinges, a.horn_body, a.horn_point);
    const Vec3<T> L = r.r_P - C;
    const T len = sqrt(L.squaredNorm());
    const Vec3<T> e = L / len;
    r.e = e;
    Vec3<T> rPdot = Vec3<T>::Zero();
    for (int j = 1; j <= a.horn_body; ++j)
      rPdot += p.w[j].cross(r.r_P - p.c[j]) * qd[static_cast<std::size_t>(j - 1)];
    r.elongation = len - T(a.l_pl);
    const T edot = e.dot(rPdot - Cdot);
    r.link = tension - T(a.k_pl) * r.elongation - T(a.c_pl) * edot;
    r.f_link = -tension * e;
  } else {
    r.link = tension;
  }
  for (int k = 0; k < kMaxHinges; ++k) {
    if (k >= a.n_hinges) {
      r.hinge(k) = q[static_cast<std::size_t>(k)];
      r.moment_about_hinge(k) = T(0);
      continue;
    }
    const Hinge& h = a.hinges[static_cast<std::size_t>(k)];
    const Vec3<T>& w = p.w[k + 1];
    const Vec3<T>& c = p.c[k + 1];
    const T mb = w.dot(M + (r_root - c).cross(F));
    r.moment_about_hinge(k) = mb;
    T m = mb;
    if (a.has_link && k + 1 <= a.horn_body) m += w.dot((r.r_P - c).cross(r.f_link));
    r.hinge(k) =
        m - T(h.spring) * q[static_cast<std::size_t>(k)] - T(h.damper) * qd[static_cast<std::size_t>(k)];
  }
  return r;
}

}  // namespace rotorsim
