#pragma once
// Vertical point forces travelling along a lane at constant speed: one force, or an axle
// train at fixed spacing. An axle may carry a mass, whose inertia then joins the equations
// (a moving mass: the mass follows the deck point under it, with the convective accelerations
// of a moving point).

#include <memory>
#include <string>
#include <vector>

#include "core/lane.hpp"

namespace trestle {

struct Axle {
  double offset = 0;  // m, along the lane from the load's reference point (negative: behind)
  double force = 0;   // N, downward
  double mass = 0;    // kg: moving mass (0: a pure force)
};

class MovingLoad {
 public:
  // The reference point is at `start` (m along the lane; negative: before the deck) at t = 0
  // and moves at `speed` (m/s; negative: backwards along the lane).
  MovingLoad(std::string id, std::shared_ptr<const Lane> lane, std::vector<Axle> axles, double speed, double start);

  const std::string& id() const { return id_; }
  const Lane& lane() const { return *lane_; }
  const std::vector<Axle>& axles() const { return axles_; }
  double speed() const { return speed_; }
  // Distance of axle k along the lane at time t.
  double axle_position(std::size_t k, double t) const { return start_ + speed_ * t + axles_[k].offset; }
  bool has_mass() const;
  // The time at which the last axle has left the lane (when speed != 0).
  double exit_time() const;
  // Where the deck defines it (for messages).
  const SourceLocation& where() const { return where_; }
  void set_where(SourceLocation w) { where_ = std::move(w); }

 private:
  std::string id_;
  std::shared_ptr<const Lane> lane_;
  std::vector<Axle> axles_;
  double speed_, start_;
  SourceLocation where_;
};

}  // namespace trestle
