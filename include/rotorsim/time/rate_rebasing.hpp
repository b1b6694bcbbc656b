// DaeSystem::acceptState for one-step methods whose history is a state and its rate (x_n, ẋ_n):
// acceptState re-expresses states (rotation parameters in moved references), not rates. The rate goes
// through as two pseudo-states y± = x_n ± h ẋ_n, and ẋ_n' = (y+' − y−')/(2h) afterwards: the central
// difference of the nonlinear change of parameters along ẋ_n, exact for unknowns the change leaves alone
// and O(h²) for moved rotations. Components acceptState did not touch keep their rate bit for bit.
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "rotorsim/assembly/dae_system.hpp"

namespace rotorsim {

class RateRebasing {
public:
  explicit RateRebasing(int n) {
    x0_.setZero(n);
    ym_.setZero(n);
    yp_.setZero(n);
  }
  /// acceptState(x, {y−, y+, others…}) and the rate re-expressed; `others` are further states (e.g. x_{n−1}).
  void accept(DaeSystem& sys, Eigen::VectorXd& x, Eigen::VectorXd& xdot, double h,
              Eigen::VectorXd* other = nullptr) {
    x0_ = x;
    ym_ = x - h * xdot;
    yp_ = x + h * xdot;
    hist_.clear();  // keeps the capacity of 3 it was made with: no allocation
    hist_.push_back(&ym_);
    hist_.push_back(&yp_);
    if (other) hist_.push_back(other);
    sys.acceptState(x, hist_);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const double xi = x0_(i), vi = xdot(i);
      if (x(i) != xi || ym_(i) != xi - h * vi || yp_(i) != xi + h * vi)
        xdot(i) = (yp_(i) - ym_(i)) / (2.0 * h);
    }
  }

private:
  Eigen::VectorXd x0_, ym_, yp_;
  std::vector<Eigen::VectorXd*> hist_ = std::vector<Eigen::VectorXd*>(3, nullptr);
};

}  // namespace rotorsim
