#pragma once
// Rayleigh damping C = alpha M + beta K. The damping ratio at circular frequency w is
// zeta(w) = alpha / (2 w) + beta w / 2; from a ratio zeta wanted at w1 and w2,
//   alpha = 2 zeta w1 w2 / (w1 + w2),  beta = 2 zeta / (w1 + w2).

namespace trestle {

struct RayleighDamping {
  double alpha = 0;  // 1/s, mass-proportional
  double beta = 0;   // s, stiffness-proportional

  static RayleighDamping from_ratio(double zeta, double omega1, double omega2) {
    return {2 * zeta * omega1 * omega2 / (omega1 + omega2), 2 * zeta / (omega1 + omega2)};
  }
  double ratio(double omega) const { return alpha / (2 * omega) + beta * omega / 2; }
  bool any() const { return alpha != 0 || beta != 0; }
};

}  // namespace trestle
