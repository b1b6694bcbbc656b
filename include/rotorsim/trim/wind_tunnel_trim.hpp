// Jacobian (Newton) wind-tunnel trim: find controls c (θ0, θ1c, θ1s or the swashplate's height and tilts)
// such that the periodic outputs y(c) (C_T/σ, β1c, β1s) meet the targets y*:
//   r(c) = (y(c) − y*) / tol   (scaled: converged when ‖r‖_∞ ≤ 1)
//   Δc = −J⁻¹ (y − y*),  J = ∂y/∂c by forward differences of periodic solutions (step δ_j per control),
//   step limited to |Δc_j| ≤ max_step_j (the whole step scaled),
//   J kept between iterations with Broyden's update J ← J + (Δy − J Δc) Δcᵀ / (Δcᵀ Δc) while the residual
//   falls by at least `rebuild_ratio` per iteration, rebuilt by differences when it does not; a step that
//   raises the residual is retried from the last point with a fresh J, then halved.
// Every periodic solution starts from the last accepted one (warm start).
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

namespace rotorsim {

/// What trim iterates on: periodic solutions from a current state that can be saved and restored.
class TrimPlant {
public:
  virtual ~TrimPlant() = default;
  /// Periodic solution at `controls`, starting from the current state (left at the solution).
  /// False with `why` if it failed.
  virtual bool periodicSolution(const Eigen::VectorXd& controls, Eigen::VectorXd& achieved,
                                std::string& why) = 0;
  enum class Slot { Base, Best };
  virtual void save(Slot s) = 0;
  virtual void restore(Slot s) = 0;
};

struct TrimOptions {
  Eigen::VectorXd targets, tol;  // per target
  Eigen::VectorXd perturbation;  // finite-difference step per control
  Eigen::VectorXd max_step;      // per control
  std::vector<std::string> target_names, control_names;
  Eigen::VectorXd target_display_scale;  // SI → the unit of the name (e.g. rad → deg) for messages
  int max_iter = 20;
  double rebuild_ratio = 0.5;  // rebuild J unless ‖r_new‖ ≤ rebuild_ratio ‖r_old‖
  int max_halvings = 4;
};

struct TrimIteration {
  int iteration = 0;
  Eigen::VectorXd controls, achieved;
  double residual_norm = 0;       // ‖(y − y*)/tol‖_∞
  bool jacobian_rebuilt = false;  // J was rebuilt by differences before the step that led here
};

struct TrimResult {
  bool converged = false;
  int iterations = 0;          // accepted Newton steps
  int periodic_solutions = 0;  // including the finite-difference ones
  int jacobian_builds = 0;
  TrimIteration best;  // smallest residual (the final one when converged)
  Eigen::MatrixXd jacobian;
  std::string reason;  // why it failed: which target, by how much
};

/// Trim from `c0`. `on_iteration` after every accepted iteration (iteration 0 is the starting point).
/// On return the plant is at the best point (restored from Slot::Best).
TrimResult solveTrim(TrimPlant& plant, const Eigen::VectorXd& c0, const TrimOptions& opt,
                     const std::function<void(const TrimIteration&)>& on_iteration = {});

}  // namespace rotorsim
