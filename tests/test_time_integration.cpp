// Newmark and generalized-alpha on a one-DOF oscillator, with no mesh: order of accuracy,
// period elongation, energy conservation, damping and spectral radius against the
// textbook formulas (Hughes, The Finite Element Method, 1987, ch. 9; Chung and Hulbert 1993).
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "solvers/dense_system.hpp"
#include "solvers/generalized_alpha.hpp"
#include "solvers/rayleigh.hpp"

using namespace trestle;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using std::numbers::pi;

namespace {

DenseSystem oscillator(double m, double c, double k) {
  return DenseSystem(Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Constant(1, 1, c),
                     Eigen::MatrixXd::Constant(1, 1, k));
}

Eigen::VectorXd scalar(double x) { return Eigen::VectorXd::Constant(1, x); }

// Largest error against the exact damped free vibration u(0) = 1, v(0) = 0 over two periods.
double free_vibration_error(IntegratorParameters p, double steps_per_period) {
  const double omega = 2 * pi, zeta = 0.05, wd = omega * std::sqrt(1 - zeta * zeta);
  auto sys = oscillator(1, 2 * zeta * omega, omega * omega);
  const double dt = 1.0 / steps_per_period;
  GeneralizedAlpha g(sys, dt, p);
  g.initialize(0, scalar(1), scalar(0), scalar(0));
  double worst = 0;
  for (int n = 1; n <= 2 * steps_per_period; ++n) {
    const double t = g.solve_step(scalar(0)).t;
    g.commit();
    const double exact = std::exp(-zeta * omega * t) * (std::cos(wd * t) + zeta * omega / wd * std::sin(wd * t));
    worst = std::max(worst, std::abs(g.state().u[0] - exact));
  }
  return worst;
}

// The amplification matrix of one step on the scaled state (u, dt v, dt^2 a) for an undamped
// oscillator with omega dt = big_omega, found by stepping from unit states. (The scaling is a
// similarity transform: same eigenvalues, better conditioned at large dt.)
Eigen::Matrix3d amplification(IntegratorParameters p, double big_omega) {
  const double omega = 1.0, dt = big_omega / omega;
  auto sys = oscillator(1, 0, omega * omega);
  GeneralizedAlpha g(sys, dt, p);
  Eigen::Matrix3d A;
  for (int j = 0; j < 3; ++j) {
    DynamicState s{0, scalar(j == 0), scalar((j == 1) / dt), scalar((j == 2) / (dt * dt)), scalar(0)};
    g.initialize(s);
    const auto& next = g.solve_step(scalar(0));
    A.col(j) << next.u[0], next.v[0] * dt, next.a[0] * dt * dt;
  }
  return A;
}

double spectral_radius(const Eigen::Matrix3d& A) { return A.eigenvalues().cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("average acceleration and generalized-alpha converge at second order") {
  for (auto p : {IntegratorParameters::newmark(), IntegratorParameters::generalized_alpha(0.8)}) {
    const double e1 = free_vibration_error(p, 40), e2 = free_vibration_error(p, 80), e3 = free_vibration_error(p, 160);
    INFO("errors " << e1 << " " << e2 << " " << e3);
    CHECK_THAT(e1 / e2, WithinAbs(4.0, 0.2));
    CHECK_THAT(e2 / e3, WithinAbs(4.0, 0.1));
  }
}

TEST_CASE("average acceleration: period elongation and no amplitude decay, as the formula says") {
  // The trapezoidal rule's discrete frequency: omega_bar dt = 2 atan(omega dt / 2)
  // (Hughes 1987, section 9.3), so T_bar / T = (omega dt / 2) / atan(omega dt / 2).
  for (double big_omega : {0.1, 0.5, 1.0, 3.0}) {
    const Eigen::Matrix3d A = amplification(IntegratorParameters::newmark(), big_omega);
    const Eigen::Vector3cd lambda = A.eigenvalues();
    // The principal roots are the complex pair; the third (spurious) root is real.
    double theta = 0;
    for (int i = 0; i < 3; ++i)
      if (std::abs(lambda[i].imag()) > 1e-12) theta = std::abs(std::arg(lambda[i]));
    CHECK_THAT(theta, WithinRel(2 * std::atan(big_omega / 2), 1e-12));
    CHECK_THAT(spectral_radius(A), WithinRel(1.0, 1e-12));
    const double elongation = big_omega / theta;  // T_bar / T
    CHECK_THAT(elongation, WithinRel((big_omega / 2) / std::atan(big_omega / 2), 1e-12));
  }
}

TEST_CASE("average acceleration conserves the energy of an undamped oscillator to round-off") {
  const double m = 2.5, k = 400.0;
  auto sys = oscillator(m, 0, k);
  GeneralizedAlpha g(sys, 0.013, IntegratorParameters::newmark());
  g.initialize(0, scalar(0.02), scalar(-0.3), scalar(0));
  auto energy = [&](const DynamicState& s) { return 0.5 * m * s.v[0] * s.v[0] + 0.5 * k * s.u[0] * s.u[0]; };
  const double e0 = energy(g.state());
  double worst = 0;
  for (int n = 0; n < 5000; ++n) {
    g.solve_step(scalar(0));
    g.commit();
    worst = std::max(worst, std::abs(energy(g.state()) - e0) / e0);
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("damped free decay: the logarithmic decrement gives back the damping ratio") {
  const double omega = 2 * pi * 3.0, zeta = 0.03;
  auto sys = oscillator(1, 2 * zeta * omega, omega * omega);
  const double T = 2 * pi / omega, dt = T / 400;
  GeneralizedAlpha g(sys, dt, IntegratorParameters::newmark());
  g.initialize(0, scalar(1), scalar(0), scalar(0));
  std::vector<double> peaks;
  double prev2 = 0, prev1 = 1;
  for (int n = 0; n < 400 * 6; ++n) {
    const double u = g.solve_step(scalar(0)).u[0];
    g.commit();
    if (prev1 > prev2 && prev1 > u && n > 1) peaks.push_back(prev1);
    prev2 = prev1;
    prev1 = u;
  }
  REQUIRE(peaks.size() >= 4);
  const double delta = std::log(peaks[0] / peaks[3]) / 3;
  CHECK_THAT(delta / std::sqrt(4 * pi * pi + delta * delta), WithinRel(zeta, 2e-3));
}

TEST_CASE("generalized-alpha: spectral radius at large omega dt equals rho_infinity") {
  // At infinite dt the method is designed to have a triple root -rho_inf, so the
  // characteristic polynomial tends to (lambda + rho)^3: its coefficients (trace, sum of
  // principal 2x2 minors, determinant) are checked tightly. The roots of a triple root move
  // by the cube root of round-off (about 1e-5), so the radius itself is checked to 1e-4.
  for (double rho : {0.0, 0.3, 0.6, 0.9, 1.0}) {
    const Eigen::Matrix3d A = amplification(IntegratorParameters::generalized_alpha(rho), 1e7);
    const double minors = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0) + A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0) +
                          A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
    CHECK_THAT(A.trace(), WithinAbs(-3 * rho, 1e-9));
    CHECK_THAT(minors, WithinAbs(3 * rho * rho, 1e-9));
    CHECK_THAT(A.determinant(), WithinAbs(-rho * rho * rho, 1e-9));
    const double r = spectral_radius(A);
    INFO("rho_inf " << rho << ": spectral radius " << r);
    CHECK_THAT(r, WithinAbs(rho, 1e-4));
  }
  // Low frequencies are hardly touched: second order, little dissipation.
  CHECK_THAT(spectral_radius(amplification(IntegratorParameters::generalized_alpha(0.5), 0.01)),
             WithinAbs(1.0, 1e-5));
}

TEST_CASE("Rayleigh damping gives exactly the requested ratio at its two frequencies") {
  const double w1 = 2 * pi * 3.0, w2 = 2 * pi * 25.0;
  const auto r = RayleighDamping::from_ratio(0.03, w1, w2);
  CHECK_THAT(r.ratio(w1), WithinRel(0.03, 1e-14));
  CHECK_THAT(r.ratio(w2), WithinRel(0.03, 1e-14));
  CHECK(r.ratio(std::sqrt(w1 * w2)) < 0.03);  // below the target between the two
}
