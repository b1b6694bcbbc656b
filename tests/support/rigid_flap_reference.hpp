// Reference solutions for the flapping of a rigid articulated blade in forward flight (the rigid-blade limit
// of the periodic-response and wind-tunnel-trim analyses). Header-only, Eigen only; independent of rotorsim.
//
// Idealisation (Johnson, Helicopter Theory, ch. 5; derived here, not copied): uniform blade of mass m per
// length, flap hinge on the rotation axis (e = 0), no hinge spring, radius R, speed Ω, ψ = Ωt (0 aft, ccw),
// ( )* = d/dψ, r = radius/R, Lock number γ = ρ a c R⁴/I_β (I_β = m R³/3), prescribed uniform inflow ratio λ
// (positive down through the disk), advance ratio μ, and
//   u_T = r + μ sin ψ,   u_P = λ + r β* + μ β cos ψ,   θ = θ0 + θ_tw r + θ1c cos ψ + θ1s sin ψ,
//   f(r, ψ) = u_T² θ − u_P u_T   (normal airload / (½ ρ c a (ΩR)²): small angles, no drag, lift on 0..R).
//   Flap:    β** + β = (γ/2) ∫0^1 r f dr                                                       (F1)
//   Thrust:  C_T/σ = (a/2) ⟨∫0^1 f dr⟩_ψ,  σ = N c/(π R)                                        (F2)
// Optionally the lift acts from a root cutout r_c (all radial integrals over r_c … 1 instead of 0 … 1).
// Harmonics: x(ψ) = x0 + Σ (x_nc cos nψ + x_ns sin nψ); β1c > 0 tip-path plane forward, β1s > 0 toward 270°.
//
// What is here:
//   firstHarmonic / firstHarmonicTrim   closed-form first-harmonic solution of (F1)–(F2) and its trim;
//   periodicSolution / exactTrim        the exact periodic solution of the linear periodic-coefficient ODE
//                                       (F1) by harmonic balance with K harmonics, and its trim (with
//                                       trimLinearisation: the trim outputs are affine in the controls);
//   marchToPeriodic                     time integration to the periodic state (RK4, or BDF2 with airloads
//                                       from the extrapolated state as rotorsim's loose coupling), of (F1) or
//                                       of the large-angle model below, for independent checks and for
//                                       measuring the idealisation's model error; marchTrim trims it;
//   linkPitch                           the feathering a pitch link gives at flap β (second-order coupling).
// Large-angle model (the rigid-blade limit of rotorsim's lifting line, docs/case-format.md): flap kinematics
// exact (section at r(cos β, 0, sin β) in the rotating frame), 2-D section flow in the blade's normal plane
// (radial component not loaded), exact inflow angle and angle of attack α = atan2 over ±180° with the linear
// airfoil c_l = a α (as rotorsim evaluates its linear model, also in reverse flow, where α is near ±180° and
// c_l near ∓aπ: far from (F1)'s signed-u_T lift, hence a root cutout r_c ≥ μ to compare the two), lift ⟂ to
// the flow:
//   u_T = r cos β + μ sin ψ,   u_P = λ cos β + μ sin β cos ψ + r β*,   U = √(u_T² + u_P²),
//   α = atan2(u_T sin θ − u_P cos θ, u_T cos θ + u_P sin θ)   (= θ − atan(u_P/u_T) for u_T > 0),
//   f = U u_T α   (lift U² α resolved on the blade normal: × u_T/U),
//   β** + sin β cos β = (γ/2) ∫ r f dr,   C_T/σ = (a/2) ⟨∫ f cos β dr⟩.                         (F3)
#pragma once
#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace rotorsim::test::rigid_flap {

/// Non-dimensional rotor and flight condition.
struct Rotor {
  double gamma = 3.0;        // Lock number ρ a c R⁴ / I_β
  double mu = 0.1;           // advance ratio μ
  double lambda = 0.015;     // uniform inflow ratio, positive down through the disk
  double theta_tw = 0.0;     // linear twist (rad): θ(r) = θ0 + θ_tw r + …
  double a = 5.73;           // lift-curve slope (per rad), for C_T/σ only
  double root_cutout = 0.0;  // r_c: the lift acts over r_c … 1 (0: the idealisation above)
};

/// Collective and cyclic pitch (rad): θ = θ0 + θ1c cos ψ + θ1s sin ψ (+ θ_tw r).
struct Controls {
  double theta0 = 0.0, theta1c = 0.0, theta1s = 0.0;
};

/// First-harmonic flapping (rad) and the mean thrust coefficient.
struct FlapResponse {
  double beta0 = 0.0, beta1c = 0.0, beta1s = 0.0, ct_over_sigma = 0.0;
};

/// Trim targets (wind tunnel: C_T/σ and the tip-path-plane tilt).
struct TrimTargets {
  double ct_over_sigma = 0.0, beta1c = 0.0, beta1s = 0.0;  // β in rad
};

// ---- closed-form first-harmonic solution ------------------------------------------------------------------
// Insert β = β0 + β1c cos ψ + β1s sin ψ in (F1) with the lift over r_c … 1 (r_c = 0: no root cutout), and
// keep the mean, cos ψ and sin ψ balances (the 1/rev part of β** + β vanishes; β2, β3, … are dropped). With
// I_k = ∫_{r_c}^1 r^k dr = (1 − r_c^{k+1})/(k+1) and s = sin ψ, c = cos ψ:
//   ∫ r u_T² = I3 + 2μs I2 + μ²s² I1,  ∫ r² u_T² = I4 + 2μs I3 + μ²s² I2,  ∫ r u_T = I2 + μs I1,
//   ∫ r² u_T = I3 + μs I2,  ∫ u_T² = I2 + 2μs I1 + μ²s² I0,  ∫ u_T = I1 + μs I0;
//   mean:  β0 = (γ/2) [θ0 (I3 + μ² I1/2) + θ_tw (I4 + μ² I2/2) + θ1s μ I2 − λ I2]                       (H0)
//   cos:   (θ1c − β1s)(I3 + μ² I1/4) − μ I2 β0 = 0 (H1c) sin:   β1c (I3 − μ² I1/4) = −[2μ I2 θ0 + 2μ I3 θ_tw
//   − μ I1 λ + (I3 + ¾μ² I1) θ1s]                      (H1s) (F2):  C_T/σ = (a/2) [θ0 (I2 + μ² I0/2) + θ_tw
//   (I3 + μ² I1/2) + θ1s μ I1 − λ I1]                     (HT)
// (the β1c terms of (H0) and (HT) cancel: −μ I⟨β cos ψ⟩ from u_P's μβ cos ψ against −I μ⟨β* sin ψ⟩ = +μ I
// β1c/2). At r_c = 0 (I0…I4 = 1, 1/2, 1/3, 1/4, 1/5):
//   β0 = (γ/2)[θ0 (1/4 + μ²/4) + θ_tw (1/5 + μ²/6) + θ1s μ/3 − λ/3],
//   (θ1c − β1s)(1/4 + μ²/8) = μ β0/3,   β1c (1 − μ²/2) = −[(8/3) μ (θ0 + ¾θ_tw − ¾λ) + (1 + 3μ²/2) θ1s],
//   C_T/σ = (a/2)[θ0 (1/3 + μ²/2) + θ_tw (1/4 + μ²/4) + θ1s μ/2 − λ/2].
// For the exact periodic β of (F1) (any harmonics) the mean balances give exactly
//   β0 = (H0) − (γ/2) μ² I1 β2s/4,   C_T/σ = (HT) − (a/2) μ² I0 β2s/4                               (E0)
// (⟨β cos ψ sin ψ⟩ = β2s/4 is the only term that survives), so their truncation is μ² β2s.
namespace detail {
inline double cutoutMoment(const Rotor& p, int k) {  // I_k
  return (1.0 - std::pow(p.root_cutout, k + 1)) / (k + 1);
}
}  // namespace detail

inline FlapResponse firstHarmonic(const Rotor& p, const Controls& c) {
  double I[5];
  for (int k = 0; k < 5; ++k) I[k] = detail::cutoutMoment(p, k);
  const double mu = p.mu, mu2 = mu * mu;
  FlapResponse s;
  s.beta0 = p.gamma / 2 *
            (c.theta0 * (I[3] + mu2 * I[1] / 2) + p.theta_tw * (I[4] + mu2 * I[2] / 2) +
             c.theta1s * mu * I[2] - p.lambda * I[2]);                   // (H0)
  s.beta1s = c.theta1c - mu * I[2] * s.beta0 / (I[3] + mu2 * I[1] / 4);  // (H1c)
  s.beta1c = -(2 * mu * I[2] * c.theta0 + 2 * mu * I[3] * p.theta_tw - mu * I[1] * p.lambda +
               (I[3] + 0.75 * mu2 * I[1]) * c.theta1s) /
             (I[3] - mu2 * I[1] / 4);  // (H1s)
  s.ct_over_sigma = p.a / 2 *
                    (c.theta0 * (I[2] + mu2 * I[0] / 2) + p.theta_tw * (I[3] + mu2 * I[1] / 2) +
                     c.theta1s * mu * I[1] - p.lambda * I[1]);  // (HT)
  return s;
}

/// Controls that give the targets in the first-harmonic model: (H1s) gives θ1s = s0 + s1 θ0, (HT) is then
/// linear in θ0, and (H1c) with (H0) gives θ1c. At r_c = 0 and β1c = β1s = 0:
///   θ1s = −(8/3) μ (θ0 + ¾θ_tw − ¾λ)/(1 + 3μ²/2),  θ1c = (4/3) μ β0/(1 + μ²/2).
inline Controls firstHarmonicTrim(const Rotor& p, const TrimTargets& t) {
  double I[5];
  for (int k = 0; k < 5; ++k) I[k] = detail::cutoutMoment(p, k);
  const double mu = p.mu, mu2 = mu * mu, q = I[3] + 0.75 * mu2 * I[1];
  const double s1 = -2 * mu * I[2] / q;
  const double s0 =
      -(t.beta1c * (I[3] - mu2 * I[1] / 4) + 2 * mu * I[3] * p.theta_tw - mu * I[1] * p.lambda) / q;
  Controls c;
  c.theta0 =
      (2 * t.ct_over_sigma / p.a - p.theta_tw * (I[3] + mu2 * I[1] / 2) - mu * I[1] * s0 + p.lambda * I[1]) /
      (I[2] + mu2 * I[0] / 2 + mu * I[1] * s1);
  c.theta1s = s0 + s1 * c.theta0;
  const double beta0 = firstHarmonic(p, c).beta0;  // (H0) does not depend on θ1c
  c.theta1c = t.beta1s + mu * I[2] * beta0 / (I[3] + mu2 * I[1] / 4);
  return c;
}

// ---- quadrature -------------------------------------------------------------------------------------------

/// Radial quadrature (nodes r, weights w) over the lifting span.
struct RadialQuadrature {
  std::vector<double> r, w;
};

/// Gauss–Legendre with `points` (1 … 5) per element on `elements` equal elements of [r0, r1] (composite: the
/// rule rotorsim uses on a uniform mesh with `aero.gauss_points`, with a root cutout on an element boundary).
inline RadialQuadrature gaussElements(int elements, int points, double r0 = 0.0, double r1 = 1.0) {
  static const double gx[5][5] = {
      {0.5},
      {0.2113248654051871, 0.7886751345948129},
      {0.1127016653792583, 0.5, 0.8872983346207417},
      {0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263},
      {0.0469100770306680, 0.2307653449471585, 0.5, 0.7692346550528415, 0.9530899229693320}};
  static const double gw[5][5] = {
      {1.0},
      {0.5, 0.5},
      {0.2777777777777778, 0.4444444444444444, 0.2777777777777778},
      {0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269},
      {0.1184634425280945, 0.2393143352496832, 0.2844444444444444, 0.2393143352496832, 0.1184634425280945}};
  if (elements < 1 || points < 1 || points > 5) throw std::invalid_argument("gaussElements: bad arguments");
  RadialQuadrature q;
  const double h = (r1 - r0) / elements;
  for (int e = 0; e < elements; ++e)
    for (int g = 0; g < points; ++g) {
      q.r.push_back(r0 + (e + gx[points - 1][g]) * h);
      q.w.push_back(gw[points - 1][g] * h);
    }
  return q;
}

// ---- exact periodic solution of (F1) by harmonic balance ------------------------------------------------
// (F1) is linear with periodic coefficients:
//   β** + D(ψ) β* + (1 + S(ψ)) β = F(ψ),                                                            (P1)
//   D = (γ/2) ∫ r² u_T dr,  S = (γ/2) μ cos ψ ∫ r u_T dr,  F = (γ/2) ∫ r (u_T² θ − λ u_T) dr,
// the radial integrals by 4-point Gauss–Legendre (exact: the integrands are polynomials of degree ≤ 4 in r).
// With β = Σ_k b_k φ_k (φ_0 = 1, φ_{2n−1} = cos nψ, φ_{2n} = sin nψ, n ≤ K), the residual of (P1) is made
// orthogonal to every φ_i (harmonic balance / Galerkin). The products are trigonometric polynomials of degree
// ≤ 2K + 3, so the mean over M = 4K + 8 equally spaced azimuths is the exact inner product. The truncation
// error falls off geometrically in K (each harmonic is coupled to its neighbours through terms ∝ μ).

/// Periodic flapping: b(0) = β0, b(2n−1) = β_nc, b(2n) = β_ns (rad), and the exact C_T/σ of (F2).
struct PeriodicFlap {
  int K = 0;
  Eigen::VectorXd b;
  double ct_over_sigma = 0.0;

  double cosCoefficient(int n) const { return n == 0 ? b(0) : (n <= K ? b(2 * n - 1) : 0.0); }
  double sinCoefficient(int n) const { return n == 0 || n > K ? 0.0 : b(2 * n); }
  double beta(double psi) const {
    double v = b(0);
    for (int n = 1; n <= K; ++n) v += b(2 * n - 1) * std::cos(n * psi) + b(2 * n) * std::sin(n * psi);
    return v;
  }
  double betaStar(double psi) const {  // dβ/dψ
    double v = 0.0;
    for (int n = 1; n <= K; ++n) v += n * (-b(2 * n - 1) * std::sin(n * psi) + b(2 * n) * std::cos(n * psi));
    return v;
  }
  FlapResponse firstHarmonics() const { return {b(0), b(1), b(2), ct_over_sigma}; }
};

namespace detail {

inline double pitch(const Rotor& p, const Controls& c, double r, double psi) {
  return c.theta0 + p.theta_tw * r + c.theta1c * std::cos(psi) + c.theta1s * std::sin(psi);
}

/// Small-angle normal airload f = u_T² θ − u_P u_T of (F1); θ = θ_b + θ_tw r with θ_b the pitch at the
/// bearing.
inline double smallAngleLoad(const Rotor& p, double r, double psi, double beta, double beta_star,
                             double theta_b) {
  const double ut = r + p.mu * std::sin(psi);
  const double up = p.lambda + r * beta_star + p.mu * beta * std::cos(psi);
  return ut * ut * (theta_b + p.theta_tw * r) - up * ut;
}

/// Large-angle normal airload f = U u_T α of (F3), in the blade-normal direction.
inline double largeAngleLoad(const Rotor& p, double r, double psi, double beta, double beta_star,
                             double theta_b) {
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double ut = r * cb + p.mu * std::sin(psi);
  const double up = p.lambda * cb + p.mu * sb * std::cos(psi) + r * beta_star;
  const double th = theta_b + p.theta_tw * r;
  const double alpha =
      std::atan2(ut * std::sin(th) - up * std::cos(th), ut * std::cos(th) + up * std::sin(th));
  return std::hypot(ut, up) * ut * alpha;
}

}  // namespace detail

/// Exact periodic solution of (F1) with K harmonics (K ≥ 1), and C_T/σ of (F2) with that β(ψ) (its higher
/// harmonics included), the mean over M azimuths and the radial integral by Gauss (both exact).
inline PeriodicFlap periodicSolution(const Rotor& p, const Controls& c, int K = 16) {
  if (K < 1) throw std::invalid_argument("periodicSolution: K must be ≥ 1");
  const int n = 2 * K + 1, M = 4 * K + 8;
  const RadialQuadrature q = gaussElements(1, 4, p.root_cutout, 1.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd phi(n), dphi(n), ddphi(n);
  for (int j = 0; j < M; ++j) {
    const double psi = 2 * M_PI * j / M;
    double D = 0, S = 0, F = 0;
    for (std::size_t g = 0; g < q.r.size(); ++g) {
      const double r = q.r[g], w = q.w[g], ut = r + p.mu * std::sin(psi);
      D += w * r * r * ut;
      S += w * r * p.mu * std::cos(psi) * ut;
      F += w * r * (ut * ut * detail::pitch(p, c, r, psi) - p.lambda * ut);
    }
    D *= p.gamma / 2;
    S *= p.gamma / 2;
    F *= p.gamma / 2;
    phi(0) = 1;
    dphi(0) = ddphi(0) = 0;
    for (int k = 1; k <= K; ++k) {
      const double ck = std::cos(k * psi), sk = std::sin(k * psi);
      phi(2 * k - 1) = ck;
      phi(2 * k) = sk;
      dphi(2 * k - 1) = -k * sk;
      dphi(2 * k) = k * ck;
      ddphi(2 * k - 1) = -k * k * ck;
      ddphi(2 * k) = -k * k * sk;
    }
    const Eigen::VectorXd L = ddphi + D * dphi + (1 + S) * phi;  // (P1) applied to each basis function
    A += phi * L.transpose() / M;
    rhs += phi * F / M;
  }
  PeriodicFlap s;
  s.K = K;
  s.b = A.fullPivLu().solve(rhs);
  // (F2): C_T/σ = (a/2) (1/M) Σ_j ∫ f(r, ψ_j; β(ψ_j), β*(ψ_j)) dr
  double ct = 0;
  for (int j = 0; j < M; ++j) {
    const double psi = 2 * M_PI * j / M, be = s.beta(psi), bs = s.betaStar(psi);
    for (std::size_t g = 0; g < q.r.size(); ++g)
      ct += q.w[g] * detail::smallAngleLoad(p, q.r[g], psi, be, bs, detail::pitch(p, c, 0.0, psi));
  }
  s.ct_over_sigma = p.a / 2 * ct / M;
  return s;
}

/// The trim outputs y = (C_T/σ, β1c, β1s) of (F1)–(F2) are affine in c = (θ0, θ1c, θ1s): y = y0 + J c, with
/// y0 = y(0) and J's columns y(e_i) − y0 (exact up to round-off).
struct TrimLinearisation {
  Eigen::Vector3d y0;
  Eigen::Matrix3d J;
};

inline TrimLinearisation trimLinearisation(const Rotor& p, int K = 16) {
  auto outputs = [&](const Controls& c) {
    const PeriodicFlap s = periodicSolution(p, c, K);
    return Eigen::Vector3d(s.ct_over_sigma, s.cosCoefficient(1), s.sinCoefficient(1));
  };
  TrimLinearisation l;
  l.y0 = outputs({});
  l.J.col(0) = outputs({1.0, 0.0, 0.0}) - l.y0;
  l.J.col(1) = outputs({0.0, 1.0, 0.0}) - l.y0;
  l.J.col(2) = outputs({0.0, 0.0, 1.0}) - l.y0;
  return l;
}

/// Controls that give the targets in the exact model (F1)–(F2): J c = target − y0, solved directly.
inline Controls exactTrim(const Rotor& p, const TrimTargets& t, int K = 16) {
  const TrimLinearisation l = trimLinearisation(p, K);
  const Eigen::Vector3d x =
      l.J.fullPivLu().solve(Eigen::Vector3d(t.ct_over_sigma, t.beta1c, t.beta1s) - l.y0);
  return {x(0), x(1), x(2)};
}

// ---- time integration to the periodic state -------------------------------------------------------------

/// Feathering through a pitch link, as rotorsim's control system with the flap hinge and the pitch bearing on
/// the axis (flap inboard), the horn point P at h a2 from the bearing at zero pitch and a link of length L
/// hanging vertically from it to the lower end C, which the controls raise by h sin θ_c (the horn's lift when
/// the unflapped blade is pitched by θ_c). A flap β (about −a2) and a pitch θ (about the flapped blade axis)
/// put the horn at P = h (−sin θ sin β, cos θ, sin θ cos β), and a rigid link keeps |P − C| = L with
/// C = (0, h, h sin θ_c − L):
///   (h sin θ sin β)² + h² (1 − cos θ)² + (h sin θ cos β − h sin θ_c + L)² = L².                    (L1)
/// So θ ≠ θ_c at second order: θ ≈ asin(sin θ_c / cos β) for a long link (the horn's lift shrinks by cos β),
/// less ≈ h (1 − cos θ)²/(2L) from the link's tilt. Lengths relative to R; horn = 0: θ = θ_c (ideal).
struct PitchLink {
  double horn = 0.0, length = 0.0;
};

/// θ solving (L1) by Newton from θ_c (or θ_c when link.horn = 0).
inline double linkPitch(const PitchLink& link, double theta_c, double beta) {
  if (link.horn == 0.0) return theta_c;
  const double h = link.horn, L = link.length, sb = std::sin(beta), cb = std::cos(beta);
  double th = theta_c;
  for (int it = 0; it < 50; ++it) {
    const double s = std::sin(th), c = std::cos(th);
    // P − C = (px, py, L + d); |P − C|² − L² = px² + py² + d (d + 2L), free of cancellation for L ≫ h
    const double px = -h * s * sb, py = h * c - h, d = h * s * cb - h * std::sin(theta_c);
    const double f = px * px + py * py + d * (d + 2 * L);
    const double df = 2 * (px * (-h * c * sb) + py * (-h * s) + (d + L) * (h * c * cb));
    const double step = f / df;
    th -= step;
    if (std::abs(step) < 1e-16) break;
  }
  return th;
}

enum class Model {
  SmallAngle,  // (F1)–(F2)
  LargeAngle   // (F3)
};
enum class Scheme {
  Rk4,           // classical Runge–Kutta on (β, β*), the airload evaluated at every stage
  Bdf2Predicted  // rotorsim's loose coupling: BDF2 on (β, β*) with the airload of step n+1 evaluated at the
                 // predictor 2y_n − y_{n−1} of the state and of the pitch, 2θ_n − θ_{n−1} (on the first step
                 // backward Euler and the current state), and held; the centrifugal term implicit
};

struct MarchOptions {
  Model model = Model::SmallAngle;
  Scheme scheme = Scheme::Rk4;
  int steps_per_rev = 720;
  RadialQuadrature quadrature;  // empty: 20 elements × 4 Gauss points over r_c … 1
  PitchLink link;               // default: the pitch is θ_c exactly
  double tol = 1e-13;           // periodicity: |Δβ| + |Δβ*| over one revolution at ψ = 0
  int max_revolutions = 400;
  int harmonics = 4;  // harmonics returned
};

struct MarchResult {
  std::vector<double> cos, sin;  // β harmonics n = 0 … harmonics of the last revolution (cos[0] = β0)
  std::vector<double> pitch_cos, pitch_sin;  // the same for the pitch at the bearing θ_b
  double ct_over_sigma = 0.0;                // mean over the last revolution
  int revolutions = 0;
  double periodicity = 0.0;  // |Δβ| + |Δβ*| of the last revolution
  bool converged = false;
  Eigen::Vector2d end_state = Eigen::Vector2d::Zero();  // (β, β*) at the end of the last revolution
  FlapResponse firstHarmonics() const { return {cos[0], cos[1], sin[1], ct_over_sigma}; }
};

/// Marches (F1) or (F3) from (β, β*)(0) = `start` (e.g. a periodic solution's) revolution by revolution until
/// periodic. Harmonics of the last revolution by the rectangle rule on the samples at the step ends (exact
/// for harmonics below steps_per_rev/2); C_T/σ is the mean of the samples.
inline MarchResult marchToPeriodic(const Rotor& p, const Controls& c, const MarchOptions& o,
                                   Eigen::Vector2d start) {
  const RadialQuadrature q = o.quadrature.r.empty() ? gaussElements(20, 4, p.root_cutout, 1.0) : o.quadrature;
  const bool large = o.model == Model::LargeAngle;
  auto pitch = [&](double psi, double be) { return linkPitch(o.link, detail::pitch(p, c, 0.0, psi), be); };
  auto load = [&](double r, double psi, double be, double bs, double th) {
    return large ? detail::largeAngleLoad(p, r, psi, be, bs, th)
                 : detail::smallAngleLoad(p, r, psi, be, bs, th);
  };
  auto moment = [&](double psi, const Eigen::Vector2d& y, double th) {  // (γ/2) ∫ r f dr
    double m = 0;
    for (std::size_t g = 0; g < q.r.size(); ++g) m += q.w[g] * q.r[g] * load(q.r[g], psi, y(0), y(1), th);
    return p.gamma / 2 * m;
  };
  auto thrust = [&](double psi, const Eigen::Vector2d& y, double th) {  // ∫ f dr (× cos β in (F3))
    double t = 0;
    for (std::size_t g = 0; g < q.r.size(); ++g) t += q.w[g] * load(q.r[g], psi, y(0), y(1), th);
    return large ? t * std::cos(y(0)) : t;
  };
  auto spring = [&](double be) { return large ? std::sin(be) * std::cos(be) : be; };  // centrifugal term
  auto dspring = [&](double be) { return large ? std::cos(2 * be) : 1.0; };
  auto rhs = [&](double psi, const Eigen::Vector2d& y) {
    return Eigen::Vector2d(y(1), moment(psi, y, pitch(psi, y(0))) - spring(y(0)));
  };
  const int N = o.steps_per_rev;
  const double h = 2 * M_PI / N;
  MarchResult res;
  Eigen::Vector2d y = start, y_prev = start;  // BDF2 history
  double th = pitch(0.0, start(0)), th_prev = th;
  long step = 0;
  std::vector<double> psis(N), betas(N), pitches(N), cts(N);
  for (int rev = 1; rev <= o.max_revolutions; ++rev) {
    const Eigen::Vector2d y_start = y;
    for (int k = 1; k <= N; ++k, ++step) {
      const double psi0 = h * (k - 1), psi1 = h * k;
      if (o.scheme == Scheme::Rk4) {
        const Eigen::Vector2d k1 = rhs(psi0, y), k2 = rhs(psi0 + h / 2, y + h / 2 * k1),
                              k3 = rhs(psi0 + h / 2, y + h / 2 * k2), k4 = rhs(psi1, y + h * k3);
        y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      } else {
        // y_{n+1} = (a_h y_n − b_h y_{n−1} + h ẏ_{n+1}) / c_h: BDF2 (c_h = 3/2, a_h = 2, b_h = 1/2) or, on
        // the first step, backward Euler (1, 1, 0); ẏ = (β*, m − g(β)) with m held at the predictor's value.
        const bool first = step == 0;
        const double ch = first ? 1.0 : 1.5;
        const Eigen::Vector2d hist = first ? y : Eigen::Vector2d(2.0 * y - 0.5 * y_prev);
        const Eigen::Vector2d pred = first ? y : Eigen::Vector2d(2.0 * y - y_prev);
        const double m = moment(psi1, pred, first ? th : 2.0 * th - th_prev);
        // ch β = hist_β + h β*,  ch β* = hist_β* + h (m − g(β))  →  scalar Newton in β
        double be = pred(0);
        for (int it = 0; it < 50; ++it) {
          const double bs = (hist(1) + h * (m - spring(be))) / ch;
          const double r = ch * be - hist(0) - h * bs;
          const double dr = ch + h * h * dspring(be) / ch;
          be -= r / dr;
          if (std::abs(r) < 1e-16) break;
        }
        y_prev = y;
        y = Eigen::Vector2d(be, (hist(1) + h * (m - spring(be))) / ch);
      }
      th_prev = th;
      th = pitch(psi1, y(0));
      psis[k - 1] = psi1;
      betas[k - 1] = y(0);
      pitches[k - 1] = th;
      cts[k - 1] = thrust(psi1, y, th);
    }
    res.revolutions = rev;
    res.periodicity = (y - y_start).cwiseAbs().sum();
    if (res.periodicity < o.tol) {
      res.converged = true;
      break;
    }
  }
  for (auto* v : {&res.cos, &res.sin, &res.pitch_cos, &res.pitch_sin}) v->assign(o.harmonics + 1, 0.0);
  double ct = 0;
  for (int k = 0; k < N; ++k) {
    ct += cts[k] / N;
    for (int n = 0; n <= o.harmonics; ++n) {
      const double f = n == 0 ? 1.0 / N : 2.0 / N, cn = std::cos(n * psis[k]), sn = std::sin(n * psis[k]);
      res.cos[n] += f * betas[k] * cn;
      res.sin[n] += f * betas[k] * sn;
      res.pitch_cos[n] += f * pitches[k] * cn;
      res.pitch_sin[n] += f * pitches[k] * sn;
    }
  }
  res.ct_over_sigma = p.a / 2 * ct;
  res.end_state = y;
  return res;
}

/// The same, started from the exact small-angle periodic solution at ψ = 0.
inline MarchResult marchToPeriodic(const Rotor& p, const Controls& c, const MarchOptions& o) {
  const PeriodicFlap s = periodicSolution(p, c);
  return marchToPeriodic(p, c, o, Eigen::Vector2d(s.beta(0.0), s.betaStar(0.0)));
}

/// Trim of a marched model ((F3), or (F1) with a time scheme) to the targets: quasi-Newton with the exact
/// Jacobian J of (F1), c ← c + J⁻¹ (target − y(c)), each y(c) from marchToPeriodic started from the previous
/// periodic state. J differs from the marched model's by O(model error), so the iteration contracts by about
/// that factor per step; it stops when ‖target − y‖∞ < tol.
struct MarchTrim {
  Controls controls;
  MarchResult response;
  int iterations = 0;
  bool converged = false;
};

inline MarchTrim marchTrim(const Rotor& p, const TrimTargets& t, const MarchOptions& o, double tol = 1e-12,
                           int max_iter = 20) {
  const TrimLinearisation l = trimLinearisation(p);
  const auto lu = l.J.fullPivLu();
  const Eigen::Vector3d target(t.ct_over_sigma, t.beta1c, t.beta1s);
  MarchTrim m;
  m.controls = exactTrim(p, t);
  const PeriodicFlap s0 = periodicSolution(p, m.controls);
  Eigen::Vector2d start(s0.beta(0.0), s0.betaStar(0.0));
  for (m.iterations = 1; m.iterations <= max_iter; ++m.iterations) {
    m.response = marchToPeriodic(p, m.controls, o, start);
    const FlapResponse r = m.response.firstHarmonics();
    const Eigen::Vector3d res = target - Eigen::Vector3d(r.ct_over_sigma, r.beta1c, r.beta1s);
    if (res.lpNorm<Eigen::Infinity>() < tol) {
      m.converged = true;
      break;
    }
    const Eigen::Vector3d dc = lu.solve(res);
    m.controls.theta0 += dc(0);
    m.controls.theta1c += dc(1);
    m.controls.theta1s += dc(2);
    start = m.response.end_state;
  }
  return m;
}

}  // namespace rotorsim::test::rigid_flap
