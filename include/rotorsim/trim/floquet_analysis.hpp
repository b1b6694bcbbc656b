// Floquet stability of a periodic solution (Peters & Hohenemser 1971; Friedmann, Hammond & Woo 1977):
// the monodromy matrix Φ maps a perturbation of the state at ψ = 0 to its value one revolution later; its
// eigenvalues (the multipliers λ) give the exponents s = (ln λ + i 2πk)/T of the modes x(t) = e^{st} p(t),
// p T-periodic.
//
// Φ is applied without being formed: Φv = [S(z* + εv) − S(z* − εv)] / 2ε, S the revolution map of the
// march (trim/revolution_map.hpp, weighted coordinates), two revolutions per product; the largest
// multipliers (the least damped modes) come from an Arnoldi iteration with full reorthogonalisation,
// accepted when the Ritz residual |h_{m+1,m} y_m| ≤ tol |λ|. The same march and integrator make the
// multipliers those of the discrete map, so the time step's own damping is in them (BDF2: ≈ (ωΔt)³/...;
// the tests quantify it).
//
// k (which branch of the logarithm) is not in λ: it is read from the mode's time history. With
// y(t) = δx_R(t) + i δx_I(t), the response to the real and imaginary parts of the eigenvector,
// q(t) = y(t) e^{−s₀t} (s₀ the principal exponent) is T-periodic, q = e^{ikΩt} p(t), and k is the harmonic
// of q with the most energy — in the blade's own unknowns for the rotating-frame frequency, and in
// multiblade coordinates (collective q₀ = (1/N)Σy_m, cyclic q_nc,ns = (2/N)Σy_m (cos, sin) nψ_m, differential
// q_{N/2} = (1/N)Σ(−1)^m y_m) for the fixed-frame frequency. The MBC group holding most of the energy names
// the mode (collective, cyclic progressive / regressive, reactionless, differential).
#pragma once
#include <complex>
#include <string>
#include <vector>

#include "rotorsim/trim/revolution_map.hpp"

namespace rotorsim {

struct FloquetOptions {
  int modes = 12;                // multipliers wanted (a conjugate pair counts once)
  double perturbation = 1e-4;    // ε, in the weighted coordinates of the revolution map
  double tol = 1e-6;             // Ritz residual relative to |λ|
  int max_krylov = 0;            // Arnoldi dimension bound (0: 4·modes + 20, at most the map's size)
  double min_multiplier = 1e-8;  // |λ| below this is a mode that dies within the revolution: not reported
};

struct FloquetMode {
  std::complex<double> multiplier;
  std::complex<double> exponent;  // s in the rotating (blade) frame, 1/s
  double frequency_hz = 0, damping_ratio = 0;
  double fixed_frequency_hz = 0;  // of the multiblade coordinates (equal to the rotating one for 1 blade)
  std::string
      mbc;  // blade | collective | cyclic_progressive | cyclic_regressive | reactionless | differential
  std::string kind;     // flap, lag, torsion, axial (the blade with the largest share)
  double residual = 0;  // Ritz residual over |λ|
};

struct FloquetResult {
  bool ok = false;
  std::string reason;
  int revolutions = 0;  // revolutions marched
  int krylov_dimension = 0;
  std::vector<FloquetMode> modes;  // by rotating-frame frequency
};

/// Floquet analysis of the periodic state `start` (a march snapshot at the start of a periodic
/// revolution). The march is left restored to `start`.
FloquetResult floquetAnalysis(RotorMarch& march, const MarchSnapshot& start, const FloquetOptions& opt);

}  // namespace rotorsim
