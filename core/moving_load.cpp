#include "core/moving_load.hpp"

#include <algorithm>
#include <limits>

namespace trestle {

MovingLoad::MovingLoad(std::string id, std::shared_ptr<const Lane> lane, std::vector<Axle> axles, double speed,
                       double start)
    : id_(std::move(id)), lane_(std::move(lane)), axles_(std::move(axles)), speed_(speed), start_(start) {}

bool MovingLoad::has_mass() const {
  return std::any_of(axles_.begin(), axles_.end(), [](const Axle& a) { return a.mass > 0; });
}

double MovingLoad::exit_time() const {
  if (speed_ == 0) return std::numeric_limits<double>::infinity();
  double t = 0;
  for (const auto& a : axles_) {
    const double exit = speed_ > 0 ? lane_->length() : 0.0;
    t = std::max(t, (exit - start_ - a.offset) / speed_);
  }
  return t;
}

}  // namespace trestle
