#pragma once
// How far a vehicle has travelled along its lane: its speed is piecewise linear in time, each
// piece at a constant acceleration, and the last piece lasts for ever. The speed never goes
// below zero: braking at a constant rate ends at rest, and a vehicle never drives backwards.

#include <utility>
#include <vector>

namespace trestle::vbi {

class SpeedProfile {
 public:
  // Speed v0 from t = 0 on, changing at `acceleration` (negative: braking, until it stops).
  static SpeedProfile constant_acceleration(double v0, double acceleration);
  // Speed v0 at t = 0, then straight lines through the (time, speed) points, constant after
  // the last. Times must increase and speeds be non-negative (std::invalid_argument).
  static SpeedProfile through_points(double v0, const std::vector<std::pair<double, double>>& points);

  double distance(double t) const;      // travelled since t = 0, m
  double speed(double t) const;         // m/s, >= 0
  double acceleration(double t) const;  // m/s^2; at a corner, the one of the piece that starts there

 private:
  struct Piece {
    double t0, v0, a, s0;  // start time, speed and distance there; constant acceleration
  };
  std::vector<Piece> pieces_;
  const Piece& piece_at(double t) const;
  void append(double t0, double v0, double a);
};

}  // namespace trestle::vbi
