// Internal: ChannelSampler turns a converged rotor state into the rows of the output channel tables
// (CASE_FORMAT.md): tip, root_loads, span, hub_loads, hinges, pitch_link, swashplate, stations, and with
// aerodynamics airloads, rotor, inflow. Derived outputs are computed here, not in a writer: the fixed-frame
// transform of hub and swashplate loads, station interpolation, the tip twist. A harmonic collector can
// listen to every row (the periodic output pass), with or without the row being stored.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "rotorsim/assembly/multi_blade_system.hpp"
#include "rotorsim/core/channel_table.hpp"
#include "rotorsim/coupling/rotor_aerodynamics.hpp"
#include "rotorsim/trim/harmonic_analysis.hpp"

namespace rotorsim::detail {

inline constexpr double kRad2Deg = 180.0 / M_PI;

/// Rodrigues parameters of a rotation matrix for output; the denominator is clipped within 1e-12 of the
/// 180° singularity (flagged by `clipped`).
Eigen::Vector3d outputParameters(const Eigen::Matrix3d& r, bool& clipped);

/// Fixed hub frame H components of a frame-a vector of blade m at azimuth ψ_m: rotation by ψ_m about z;
/// a clockwise rotor mirrors the fixed-frame y axis (CONVENTIONS.md).
Eigen::Vector3d toHub(const Eigen::Vector3d& v, double psi, bool cw);

/// Element-centre states interpolated linearly in the beam coordinate at radial station r (beyond the last
/// centre toward the tip node, before the first centre extrapolated from the first two): u (frame a) and
/// F, M (frame B).
void stationState(const BeamSystem& sys, const Eigen::VectorXd& x, double r, Eigen::Vector3d& u,
                  Eigen::Vector3d& F, Eigen::Vector3d& M);

/// Rotor azimuth in degrees in [0, 360).
double azimuthDeg(const MultiBladeSystem& rotor, double t);

class ChannelSampler {
public:
  struct Layout {
    bool articulated = false, control = false, clockwise = false, servos = false;
    std::vector<double> stations_r_over_R;
    double radius = 1.0;
  };
  /// The tables a rotor has (hinges with an articulated root, pitch link and swashplate with a control
  /// system, stations if any are asked for).
  static Layout layoutOf(const RotorSpec& rotor, const std::vector<double>& stations_r_over_R) {
    Layout l;
    l.articulated = rotor.root == RotorSpec::Root::Articulated;
    l.control = rotor.control.enabled;
    l.clockwise = rotor.clockwise;
    l.servos = rotor.control.enabled && rotor.control.servos;
    l.stations_r_over_R = stations_r_over_R;
    l.radius = rotor.radius_m;
    return l;
  }
  /// Adds the structural tables (and the aerodynamic ones if `aero`) to `set`.
  ChannelSampler(ChannelSet& set, const Layout& layout, const RotorAerodynamics* aero);

  /// Rows of every table at time t. `store`: keep them in the tables (else only the harmonic collector
  /// sees them). Aerodynamic rows need the aerodynamics' sections recorded for this state.
  void sample(const MultiBladeSystem& rotor, double t, const Eigen::VectorXd& X, const Eigen::VectorXd& Xdot,
              bool store = true);
  /// Every row also feeds `h` (quantity FILE.COLUMN, with @r/R=… for per-station tables), or none.
  void setHarmonics(HarmonicCollector* h, int blades, double radius) {
    harmonics_ = h;
    blades_ = blades;
    radius_ = radius;
  }
  bool clipped() const { return clipped_; }
  long rows() const { return rows_; }

private:
  void emit(ChannelTable& t, const double* v, bool store);
  Layout layout_;
  const RotorAerodynamics* aero_;
  ChannelTable *tip_ = nullptr, *root_ = nullptr, *span_ = nullptr, *hub_ = nullptr, *hinges_ = nullptr,
               *link_ = nullptr, *swash_ = nullptr, *stations_ = nullptr, *air_ = nullptr, *rotor_ = nullptr,
               *inflow_ = nullptr, *servos_ = nullptr;
  HarmonicCollector* harmonics_ = nullptr;
  int blades_ = 1;
  double radius_ = 1.0;
  bool clipped_ = false;
  long rows_ = 0;  // sample() calls that stored rows
};

}  // namespace rotorsim::detail
