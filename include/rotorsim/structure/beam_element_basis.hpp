// BeamElementBasis: the reference element [0, 1] of a beam element of order p (docs/theory.md, "Elements of
// any order").
//   trial space (u, θ, F, M, P, H):  polynomials of degree p − 1 on each element, discontinuous between
//                                    elements, held as their values at the p Gauss–Legendre points ξ_g;
//   test space (equilibrium and compatibility equations): continuous polynomials of degree p, the Lagrange
//                                    basis N_k on the p + 1 Gauss–Lobatto points (N_0 = 1 at the left
//                                    node, N_p = 1 at the right node, N_1..N_{p−1} interior);
//   quadrature: the p Gauss points, weights w_g (Σ w_g = 1).
// p = 1 is the seed's element: element-centre states, linear test functions, midpoint rule.
// With these spaces the weak form of y' = f(y) is Gauss–Legendre collocation along the span (order 2p at the
// nodes), so smooth solutions converge as h^{2p} and exponentially in p.
#pragma once
#include <array>
#include <vector>

namespace rotorsim {

class BeamElementBasis {
public:
  static constexpr int kMaxOrder = 16;
  explicit BeamElementBasis(int order);

  int order() const { return p_; }
  /// Gauss point g: ξ_g ∈ (0, 1) and weight w_g.
  double xi(int g) const { return xi_[g]; }
  double weight(int g) const { return w_[g]; }
  /// Test function k (0..p) and its derivative dN_k/dξ at Gauss point g.
  double N(int k, int g) const { return n_[k * p_ + g]; }
  double dN(int k, int g) const { return dn_[k * p_ + g]; }
  /// Lagrange trial basis ℓ_g(ξ) (interpolation through the Gauss points), g = 0..p−1, into out[0..p−1].
  void trialAt(double xi, double* out) const;
  /// Test functions N_k(ξ), k = 0..p, into out[0..p].
  void testAt(double xi, double* out) const;

private:
  int p_;
  std::vector<double> xi_, w_, lobatto_, n_, dn_;
};

/// The shared basis of order p (1 ≤ p ≤ kMaxOrder), built once.
const BeamElementBasis& beamElementBasis(int order);

/// Gauss–Legendre rule with n points on [0, 1] (nodes ascending, weights summing to 1).
void gaussLegendreRule(int n, std::vector<double>& xi, std::vector<double>& w);

}  // namespace rotorsim
