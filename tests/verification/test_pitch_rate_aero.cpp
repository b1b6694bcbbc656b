// Quasi-steady pitch-rate airloads (aero.pitch_rate_terms; Theodorsen with C(k) = 1, no accelerations):
// the section formulas against the theory's coefficients, and the aerodynamic damping of the feathering
// mode of a rotor blade in hover against its closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "rotorsim/aero/lifting_line_section.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/csv_table.hpp"
#include "rotorsim/io/run_case.hpp"

#ifndef ROTORSIM_TEST_OUTPUT_DIR
#define ROTORSIM_TEST_OUTPUT_DIR "."
#endif

using namespace rotorsim;

TEST_CASE("section airloads: pitch-rate lift and moment follow quasi-steady thin-airfoil theory",
          "[verification]") {
  // Linear airfoil a = 2π, no drag; U = 100 m/s at α = 4°, c = 0.2 m, y_ac = 0.01 m, q = 3 rad/s (qc/U =
  // 6e-3).
  const double a = 2 * M_PI, rho = 1.2, c = 0.2, yac = 0.01, U = 100.0, al = 4.0 * M_PI / 180, q = 3.0;
  const Eigen::Vector3d w(5.0, -U * std::cos(al), U * std::sin(al));
  const auto lin = [&](double alpha, double, double& cl, double& cd, double& cm) {
    cl = a * alpha;
    cd = 0.0;
    cm = -0.02;
  };
  const SectionAirloads s0 = sectionAirloads(w, rho, 340.0, c, yac, 1.0, lin);
  const SectionAirloads s1 = sectionAirloads(w, rho, 340.0, c, yac, 1.0, lin, q);
  const double qd = 0.5 * rho * U * U * c, qcU = q * c / U;
  // circulatory: α at the 3/4-chord point, which is c/2 − y_ac behind the pitch axis
  CHECK(s1.alpha - s0.alpha == Approx(q * (0.5 * c - yac) / U).epsilon(1e-12));
  CHECK(s1.lift - s0.lift == Approx(qd * a * q * (0.5 * c - yac) / U).epsilon(1e-12));
  // moment about the aerodynamic centre: Δc_m = −(π/4) qc/U
  CHECK(s1.cm - s0.cm == Approx(-0.25 * M_PI * qcU).epsilon(1e-12));
  // non-circulatory normal force (π/2)(qc/U) q_dyn along B3
  const Eigen::Vector3d df = s1.force_B - s0.force_B;
  const Eigen::Vector3d l(0.0, w(2) / U, -w(1) / U);
  const Eigen::Vector3d circ = (s1.lift - s0.lift) * l;
  CHECK((df - circ - Eigen::Vector3d(0, 0, qd * 0.5 * M_PI * qcU)).norm() < 1e-9 * qd);
  // reverse flow: no pitch-rate terms (the theory is for the leading edge first)
  const Eigen::Vector3d wr(0.0, U * std::cos(al), U * std::sin(al));
  const SectionAirloads r0 = sectionAirloads(wr, rho, 340.0, c, yac, 1.0, lin);
  const SectionAirloads r1 = sectionAirloads(wr, rho, 340.0, c, yac, 1.0, lin, q);
  CHECK((r1.force_B - r0.force_B).norm() == 0.0);
  CHECK(r1.cm == r0.cm);
}

TEST_CASE("hover: the feathering mode's aerodynamic damping equals the pitch-rate theory's",
          "[verification]") {
  // A torsionally rigid blade on a pitch bearing (no flap or lag hinge, flap-stiff), pitch link spring only,
  // zero pitch in hover with no inflow: the section speed is Ωr and the only pitching moment from feathering
  // is the pitch-rate moment about the reference line (ac on it, y_ac = 0):
  //   M' = ½ρ(Ωr)²c²·(−π/4)(q c/(Ωr)) = −(π/8)ρΩ c³ r q   ⇒   D = (π/8)ρΩc³ (R² − r0²)/2,
  // and the feathering mode θ̈ I_f + D θ̇ + K θ = 0 decays at σ = D/(2 I_f), I_f = i11 L (i22 = i33: no
  // propeller moment). Measured from the pitch-hinge angle's peaks after a short torque pulse.
  const double R = 1.0, Om = 100.0, c = 0.05, rho = 1.225, i11 = 1.0e-4;
  const std::string yaml =
      "schema_version: 1\n"
      "name: feathering_damping\n"
      "analysis: {type: transient, steps_per_rev: 720, revolutions: 3, initial_state: steady}\n"
      "flight: {air_density_kg_m3: 1.225}\n"
      "rotor:\n"
      "  blades: 1\n"
      "  omega_rad_s: 100.0\n"
      "  root: {type: articulated, hinges: [{type: pitch, radius_m: 0.0}]}\n"
      "  control:\n"
      "    pitch_horn: {attach_m: [0.0, 0.05, 0.0]}\n"
      "    pitch_link: {stiffness_N_m: 1.0e3, lower_end_m: [0.0, 0.05, -0.2]}\n"
      "  aero:\n"
      "    chord_m: 0.05\n"
      "    airfoil: {linear: {cl_alpha_per_rad: 5.73, cd0: 0.0}}\n"
      "    root_cutout_m: 0.0\n"
      "    gauss_points: 3\n"
      "    pitch_rate_terms: true\n"
      "  inflow: {model: none}\n"
      "  blade:\n"
      "    length_m: 1.0\n"
      "    elements: 8\n"
      "    sections:\n"
      "      - r_m: 0.0\n"
      "        stiffness_diag: [1.0e9, 1.0e20, 1.0e20, 1.0e6, 1.0e7, 1.0e8]\n"
      "        mass_per_length_kg_m: 0.5\n"
      "        inertia_diag: [1.0e-4, 5.0e-5, 5.0e-5]\n"
      "loads:\n"
      "  - {at: tip, moment_Nm: [0.3, 0, 0], time_function: {type: table, points: [[0, 0], [0.001, 1], "
      "[0.002, 0]]}}\n";
  const std::string dir = std::string(ROTORSIM_TEST_OUTPUT_DIR) + "/feathering_damping";
  std::filesystem::remove_all(dir);
  const RunSummary r = runCase(readCaseText(yaml, "f.yaml"), dir);
  INFO(r.reason);
  REQUIRE(r.exit_code == 0);
  const CsvTable h = readCsvTable(dir + "/hinges.csv");
  const auto ct = static_cast<std::size_t>(h.column("time_s")),
             cp = static_cast<std::size_t>(h.column("pitch_deg"));
  // peaks of θ after the pulse: σ from the logarithmic decrement between the first and the last peak
  std::vector<double> tp, vp;
  for (std::size_t k = 1; k + 1 < h.rows.size(); ++k) {
    const double t = h.rows[k][ct], v = h.rows[k][cp];
    if (t > 0.004 && v > h.rows[k - 1][cp] && v >= h.rows[k + 1][cp] && v > 0) {
      tp.push_back(t);
      vp.push_back(v);
    }
  }
  REQUIRE(vp.size() >= 4);
  const double sigma = std::log(vp.front() / vp.back()) / (tp.back() - tp.front());
  const double D = M_PI / 8 * rho * Om * c * c * c * R * R / 2, sigma_ref = D / (2 * i11 * R);
  // Tolerance 0.5% (observed 2e-5): peaks are sampled at the steps (ω dt ≈ 0.014 rad, amplitude error ~1e-4
  // but nearly the same at every peak), the linkage's kinematic nonlinearity at ~1° and BDF2's numerical
  // damping (~ω(ωdt)³/4 ≈ 1e-4 1/s against σ ≈ 15). The pulse (0.3 N m for 2 ms, ~1° of feathering) is
  // sized well above Newton's residual scale for so stiff a blade (EI/L² = 1e7 N × tol 1e-10).
  INFO("sigma " << sigma << " 1/s, reference " << sigma_ref << " 1/s, " << vp.size() << " peaks");
  CHECK(sigma == Approx(sigma_ref).epsilon(5e-3));
  CHECK(sigma_ref > 5.0);  // damping the comparison can see: ~10% critical
}
