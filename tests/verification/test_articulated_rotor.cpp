// Articulated rotor and control system against closed forms (../shared/reference §4, §5).
#include <catch2/catch.hpp>

#include <cmath>
#include "steady_rotor.hpp"

#include "rotorsim/assembly/beam_mode_kind.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/solve/modal_analysis.hpp"
#include "rotorsim/time/bdf2.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

/// A very stiff uniform blade (elastic frequencies ≫ Ω) from `root` to R = 1 m on an articulated hub.
CaseSpec rigidBladeRotor(double omega, double root, std::vector<HingeSpec> hinges,
                         const Eigen::Vector3d& inertia, int elements = 10) {
  CaseSpec c;
  c.rotor.blades = 1;
  c.rotor.omega_rad_s = omega;
  c.rotor.root = RotorSpec::Root::Articulated;
  c.rotor.hinges = std::move(hinges);
  c.rotor.blade = uniformBlade(1.0 - root, elements,
                               diagonalSection(0, diag6(1e9, 1e20, 1e20, 1e6, 1e6, 1e6), 1.0, inertia), root);
  return c;
}

HingeSpec hinge(HingeSpec::Type t, double r, double spring = 0.0, double damper = 0.0) {
  HingeSpec h;
  h.type = t;
  h.radius_m = r;
  h.spring_Nm_per_rad = spring;
  h.damper_Nms_per_rad = damper;
  return h;
}

using Steady = rotorsim::test::SteadyRotor;
Steady steady(const CaseSpec& c) { return rotorsim::test::steadyRotor(c); }

std::vector<double> perRev(BeamSystem& sys, const Eigen::VectorXd& x, const char* kind, double omega) {
  auto lin = makeKluSolver();
  std::vector<double> out;
  for (const auto& m : modalAnalysis(sys, *lin, 0.0, x, 12))
    if (std::string(beamModeKind(sys, x, m.shape)) == kind) out.push_back(std::abs(m.eigenvalue) / omega);
  return out;
}

/// |s| of the lowest mode of `kind` (0 if none among the lowest 12).
double lowestFrequency(BeamSystem& sys, const Eigen::VectorXd& x, const char* kind) {
  auto lin = makeKluSolver();
  for (const auto& m : modalAnalysis(sys, *lin, 0.0, x, 12))
    if (std::string(beamModeKind(sys, x, m.shape)) == kind) return std::abs(m.eigenvalue);
  return 0.0;
}

// The rotor of the propeller-moment tests (../shared/reference §5): Ω = 50 rad/s, flap and pitch hinges
// coincident at 0.1 m, horn arm h = 0.03 m along a2 at the hinge radius (so flapping does not stretch the
// link: no kinematic pitch–flap coupling), vertical link k_pl = 2e4 N/m, collective 8°, section inertias
// i22 = 2e-4, i33 = 3e-3 (I_yz = 0).
constexpr double kPropOmega = 50.0, kPropHinge = 0.1, kHornArm = 0.03, kLinkStiffness = 2e4;
constexpr double kI22 = 2e-4, kI33 = 3e-3;

CaseSpec propellerRotor(int elements) {
  CaseSpec c =
      rigidBladeRotor(kPropOmega, kPropHinge,
                      {hinge(HingeSpec::Type::Flap, kPropHinge), hinge(HingeSpec::Type::Pitch, kPropHinge)},
                      Eigen::Vector3d(kI22 + kI33, kI22, kI33), elements);
  ControlSpec& ctl = c.rotor.control;
  ctl.enabled = true;
  ctl.horn_attach_m = Eigen::Vector3d(0, kHornArm, 0);
  ctl.link_lower_end_m = Eigen::Vector3d(kPropHinge, kHornArm, -0.2);
  ctl.link_stiffness_N_m = kLinkStiffness;
  ctl.collective_rad = 8.0 * M_PI / 180.0;
  return c;
}

}  // namespace

TEST_CASE("Articulated rigid blade: flap and lag frequencies vs hinge offset", "[verification]") {
  // ν_β² = 1 + e S_β/I_β, ν_ζ² = e S_β/I_β; uniform blade: 1 + 1.5 e/(1 − e) and 1.5 e/(1 − e) (exact for a
  // rigid blade; the elastic flap frequency here is > 100/rev and the section inertias are 1e-8, so the
  // model error is < 1e-4). Coincident flap and lag hinges at the beam root. Tolerance 0.2%.
  const double omega = 10.0;
  for (double e : {0.0, 0.05, 0.1}) {
    CaseSpec c = rigidBladeRotor(omega, e, {hinge(HingeSpec::Type::Flap, e), hinge(HingeSpec::Type::Lag, e)},
                                 Eigen::Vector3d(2e-8, 1e-8, 1e-8));
    auto s = steady(c);
    BeamSystem& b = s.rotor->blade(0);
    const auto flap = perRev(b, s.x, "flap", omega);
    REQUIRE(!flap.empty());
    INFO("e = " << e << ": flap " << flap[0]);
    CHECK(flap[0] == Approx(std::sqrt(1.0 + 1.5 * e / (1.0 - e))).epsilon(2e-3));
    if (e > 0) {
      const auto lag = perRev(b, s.x, "lag", omega);
      REQUIRE(!lag.empty());
      INFO("lag " << lag[0]);
      CHECK(lag[0] == Approx(std::sqrt(1.5 * e / (1.0 - e))).epsilon(2e-3));
    }
  }
}

TEST_CASE("Articulated rigid blade: time-domain free decay in flap and lag matches the modal result",
          "[verification]") {
  // Started on the mode (x_steady + ε Re x̂), 200 steps per period, 5 periods; BDF2's phase error is
  // ~(ω dt)²/12 ≈ 1e-4: tolerance 0.1% in frequency.
  const double omega = 10.0, e = 0.1;
  CaseSpec c = rigidBladeRotor(omega, e, {hinge(HingeSpec::Type::Flap, e), hinge(HingeSpec::Type::Lag, e)},
                               Eigen::Vector3d(2e-8, 1e-8, 1e-8));
  for (const char* kind : {"flap", "lag"}) {
    auto s = steady(c);
    BeamSystem& b = s.rotor->blade(0);
    auto lin = makeKluSolver();
    const auto modes = modalAnalysis(b, *lin, 0.0, s.x, 12);
    const Mode* mode = nullptr;
    for (const auto& m : modes)
      if (std::string(beamModeKind(b, s.x, m.shape)) == kind) {
        mode = &m;
        break;
      }
    REQUIRE(mode);
    const double w_modal = std::abs(mode->eigenvalue);
    const int slot = std::string(kind) == "flap" ? 0 : 1;
    const Eigen::VectorXd shape = mode->shape.real();
    Eigen::VectorXd x = s.x + (0.01 / std::abs(shape(b.hingeAngles() + slot))) * shape;
    NewtonSolver newton(*s.rotor, *lin, NewtonOptions{});
    Bdf2Options bo;
    bo.dt = 2 * M_PI / w_modal / 200;
    bo.t_end = 5 * 2 * M_PI / w_modal;
    std::vector<double> t, q;
    const double q0 = s.x(b.hingeAngles() + slot);
    REQUIRE(integrateBdf2(*s.rotor, newton, x, bo, [&](long, double tt, const Eigen::VectorXd& xs) {
              t.push_back(tt);
              q.push_back(xs(b.hingeAngles() + slot) - q0);
              return true;
            }).completed);
    std::vector<double> up;
    for (std::size_t k = 1; k < q.size(); ++k)
      if (q[k - 1] < 0 && q[k] >= 0)
        up.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-q[k - 1]) / (q[k] - q[k - 1]));
    REQUIRE(up.size() >= 3);
    const double w_meas = 2 * M_PI * double(up.size() - 1) / (up.back() - up.front());
    INFO(kind << ": free decay " << w_meas << " rad/s, modal " << w_modal);
    CHECK(w_meas == Approx(w_modal).epsilon(1e-3));
  }
}

TEST_CASE("Propeller moment, static pitch-link load and feathering frequency of a stiff blade in vacuum",
          "[verification]") {
  // ../shared/reference §5 on propellerRotor() with a torsionally very stiff blade:
  //   M_prop = −Ω² (I_y − I_z) sin θ cos θ,  link load = feathering moment / h,
  //   ω_θ² = [K_θ + Ω² (I_y − I_z) cos 2θ] / (I_y + I_z), K_θ = k_pl h².
  // Rigid-blade formulas: the stiff blade's elastic twist is < 1e-5 rad, so 0.2% (static) and 0.5% (ω_θ,
  // whose mode also carries the link's small geometric stiffness T/l) are generous.
  const double omega = kPropOmega, e = kPropHinge, h = kHornArm, k_pl = kLinkStiffness;
  const CaseSpec c = propellerRotor(10);
  const ControlSpec& ctl = c.rotor.control;
  auto s = steady(c);
  BeamSystem& b = s.rotor->blade(0);
  const double L = 1.0 - e, Iy = kI33 * L, Iz = kI22 * L;
  const double theta = s.x(b.hingeAngles() + 1);  // pitch slot
  const auto st = b.rootState(0.0, s.x, Eigen::VectorXd::Zero(b.size()));
  const double m_prop = -omega * omega * (Iy - Iz) * std::sin(theta) * std::cos(theta);
  INFO("pitch " << theta * 180 / M_PI << " deg, moment about the pitch bearing " << st.moment_about_hinge(1)
                << ", propeller " << m_prop << ", link force " << s.x(b.linkTension()));
  CHECK(st.moment_about_hinge(1) == Approx(m_prop).epsilon(2e-3));
  // The link balances it: a link force T (tension positive) on the horn, rotated by θ, has the moment
  // −T h cos θ about the pitch axis (vertical link, to first order in the link's tilt), so T h cos θ = M.
  CHECK(s.x(b.linkTension()) * h * std::cos(theta) == Approx(m_prop).epsilon(2e-3));
  CHECK(s.x(b.linkTension()) < 0.0);  // compression holds the nose up
  CHECK(theta < ctl.collective_rad);  // nose-down propeller moment, elastic link
  const double w_theta = lowestFrequency(b, s.x, "torsion");
  const double w_exact =
      std::sqrt((k_pl * h * h + omega * omega * (Iy - Iz) * std::cos(2 * theta)) / (Iy + Iz));
  INFO("feathering " << w_theta << " rad/s, formula " << w_exact);
  CHECK(w_theta == Approx(w_exact).epsilon(5e-3));
}

TEST_CASE("Pitch-horn arm x link force equals the feathering moment at every step", "[verification]") {
  // The seed's articulated rotor with cyclic pitch: the blade's moment about the pitch bearing and the
  // moment of the link force about it cancel to Newton tolerance (scaled residual 1e-10 × F_ref L).
  CaseSpec c = rigidBladeRotor(199.38, 0.08,
                               {hinge(HingeSpec::Type::Flap, 0.06), hinge(HingeSpec::Type::Lag, 0.06, 0, 1.0),
                                hinge(HingeSpec::Type::Pitch, 0.07)},
                               Eigen::Vector3d(5.76e-5, 3.6e-6, 5.4e-5));
  c.rotor.blade = uniformBlade(
      1.129 - 0.08, 10,
      diagonalSection(0, diag6(3e6, 1e20, 1e20, 15, 20, 400), 0.4, Eigen::Vector3d(5.76e-5, 3.6e-6, 5.4e-5)),
      0.08);
  ControlSpec& ctl = c.rotor.control;
  ctl.enabled = true;
  ctl.horn_attach_m = Eigen::Vector3d(0, 0.03, 0);
  ctl.link_lower_end_m = Eigen::Vector3d(0.07, 0.03, -0.10);
  ctl.link_stiffness_N_m = 2e5;
  ctl.collective_rad = 1.3 * M_PI / 180;
  ctl.cyclic_cos_rad = 1.0 * M_PI / 180;
  ctl.cyclic_sin_rad = -0.5 * M_PI / 180;
  auto s = steady(c);
  BeamSystem& b = s.rotor->blade(0);
  auto lin = makeKluSolver();
  NewtonSolver newton(*s.rotor, *lin, NewtonOptions{});
  Bdf2Options bo;
  bo.dt = 2 * M_PI / 199.38 / 120;
  bo.t_end = 120 * bo.dt;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(b.size());
  double worst = 0, scale = 0;
  REQUIRE(integrateBdf2(*s.rotor, newton, s.x, bo, [&](long, double t, const Eigen::VectorXd& xs) {
            const auto st = b.rootState(t, xs, zero);
            const auto& a = *b.articulatedRoot();
            // moment of the link force about the pitch bearing's current axis
            std::array<double, 3> q{xs(b.hingeAngles()), xs(b.hingeAngles() + 1), xs(b.hingeAngles() + 2)};
            const auto pose = hingePose<double>(a.hinges, a.n_hinges, q);
            const double m_link = pose.w[3].dot((st.r_P - pose.c[3]).cross(st.f_link));
            worst = std::max(worst, std::abs(st.moment_about_hinge(2) + m_link));
            scale = std::max(scale, std::abs(m_link));
            return true;
          }).completed);
  INFO("largest imbalance " << worst << " N m against moments up to " << scale);
  CHECK(scale > 1e-3);
  CHECK(worst <= 1e-8 * std::max(1.0, scale));
}

TEST_CASE("Blade m's histories equal blade 1's shifted by 2 pi (m-1)/N in a steady condition",
          "[verification]") {
  // 4-blade articulated rotor under an azimuth-dependent prescribed airload f3 = 2(1 + 0.5 cos ψ + 0.3 sin
  // 2ψ) N/m, heavily damped flap and lag hinges (flap ζ ≈ 0.35, lag ζ ≈ 0.45: the start-up transient falls
  // below 1e-6 of its size in the 8 revolutions before the comparison), 72 steps per revolution so the
  // blades are 18 steps apart: compared on the last revolution to 1e-5 of the flap amplitude.
  const double omega = 20.0;
  CaseSpec c = rigidBladeRotor(
      omega, 0.05, {hinge(HingeSpec::Type::Flap, 0.05, 0, 4.0), hinge(HingeSpec::Type::Lag, 0.05, 0, 1.5)},
      Eigen::Vector3d(2e-4, 1e-4, 1e-4), 6);
  c.rotor.blades = 4;
  DistributedLoad d;
  d.r_m = {0.05, 1.0};
  for (int k = 0; k < 24; ++k) d.psi_rad.push_back(2 * M_PI * k / 24);
  for (int ir = 0; ir < 2; ++ir)
    for (double p : d.psi_rad) {
      Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
      v(2) = 2.0 * (1 + 0.5 * std::cos(p) + 0.3 * std::sin(2 * p));
      d.values.push_back(v);
    }
  c.distributed_loads = {d};
  auto s = steady(c);
  auto lin = makeKluSolver();
  NewtonSolver newton(*s.rotor, *lin, NewtonOptions{});
  const int spr = 72;
  Bdf2Options bo;
  bo.dt = 2 * M_PI / omega / spr;
  bo.t_end = 9 * spr * bo.dt;
  std::vector<std::array<double, 4>> flap;
  REQUIRE(integrateBdf2(*s.rotor, newton, s.x, bo, [&](long n, double, const Eigen::VectorXd& xs) {
            if (n > 7 * spr) {
              std::array<double, 4> f;
              for (int m = 0; m < 4; ++m) f[m] = xs(s.rotor->offset(m) + s.rotor->blade(m).hingeAngles());
              flap.push_back(f);
            }
            return true;
          }).completed);
  double amp = 0, worst = 0;
  for (const auto& f : flap) amp = std::max(amp, std::abs(f[0]));
  for (std::size_t k = 0; k + spr < flap.size(); ++k)
    for (int m = 1; m < 4; ++m) worst = std::max(worst, std::abs(flap[k][m] - flap[k + m * spr / 4][0]));
  INFO("flap amplitude " << amp << " rad, largest mismatch " << worst);
  CHECK(amp > 1e-3);
  CHECK(worst < 1e-5 * amp);  // observed 3e-7
}

TEST_CASE("Propeller moment and feathering frequency of a torsionally elastic blade", "[verification]") {
  // Same rotor as the stiff-blade case but GJ = 5 N m² (the blade's own torsion stiffness GJ/L ≈ 5.6 N m/rad
  // is comparable to the link's K_θ = k_pl h² = 18 N m/rad). Derivation (uniform blade, ψ(x) the total
  // pitch, Δi = i33 − i22, θ0 the steady root pitch, x from the beam root):
  //   statics: the feathering moment at the pitch bearing is the span integral of the local propeller
  //            moment, M = −Ω² Δi ∫ sin ψ cos ψ dx, with ψ(x) the computed elastic pitch (equilibrium);
  //   dynamics: i11 ψ̈ − GJ ψ'' + Ω² Δi cos 2θ0 ψ = 0, ψ'(L) = 0, GJ ψ'(0) = K_θ ψ(0) (root spring):
  //            ψ = cos k(L − x), k tan kL = K_θ/GJ, ω² = (GJ k² + Ω² Δi cos 2θ0)/i11.
  // Tolerance 0.5%: 20 elements (midpoint quadrature of the moment O(h²) ≈ 1e-3) and the link's tilt.
  const double omega = kPropOmega, e = kPropHinge, h = kHornArm, k_pl = kLinkStiffness, gj = 5.0;
  const double i11 = kI22 + kI33, dI = kI33 - kI22;
  CaseSpec c = propellerRotor(20);
  c.rotor.blade.sections[0].compliance(3, 3) = c.rotor.blade.sections[1].compliance(3, 3) = 1.0 / gj;
  c.rotor.blade.sections[0].stiffness(3, 3) = c.rotor.blade.sections[1].stiffness(3, 3) = gj;
  auto s = steady(c);
  BeamSystem& b = s.rotor->blade(0);
  double m_int = 0;
  for (int i = 0; i < b.points(); ++i) {
    const Eigen::Matrix3d R = b.pointRotation(s.x, i);
    const double psi = std::atan2(R(2, 1), R(1, 1));
    m_int += -omega * omega * dI * std::sin(psi) * std::cos(psi) * b.model().pt[i].length;
  }
  const auto st = b.rootState(0.0, s.x, Eigen::VectorXd::Zero(b.size()));
  const double theta_root = s.x(b.hingeAngles() + 1);
  const double tip_pitch = std::atan2(b.tipRotationMatrix(s.x)(2, 1), b.tipRotationMatrix(s.x)(1, 1));
  INFO("root pitch " << theta_root * 180 / M_PI << " deg, tip pitch " << tip_pitch * 180 / M_PI
                     << " deg; feathering moment " << st.moment_about_hinge(1) << " vs integral " << m_int);
  CHECK(tip_pitch < theta_root);  // the propeller moment twists the elastic blade nose down outboard
  CHECK(st.moment_about_hinge(1) == Approx(m_int).epsilon(5e-3));
  CHECK(s.x(b.linkTension()) * h * std::cos(theta_root) == Approx(st.moment_about_hinge(1)).epsilon(5e-3));
  // feathering/torsion frequency
  const double L = 1.0 - e, kth = k_pl * h * h, ratio = kth / gj;
  double lo = 1e-9, hi = M_PI / (2 * L) - 1e-12;  // k tan kL − ratio is increasing on (0, π/2L)
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mid * std::tan(mid * L) > ratio ? hi : lo) = mid;
  }
  const double k = 0.5 * (lo + hi);
  const double w_exact = std::sqrt((gj * k * k + omega * omega * dI * std::cos(2 * theta_root)) / i11);
  const double w = lowestFrequency(b, s.x, "torsion");
  INFO("elastic feathering " << w << " rad/s, derived " << w_exact);
  CHECK(w == Approx(w_exact).epsilon(5e-3));
}
