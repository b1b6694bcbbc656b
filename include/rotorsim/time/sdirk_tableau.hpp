// Butcher tableaux of the L-stable, stiffly accurate, singly-diagonally-implicit Runge–Kutta schemes of
// SdirkStepper (time/sdirk.hpp). Stage i of a step of h from (t_n, x_n):
//   X_i = x_n + h Σ_{j≤i} a_ij K_j,   F(t_n + c_i h, X_i, K_i) = 0,   c_i = Σ_j a_ij,   a_ii = γ (i ≥ 2)
// Stiffly accurate: b_j = a_sj, so x_{n+1} = X_s and ẋ_{n+1} = K_s. ESDIRK: a_11 = 0, the first stage is
// explicit (X_1 = x_n, K_1 = ẋ_n).
//   sdirk3   Alexander (SIAM J. Numer. Anal. 14, 1977), 3 implicit stages, order 3, stage order 1,
//            γ = 0.43586652150845900 (the root of γ³ − 3γ² + 3γ/2 − 1/6 in (1/6, 1/2) that makes R(∞) = 0).
//   esdirk3  Kennedy & Carpenter, Appl. Numer. Math. 44 (2003), ARK3(2)4L[2]SA, implicit part: 1 explicit +
//            3 implicit stages, order 3, stage order 2, the same γ as sdirk3.
//   sdirk4   Hairer & Wanner, Solving ODEs II, §IV.6, Table 6.5 (γ = 1/4): 5 implicit stages, order 4,
//            stage order 1.
//   esdirk4  Kennedy & Carpenter (2003), ARK4(3)6L[2]SA, implicit part: 1 explicit + 5 implicit stages,
//            order 4, stage order 2, γ = 1/4.
// Every ESDIRK scheme names an SDIRK scheme of the same γ (so the same Newton matrix ∂F/∂X + ∂F/∂Ẋ/(hγ))
// and at least its order, used for a step that starts without a known rate ẋ_n.
#pragma once
#include <array>

namespace rotorsim {

enum class SdirkScheme { Sdirk3, Esdirk3, Sdirk4, Esdirk4 };

struct SdirkTableau {
  static constexpr int kMaxStages = 6;
  const char* name = "";
  int stages = 0;               // s, the explicit first stage of an ESDIRK included
  bool explicit_first = false;  // ESDIRK: a_11 = 0
  int order = 0, stage_order = 0;
  double gamma = 0.0;                                          // a_ii of the implicit stages
  std::array<std::array<double, kMaxStages>, kMaxStages> a{};  // lower triangular, row i: stage i
  std::array<double, kMaxStages> c{};                          // row sums of a
  SdirkScheme starter = SdirkScheme::Sdirk3;  // scheme for a step without ẋ_n (itself if SDIRK)
};

/// The tableau of a scheme (built once; c = row sums of a).
const SdirkTableau& sdirkTableau(SdirkScheme s);

}  // namespace rotorsim
