// Biot–Savart direct sum (wake/biot_savart.hpp): interactions per second of the blocked, vectorised sum
// against the plain loop over segmentVelocity, on a free-wake-sized problem (4 blades × 10 turns × 72 markers
// per turn: 2880 segments against 2880 markers). Prints both and their ratio, measured in the same run.
#include <chrono>
#include <cstdio>
#include <vector>

#include "rotorsim/wake/biot_savart.hpp"

int main() {
  using Eigen::Vector3d;
  const int blades = 4, turns = 10, per_turn = 72, n = blades * turns * per_turn;
  rotorsim::wake::SegmentSet set;
  std::vector<double> px, py, pz;
  for (int b = 0; b < blades; ++b)
    for (int k = 0; k < turns * per_turn; ++k) {
      auto at = [&](int i) {
        const double phi = 2.0 * M_PI * i / per_turn + 2.0 * M_PI * b / blades;
        const double r = 0.78 + 0.22 * std::exp(-0.2 * i / per_turn);
        return Vector3d(r * std::cos(phi), r * std::sin(phi), -0.02 * i / per_turn);
      };
      set.add(at(k), at(k + 1), 0.01, 0.005);
      const Vector3d p = at(k);
      px.push_back(p.x()), py.push_back(p.y()), pz.push_back(p.z());
    }
  std::vector<double> ux(n), uy(n), uz(n);
  using Clock = std::chrono::steady_clock;
  double best_blocked = 1e30, best_plain = 1e30, check = 0;
  for (int rep = 0; rep < 5; ++rep) {
    std::fill(ux.begin(), ux.end(), 0.0), std::fill(uy.begin(), uy.end(), 0.0),
        std::fill(uz.begin(), uz.end(), 0.0);
    auto t0 = Clock::now();
    rotorsim::wake::addInducedVelocities(set, px.data(), py.data(), pz.data(), n, ux.data(), uy.data(),
                                         uz.data());
    best_blocked = std::min(best_blocked, std::chrono::duration<double>(Clock::now() - t0).count());
    t0 = Clock::now();
    double s = 0;
    for (int i = 0; i < n; ++i) {
      Vector3d v = Vector3d::Zero();
      const Vector3d p(px[i], py[i], pz[i]);
      for (std::size_t j = 0; j < set.size(); ++j)
        v += rotorsim::wake::segmentVelocity(p, Vector3d(set.ax[j], set.ay[j], set.az[j]),
                                             Vector3d(set.bx[j], set.by[j], set.bz[j]), set.gamma[j],
                                             set.delta[j]);
      s += v.z();
    }
    best_plain = std::min(best_plain, std::chrono::duration<double>(Clock::now() - t0).count());
    check = s;
  }
  double s_blocked = 0;
  for (double v : uz) s_blocked += v;
  const double pairs = double(n) * double(set.size());
  std::printf("Biot-Savart direct sum, %d markers x %zu segments (best of 5, one core)\n", n, set.size());
  std::printf("  plain loop of segmentVelocity  %8.2f ms  %6.1f M interactions/s  (1.00)\n", 1e3 * best_plain,
              pairs / best_plain / 1e6);
  std::printf("  blocked, vectorised sum        %8.2f ms  %6.1f M interactions/s  (%.2f)\n",
              1e3 * best_blocked, pairs / best_blocked / 1e6, best_plain / best_blocked);
  std::printf("  sums agree: %.3e relative\n", std::abs(s_blocked - check) / std::abs(check));
}
