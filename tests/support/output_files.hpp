// Reading rotorsim's output files in tests: whole files (for bit-identity checks) and harmonics.csv, whose
// first column is text, so readCsvTable does not take it.
#pragma once
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

namespace rotorsim::test {

/// The whole file as bytes ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// harmonics.csv: (quantity, blade, n) → (cos, sin).
using Harmonics = std::map<std::tuple<std::string, int, int>, std::pair<double, double>>;

inline Harmonics readHarmonics(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::string line;
  std::getline(in, line);
  REQUIRE(line.rfind("quantity,blade,n,cos,sin", 0) == 0);
  Harmonics h;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string q, blade, n, c, sn;
    std::getline(s, q, ',');
    std::getline(s, blade, ',');
    std::getline(s, n, ',');
    std::getline(s, c, ',');
    std::getline(s, sn, ',');
    h[{q, std::stoi(blade), std::stoi(n)}] = {std::stod(c), std::stod(sn)};
  }
  return h;
}

/// The cos (or, with `sine`, the sin) coefficient of harmonic n of a quantity; fails the test if absent.
inline double harmonic(const Harmonics& h, const std::string& q, int blade, int n, bool sine) {
  const auto it = h.find({q, blade, n});
  INFO("harmonics.csv: " << q << ", blade " << blade << ", n " << n);
  REQUIRE(it != h.end());
  return sine ? it->second.second : it->second.first;
}

}  // namespace rotorsim::test
