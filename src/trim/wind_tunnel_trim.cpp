#include "rotorsim/trim/wind_tunnel_trim.hpp"

#include <cmath>
#include <cstdio>

namespace rotorsim {

namespace {
std::string fmtNumber(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
}  // namespace

TrimResult solveTrim(TrimPlant& plant, const Eigen::VectorXd& c0, const TrimOptions& opt,
                     const std::function<void(const TrimIteration&)>& on_iteration) {
  TrimResult res;
  const int n = static_cast<int>(c0.size());
  const auto norm = [&](const Eigen::VectorXd& y) {
    return ((y - opt.targets).array() / opt.tol.array()).abs().maxCoeff();
  };
  const auto display = [&](int i) {
    return opt.target_display_scale.size() == n ? opt.target_display_scale(i) : 1.0;
  };
  std::string why;
  Eigen::VectorXd c = c0, y(n);
  if (!plant.periodicSolution(c, y, why)) {
    res.reason = "the periodic solution at the initial controls failed: " + why;
    res.best.controls = c;
    res.best.achieved = Eigen::VectorXd::Zero(n);
    return res;
  }
  ++res.periodic_solutions;
  TrimIteration cur{0, c, y, norm(y), false};
  res.best = cur;
  plant.save(TrimPlant::Slot::Best);
  if (on_iteration) on_iteration(cur);

  Eigen::MatrixXd J(n, n);
  bool have_J = false, need_rebuild = true;
  // J by forward differences around the saved base point (c, y); the plant is left at the base.
  const auto buildJacobian = [&]() -> bool {
    for (int j = 0; j < n; ++j) {
      plant.restore(TrimPlant::Slot::Base);
      Eigen::VectorXd cj = c, yj(n);
      cj(j) += opt.perturbation(j);
      if (!plant.periodicSolution(cj, yj, why)) {
        res.reason = "the finite-difference periodic solution for control '" +
                     opt.control_names[static_cast<std::size_t>(j)] + "' failed: " + why;
        plant.restore(TrimPlant::Slot::Base);
        return false;
      }
      ++res.periodic_solutions;
      J.col(j) = (yj - y) / opt.perturbation(j);
    }
    plant.restore(TrimPlant::Slot::Base);
    ++res.jacobian_builds;
    have_J = true;
    need_rebuild = false;
    return true;
  };
  const auto newtonStep = [&](Eigen::VectorXd& dc) -> bool {
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
    if (qr.rank() < n) {
      res.reason = "the trim Jacobian is singular: the controls do not move the targets independently";
      return false;
    }
    dc = -qr.solve(y - opt.targets);
    const double s = (dc.array().abs() / opt.max_step.array()).maxCoeff();
    if (s > 1.0) dc /= s;  // step limiting, direction kept
    return true;
  };

  bool failed = false;
  for (int it = 1; cur.residual_norm > 1.0 && !failed; ++it) {
    if (it > opt.max_iter) break;
    plant.save(TrimPlant::Slot::Base);
    bool fresh = false;
    if (!have_J || need_rebuild) {
      if (!buildJacobian()) {
        failed = true;
        break;
      }
      fresh = true;
    }
    Eigen::VectorXd dc;
    if (!newtonStep(dc)) {
      failed = true;
      break;
    }
    bool accepted = false;
    for (int h = 0; h <= opt.max_halvings && !accepted;) {
      Eigen::VectorXd cn = c + dc, yn(n);
      double rn = 0;
      const bool ok = plant.periodicSolution(cn, yn, why);
      if (ok) {
        ++res.periodic_solutions;
        rn = norm(yn);
      }
      if (ok && rn < cur.residual_norm) {
        const Eigen::VectorXd dy = yn - y;
        J += (dy - J * dc) * dc.transpose() / dc.squaredNorm();  // Broyden
        need_rebuild = rn > opt.rebuild_ratio * cur.residual_norm;
        c = cn;
        y = yn;
        cur = TrimIteration{it, c, y, rn, fresh};
        if (rn < res.best.residual_norm) {
          res.best = cur;
          plant.save(TrimPlant::Slot::Best);
        }
        if (on_iteration) on_iteration(cur);
        accepted = true;
        break;
      }
      plant.restore(TrimPlant::Slot::Base);
      if (!fresh) {  // an old J: rebuild it at the base point and take the full Newton step again
        if (!buildJacobian() || !newtonStep(dc)) {
          failed = true;
          break;
        }
        fresh = true;
        continue;
      }
      dc *= 0.5;
      ++h;
    }
    if (!accepted && !failed) {
      res.reason = "no trim step reduced the residual (" + fmtNumber(cur.residual_norm) +
                   " tolerances) after " + std::to_string(opt.max_halvings) + " step halvings" +
                   (why.empty() ? "" : "; last periodic solution: " + why);
      failed = true;
    }
  }
  res.iterations = cur.iteration;
  res.jacobian = J;
  res.converged = res.best.residual_norm <= 1.0;
  if (!res.converged) {
    std::string miss;
    for (int i = 0; i < n; ++i) {
      const double e = std::abs(res.best.achieved(i) - opt.targets(i));
      if (e > opt.tol(i)) {
        if (!miss.empty()) miss += "; ";
        miss += opt.target_names[static_cast<std::size_t>(i)] + " = " +
                fmtNumber(res.best.achieved(i) * display(i)) + " (target " +
                fmtNumber(opt.targets(i) * display(i)) + ", tol " + fmtNumber(opt.tol(i) * display(i)) + ")";
      }
    }
    const std::string head =
        failed ? res.reason : "no convergence in " + std::to_string(opt.max_iter) + " trim iterations";
    res.reason = "trim failed: " + head + "; not met at the best iteration (" +
                 std::to_string(res.best.iteration) + "): " + miss;
  }
  plant.restore(TrimPlant::Slot::Best);
  return res;
}

}  // namespace rotorsim
