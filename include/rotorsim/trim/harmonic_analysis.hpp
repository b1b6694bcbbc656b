// Harmonic analysis of one revolution of a periodic response (CONVENTIONS.md):
//   x(ψ) = x0 + Σ_{n≥1} (x_nc cos nψ + x_ns sin nψ),
// from S samples evenly spaced over exactly one period (rectangle rule, exact for harmonics n < S/2):
//   x0 = (1/S) Σ x_k,  x_nc = (2/S) Σ x_k cos nψ_k,  x_ns = (2/S) Σ x_k sin nψ_k.
// amplitude = hypot(x_nc, x_ns) and phase = atan2(x_ns, x_nc), so x_n(ψ) = amplitude · cos(nψ − phase); the
// n = 0 row has cos = x0, sin = 0 (amplitude |x0|, phase 0° or 180°).
#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace rotorsim {

struct HarmonicCoefficients {
  std::vector<double> cos, sin;  // index n = 0 … n_max; cos[0] is the mean, sin[0] = 0
};

/// Coefficients of the samples x[k] at azimuths psi[k] (rad), k = 0 … count−1, evenly spaced over one period.
HarmonicCoefficients harmonicCoefficients(const double* psi, const double* x, int count, int n_max);

/// Collects samples of many named quantities over one revolution; rows() gives their coefficients (the rows
/// of harmonics.csv). Blade quantities (blade ≥ 1) are analysed on
/// the blade's own azimuth ψ_m, rotor and fixed-frame quantities (blade 0) on the rotor azimuth ψ.
class HarmonicCollector {
public:
  explicit HarmonicCollector(int n_max) : n_max_(n_max) {}
  void add(const std::string& quantity, int blade, double psi, double value);
  struct Row {
    std::string quantity;
    int blade = 0, n = 0;
    double cos = 0, sin = 0;
  };
  /// Every quantity's coefficients, quantities in the order first seen, then by blade.
  std::vector<Row> rows() const;
  /// The coefficients of one quantity (empty if it was never sampled).
  HarmonicCoefficients coefficients(const std::string& quantity, int blade) const;
  /// Samples of one quantity (in order), for peak-to-peak figures.
  const std::vector<double>* samples(const std::string& quantity, int blade) const;

private:
  struct Series {
    std::string quantity;
    int blade = 0;
    std::size_t rank = 0;  // order in which its quantity was first seen
    std::vector<double> psi, x;
  };
  int n_max_;
  std::vector<Series> series_;
  std::map<std::pair<std::string, int>, std::size_t> index_;
  std::map<std::string, std::size_t> rank_;
};

}  // namespace rotorsim
