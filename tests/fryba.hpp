#pragma once
// Fryba's series solution (Vibration of Solids and Structures under Moving Loads, 1972,
// ch. 1) for a constant force P crossing an undamped simply supported Euler-Bernoulli beam:
// the deflection (positive down) at x while the force is on the beam, 0 <= t <= L / v.

#include <cmath>
#include <numbers>

namespace trestle::test {

struct FrybaBeam {
  double L, EI, mu;  // span (m), bending stiffness (N m^2), mass per length (kg/m)
  double omega(int n) const { return std::pow(n * std::numbers::pi / L, 2) * std::sqrt(EI / mu); }
  // The speed at which the force's frequency pi v / L equals the first natural frequency.
  double critical_speed() const { return omega(1) * L / std::numbers::pi; }

  double deflection(double P, double v, double x, double t, int n_terms = 60) const {
    const double c = 2 * P / (mu * L), Om = std::numbers::pi * v / L;
    double w = 0;
    for (int n = 1; n <= n_terms; ++n) {
      const double wn = omega(n), f = n * Om;
      const double q = std::abs(wn - f) < 1e-9 * wn  // resonance: the limit of the general term
                           ? c * (std::sin(wn * t) - wn * t * std::cos(wn * t)) / (2 * wn * wn)
                           : c / (wn * wn - f * f) * (std::sin(f * t) - f / wn * std::sin(wn * t));
      w += q * std::sin(n * std::numbers::pi * x / L);
    }
    return w;
  }
};

}  // namespace trestle::test
