#pragma once
// A small second-order system with dense matrices (an oscillator, a vehicle, a modal system).

#include <Eigen/Dense>

#include "solvers/second_order_system.hpp"

namespace trestle {

class DenseSystem final : public SecondOrderSystem {
 public:
  DenseSystem(Eigen::MatrixXd M, Eigen::MatrixXd C, Eigen::MatrixXd K)
      : M_(std::move(M)), C_(std::move(C)), K_(std::move(K)) {}

  Eigen::Index size() const override { return M_.rows(); }
  void add_mass_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const override { y.noalias() += s * (M_ * x); }
  void add_damping_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const override { y.noalias() += s * (C_ * x); }
  void add_stiffness_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const override { y.noalias() += s * (K_ * x); }
  void factor_effective(double cm, double cc, double ck) override { lu_.compute(cm * M_ + cc * C_ + ck * K_); }
  void solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) const override { x = lu_.solve(b); }

 private:
  Eigen::MatrixXd M_, C_, K_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

// Uncoupled equations q'' + c_i q' + k_i q = p_i with unit mass (modal coordinates).
class DiagonalSystem final : public SecondOrderSystem {
 public:
  DiagonalSystem(Eigen::VectorXd c, Eigen::VectorXd k) : c_(std::move(c)), k_(std::move(k)) {}
  Eigen::Index size() const override { return k_.size(); }
  void add_mass_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const override { y += s * x; }
  void add_damping_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const override {
    y += s * c_.cwiseProduct(x);
  }
  void add_stiffness_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const override {
    y += s * k_.cwiseProduct(x);
  }
  void factor_effective(double cm, double cc, double ck) override {
    inverse_ = (Eigen::VectorXd::Constant(k_.size(), cm) + cc * c_ + ck * k_).cwiseInverse();
  }
  void solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) const override { x = inverse_.cwiseProduct(b); }

 private:
  Eigen::VectorXd c_, k_, inverse_;
};

}  // namespace trestle
