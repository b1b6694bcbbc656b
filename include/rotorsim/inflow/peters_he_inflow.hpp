// Peters–He finite-state dynamic inflow (Peters & He 1995, J. Aircraft 32(2); Peters, Boyd & He 1989,
// JAHS 34(4)); coefficients in peters_he_matrices.hpp.
//
//   λ_i(r̄, ψ) = Σ_r Σ_j φ_j^r(r̄) [α_j^r cos rψ + β_j^r sin rψ],   ψ = 0 aft
//   [K] dα/dψ + [V] [L^c]⁻¹ α = ½ τ^c,   [K] dβ/dψ + [V] [L^s]⁻¹ β = ½ τ^s,   ψ = Ωt
//   τ_n^0c = (1/2π) Σ_q ∫₀¹ L_q φ_n^0 dr̄,  τ_n^mc = (1/π) Σ_q ∫₀¹ L_q φ_n^m cos mψ_q dr̄,
//   τ_n^ms = (1/π) Σ_q ∫₀¹ L_q φ_n^m sin mψ_q dr̄,       L_q: lift per length of blade q over ρΩ²R³ (up > 0)
//   [V] = diag(V_T for (r, j) = (0, 1); V for the others), from disk_flow.hpp at ν_m = √3 α_1^0.
//
// Truncation: harmonics r = 0 … max_harmonic, radial functions j = r+1, r+3, … ≤ max_power + 1 (max_power
// is the highest power of r̄ in the inflow; ≥ max_harmonic). States: cosine (r ≥ 0) first, ordered by r
// then j, then sine (r ≥ 1) in the same order; state 0 is α_1^0.
//
// Relation to Pitt–Peters (derived in tests/verification/test_inflow_peters_he.cpp):
//  * ν0 = √3 α_1^0, νc = √(15/2) α_2^1, νs = √(15/2) β_2^1 (φ_1^0 = √3, φ_2^1 = √(15/2) r̄), and the totals
//    load the lowest states as τ_1^0c = (√3/2) C_T, τ_2^1s = √(15/2) C_L, τ_2^1c = −√(15/2) C_M; scaled this
//    way K reproduces the Pitt–Peters [M] exactly.
//  * The static gains differ: the 3-state model (max_harmonic = max_power = 1) sees every thrust as the
//    elliptic Kinner pressure, and its L maps to diag(9/16, 75/32 (1+X²), 75/32 (1−X²)) with ±(3π/8) X
//    coupling, against Pitt–Peters' 1/2, 2(1±X²), ±(15π/64) X. Pitt–Peters' L₃₁ is the uniform-thrust
//    value: with max_power ≥ 2, Totals::UniformLinear and V_T on every r = 0 state
//    (mean_mass_flow_all_axisymmetric) the thrust-induced νc is exactly (15π/64) X C_T/V_T and the mean
//    inflow converges to momentum theory as max_power grows (λ error 0.78 % at 2, 0.056 % at 8). With the
//    paper's V on the higher r = 0 states the hover mean tends to ν_m² = (17/32) C_T instead (λ 3.1 % high).
//    L₁₃ = (15π/64) X is the area mean of the inflow induced by the P_2^1 moment pressure.
//
// Residual for a Newton system (time in seconds; ẋ = dx/dt), x = (α, β):
//   R(x, ẋ, τ) = K ẋ / Ω + V L⁻¹ x − ½ τ,   ∂R/∂ẋ = K/Ω,   ∂R/∂τ = −½ I,   ∂R/∂(C_T, C_L, C_M) = −½ B,
// with B the totals map (totalsMap()). ∂R/∂x is analytic, including the ν_m dependence of V_T, V and X.
// Every work array is allocated in the constructor; residual, jacobian, steady, updateStates, calcOutput
// and the load helpers do not allocate (own small dense LU / Gauss–Jordan on preallocated storage).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "rotorsim/inflow/disk_flow.hpp"
#include "rotorsim/inflow/inflow_input.hpp"

namespace rotorsim {

struct PetersHeOptions {
  int max_harmonic = 1;  ///< highest azimuthal harmonic (M)
  int max_power = 1;  ///< highest power of r̄ in the radial shapes (j − 1 ≤ max_power), ≥ max_harmonic
  /// How C_T, C_L, C_M load the states when no distributed loads are given:
  ///  UniformLinear: uniform thrust pressure, moments from pressure linear in r̄ cos ψ, r̄ sin ψ;
  ///  LowestKinner:  only the lowest pressure of each kind (elliptic thrust, P_2^1 moments).
  /// They differ only for max_power ≥ 2.
  enum class Totals { UniformLinear, LowestKinner };
  Totals totals = Totals::UniformLinear;
  /// false (the paper): V_T for α_1^0 only, V for all other states. true: V_T for every r = 0 state.
  bool mean_mass_flow_all_axisymmetric = false;
  DiskFlowOptions flow;
  TimeIntegration integration = TimeIntegration::Trapezoidal;
  int max_newton_iterations = 50;
  double newton_tolerance = 1e-13;  ///< on the max-norm of the Newton update
};

class PetersHeInflow {
public:
  using State = Eigen::VectorXd;
  using Matrix = Eigen::MatrixXd;

  explicit PetersHeInflow(const PetersHeOptions& o = {});
  const PetersHeOptions& options() const { return opt_; }
  int size() const { return n_; }
  int harmonic(int i) const { return harm_[static_cast<std::size_t>(i)]; }
  int radial(int i) const { return rad_[static_cast<std::size_t>(i)]; }
  bool isSine(int i) const { return sine_[static_cast<std::size_t>(i)] != 0; }
  /// Index of state (r, j), cosine or sine; −1 if not in the truncation.
  int index(int r, int j, bool sine) const;

  const Eigen::VectorXd& apparentMass() const { return K_; }  ///< diag K
  /// L(X) (block diagonal: L^c, L^s in the state order) and optionally dL/dX.
  void lMatrix(double X, Matrix& L, Matrix* dL = nullptr) const;
  /// B: τ = B (C_T, C_L, C_M) under options().totals (N × 3).
  const Eigen::MatrixXd& totalsMap() const { return B_; }
  void loadsFromTotals(const InflowInput& in, Eigen::VectorXd& tau) const;
  /// Adds one blade section's lift: lift_dr = L_q dr̄ (lift per length over ρΩ²R³, times dr/R) at (r̄, ψ_q).
  void addSectionLoad(double rbar, double psi, double lift_dr, Eigen::VectorXd& tau) const;

  /// Initial state: the steady solution for `in` under the totals loading.
  bool init(const InflowInput& in);
  bool init(const InflowInput& in, const Eigen::VectorXd& tau);
  /// Newton solve of V L⁻¹ x = ½ τ from the current state (falls back to the Glauert start).
  bool steady(const InflowInput& in);
  bool steady(const InflowInput& in, const Eigen::VectorXd& tau);
  /// Advance over dt with the inputs at the end of the step.
  bool updateStates(double dt, const InflowInput& in);
  bool updateStates(double dt, const InflowInput& in, const Eigen::VectorXd& tau);

  const State& states() const { return x_; }
  void setStates(const State& x) { x_ = x; }
  const InflowInput& input() const { return in_; }
  const Eigen::VectorXd& loads() const { return tau_; }  ///< the τ of the last init/steady/updateStates

  /// g(x) = V L⁻¹ x − ½ τ (M dx/dψ + g = 0) and, if asked, ∂g/∂x.
  void rhs(const State& x, const InflowInput& in, const Eigen::VectorXd& tau, State& g,
           Matrix* dg_dx = nullptr);
  void residual(const State& x, const State& xdot, const InflowInput& in, const Eigen::VectorXd& tau,
                State& r);
  void residual(const State& x, const State& xdot, const InflowInput& in, State& r);  ///< totals loading
  void jacobian(const State& x, const InflowInput& in, Matrix& dr_dx, Matrix& dr_dxdot);
  /// ∂R/∂(C_T, C_L, C_M) = −½ B (N × 3).
  void loadJacobian(Matrix& dr_du) const { dr_du = -0.5 * B_; }
  DiskFlow flow(const State& x, const InflowInput& in) const {
    return diskFlow(in.mu, in.lambda_free, meanInflow(x), opt_.flow);
  }
  static double meanInflow(const State& x) { return 1.7320508075688772 * x(0); }  ///< ν_m = √3 α_1^0

  double calcOutput(double rbar, double psi) const { return inflow(x_, rbar, psi); }
  double inflow(const State& x, double rbar, double psi) const;
  /// ∂λ_i(r̄, ψ)/∂x (g must have size()).
  void inflowGradient(double rbar, double psi, State& g) const;

private:
  bool solveSteady(const InflowInput& in, const Eigen::VectorXd& tau);
  bool step(double dt, const InflowInput& in, const Eigen::VectorXd& tau);
  double shapeValue(int i, double rbar) const;
  double massFlowFactor(int i) const;  // 1: uses V_T; 0: uses V

  PetersHeOptions opt_;
  int n_ = 0, nc_ = 0;
  std::vector<int> harm_, rad_;
  std::vector<char> sine_;
  Eigen::VectorXd K_;
  Eigen::MatrixXd Gamma_, shape_, B_;
  Eigen::MatrixXi expA_, expB_;        // X^expA + sgnB X^expB per entry
  mutable Eigen::VectorXd pow_;        // lMatrix: X^k, k = 0 … max exponent (each std::pow once per call)
  mutable Eigen::VectorXd cos_, sin_;  // inflow, addSectionLoad, inflowGradient: cos rψ, sin rψ, r = 0 … M
  void trig(double psi) const;
  Eigen::MatrixXd sgnB_;
  State x_;
  InflowInput in_;
  Eigen::VectorXd tau_, tau_prev_, tauw_;
  // workspace
  Eigen::MatrixXd L_, dL_, Linv_, work_, J_;
  Eigen::VectorXd y_, z_, w_, g_, g0_, x0_, dx_, res_, xt_;
};

}  // namespace rotorsim
