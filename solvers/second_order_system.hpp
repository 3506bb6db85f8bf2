#pragma once
// The abstract second-order system M a + C v + K u = f that the time integrators work on
// (after MFEM's SecondOrderTimeDependentOperator). The integrator never sees a mesh: an FE
// model, a vehicle, a coupled system or a one-DOF oscillator are all the same to it.

#include <Eigen/Core>

namespace trestle {

class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;
  virtual Eigen::Index size() const = 0;
  // y += s * (M x), s * (C x), s * (K x).
  virtual void add_mass_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const = 0;
  virtual void add_damping_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const = 0;
  virtual void add_stiffness_times(const Eigen::VectorXd& x, double s, Eigen::VectorXd& y) const = 0;
  // y += s (C v + K u): one call so that a system can fuse the products.
  virtual void add_damping_stiffness_times(const Eigen::VectorXd& v, const Eigen::VectorXd& u, double s,
                                           Eigen::VectorXd& y) const {
    add_damping_times(v, s, y);
    add_stiffness_times(u, s, y);
  }
  // Prepares solves with the effective matrix cm M + cc C + ck K. Integrators call it once for
  // a constant time step, so a linear system factors once per run.
  virtual void factor_effective(double cm, double cc, double ck) = 0;
  virtual void solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) const = 0;
};

}  // namespace trestle
