// Airfoil tables: the linear model, bilinear evaluation with the flat-plate fallback and the spanwise
// distribution. Formulas and choices: include/rotorsim/aero/airfoil_table.hpp. The C81 / CSV polar readers
// and the table writer are io's (src/io/airfoil_files.cpp).
#include "rotorsim/aero/airfoil_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rotorsim {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// deg / 180 * pi maps +-180 to +-pi exactly.
double degToRad(double d) { return d / 180.0 * kPi; }

// To [-pi, pi).
double wrapAngle(double a) {
  if (a >= -kPi && a < kPi) return a;
  double w = a - kTwoPi * std::floor((a + kPi) / kTwoPi);
  if (w >= kPi) w -= kTwoPi;
  if (w < -kPi) w = -kPi;
  return w;
}

// Shortest text that reads back to the same double.
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// ---------------------------------------------------------------------------------------- interpolation --

// f(v) = (1 - w) f[k] + w f[k + 1]; dw = dw/dv.
struct Bracket {
  std::size_t k = 0;
  double w = 0.0, dw = 0.0;
};

// x has >= 2 strictly increasing values and x.front() <= v <= x.back(). Right interval at a breakpoint, the
// last interval at x.back().
Bracket bracketInside(const std::vector<double>& x, double v) {
  const std::size_t n = x.size();
  const auto it = std::upper_bound(x.begin(), x.end(), v);
  std::size_t k = it == x.begin() ? 0 : static_cast<std::size_t>(it - x.begin()) - 1;
  if (k > n - 2) k = n - 2;
  const double h = x[k + 1] - x[k];
  return {k, (v - x[k]) / h, 1.0 / h};
}

// Alpha: as bracketInside, with w snapped to 0 or 1 within kSnap of a grid angle, so that an angle converted
// from the tabulated degrees in another way (d * pi / 180 vs d / 180 * pi) still returns the tabulated value.
constexpr double kSnap = 1e-12;
Bracket bracketAlpha(const std::vector<double>& x, double v) {
  Bracket b = bracketInside(x, v);
  if (b.w < kSnap) b.w = 0.0;
  if (b.w > 1.0 - kSnap) b.w = 1.0;
  return b;
}

// Mach: clamped to [x.front(), x.back()] (derivative 0 outside, and at x.back()).
Bracket bracketClamped(const std::vector<double>& x, double v) {
  if (x.size() <= 1 || v < x.front()) return {0, 0.0, 0.0};
  if (v >= x.back()) return {x.size() - 2, 1.0, 0.0};
  return bracketInside(x, v);
}

// Bilinear value, d/dalpha, d/dMach of grid g at a (inside its alpha range) with Mach bracket bm.
void tableValue(const AirfoilTable::Grid& g, const std::vector<double>& alpha_rad, double a,
                const Bracket& bm, double out[3]) {
  const Bracket ba = bracketAlpha(alpha_rad, a);
  if (g.machCount() == 1) {
    const double f0 = g.at(ba.k, 0), f1 = g.at(ba.k + 1, 0);
    out[0] = (1.0 - ba.w) * f0 + ba.w * f1;
    out[1] = (f1 - f0) * ba.dw;
    out[2] = 0.0;
    return;
  }
  const double v00 = g.at(ba.k, bm.k), v01 = g.at(ba.k, bm.k + 1);
  const double v10 = g.at(ba.k + 1, bm.k), v11 = g.at(ba.k + 1, bm.k + 1);
  const double wa = ba.w, wm = bm.w;
  out[0] = (1.0 - wa) * ((1.0 - wm) * v00 + wm * v01) + wa * ((1.0 - wm) * v10 + wm * v11);
  out[1] = ba.dw * ((1.0 - wm) * (v10 - v00) + wm * (v11 - v01));
  out[2] = bm.dw * ((1.0 - wa) * (v01 - v00) + wa * (v11 - v10));
}

// Flat plate: value and d/da of coefficient k.
void flatPlate(int k, double a, double cd_min, double out[2]) {
  switch (k) {
    case 0:
      out[0] = std::sin(2.0 * a);
      out[1] = 2.0 * std::cos(2.0 * a);
      return;
    case 1: {
      const double s = std::sin(a);
      out[0] = cd_min + 2.0 * s * s;
      out[1] = 2.0 * std::sin(2.0 * a);
      return;
    }
    default:
      out[0] = -0.5 * std::sin(a);
      out[1] = -0.5 * std::cos(a);
      return;
  }
}

// Blend width (rad) of a grid with alpha range [lo, hi] (see the header).
double blendWidth(double lo, double hi) {
  const double gap = lo + kTwoPi - hi;
  return std::min(degToRad(AirfoilTable::kFlatPlateBlendDeg), 0.5 * gap);
}

bool coversCircle(const AirfoilTable::Grid& g) {
  return g.alpha_deg.front() <= -180.0 && g.alpha_deg.back() >= 180.0;
}

// Validates g and returns its angles of attack in radians.
std::vector<double> validateGrid(const AirfoilTable::Grid& g, const char* name) {
  const auto bad = [&](const std::string& what) {
    throw std::invalid_argument(std::string("AirfoilTable: ") + name + " grid: " + what);
  };
  if (g.alpha_deg.size() < 2) bad("needs at least 2 angles of attack");
  for (std::size_t i = 0; i < g.alpha_deg.size(); ++i) {
    const double a = g.alpha_deg[i];
    if (!std::isfinite(a) || a < -180.0 || a > 180.0)
      bad("angle of attack " + num(a) + " deg outside -180..180");
    if (i > 0 && !(a > g.alpha_deg[i - 1])) bad("angles of attack must increase strictly");
  }
  for (std::size_t i = 0; i < g.mach.size(); ++i) {
    const double m = g.mach[i];
    if (!std::isfinite(m) || m < 0.0) bad("Mach number " + num(m) + " is not a finite number >= 0");
    if (i > 0 && !(m > g.mach[i - 1])) bad("Mach numbers must increase strictly");
  }
  if (g.values.size() != g.alpha_deg.size() * g.machCount())
    bad(std::to_string(g.values.size()) + " values for " + std::to_string(g.alpha_deg.size()) +
        " angles of attack x " + std::to_string(g.machCount()) + " Mach numbers");
  for (double v : g.values)
    if (!std::isfinite(v)) bad("non-finite value");
  std::vector<double> alpha_rad(g.alpha_deg.size());
  for (std::size_t i = 0; i < g.alpha_deg.size(); ++i) alpha_rad[i] = degToRad(g.alpha_deg[i]);
  return alpha_rad;
}

}  // namespace

// ------------------------------------------------------------------------------------------ AirfoilTable --

AirfoilTable AirfoilTable::fromGrids(std::string name, Grid cl, Grid cd, Grid cm, Kind kind,
                                     std::string source) {
  if (kind == Kind::Linear) throw std::invalid_argument("AirfoilTable::fromGrids: use linearAirfoil()");
  AirfoilTable t;
  t.alpha_rad_[0] = validateGrid(cl, "CL");
  t.alpha_rad_[1] = validateGrid(cd, "CD");
  t.alpha_rad_[2] = validateGrid(cm, "CM");
  t.data_.kind = kind;
  t.data_.name = std::move(name);
  t.data_.source = std::move(source);
  t.cd_min_ = *std::min_element(cd.values.begin(), cd.values.end());
  t.data_.cl = std::move(cl);
  t.data_.cd = std::move(cd);
  t.data_.cm = std::move(cm);
  return t;
}

AirfoilTable AirfoilTable::fromData(const AirfoilData& d) {
  if (d.kind == Kind::Linear)
    return linearAirfoil(d.linear.cl_alpha_per_rad, d.linear.alpha0_rad, d.linear.cd0, d.linear.cm0);
  return fromGrids(d.name, d.cl, d.cd, d.cm, d.kind, d.source);
}

bool AirfoilTable::usesFlatPlateFallback() const {
  if (data_.kind == Kind::Linear) return false;
  for (int k = 0; k < 3; ++k)
    if (!coversCircle(grid(k))) return true;
  return false;
}

void AirfoilTable::evalCoefficient(int k, double a, double mach, double out[3]) const {
  const Grid& g = grid(k);
  const std::vector<double>& alpha_rad = alpha_rad_[k];
  const Bracket bm = bracketClamped(g.mach, mach);
  const double lo = alpha_rad.front(), hi = alpha_rad.back();
  if (a >= lo && a <= hi) {
    tableValue(g, alpha_rad, a, bm, out);
    return;
  }
  // In the gap (hi, lo + 2 pi), going round through +-pi: d1 from the upper edge, d2 to the lower edge.
  const double width = blendWidth(lo, hi);
  const double d1 = a > hi ? a - hi : a + kTwoPi - hi;
  const double d2 = a > hi ? lo + kTwoPi - a : lo - a;
  double fp[2];
  flatPlate(k, a, cd_min_, fp);
  if (d1 < width || d2 < width) {
    const bool upper = d1 < width;
    double edge[3];
    tableValue(g, alpha_rad, upper ? hi : lo, bm, edge);
    const double w = (upper ? d1 : d2) / width;
    const double dw = (upper ? 1.0 : -1.0) / width;
    out[0] = (1.0 - w) * edge[0] + w * fp[0];
    out[1] = dw * (fp[0] - edge[0]) + w * fp[1];
    out[2] = (1.0 - w) * edge[2];
    return;
  }
  out[0] = fp[0];
  out[1] = fp[1];
  out[2] = 0.0;
}

AirfoilTable::Sample AirfoilTable::sampleUnwrapped(double a, double mach) const {
  Sample s;
  if (data_.kind == Kind::Linear) {
    const LinearModel& lin = data_.linear;
    // reverse flow (|α| > 90°): the trailing edge leads; lift is linear in the angle to the reversed chord,
    // α ∓ π, with the camber mirrored (zero lift at −α0): cl = a (α ∓ π + α0)
    const double hp = 0.5 * std::numbers::pi;
    const double cl = a > hp    ? lin.cl_alpha_per_rad * (a - std::numbers::pi + lin.alpha0_rad)
                      : a < -hp ? lin.cl_alpha_per_rad * (a + std::numbers::pi + lin.alpha0_rad)
                                : lin.cl_alpha_per_rad * (a - lin.alpha0_rad);
    s.value = {cl, lin.cd0, lin.cm0};
    s.d_dalpha = {lin.cl_alpha_per_rad, 0.0, 0.0};
    return s;
  }
  double r[3][3];
  for (int k = 0; k < 3; ++k) evalCoefficient(k, a, mach, r[k]);
  s.value = {r[0][0], r[1][0], r[2][0]};
  s.d_dalpha = {r[0][1], r[1][1], r[2][1]};
  s.d_dmach = {r[0][2], r[1][2], r[2][2]};
  return s;
}

AirfoilTable::Sample AirfoilTable::sample(double alpha_rad, double mach) const {
  if (!std::isfinite(alpha_rad) || !std::isfinite(mach)) {
    const Coefficients n{kNaN, kNaN, kNaN};
    return {n, n, n};
  }
  return sampleUnwrapped(wrapAngle(alpha_rad), mach);
}

AirfoilTable::Coefficients AirfoilTable::eval(double alpha_rad, double mach) const {
  return sample(alpha_rad, mach).value;
}
AirfoilTable::Coefficients AirfoilTable::derivative_alpha(double alpha_rad, double mach) const {
  return sample(alpha_rad, mach).d_dalpha;
}
AirfoilTable::Coefficients AirfoilTable::derivative_mach(double alpha_rad, double mach) const {
  return sample(alpha_rad, mach).d_dmach;
}

AirfoilTable linearAirfoil(double cl_alpha_per_rad, double alpha0_rad, double cd0, double cm0) {
  if (!std::isfinite(cl_alpha_per_rad) || !std::isfinite(alpha0_rad) || !std::isfinite(cd0) ||
      !std::isfinite(cm0))
    throw std::invalid_argument("linearAirfoil: cl_alpha_per_rad, alpha0, cd0 and cm0 must be finite");
  AirfoilTable t;
  t.data_.kind = AirfoilTable::Kind::Linear;
  t.data_.name = "linear";
  t.data_.linear = {cl_alpha_per_rad, alpha0_rad, cd0, cm0};
  return t;
}

// ----------------------------------------------------------------------------------- AirfoilDistribution --

void AirfoilDistribution::add(double r_m, std::shared_ptr<const AirfoilTable> table) {
  if (!table) throw std::invalid_argument("AirfoilDistribution::add: null table");
  if (!std::isfinite(r_m)) throw std::invalid_argument("AirfoilDistribution::add: non-finite radius");
  const auto it = std::lower_bound(r_.begin(), r_.end(), r_m);
  if (it != r_.end() && *it == r_m)
    throw std::invalid_argument("AirfoilDistribution::add: a station at r = " + num(r_m) +
                                " m already exists");
  const auto pos = it - r_.begin();
  r_.insert(it, r_m);
  tables_.insert(tables_.begin() + pos, std::move(table));
}

AirfoilDistribution::Sample AirfoilDistribution::sample(double r_m, double alpha_rad, double mach) const {
  if (r_.empty()) throw std::logic_error("AirfoilDistribution: no airfoil station");
  if (std::isnan(r_m)) {
    const Coefficients n{kNaN, kNaN, kNaN};
    return {n, n, n};
  }
  if (r_.size() == 1 || r_m <= r_.front()) return tables_.front()->sample(alpha_rad, mach);
  if (r_m >= r_.back()) return tables_.back()->sample(alpha_rad, mach);
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(r_.begin(), r_.end(), r_m) - r_.begin()) - 1;
  const double w = (r_m - r_[k]) / (r_[k + 1] - r_[k]);
  const Sample a = tables_[k]->sample(alpha_rad, mach), b = tables_[k + 1]->sample(alpha_rad, mach);
  const auto mix = [w](const Coefficients& x, const Coefficients& y) {
    return Coefficients{(1.0 - w) * x.cl + w * y.cl, (1.0 - w) * x.cd + w * y.cd,
                        (1.0 - w) * x.cm + w * y.cm};
  };
  return {mix(a.value, b.value), mix(a.d_dalpha, b.d_dalpha), mix(a.d_dmach, b.d_dmach)};
}

AirfoilDistribution::Coefficients AirfoilDistribution::eval(double r_m, double alpha_rad, double mach) const {
  return sample(r_m, alpha_rad, mach).value;
}
AirfoilDistribution::Coefficients AirfoilDistribution::derivative_alpha(double r_m, double alpha_rad,
                                                                        double mach) const {
  return sample(r_m, alpha_rad, mach).d_dalpha;
}
AirfoilDistribution::Coefficients AirfoilDistribution::derivative_mach(double r_m, double alpha_rad,
                                                                       double mach) const {
  return sample(r_m, alpha_rad, mach).d_dmach;
}

}  // namespace rotorsim