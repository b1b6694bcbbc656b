// RotorAnalysis: the analyses of a RotorModel, each returning its results in memory (AnalysisResult):
//   steady()    the static solution in frame a (automatic load stepping; coupled with the airloads);
//   march()     the time march from the steady state (or undeformed) to a time or a number of revolutions,
//               with an observer called after every converged step;
//   periodic()  revolutions until the response repeats (trim/periodic_solver.hpp), harmonics of the last;
//   trim()      Jacobian wind-tunnel trim of the controls to the targets (trim/wind_tunnel_trim.hpp);
//   modes()     modes about the steady state, and the fan plot over the settings' spin rates;
//   run()       the analysis the settings name (analysis.type).
// Nothing here reads or writes a file. The io layer (io/output_folder.hpp) writes results to a folder.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rotorsim/simulation/analysis_result.hpp"
#include "rotorsim/simulation/rotor_model.hpp"

namespace rotorsim {

/// What an observer sees: after a converged step of a march (kind Step), after each revolution of a
/// periodic march (kind Revolution), after each accepted trim iteration (kind TrimIteration). The result
/// holds the channels so far (for Step: the rows of every output step up to this one).
struct AnalysisProgress {
  enum class Kind { Step, Revolution, TrimIteration };
  Kind kind = Kind::Step;
  long step = 0;
  double time_s = 0.0;
  double fraction = 0.0;  // of the requested march (Step), or 0
  int revolution = 0;     // revolutions marched in all (Revolution, TrimIteration)
  int solution = 0;       // periodic solution number (trim: accepted points; FD solutions share it)
  double CT_over_sigma = 0, beta1c_deg = 0, beta1s_deg = 0;  // of the last revolution
  double state_change = 0;  // Revolution: the revolution's residual ‖ΔX/scale‖_∞ (periodic convergence)
  double tol_state = 0;     // … and the periodic tolerance it is tested against
  int trim_iteration = 0;   // TrimIteration: the accepted iteration
  double trim_residual = 0;               // … and max |achieved − target| / tol over the targets
  std::vector<std::string> trim_targets;  // … the targets' names (CT_over_sigma, beta_1c_deg, beta_1s_deg)
  std::vector<double> trim_errors;        // … achieved − target of each, in the unit of its name
  const Eigen::VectorXd* x = nullptr;     // Step: the converged state (all blades)
  const Eigen::VectorXd* xdot = nullptr;  // Step: its rate, from the integrator's formula
  const AnalysisResult* result = nullptr;
};
/// Return false to stop (the result then says why: stopped by the observer).
using AnalysisObserver = std::function<bool(const AnalysisProgress&)>;

/// The scalar μ of a structural damping target given by mode (rotor.blade.structural_damping with
/// Target::Mode, docs/theory.md "Structural damping"): the damped modes of blade 1 about the steady state at
/// the model's Ω (the modes analysis) give ζ_n = damping_ratio for mode n (lowest first, counted as in the
/// undamped modes). Secant on ζ_n(μ) from μ = 2ζ/ω_n to 1e-6 relative; the mode is followed by its natural
/// frequency |s|. Sets mu_s (all six) and resolved; a no-op for any other form. Throws std::runtime_error
/// if the steady solve or the iteration fails.
struct DampingTargetResolution {
  double mu_s = 0.0, damping_ratio = 0.0, natural_frequency_hz = 0.0;
  int iterations = 0;
};
DampingTargetResolution resolveStructuralDamping(RotorModel& model, const AnalysisSettings& settings);

class RotorAnalysis {
public:
  RotorAnalysis(RotorModel model, AnalysisSettings settings);

  AnalysisResult steady();
  /// March to t_end_s (default: the settings' t_end_s), starting as analysis.initial_state says.
  AnalysisResult march(const AnalysisObserver& observe = {});
  AnalysisResult march(double t_end_s, const AnalysisObserver& observe = {});
  AnalysisResult marchRevolutions(double revolutions, const AnalysisObserver& observe = {});
  AnalysisResult periodic(const AnalysisObserver& observe = {});
  AnalysisResult trim(const AnalysisObserver& observe = {});
  AnalysisResult modes();
  AnalysisResult run(const AnalysisObserver& observe = {});

  const RotorModel& model() const { return model_; }
  const AnalysisSettings& settings() const { return settings_; }
  AnalysisSettings& settings() { return settings_; }

private:
  /// Resolves a modal damping target (resolveStructuralDamping) once; a failed result if that fails.
  std::optional<AnalysisResult> resolveDamping();
  RotorModel model_;
  AnalysisSettings settings_;
};

}  // namespace rotorsim
