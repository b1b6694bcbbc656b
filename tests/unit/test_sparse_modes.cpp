// The sparse modal solver (shift-invert Arnoldi) against the dense reference on the same pencil. The dense
// eigensolution of T_dd (this mixed pencil is badly scaled: shear stiffness 1e20) is the less accurate of the
// two: Re s of the undamped modes is up to 1e-9 |s| dense, ~1e-13 |s| sparse. Hence eigenvalues to 1e-8
// relative (measured ≤ 2e-9) and shapes (normalised, compared up to a complex factor) to 1e-4 (measured
// ≤ 2.4e-5, a mode 1.4% from its neighbour: the dense eigenvector error is the eigenvalue error over the
// gap), on the Wright blade of the fan plot at every spin rate, an articulated blade with lag damper and
// pitch link (damped, non-symmetric), and the four-blade rotor with servo swashplate (repeated eigenvalues);
// a complex shift for a target frequency; the fallback to dense.
#include <catch2/catch.hpp>
#include <cmath>

#include "rotorsim/assembly/beam_mode_kind.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/solve/modal_analysis.hpp"
#include "steady_rotor.hpp"
#include "support/test_blades.hpp"

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {

/// Dense and sparse modes of sys about x; every sparse mode must match a dense one.
void requireSameModes(DaeSystem& sys, const Eigen::VectorXd& x, int count, double target_hz = 0.0,
                      int expected_count = -1) {
  auto lin = makeKluSolver();
  ModalOptions o;
  o.count = count;
  o.target_hz = target_hz;
  o.solver = ModesSpec::Solver::Dense;
  const ModalResult d = modalAnalysis(sys, *lin, 0.0, x, o);
  o.solver = ModesSpec::Solver::Sparse;
  const ModalResult s = modalAnalysis(sys, *lin, 0.0, x, o);
  REQUIRE(!d.sparse);
  REQUIRE(s.sparse);
  CHECK(s.warnings.empty());
  REQUIRE(s.modes.size() == d.modes.size());
  REQUIRE(static_cast<int>(s.modes.size()) == (expected_count < 0 ? count : expected_count));
  for (std::size_t k = 0; k < s.modes.size(); ++k) {
    const Mode& ms = s.modes[k];
    const Mode& md = d.modes[k];
    const double scale = std::abs(md.eigenvalue);
    INFO("mode " << k + 1 << ": dense " << md.eigenvalue << ", sparse " << ms.eigenvalue);
    CHECK(std::abs(ms.eigenvalue - md.eigenvalue) <= 1e-8 * scale);
    // Shapes of a repeated eigenvalue are any basis of its eigenspace: compare only isolated ones.
    double gap = INFINITY;
    for (std::size_t j = 0; j < d.modes.size(); ++j)
      if (j != k) gap = std::min(gap, std::abs(d.modes[j].eigenvalue - md.eigenvalue));
    if (gap < 1e-6 * scale) continue;
    const std::complex<double> c = md.shape.dot(ms.shape) / md.shape.squaredNorm();  // dᴴ s / dᴴ d
    CHECK((ms.shape - c * md.shape).norm() <= 1e-4 * ms.shape.norm());
    CHECK(std::abs(c - 1.0) <= 1e-4);  // the same normalisation (largest entry 1)
  }
}

std::unique_ptr<BeamSystem> wrightBlade(int n, double omega, Eigen::VectorXd& x) {
  const BladeSpec b = uniformBlade(
      31.623, n, diagonalSection(0, diag6(1e12, 1e20, 1e20, 1e5, 1e8, 1e9), 100.0, Eigen::Vector3d(2, 1, 1)));
  auto sys = std::make_unique<BeamSystem>(buildBeamModel(b), omega, TimeFunction{}, std::vector<PointLoad>{},
                                          std::vector<DistributedLoad>{});
  auto st = solveStatic(*sys);
  REQUIRE(st.result.converged);
  x = st.x;
  return sys;
}

}  // namespace

TEST_CASE("sparse modes equal the dense ones: fan plot of the Wright blade", "[unit]") {
  const CaseSpec c = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/fan_plot_uniform_blade.yaml");
  for (double omega : {0.0, 2.0, 4.0, 8.0, 12.0}) {
    INFO("Omega = " << omega);
    Eigen::VectorXd x;
    auto sys = wrightBlade(c.rotor.blade.elements, omega, x);
    requireSameModes(*sys, x, c.analysis.modes.count);
  }
  Eigen::VectorXd x;
  auto sys = wrightBlade(20, 4.0, x);
  requireSameModes(*sys, x, 16);  // the verification tests' count and mesh
}

TEST_CASE("sparse modes equal the dense ones: articulated blade, lag damper, pitch link", "[unit]") {
  // The seed articulated rotor (flap and lag hinges, lag damper: complex damped modes of a non-symmetric
  // pencil; pitch link) at its spin rate and at half of it (at rest the free flap hinge has no steady
  // state), one blade and all four (each eigenvalue four times).
  CaseSpec c = readCase(std::string(ROTORSIM_SOURCE_DIR) + "/cases/seed_articulated_rotor_vacuum.yaml");
  for (double omega : {c.rotor.omega_rad_s, 0.5 * c.rotor.omega_rad_s}) {
    for (int blades : {1, 4}) {
      INFO("Omega = " << omega << ", " << blades << " blades");
      CaseSpec one = c;
      one.rotor.omega_rad_s = omega;
      one.rotor.blades = blades;
      auto s = rotorsim::test::steadyRotor(one);
      requireSameModes(*s.rotor, s.x, 12);
    }
  }
}

TEST_CASE("sparse modes: complex shift for a target frequency", "[unit]") {
  // σ = i 2π f: the modes nearest the target, against the dense selection of the same ones.
  Eigen::VectorXd x;
  auto sys = wrightBlade(20, 4.0, x);
  for (double f : {1.0, 5.0, 20.0}) {
    INFO("target " << f << " Hz");
    requireSameModes(*sys, x, 6, f);
  }
  // The Jacobian is A again and the solver analysed for it: Newton goes on.
  auto lin = makeKluSolver();
  NewtonSolver newton(*sys, *lin, NewtonOptions{});
  ModalOptions o;
  o.count = 4;
  o.target_hz = 3.0;
  const auto m = modalAnalysis(*sys, *lin, 0.0, x, o);
  REQUIRE(m.sparse);
  for (const Mode& mode : m.modes) CHECK(mode.eigenvalue.imag() >= 0.0);
  CHECK(solveSteady(*sys, newton, 0.0, x, SteadyOptions{}).converged);
}

TEST_CASE("sparse modes fall back to dense on a small system, with a warning", "[unit]") {
  Eigen::VectorXd x;
  auto sys = wrightBlade(2, 4.0, x);
  auto lin = makeKluSolver();
  ModalOptions o;
  o.count = 20;
  const ModalResult r = modalAnalysis(*sys, *lin, 0.0, x, o);
  CHECK(!r.sparse);
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].find("dense") != std::string::npos);
  CHECK(!r.modes.empty());
}
