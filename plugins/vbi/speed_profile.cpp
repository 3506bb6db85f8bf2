#include "plugins/vbi/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trestle::vbi {

void SpeedProfile::append(double t0, double v0, double a) {
  double s0 = 0;
  if (!pieces_.empty()) {
    const Piece& p = pieces_.back();
    const double dt = t0 - p.t0;
    s0 = p.s0 + p.v0 * dt + 0.5 * p.a * dt * dt;
  }
  pieces_.push_back({t0, v0, a, s0});
}

SpeedProfile SpeedProfile::constant_acceleration(double v0, double acceleration) {
  if (!(v0 >= 0)) throw std::invalid_argument("a vehicle's speed cannot be negative (use direction=\"backward\")");
  SpeedProfile p;
  if (v0 == 0 && acceleration < 0) acceleration = 0;  // braking while stopped: stays put
  p.append(0, v0, acceleration);
  if (acceleration < 0) p.append(v0 / -acceleration, 0, 0);  // stopped
  return p;
}

SpeedProfile SpeedProfile::through_points(double v0, const std::vector<std::pair<double, double>>& points) {
  if (!(v0 >= 0)) throw std::invalid_argument("a vehicle's speed cannot be negative (use direction=\"backward\")");
  SpeedProfile p;
  double t_prev = 0, v_prev = v0;
  for (const auto& [t, v] : points) {
    if (!(t > t_prev))
      throw std::invalid_argument("speed points must come at increasing times after t = 0 (t = " + std::to_string(t) +
                                  " s follows t = " + std::to_string(t_prev) + " s)");
    if (!(v >= 0)) throw std::invalid_argument("a speed point's speed cannot be negative (use direction=\"backward\")");
    p.append(t_prev, v_prev, (v - v_prev) / (t - t_prev));
    t_prev = t, v_prev = v;
  }
  p.append(t_prev, v_prev, 0);
  return p;
}

const SpeedProfile::Piece& SpeedProfile::piece_at(double t) const {
  const auto after = std::upper_bound(pieces_.begin(), pieces_.end(), t, [](double x, const Piece& p) { return x < p.t0; });
  return after == pieces_.begin() ? pieces_.front() : *(after - 1);
}

// Before t = 0 the vehicle is taken to have kept its initial speed.
double SpeedProfile::distance(double t) const {
  const Piece& p = piece_at(t);
  const double dt = t - p.t0;
  if (dt < 0) return p.s0 + p.v0 * dt;
  return p.s0 + p.v0 * dt + 0.5 * p.a * dt * dt;
}

double SpeedProfile::speed(double t) const {
  const Piece& p = piece_at(t);
  return t < p.t0 ? p.v0 : std::max(0.0, p.v0 + p.a * (t - p.t0));
}

double SpeedProfile::acceleration(double t) const {
  const Piece& p = piece_at(t);
  return t < p.t0 ? 0.0 : p.a;
}

}  // namespace trestle::vbi
