// Biot–Savart of straight vortex segments (wake/biot_savart.hpp) against closed forms (issue 15, "Must
// show"): the singular segment's Γ/(4πh)(cos θ1 − cos θ2); the regularised kernel against quadrature of its
// integrand and, for a long segment, the Kaufmann–Scully swirl Γs/(2π(s² + δ²)); a thin ring's self-induced
// speed against Saffman's formula for that core, Γ/(4πR)(ln(8R/δ) − 1); a semi-infinite helix's axial
// velocity on its axis, Γ/(2h) at its start plane (h the pitch per turn); the blocked direct sum against the
// segment law.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "rotorsim/wake/biot_savart.hpp"

using Eigen::Vector3d;
using rotorsim::wake::segmentVelocity;

namespace {

/// Γ/(4πh)(cos θ1 − cos θ2) along the binormal, from the angles at P (the textbook construction, independent
/// of the kernel's algebra): θ1, θ2 between a → b and P − a, P − b.
Vector3d singularSegmentByAngles(const Vector3d& p, const Vector3d& a, const Vector3d& b, double gamma) {
  const Vector3d t = (b - a).normalized();
  const Vector3d foot = a + t * t.dot(p - a);
  const Vector3d radial = p - foot;
  const double h = radial.norm();
  const double cos1 = t.dot((p - a).normalized()), cos2 = t.dot((p - b).normalized());
  return gamma / (4.0 * M_PI * h) * (cos1 - cos2) * t.cross(radial / h);
}

/// Γ/(4π) ∫ dl × (P − x)/(|P − x|² + δ²)^{3/2} by composite Gauss–Legendre (5 points on each of k pieces).
Vector3d regularisedByQuadrature(const Vector3d& p, const Vector3d& a, const Vector3d& b, double gamma,
                                 double delta, int pieces) {
  const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                        0.9061798459386640};
  const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                        0.2369268850561891};
  const Vector3d dl = b - a;
  Vector3d v = Vector3d::Zero();
  for (int k = 0; k < pieces; ++k)
    for (int q = 0; q < 5; ++q) {
      const double t = (k + 0.5 * (xg[q] + 1.0)) / pieces;
      const Vector3d r = p - (a + t * dl);
      v += wg[q] * 0.5 / pieces * dl.cross(r) / std::pow(r.squaredNorm() + delta * delta, 1.5);
    }
  return gamma / (4.0 * M_PI) * v;
}

}  // namespace

TEST_CASE("Biot-Savart: a singular straight segment equals the closed form", "[biot_savart]") {
  const double gamma = 2.3;
  const Vector3d a(0.1, -0.4, 0.2), b(1.3, 0.5, -0.3);
  for (const Vector3d& p : {Vector3d(0.5, 0.9, 0.7), Vector3d(-2.0, 0.1, 0.4), Vector3d(0.7, 0.1, -0.05),
                            Vector3d(3.0, -1.0, 2.0)}) {
    const Vector3d v = segmentVelocity(p, a, b, gamma, 0.0), ref = singularSegmentByAngles(p, a, b, gamma);
    CHECK((v - ref).norm() <= 1e-12 * ref.norm());  // two algebraic forms of one expression: round-off
  }
  // on the segment's line (inside and beyond it): no velocity, no NaN
  CHECK(segmentVelocity(a + 0.5 * (b - a), a, b, gamma, 0.0).norm() == 0.0);
  CHECK(segmentVelocity(a + 2.0 * (b - a), a, b, gamma, 0.0).norm() == 0.0);
  CHECK(segmentVelocity(a, a, b, gamma, 0.0).norm() == 0.0);
  // the sense (right-hand rule): a filament along +x at (0, −1, 0) induces Γ/(2πs) x̂ × (−ŷ) = −ẑ
  const Vector3d v = segmentVelocity(Vector3d(0, -1, 0), Vector3d(-100, 0, 0), Vector3d(100, 0, 0), 1.0, 0.0);
  CHECK(v.z() < 0.0);
  CHECK(v.z() == Approx(-1.0 / (2.0 * M_PI)).epsilon(1e-4));  // a 200-long segment at distance 1: 5e-5 short
}

TEST_CASE(
    "Biot-Savart: the regularised segment equals quadrature of its kernel and the Kaufmann-Scully swirl",
    "[biot_savart]") {
  const double gamma = 1.7, delta = 0.05;
  const Vector3d a(0.0, 0.0, 0.0), b(1.0, 0.2, -0.1);
  for (const Vector3d& p : {Vector3d(0.5, 0.13, -0.03), Vector3d(0.3, 0.1, 0.02), Vector3d(1.2, 0.3, 0.0),
                            Vector3d(0.5, 0.6, 0.4), Vector3d(a + 0.4 * (b - a))}) {
    const Vector3d v = segmentVelocity(p, a, b, gamma, delta);
    const Vector3d q = regularisedByQuadrature(p, a, b, gamma, delta, 400);  // converged to ~1e-13 here
    CHECK((v - q).norm() <= 1e-9 * std::max(q.norm(), 1.0));
  }
  // a long straight filament: the swirl of the Kaufmann–Scully core Γs/(2π(s² + δ²)), peak Γ/(4πδ) at s = δ
  for (const double s : {0.01, 0.05, 0.2, 1.0}) {
    const Vector3d v =
        segmentVelocity(Vector3d(0, s, 0), Vector3d(0, 0, -1e4), Vector3d(0, 0, 1e4), gamma, delta);
    const double ref = gamma * s / (2.0 * M_PI * (s * s + delta * delta));
    CHECK(v.norm() == Approx(ref).epsilon(1e-7));  // the ends at 1e4: (s/1e4)² relative
  }
}

TEST_CASE("Biot-Savart: a thin vortex ring moves at Saffman's speed for the core", "[biot_savart]") {
  // Ring of radius R in the xy plane, Γ about +z (counter-clockwise): it moves along +z at
  // U = Γ/(4πR)(ln(8R/δ) − 1) for the Rosenhead–Moore core, up to terms O((δ/R)² ln(R/δ)) (Saffman 1970).
  // The polygon of N segments, evaluated at a marker (a vertex, as a free wake does), adds an error
  // O((Δs/δ)²): its order is measured from N = 400 … 3200, the polygon's error is removed by Richardson
  // extrapolation, and what is left is compared with Saffman's next-order term.
  const double R = 1.0, gamma = 1.0;
  for (const double delta : {0.02, 0.05}) {
    const double u_ref = gamma / (4.0 * M_PI * R) * (std::log(8.0 * R / delta) - 1.0);
    std::vector<double> u;
    for (const int n : {400, 800, 1600, 3200}) {
      rotorsim::wake::SegmentSet ring;
      ring.reserve(n);
      for (int k = 0; k < n; ++k) {
        const double t0 = 2.0 * M_PI * k / n, t1 = 2.0 * M_PI * (k + 1) / n;
        ring.add(Vector3d(R * std::cos(t0), R * std::sin(t0), 0),
                 Vector3d(R * std::cos(t1), R * std::sin(t1), 0), gamma, delta);
      }
      double px = R, py = 0, pz = 0, ux = 0, uy = 0, uz = 0;
      rotorsim::wake::addInducedVelocities(ring, &px, &py, &pz, 1, &ux, &uy, &uz);
      CHECK(std::abs(ux) < 1e-12 * std::abs(uz));  // in the plane only round-off: the ring is symmetric
      CHECK(std::abs(uy) < 1e-12 * std::abs(uz));
      u.push_back(uz);
    }
    const double order = std::log2((u[1] - u[0]) / (u[2] - u[1])),
                 order2 = std::log2((u[2] - u[1]) / (u[3] - u[2]));
    const double u_ext = (4.0 * u[3] - u[2]) / 3.0;
    const double next_term = (delta / R) * (delta / R) * std::log(R / delta);
    CAPTURE(delta, u[0], u[1], u[2], u[3], order, order2, u_ext, u_ref);
    CHECK(order == Approx(2.0).margin(0.15));  // measured 1.99 … 2.00
    CHECK(order2 == Approx(2.0).margin(0.3));
    CHECK(std::abs(u_ext - u_ref) / u_ref < next_term);  // measured 7e-5 (δ = 0.02), 4.3e-4 (δ = 0.05)
  }
}

TEST_CASE("Biot-Savart: a semi-infinite helix induces Gamma/(2h) on its axis at its start", "[biot_savart]") {
  // Helix x = R cos φ, y = R sin φ, z = −hφ/2π, 0 ≤ φ ≤ 2πM (a descending tip vortex), Γ > 0 about the
  // direction of increasing φ (counter-clockwise seen from above): the flow on the axis is along +z. The
  // axial component of each element integrates as a solenoid's, so on the axis, exactly for a thin filament,
  // w(z) = Γ/(2h) [(z + z_M)/√(R² + (z + z_M)²) − z/√(R² + z²)] (z_M = Mh; z above the start plane):
  // Γ/(2h) at the start plane of a semi-infinite helix, Γ/h deep inside it.
  const double R = 1.0, h = 0.3, gamma = 1.0;
  const int turns = 40, per_turn = 720;
  rotorsim::wake::SegmentSet helix;
  helix.reserve(turns * per_turn);
  auto point = [&](int k) {
    const double phi = 2.0 * M_PI * k / per_turn;
    return Vector3d(R * std::cos(phi), R * std::sin(phi), -h * phi / (2.0 * M_PI));
  };
  for (int k = 0; k < turns * per_turn; ++k) helix.add(point(k), point(k + 1), gamma, 0.0);
  const double zm = turns * h;
  const auto axial = [&](double z) {
    return gamma / (2.0 * h) * ((z + zm) / std::hypot(R, z + zm) - z / std::hypot(R, z));
  };
  for (const double z : {0.0, 0.5, -zm / 2}) {
    double px = 0, py = 0, pz = z, ux = 0, uy = 0, uz = 0;
    rotorsim::wake::addInducedVelocities(helix, &px, &py, &pz, 1, &ux, &uy, &uz);
    CAPTURE(z, uz, axial(z));
    // chords of 0.5° lie inside the circle by R(Δφ)²/8: the polygon's error is of order (Δφ)² ≈ 8e-5
    CHECK(uz == Approx(axial(z)).epsilon(2e-4));
    CHECK(std::hypot(ux, uy) < 0.05 * std::abs(axial(z)));  // in-plane flow from the open ends only
  }
  // 40 turns (z_M = 12 R): the semi-infinite values to 1 − z_M/√(R² + z_M²) = 0.35% and 1.4%
  CHECK(axial(0.0) == Approx(gamma / (2.0 * h)).epsilon(4e-3));
  CHECK(axial(-zm / 2) == Approx(gamma / h).epsilon(1.5e-2));
}

TEST_CASE("Biot-Savart: the blocked direct sum equals the sum of segment velocities", "[biot_savart]") {
  rotorsim::wake::SegmentSet set;
  std::vector<double> px, py, pz;
  unsigned s = 12345;
  auto rnd = [&] {
    s = s * 1103515245u + 12345u;
    return (s >> 8) / double(1u << 24) - 0.5;
  };
  for (int j = 0; j < 37; ++j)
    set.add(Vector3d(rnd(), rnd(), rnd()), Vector3d(rnd(), rnd(), rnd()), rnd(),
            j % 3 == 0 ? 0.0 : 0.05 + 0.1 * rnd());
  for (int i = 0; i < 21; ++i) px.push_back(rnd()), py.push_back(rnd()), pz.push_back(rnd());
  // a target on an end point and one on a singular segment's line: finite, zero contribution from it
  px.push_back(set.ax[0]), py.push_back(set.ay[0]), pz.push_back(set.az[0]);
  const std::size_t n = px.size();
  std::vector<double> ux(n, 0.0), uy(n, 0.0), uz(n, 0.0);
  rotorsim::wake::addInducedVelocities(set, px.data(), py.data(), pz.data(), n, ux.data(), uy.data(),
                                       uz.data());
  for (std::size_t i = 0; i < n; ++i) {
    Vector3d ref = Vector3d::Zero();
    for (std::size_t j = 0; j < set.size(); ++j)
      ref += segmentVelocity(Vector3d(px[i], py[i], pz[i]), Vector3d(set.ax[j], set.ay[j], set.az[j]),
                             Vector3d(set.bx[j], set.by[j], set.bz[j]), set.gamma[j], set.delta[j]);
    CHECK(std::isfinite(ux[i]));
    CHECK((Vector3d(ux[i], uy[i], uz[i]) - ref).norm() <= 1e-12 * std::max(ref.norm(), 1.0));
  }
}
