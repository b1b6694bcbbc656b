// No heap allocation inside Newton iterations: residual + Jacobian assembly, KLU refactorization and
// solve, a whole Newton solve, and whole BDF2 steps. Every allocation goes through malloc (Eigen's
// dynamic storage, operator new, the SuiteSparse libraries), so the test interposes malloc/calloc/realloc
// and counts calls while armed. Under AddressSanitizer (which owns malloc) the count is not available and
// the test is skipped.
#include <catch2/catch.hpp>

#include "rotorsim/simulation/rotor_builder.hpp"
#include "rotorsim/time/bdf2.hpp"
#include "rotorsim/time/generalized_alpha.hpp"
#include "rotorsim/time/sdirk.hpp"
#include "support/test_blades.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define ROTORSIM_COUNT_MALLOC 0
#else
#define ROTORSIM_COUNT_MALLOC 1
#include <atomic>
#include <cstddef>
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}
namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_count{0};
}  // namespace
extern "C" {
void* malloc(std::size_t n) {
  if (g_armed) ++g_count;
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  if (g_armed) ++g_count;
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  if (g_armed) ++g_count;
  return __libc_realloc(p, n);
}
}
#endif

using namespace rotorsim;
using namespace rotorsim::testing;

namespace {
template <class F>
long allocationsDuring(F&& f) {
#if ROTORSIM_COUNT_MALLOC
  g_count = 0;
  g_armed = true;
  f();
  g_armed = false;
  return g_count;
#else
  f();
  return 0;
#endif
}
}  // namespace

TEST_CASE("No allocation in residual/Jacobian assembly, Newton iterations and BDF2 steps", "[unit]") {
#if !ROTORSIM_COUNT_MALLOC
  WARN("AddressSanitizer build: allocation counting unavailable, covered by the plain build");
  return;
#else
  PointLoad p = tipLoad({0, 0, 50}, {0, 0, 0});
  p.time_function.type = TimeFunction::Type::Sine;
  p.time_function.omega_rad_s = 20;
  DistributedLoad d;
  d.r_m = {0.0, 1.0};
  d.values.assign(2, Eigen::Matrix<double, 6, 1>::Constant(0.1));
  d.frame = GENERATE(LoadFrame::A, LoadFrame::B);
  PointLoad mid = p;  // a follower load inside an element: rotation interpolated at the station
  mid.at = PointLoad::At::Station;
  mid.r_m = 0.63;
  mid.frame = LoadFrame::B;
  BladeSpec blade = uniformBlade(1.0, 10, seedSection(0.0));
  blade.order = GENERATE(1, 4);  // the seed's element and a higher order
  if (blade.order > 1) blade.elements = 3;
  const bool damped = GENERATE(false, true);  // structural damping: F, M differential, F–M flux blocks
  if (damped) blade.structural_damping.mu_s << 1e-4, 0.0, 0.0, 2e-4, 3e-4, 1e-4;
  INFO("order " << blade.order << (damped ? ", damped" : ""));
  BeamSystem sys(buildBeamModel(blade), 10.0, TimeFunction{}, {p, mid}, {d});
  auto lin = makeKluSolver();
  NewtonSolver newton(sys, *lin, NewtonOptions{});
  Eigen::VectorXd x = sys.undeformedState(0.0), xd = Eigen::VectorXd::Zero(sys.size()), r(sys.size());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.size());
  REQUIRE(solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged);

  CHECK(allocationsDuring([&] { sys.evaluate(0.1, x, xd, 1500.0, r, true); }) == 0);
  lin->factor(sys.jacobian());  // first numeric factorization (KLU allocates its factors here, once)
  Eigen::VectorXd dx(sys.size());
  CHECK(allocationsDuring([&] {
          lin->factor(sys.jacobian());  // refactorization on the same pattern
          lin->solve(r.data(), dx.data());
        }) == 0);
  NewtonResult nr;
  CHECK(allocationsDuring([&] { nr = newton.solve(0.0, x, 0.0, zero); }) == 0);
  CHECK(nr.converged);

  Bdf2Options bo;
  bo.dt = 1e-3;
  bo.t_end = 0.02;
  long in_steps = -1;
  Eigen::VectorXd xt = x;
  // Count allocations from the end of step 1 to the end of the last step.
  integrateBdf2(sys, newton, xt, bo, [&](long n, double, const Eigen::VectorXd&) {
    if (n == 1) {
      g_count = 0;
      g_armed = true;
    }
    if (n == 20) {
      g_armed = false;
      in_steps = g_count;
    }
    return true;
  });
  CHECK(in_steps == 0);
#endif
}

TEST_CASE("No allocation in SDIRK and generalized-alpha steps", "[unit]") {
#if !ROTORSIM_COUNT_MALLOC
  WARN("AddressSanitizer build: allocation counting unavailable, covered by the plain build");
  return;
#else
  PointLoad p = tipLoad({0, 0, 50}, {0, 0, 0});
  p.time_function.type = TimeFunction::Type::Sine;
  p.time_function.omega_rad_s = 20;
  BladeSpec blade = uniformBlade(1.0, 10, seedSection(0.0));
  if (GENERATE(false, true)) blade.structural_damping.mu_s.setConstant(1e-4);  // and structurally damped
  BeamSystem sys(buildBeamModel(blade), 10.0, TimeFunction{}, {p}, {});
  auto lin = makeKluSolver();
  NewtonSolver newton(sys, *lin, NewtonOptions{});
  Eigen::VectorXd x = sys.undeformedState(0.0);
  REQUIRE(solveSteady(sys, newton, 0.0, x, SteadyOptions{}).converged);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.size());
  auto check = [&](TimeIntegrator& st) {
    INFO(st.name());
    st.init(0, x, x, zero);
    REQUIRE(st.step());  // the first factorization (KLU allocates its factors once)
    bool ok = true;
    Eigen::VectorXd xp(sys.size());
    CHECK(allocationsDuring([&] {
            for (int n = 0; n < 10; ++n) {
              st.predict(xp);
              ok = ok && st.step();
            }
          }) == 0);
    CHECK(ok);
  };
  for (bool modified : {false, true}) {
    for (SdirkScheme s :
         {SdirkScheme::Sdirk3, SdirkScheme::Esdirk3, SdirkScheme::Sdirk4, SdirkScheme::Esdirk4}) {
      SdirkStepper st(sys, newton, 1e-3, s, modified);
      check(st);
    }
    GeneralizedAlphaStepper ga(sys, newton, 1e-3, 0.5, modified);
    check(ga);
  }
#endif
}

TEST_CASE("No allocation in the rotor's evaluation with hinges, pitch links and the servo swashplate",
          "[unit]") {
#if !ROTORSIM_COUNT_MALLOC
  WARN("AddressSanitizer build: allocation counting unavailable, covered by the plain build");
  return;
#else
  CaseSpec c;
  c.rotor.blades = 3;
  c.rotor.omega_rad_s = 30.0;
  c.rotor.root = RotorSpec::Root::Articulated;
  HingeSpec f, p;
  f.type = HingeSpec::Type::Flap;
  f.radius_m = 0.05;
  p.type = HingeSpec::Type::Pitch;
  p.radius_m = 0.08;
  p.damper_Nms_per_rad = 0.1;
  c.rotor.hinges = {f, p};
  c.rotor.blade = uniformBlade(0.9, 6, seedSection(0.0), 0.1);
  ControlSpec& ctl = c.rotor.control;
  ctl.enabled = true;
  ctl.horn_attach_m = Eigen::Vector3d(0.0, 0.03, 0.0);
  ctl.link_lower_end_m = Eigen::Vector3d(0.08, 0.03, -0.1);
  ctl.link_stiffness_N_m = 2e4;
  ctl.link_damping_Ns_m = 2.0;
  ctl.mode = ControlSpec::Mode::Swashplate;
  ctl.height_m = 0.002;
  ctl.servos = true;
  ctl.servo_radius_m = 0.12;
  ctl.servo_azimuths_rad = {0.0, 2.0, 4.0};
  ctl.servo_stiffness_N_m = 1e5;
  ctl.servo_damping_Ns_m = 10.0;
  auto rotor = makeRotor(RotorModel::fromCase(c), c.rotor.omega_rad_s);
  Eigen::VectorXd x = rotor->undeformedState(0.0, true), xd = Eigen::VectorXd::Zero(rotor->size());
  Eigen::VectorXd r(rotor->size());
  rotor->evaluate(0.1, x, xd, 1500.0, r, true);
  CHECK(allocationsDuring([&] { rotor->evaluate(0.1, x, xd, 1500.0, r, true); }) == 0);
  CHECK(allocationsDuring([&] { rotor->evaluate(0.1, x, xd, 1500.0, r, false); }) == 0);
#endif
}
