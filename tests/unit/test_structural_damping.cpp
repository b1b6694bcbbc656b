// Structural damping of the beam (Kelvin–Voigt, stiffness proportional; docs/theory.md "Structural damping"):
// the analytic Jacobian ∂F/∂X + c ∂F/∂Ẋ with damping on against central finite differences of the assembled
// residual (scalar and 6-vector μ, orders 1 and 4, c = 0 and c ≠ 0) and against automatic differentiation of
// the point kernel; the damping map D S; the differential mask; the case keys and their errors.
// Tolerances as in test_beam_jacobian.cpp: central differences (h = 1e-6 × column scale) to 1e-6 relative
// to the row's largest entry, AD to round-off (1e-10).
#include <Eigen/Dense>
// AutoDiff needs Eigen's core first
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unsupported/Eigen/AutoDiff>
#include "jacobian_check.hpp"
#include "point_jacobian_check.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/run_case.hpp"
#include "rotorsim/simulation/rotor_builder.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;
using Catch::Matchers::Contains;

using rotorsim::test::checkAgainstFiniteDifferences;

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

/// A twisted blade with extension–flap coupling (a non-diagonal K) and properties varying along the span.
BladeSpec dampedBlade(int n, int order, const Vec6& mu) {
  SectionStation s = diagonalSection(0.0, diag6(1e6, 5e5, 4e5, 50, 60, 1000), 0.2,
                                     Eigen::Vector3d(2e-4, 1e-6, 1e-4), Eigen::Vector2d(0.01, -0.004));
  s.stiffness(0, 4) = s.stiffness(4, 0) = 30.0;
  s.compliance = s.stiffness.inverse();
  BladeSpec b = uniformBlade(1.0, n, s, 0.1);
  b.twist = {{0.1, 0.2}, {1.1, -0.3}};
  b.order = order;
  SectionStation t = s;
  t.r_m = 1.1;
  t.stiffness *= 0.6;
  t.stiffness(3, 3) *= 0.5;
  t.compliance = t.stiffness.inverse();
  t.mass *= 0.8;
  b.sections = {s, t};
  b.structural_damping.mu_s = mu;
  return b;
}

BeamSystem dampedSystem(int order, const Vec6& mu) {
  std::vector<PointLoad> loads{tipLoad({1, 2, 5}, {0.1, 0.3, -0.2}, LoadFrame::B)};
  DistributedLoad d;
  d.frame = LoadFrame::B;
  d.r_m = {0.1, 1.1};
  d.values = {(Vec6() << 0.1, 0.2, 3, 0.05, 0.01, 0).finished(),
              (Vec6() << 0.3, -0.2, 5, -0.05, 0.02, 0.01).finished()};
  return BeamSystem(buildBeamModel(dampedBlade(order == 1 ? 4 : 2, order, mu), 0.05), 12.0, TimeFunction{},
                    loads, {d});
}

const Vec6 kScalarMu = Vec6::Constant(2e-3);
const Vec6 kVectorMu = (Vec6() << 1e-3, 0.0, 3e-3, 2e-3, 5e-4, 4e-3).finished();

}  // namespace

TEST_CASE("Damped beam Jacobian = finite differences (scalar and 6-vector mu, orders 1 and 4)", "[unit]") {
  const int order = GENERATE(1, 4);
  const bool vector_mu = GENERATE(false, true);
  const double c = GENERATE(0.0, 1500.0);
  INFO("order " << order << (vector_mu ? " 6-vector mu" : " scalar mu") << " c " << c);
  BeamSystem sys = dampedSystem(order, vector_mu ? kVectorMu : kScalarMu);
  REQUIRE(sys.model().damped);
  std::srand(21 + order);
  const Eigen::VectorXd x = 0.4 * Eigen::VectorXd::Random(sys.size());
  // rates of F, M large enough that the viscous part matters: μ Ḟ ~ F
  const Eigen::VectorXd xd = 300.0 * Eigen::VectorXd::Random(sys.size());
  checkAgainstFiniteDifferences(sys, x, xd, c);
}

TEST_CASE("Damped beam point Jacobian = automatic differentiation of the point kernel", "[unit]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 18, 1>>;
  const int order = GENERATE(1, 4);
  const BeamModel m = buildBeamModel(dampedBlade(2, order, kVectorMu), 0.05);
  const auto& p = m.pt[static_cast<std::size_t>(m.points() / 2)];
  REQUIRE(p.damped);
  const Eigen::Matrix3d rbar = rodrigues::rotation<double>(Eigen::Vector3d(0.3, -0.5, 0.2));
  std::srand(7 + order);
  BeamElementStates<double> s;
  s.u = Eigen::Vector3d::Random() * 0.2;
  s.th = Eigen::Vector3d::Random();
  s.F = Eigen::Vector3d::Random() * 10;
  s.M = Eigen::Vector3d::Random();
  s.P = Eigen::Vector3d::Random();
  s.H = Eigen::Vector3d::Random() * 1e-3;
  s.du = Eigen::Vector3d::Random();
  s.dth = Eigen::Vector3d::Random();
  s.dF = Eigen::Vector3d::Random() * 3e3;
  s.dM = Eigen::Vector3d::Random() * 3e2;
  s.dP = Eigen::Vector3d::Random();
  s.dH = Eigen::Vector3d::Random() * 1e-2;
  const double c = 300.0, omega = 15.0;
  // seeds: ẋ = c x + const for every differential state (F, M included where damped)
  BeamElementStates<AD> a;
  auto seed = [&](const Eigen::Vector3d& v, const Eigen::Vector3d& dv, int off, Vec3<AD>& out,
                  Vec3<AD>& dout) {
    for (int k = 0; k < 3; ++k) {
      out(k) = AD(v(k), 18, off + k);
      dout(k) = AD(dv(k), Eigen::Matrix<double, 18, 1>::Zero());
      dout(k).derivatives()(off + k) = c;
    }
  };
  seed(s.u, s.du, 0, a.u, a.du);
  seed(s.th, s.dth, 3, a.th, a.dth);
  seed(s.F, s.dF, 6, a.F, a.dF);
  seed(s.M, s.dM, 9, a.M, a.dM);
  seed(s.P, s.dP, 12, a.P, a.dP);
  seed(s.H, s.dH, 15, a.H, a.dH);
  const auto o = beamPointResidual<AD>(p, rbar, a, omega);
  BeamPointJacobian jac;
  beamPointJacobian(p, rbar, s, omega, c, jac);
  rotorsim::test::checkPointJacobianAgainstAD(o, jac, order, true, false);
}

TEST_CASE("Damping map D S and the differential mask", "[unit]") {
  // diagonal K: D S = diag(μ); scalar μ: μ I exactly; coupled K: D S = diag(√μ) K diag(√μ) S
  const Matrix6d Sd = diag6(1e-6, 1e-20, 1e-20, 0.02, 0.02, 1e-3).asDiagonal();
  CHECK((dampingMap(kVectorMu, Sd) - Matrix6d(kVectorMu.asDiagonal())).cwiseAbs().maxCoeff() <= 1e-18);
  CHECK(dampingMap(kScalarMu, Sd) == Matrix6d(kScalarMu(0) * Matrix6d::Identity()));
  const BeamModel m = buildBeamModel(dampedBlade(2, 2, kVectorMu));
  const auto& p = m.pt[1];
  const Matrix6d K = p.S.inverse();
  const Vec6 r = kVectorMu.cwiseSqrt();
  const Matrix6d expect = r.asDiagonal() * K * r.asDiagonal() * p.S;
  CHECK((p.DS - expect).cwiseAbs().maxCoeff() <= 1e-12 * expect.cwiseAbs().maxCoeff());
  // the dissipation ε̇ᵀ D ε̇ = ε̇ᵀ (D S) K ε̇ ≥ 0: D = DS K is symmetric positive semi-definite
  const Matrix6d D = p.DS * K;
  CHECK((D - D.transpose()).cwiseAbs().maxCoeff() <= 1e-10 * D.cwiseAbs().maxCoeff());
  CHECK(Eigen::SelfAdjointEigenSolver<Matrix6d>(0.5 * (D + D.transpose())).eigenvalues().minCoeff() >=
        -1e-10 * D.cwiseAbs().maxCoeff());

  // F, M are differential exactly where D S has a nonzero column (μ_shear2 = 0 with diagonal K: F2 stays
  // algebraic); undamped: neither F nor M
  Vec6 mu = kVectorMu;
  BladeSpec b = uniformBlade(1.0, 3, seedSection(0.0));
  b.structural_damping.mu_s = mu;
  BeamSystem damped(buildBeamModel(b), 0.0, TimeFunction{}, {}, {});
  b.structural_damping.mu_s.setZero();
  BeamSystem plain(buildBeamModel(b), 0.0, TimeFunction{}, {}, {});
  CHECK_FALSE(plain.model().damped);
  for (int k = 0; k < damped.points(); ++k)
    for (int j = 0; j < 6; ++j) {
      const int i = BeamSystem::pointState(k, 2) + j;
      CHECK(damped.differentialMask()(i) == (mu(j) != 0.0 ? 1.0 : 0.0));
      CHECK(plain.differentialMask()(i) == 0.0);
    }
  // and the same Jacobian pattern size as before plus the F–M flux blocks only when damped
  CHECK(damped.jacobian().values().size() > plain.jacobian().values().size());
}

namespace {

const std::string kCase =
    "schema_version: 1\n"                                                    // 1
    "analysis:\n"                                                            // 2
    "  type: modes\n"                                                        // 3
    "rotor:\n"                                                               // 4
    "  omega_rad_s: 10.0\n"                                                  // 5
    "  blade:\n"                                                             // 6
    "    length_m: 1.0\n"                                                    // 7
    "    sections:\n"                                                        // 8
    "      - r_m: 0.0\n"                                                     // 9
    "        stiffness_diag: [1.0e6, 1.0e20, 1.0e20, 50.0, 50.0, 1000.0]\n"  // 10
    "        mass_per_length_kg_m: 0.2\n"                                    // 11
    "        inertia_diag: [1.0e-4, 1.0e-6, 1.0e-4]\n"                       // 12
    "    structural_damping:\n";                                             // 13

CaseSpec withDamping(const std::string& lines) { return readCaseText(kCase + lines, "d.yaml"); }

InputError errorOf(const std::string& lines) {
  try {
    withDamping(lines);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError was thrown");
  throw std::logic_error("unreachable");
}

void checkError(const InputError& e, int line, const std::string& key, const std::string& message_part,
                const std::string& expected_part) {
  INFO(e.what());
  CHECK(e.file() == "d.yaml");
  CHECK(e.line() == line);
  CHECK(e.key() == key);
  CHECK_THAT(e.message(), Contains(message_part));
  CHECK_THAT(e.expected(), Contains(expected_part));
}

}  // namespace

TEST_CASE("case reader: rotor.blade.structural_damping", "[unit]") {
  using T = StructuralDampingSpec::Target;
  const std::string k = "rotor.blade.structural_damping";
  SECTION("no key: undamped") {
    const CaseSpec c = readCaseText(kCase.substr(0, kCase.rfind("    structural_damping")), "d.yaml");
    CHECK_FALSE(c.rotor.blade.structural_damping.damped());
    CHECK(c.rotor.blade.structural_damping.target == T::None);
  }
  SECTION("scalar mu") {
    const auto d = withDamping("      stiffness_proportional_s: 1.0e-4\n").rotor.blade.structural_damping;
    CHECK(d.mu_s == Vec6::Constant(1e-4));
    CHECK(d.target == T::None);
    CHECK(d.resolved);
  }
  SECTION("6-vector mu") {
    const auto d = withDamping("      stiffness_proportional_s: [1.0e-4, 0, 0, 2.0e-4, 3.0e-4, 4.0e-4]\n")
                       .rotor.blade.structural_damping;
    CHECK(d.mu_s == (Vec6() << 1e-4, 0, 0, 2e-4, 3e-4, 4e-4).finished());
  }
  SECTION("modal target at a frequency: mu = 2 zeta / omega") {
    const auto d =
        withDamping("      damping_ratio: 0.01\n      frequency_hz: 12.0\n").rotor.blade.structural_damping;
    CHECK(d.target == T::Frequency);
    CHECK(d.mu_s == Vec6::Constant(2.0 * 0.01 / (2.0 * std::numbers::pi * 12.0)));
    CHECK(d.resolved);
  }
  SECTION("modal target on a mode: resolved later") {
    const auto d = withDamping("      damping_ratio: 0.02\n      mode: 2\n").rotor.blade.structural_damping;
    CHECK(d.target == T::Mode);
    CHECK(d.mode == 2);
    CHECK(d.damping_ratio == 0.02);
    CHECK_FALSE(d.resolved);
  }
  SECTION("negative mu") {
    checkError(errorOf("      stiffness_proportional_s: -1.0e-4\n"), 14, k + ".stiffness_proportional_s",
               "out of range: -1.0e-4", "a number >= 0");
    checkError(errorOf("      stiffness_proportional_s: [1, 1, 1, -1, 1, 1]\n"), 14,
               k + ".stiffness_proportional_s[3]", "out of range: -1", "a number >= 0");
    checkError(errorOf("      stiffness_proportional_s: [1, 1]\n"), 14, k + ".stiffness_proportional_s",
               "wrong length", "a list of 6 numbers");
  }
  SECTION("damping ratio outside [0, 1)") {
    checkError(errorOf("      damping_ratio: 1.0\n      mode: 1\n"), 14, k + ".damping_ratio",
               "out of range: 1.0", "a number in [0, 1)");
    checkError(errorOf("      damping_ratio: -0.1\n      mode: 1\n"), 14, k + ".damping_ratio",
               "out of range: -0.1", "a number in [0, 1)");
  }
  SECTION("mode < 1") {
    checkError(errorOf("      damping_ratio: 0.02\n      mode: 0\n"), 15, k + ".mode", "out of range: 0",
               "an integer >= 1");
  }
  SECTION("both forms") {
    checkError(errorOf("      stiffness_proportional_s: 1.0e-4\n      damping_ratio: 0.02\n      mode: 1\n"),
               15, k + ".damping_ratio", "two damping forms given",
               "exactly one of stiffness_proportional_s");
    checkError(errorOf("      damping_ratio: 0.02\n      mode: 1\n      frequency_hz: 3.0\n"), 16,
               k + ".frequency_hz", "give either mode or frequency_hz", "exactly one of mode");
  }
  SECTION("a target without a ratio, a ratio without a target") {
    checkError(errorOf("      mode: 1\n"), 14, k + ".damping_ratio", "missing required key 'damping_ratio'",
               "exactly one of");
    checkError(errorOf("      damping_ratio: 0.02\n"), 14, k + ".mode", "missing the target", "one of mode");
  }
}

TEST_CASE("A modal damping target resolves before the run; run.yaml echoes the mu found", "[unit]") {
  const CaseSpec c = withDamping("      damping_ratio: 0.02\n      mode: 1\n");
  const std::string out = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/structural_damping_modes";
  std::filesystem::remove_all(out);
  const RunSummary sum = runCase(c, out);
  REQUIRE(sum.ok);
  std::ifstream y(out + "/run.yaml");
  std::stringstream ss;
  ss << y.rdbuf();
  const std::string text = ss.str();
  CHECK_THAT(text, Contains("target: mode"));
  const std::size_t at = text.find("stiffness_proportional_s: [");
  REQUIRE(at != std::string::npos);
  const double mu = std::stod(text.substr(at + std::string("stiffness_proportional_s: [").size()));
  CHECK(mu > 0.0);
  // modes.csv: mode 1 has the damping ratio asked for (to the secant's 1e-6 and the file's 12 digits)
  std::ifstream m(out + "/modes.csv");
  std::string header, row;
  std::getline(m, header);
  while (!header.empty() && header[0] == '#') std::getline(m, header);
  std::getline(m, row);
  INFO(header << "\n" << row);
  std::vector<std::string> h, v;
  std::stringstream hs(header), rs(row);
  for (std::string f; std::getline(hs, f, ',');) h.push_back(f);
  for (std::string f; std::getline(rs, f, ',');) v.push_back(f);
  const auto col = std::find(h.begin(), h.end(), "damping_ratio") - h.begin();
  REQUIRE(col < static_cast<long>(v.size()));
  CHECK(std::abs(std::stod(v[static_cast<std::size_t>(col)]) - 0.02) <= 1e-6 * 0.02);
}

TEST_CASE("RotorModel::resolve checks the structural damping of a model built in code", "[unit]") {
  RotorModel m;
  m.rotor.blade = uniformBlade(1.0, 3, seedSection(0.0));
  m.rotor.blade.structural_damping.mu_s(3) = -1e-4;
  CHECK_THROWS_WITH(m.resolve(), Contains("rotor.blade.structural_damping.stiffness_proportional_s"));
  m.rotor.blade.structural_damping = StructuralDampingSpec{};
  m.rotor.blade.structural_damping.target = StructuralDampingSpec::Target::Mode;
  m.rotor.blade.structural_damping.damping_ratio = 0.02;
  CHECK_THROWS_WITH(m.resolve(), Contains("rotor.blade.structural_damping.mode"));
  m.rotor.blade.structural_damping.mode = 1;
  m.rotor.blade.structural_damping.damping_ratio = 1.0;
  CHECK_THROWS_WITH(m.resolve(), Contains("rotor.blade.structural_damping.damping_ratio"));
  m.rotor.blade.structural_damping.damping_ratio = 0.02;
  CHECK_NOTHROW(m.resolve());
}
