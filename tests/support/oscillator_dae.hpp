// Closed-form test DAEs for the time integrators (tests/unit/test_sdirk.cpp, test_generalized_alpha.cpp).
//   OscillatorDae: ẍ + ω²x = 0 as a nonlinear index-1 DAE with an algebraic unknown z,
//     x' − v = 0,   v' + ω² z = 0,   z³ + z − (x³ + x) = 0   (so z = x),
//     x = cos ωt, v = −ω sin ωt, z = x.
//   DecayDae: y' − λ y = 0 (λ < 0: a stiff mode).
#pragma once
#include <cmath>

#include "rotorsim/assembly/dae_system.hpp"

namespace rotorsim::testing {

class OscillatorDae final : public DaeSystem {
public:
  explicit OscillatorDae(double omega) : w_(omega) {
    jac_.resize(3);
    for (const auto& b : kBlocks) jac_.declareBlock(b[0], b[1], 1, 1);
    jac_.finalize();
    for (int k = 0; k < 6; ++k) h_[k] = jac_.blockHandle<1>(kBlocks[k][0], kBlocks[k][1], 1);
    ones_.setOnes(3);
    rows_ = Eigen::Vector3d(w_, w_ * w_, 1.0);  // sizes of x', v', z terms with x ~ 1
    mask_ = Eigen::Vector3d(1, 1, 0);
  }
  int size() const override { return 3; }
  BlockSparseMatrix& jacobian() override { return jac_; }
  void evaluate(double, const Eigen::VectorXd& x, const Eigen::VectorXd& xd, double c, Eigen::VectorXd& r,
                bool want_jacobian) override {
    const double X = x(0), V = x(1), Z = x(2);
    r(0) = xd(0) - V;
    r(1) = xd(1) + w_ * w_ * Z;
    r(2) = Z * Z * Z + Z - (X * X * X + X);
    if (!want_jacobian) return;
    jac_.setZero();
    const double v[6] = {c, -1.0, c, w_ * w_, -(3 * X * X + 1), 3 * Z * Z + 1};
    for (int k = 0; k < 6; ++k) jac_.add(h_[k], Eigen::Matrix<double, 1, 1>(v[k]));
  }
  const Eigen::VectorXd& rowScale() const override { return rows_; }
  const Eigen::VectorXd& colScale() const override { return ones_; }
  const Eigen::VectorXd& differentialMask() const override { return mask_; }

  Eigen::VectorXd exact(double t) const {
    return Eigen::Vector3d(std::cos(w_ * t), -w_ * std::sin(w_ * t), std::cos(w_ * t));
  }
  Eigen::VectorXd exactRate(double t) const {
    return Eigen::Vector3d(-w_ * std::sin(w_ * t), -w_ * w_ * std::cos(w_ * t), -w_ * std::sin(w_ * t));
  }

private:
  static constexpr int kBlocks[6][2] = {{0, 0}, {0, 1}, {1, 1}, {1, 2}, {2, 0}, {2, 2}};
  double w_;
  BlockSparseMatrix jac_;
  BlockHandleN<1> h_[6];
  Eigen::VectorXd ones_, rows_, mask_;
};

class DecayDae final : public DaeSystem {
public:
  explicit DecayDae(double lambda) : l_(lambda) {
    jac_.resize(1);
    jac_.declareBlock(0, 0, 1, 1);
    jac_.finalize();
    h_ = jac_.blockHandle<1>(0, 0, 1);
    ones_.setOnes(1);
    rows_.setConstant(1, std::abs(lambda));
  }
  int size() const override { return 1; }
  BlockSparseMatrix& jacobian() override { return jac_; }
  void evaluate(double, const Eigen::VectorXd& x, const Eigen::VectorXd& xd, double c, Eigen::VectorXd& r,
                bool want_jacobian) override {
    r(0) = xd(0) - l_ * x(0);
    if (!want_jacobian) return;
    jac_.setZero();
    jac_.add(h_, Eigen::Matrix<double, 1, 1>(c - l_));
  }
  const Eigen::VectorXd& rowScale() const override { return rows_; }
  const Eigen::VectorXd& colScale() const override { return ones_; }
  const Eigen::VectorXd& differentialMask() const override { return ones_; }

private:
  double l_;
  BlockSparseMatrix jac_;
  BlockHandleN<1> h_;
  Eigen::VectorXd ones_, rows_;
};

}  // namespace rotorsim::testing
