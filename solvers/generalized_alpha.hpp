#pragma once
// Implicit time integration of M a + C v + K u = f: the generalized-alpha method of Chung and
// Hulbert (J. Appl. Mech. 60, 1993), with Newmark-beta as its special case alpha_m = alpha_f = 0.
// Equilibrium is enforced at the intermediate instants
//   M a(n+1-alpha_m) + C v(n+1-alpha_f) + K u(n+1-alpha_f) = f(n+1-alpha_f),
// with x(n+1-alpha) = (1 - alpha) x(n+1) + alpha x(n), and Newmark's updates for u and v.
// The unknown is the new acceleration; the effective matrix
//   (1 - alpha_m) M + (1 - alpha_f) gamma dt C + (1 - alpha_f) beta dt^2 K
// is factored once for a constant step.

#include <Eigen/Core>

#include "solvers/second_order_system.hpp"

namespace trestle {

struct IntegratorParameters {
  double alpha_m = 0, alpha_f = 0, beta = 0.25, gamma = 0.5;

  // Newmark-beta; the default is the average acceleration (trapezoidal) rule.
  static IntegratorParameters newmark(double beta = 0.25, double gamma = 0.5);
  // Generalized-alpha with spectral radius rho_inf in [0, 1] at infinite dt (1: no dissipation).
  static IntegratorParameters generalized_alpha(double rho_inf);
};

struct DynamicState {
  double t = 0;
  Eigen::VectorXd u, v, a;
  Eigen::VectorXd f;  // load at t
};

class GeneralizedAlpha {
 public:
  GeneralizedAlpha(SecondOrderSystem& system, double dt, IntegratorParameters p);

  // Starts from u0, v0 at t0 with load f0; the acceleration comes from M a0 = f0 - C v0 - K u0
  // (no solve when the right side is zero, as for a start at rest or in static equilibrium).
  void initialize(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0, const Eigen::VectorXd& f0);
  // Starts from a complete state.
  void initialize(const DynamicState& s);

  // Solves the step to t + dt for the load at t + dt without accepting it; may be called again
  // with another load (coupling iterations) before commit().
  const DynamicState& solve_step(const Eigen::VectorXd& f_next);

  // The same step in two halves, for coupled solvers that add their own terms: the right-hand
  // side of the effective system for the load f_next (predictors are then available), and the
  // step's end state from the acceleration found and the load that actually acted.
  const Eigen::VectorXd& step_rhs(const Eigen::VectorXd& f_next);
  const DynamicState& finish_step(const Eigen::VectorXd& a_next, const Eigen::VectorXd& f_next);
  const Eigen::VectorXd& predicted_u() const { return u_pred_; }
  const Eigen::VectorXd& predicted_v() const { return v_pred_; }
  // Weight of the step-end values in the balance: 1 - alpha_f (stiffness, damping, loads).
  double load_weight() const { return 1 - p_.alpha_f; }
  void commit();
  // Refactors the effective matrix (after the system changed, e.g. attached masses).
  void refactor();

  const DynamicState& state() const { return state_; }
  // The last solved step; valid from solve_step() until commit().
  const DynamicState& trial() const { return trial_; }
  double dt() const { return dt_; }
  const IntegratorParameters& parameters() const { return p_; }

 private:
  SecondOrderSystem& sys_;
  double dt_;
  IntegratorParameters p_;
  DynamicState state_, trial_;
  Eigen::VectorXd u_pred_, v_pred_, rhs_, tmp_, tmp2_;
};

}  // namespace trestle
