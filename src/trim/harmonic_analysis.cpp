#include "rotorsim/trim/harmonic_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rotorsim {

HarmonicCoefficients harmonicCoefficients(const double* psi, const double* x, int count, int n_max) {
  HarmonicCoefficients h;
  h.cos.assign(static_cast<std::size_t>(n_max + 1), 0.0);
  h.sin.assign(static_cast<std::size_t>(n_max + 1), 0.0);
  if (count <= 0) return h;
  for (int k = 0; k < count; ++k) {
    h.cos[0] += x[k];
    for (int n = 1; n <= n_max; ++n) {
      h.cos[static_cast<std::size_t>(n)] += x[k] * std::cos(n * psi[k]);
      h.sin[static_cast<std::size_t>(n)] += x[k] * std::sin(n * psi[k]);
    }
  }
  h.cos[0] /= count;
  for (int n = 1; n <= n_max; ++n) {
    h.cos[static_cast<std::size_t>(n)] *= 2.0 / count;
    h.sin[static_cast<std::size_t>(n)] *= 2.0 / count;
  }
  return h;
}

void HarmonicCollector::add(const std::string& quantity, int blade, double psi, double value) {
  const auto key = std::make_pair(quantity, blade);
  auto it = index_.find(key);
  if (it == index_.end()) {
    it = index_.emplace(key, series_.size()).first;
    const std::size_t rank = rank_.emplace(quantity, rank_.size()).first->second;
    series_.push_back(Series{quantity, blade, rank, {}, {}});
  }
  Series& s = series_[it->second];
  s.psi.push_back(psi);
  s.x.push_back(value);
}

std::vector<HarmonicCollector::Row> HarmonicCollector::rows() const {
  // quantities in first-seen order, blades ascending within a quantity
  std::vector<std::size_t> order(series_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::make_pair(series_[a].rank, series_[a].blade) <
           std::make_pair(series_[b].rank, series_[b].blade);
  });
  std::vector<Row> out;
  for (std::size_t i : order) {
    const Series& s = series_[i];
    const HarmonicCoefficients h =
        harmonicCoefficients(s.psi.data(), s.x.data(), static_cast<int>(s.x.size()), n_max_);
    for (int n = 0; n <= n_max_; ++n)
      out.push_back(Row{s.quantity, s.blade, n, h.cos[static_cast<std::size_t>(n)],
                        h.sin[static_cast<std::size_t>(n)]});
  }
  return out;
}

HarmonicCoefficients HarmonicCollector::coefficients(const std::string& quantity, int blade) const {
  const auto it = index_.find(std::make_pair(quantity, blade));
  if (it == index_.end()) return {};
  const Series& s = series_[it->second];
  return harmonicCoefficients(s.psi.data(), s.x.data(), static_cast<int>(s.x.size()), n_max_);
}

const std::vector<double>* HarmonicCollector::samples(const std::string& quantity, int blade) const {
  const auto it = index_.find(std::make_pair(quantity, blade));
  return it == index_.end() ? nullptr : &series_[it->second].x;
}

}  // namespace rotorsim
