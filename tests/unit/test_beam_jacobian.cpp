// The analytic beam Jacobian ∂F/∂X + c ∂F/∂Ẋ against (a) central finite differences of the assembled
// residual, and (b) forward-mode automatic differentiation of the templated element kernel, at random
// states, in a rotating frame, with pretwist, offset centre of mass, follower and distributed loads and
// non-identity rotation references.
// Tolerances: AD is exact, so the two must agree to round-off (1e-10 relative to the largest entry of the
// row); central differences with h = 1e-6 × column scale leave O(h²) truncation and O(ε/h) round-off,
// so they are held to 1e-6 relative.
#include <Eigen/Dense>
// AutoDiff needs Eigen's core first
#include <catch2/catch.hpp>

#include <unsupported/Eigen/AutoDiff>
#include "jacobian_check.hpp"
#include "point_jacobian_check.hpp"

#include "rotorsim/simulation/rotor_builder.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

using rotorsim::test::checkAgainstFiniteDifferences;

namespace {

BladeSpec twistedBlade(int n, int order = 1) {
  Eigen::Matrix<double, 6, 1> k;
  k << 1e6, 5e5, 4e5, 50, 60, 1000;
  SectionStation s =
      diagonalSection(0.0, k, 0.2, Eigen::Vector3d(2e-4, 1e-6, 1e-4), Eigen::Vector2d(0.01, -0.004));
  s.stiffness(0, 4) = s.stiffness(4, 0) = 30.0;  // extension–flap coupling
  s.compliance = s.stiffness.inverse();
  BladeSpec b = uniformBlade(1.0, n, s, 0.1);
  b.twist = {{0.1, 0.2}, {1.1, -0.3}};
  b.order = order;
  // a second, different section toward the tip: properties vary along the span inside the elements
  SectionStation t = s;
  t.r_m = 1.1;
  t.stiffness *= 0.6;
  t.stiffness(3, 3) *= 0.5;
  t.compliance = t.stiffness.inverse();
  t.mass *= 0.8;
  b.sections = {s, t};
  return b;
}

BeamSystem makeSystem(int n, double omega, int order = 1) {
  std::vector<PointLoad> loads{tipLoad({1, 2, 5}, {0.1, 0.3, -0.2}, LoadFrame::B),
                               tipLoad({0, 0, 3}, {0, 1, 0})};
  PointLoad mid = tipLoad({0.5, -1, 2}, {0.2, 0, 0.1}, LoadFrame::B);
  mid.at = PointLoad::At::Station;
  mid.r_m = 0.63;
  loads.push_back(mid);
  DistributedLoad d;
  d.frame = LoadFrame::B;
  d.r_m = {0.1, 1.1};
  d.values = {(Eigen::Matrix<double, 6, 1>() << 0.1, 0.2, 3, 0.05, 0.01, 0).finished(),
              (Eigen::Matrix<double, 6, 1>() << 0.3, -0.2, 5, -0.05, 0.02, 0.01).finished()};
  return BeamSystem(buildBeamModel(twistedBlade(n, order), 0.05), omega, TimeFunction{}, loads, {d});
}

}  // namespace

TEST_CASE("Beam Jacobian = finite differences, steady form (c = 0) in a rotating frame", "[unit]") {
  const int order = GENERATE(1, 2, 4);
  INFO("order " << order);
  BeamSystem sys = makeSystem(order == 1 ? 4 : 2, 12.0, order);
  std::srand(11);
  const Eigen::VectorXd x = 0.4 * Eigen::VectorXd::Random(sys.size());
  checkAgainstFiniteDifferences(sys, x, Eigen::VectorXd::Zero(sys.size()), 0.0);
}

TEST_CASE("Beam Jacobian = finite differences, transient form (c = 3/(2 dt)), rebased references", "[unit]") {
  const int order = GENERATE(1, 3, 6);
  INFO("order " << order);
  BeamSystem sys = makeSystem(order == 1 ? 4 : 2, 12.0, order);
  std::srand(12);
  Eigen::VectorXd x = 0.4 * Eigen::VectorXd::Random(sys.size());
  // move every reference off the identity, as after large rotations
  std::vector<Eigen::VectorXd*> none;
  Eigen::VectorXd big = x;
  for (int i = 0; i < sys.points(); ++i)
    big.segment<3>(BeamSystem::pointState(i, 1)) << 0.8, -0.3 * sys.model().pt[i].element, 0.6;
  big.segment<3>(sys.tipRotation()) << 0.9, -1.0, 0.6;
  sys.rebase(big, none, 0.1);
  REQUIRE(sys.references()[0].isApprox(Eigen::Matrix3d::Identity()) == false);
  const Eigen::VectorXd xd = 2.0 * Eigen::VectorXd::Random(sys.size());
  checkAgainstFiniteDifferences(sys, x, xd, 1500.0);
}

TEST_CASE("Beam point Jacobian = automatic differentiation of the point kernel", "[unit]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 18, 1>>;
  const int order = GENERATE(1, 3, 6);
  const BeamModel m = buildBeamModel(twistedBlade(3, order), 0.05);
  const auto& p = m.pt[static_cast<std::size_t>(m.points() / 2)];
  const Eigen::Matrix3d rbar = rodrigues::rotation<double>(Eigen::Vector3d(0.3, -0.5, 0.2));
  std::srand(5 + order);
  BeamElementStates<double> s;
  s.u = Eigen::Vector3d::Random() * 0.2;
  s.th = Eigen::Vector3d::Random();
  s.F = Eigen::Vector3d::Random() * 10;
  s.M = Eigen::Vector3d::Random();
  s.P = Eigen::Vector3d::Random();
  s.H = Eigen::Vector3d::Random() * 1e-3;
  s.du = Eigen::Vector3d::Random();
  s.dth = Eigen::Vector3d::Random();
  s.dP = Eigen::Vector3d::Random();
  s.dH = Eigen::Vector3d::Random() * 1e-2;
  const double c = 300.0, omega = 15.0;
  // AD seeds: x and ẋ move together as ẋ = c x + const, so dẋ/dx = c for the differential states.
  BeamElementStates<AD> a;
  auto seed = [](const Eigen::Vector3d& v, const Eigen::Vector3d& dv, int off, double cc, Vec3<AD>& out,
                 Vec3<AD>* dout) {
    for (int k = 0; k < 3; ++k) {
      out(k) = AD(v(k), 18, off + k);
      if (dout) {
        (*dout)(k) = AD(dv(k), Eigen::Matrix<double, 18, 1>::Zero());
        (*dout)(k).derivatives()(off + k) = cc;
      }
    }
  };
  seed(s.u, s.du, 0, c, a.u, &a.du);
  seed(s.th, s.dth, 3, c, a.th, &a.dth);
  seed(s.F, s.F, 6, 0, a.F, nullptr);
  seed(s.M, s.M, 9, 0, a.M, nullptr);
  seed(s.P, s.dP, 12, c, a.P, &a.dP);
  seed(s.H, s.dH, 15, c, a.H, &a.dH);
  const auto o = beamPointResidual<AD>(p, rbar, a, omega);
  BeamPointJacobian jac;
  beamPointJacobian(p, rbar, s, omega, c, jac);
  rotorsim::test::checkPointJacobianAgainstAD(o, jac, order, false, true);
}

TEST_CASE("A rigid-body rotation of the undeformed beam gives zero strain residual", "[unit]") {
  // u_i = (R − Δ) r0_i, θ_i = θ_R, F = M = 0: the compatibility rows of interior test functions vanish (to
  // round-off: the weights of the higher orders are not exact binary fractions).
  const int order = GENERATE(1, 2, 5);
  BeamSystem sys(buildBeamModel(twistedBlade(5, order)), 0.0, TimeFunction{}, {}, {});
  const Eigen::Vector3d th(0.4, -0.7, 1.2);
  const Eigen::Matrix3d R = rodrigues::rotation<double>(th);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.size()), r(sys.size());
  const auto& m = sys.model();
  for (int i = 0; i < m.points(); ++i) {
    x.segment<3>(BeamSystem::pointState(i, 0)) = (R - Eigen::Matrix3d::Identity()) * m.pt[i].r0;
    x.segment<3>(BeamSystem::pointState(i, 1)) = th;
  }
  sys.evaluate(0.0, x, Eigen::VectorXd::Zero(sys.size()), 0.0, r, false);
  for (int j = 1; j < m.points(); ++j) {
    INFO("order " << order << " test function " << j);
    CHECK(r.segment<3>(3 * (6 * j + 2)).norm() < 1e-14);
    CHECK(r.segment<3>(3 * (6 * j + 3)).norm() < 1e-14);
  }
}

TEST_CASE("Beam Jacobian = finite differences with the hinge and pitch-link unknowns", "[unit]") {
  // Flap (δ3 = 20°), lag and pitch hinges with springs and dampers, precone, a damped pitch link and
  // cyclic controls: the hub rows (AD of the hinge chain) and the beam rows together.
  CaseSpec c;
  c.rotor.omega_rad_s = 30.0;
  c.rotor.root = RotorSpec::Root::Articulated;
  c.rotor.precone_rad = 0.04;
  HingeSpec f, l, p;
  f.type = HingeSpec::Type::Flap;
  f.radius_m = 0.05;
  f.spring_Nm_per_rad = 3.0;
  f.damper_Nms_per_rad = 0.2;
  f.delta3_rad = 20.0 * M_PI / 180.0;
  l.type = HingeSpec::Type::Lag;
  l.radius_m = 0.07;
  l.damper_Nms_per_rad = 0.5;
  p.type = HingeSpec::Type::Pitch;
  p.radius_m = 0.09;
  p.spring_Nm_per_rad = 1.0;
  c.rotor.hinges = {f, l, p};
  ControlSpec& ctl = c.rotor.control;
  ctl.enabled = true;
  ctl.horn_attach_m = Eigen::Vector3d(0.01, 0.03, 0.005);
  ctl.link_lower_end_m = Eigen::Vector3d(0.1, 0.035, -0.1);
  ctl.link_stiffness_N_m = 5e3;
  ctl.link_damping_Ns_m = 4.0;
  ctl.collective_rad = 0.1;
  ctl.cyclic_cos_rad = 0.03;
  ctl.cyclic_sin_rad = -0.02;
  const int order = GENERATE(1, 4);
  INFO("order " << order);
  c.rotor.blade = twistedBlade(order == 1 ? 4 : 2, order);
  c.rotor.blade.root_radius_m = 0.1;
  const auto rotor = makeRotor(RotorModel::fromCase(c), c.rotor.omega_rad_s);
  BeamSystem& sys = rotor->blade(0);
  std::srand(21);
  Eigen::VectorXd x = 0.3 * Eigen::VectorXd::Random(sys.size());
  const Eigen::VectorXd xd = 2.0 * Eigen::VectorXd::Random(sys.size());
  checkAgainstFiniteDifferences(sys, x, xd, 900.0);
}
