#pragma once
// The vehicles for ParaView: one .vtp a written step (and vehicles.pvd), each vehicle a body
// box and its wheels as discs, placed by the vehicle's DOFs on the displaced deck. A wheel in
// contact stands exactly on the deck surface (its deflection plus the road); a wheel that has
// lifted off is drawn above it by its gap. The body rides on the deck under its wheels, and its
// motion relative to that deck can be exaggerated. Cell data: part (0 body, 1 wheel), vehicle,
// wheel (from 1, as in the CSV files; 0 for a body), contact_force (N), in_contact (1, 0; -1 for
// a body); point data: deck_deflection, the deck deflection each point rides on, for keeping the
// vehicles on a deck drawn with exaggerated displacement. road.vtp: the rigid approach and exit
// road under the drawn vehicles, off the deck (flat, at the lanes' level).

#include <memory>
#include <string>
#include <vector>

#include "io/vtk/pvd_collection.hpp"
#include "plugins/vbi/coupled_solver.hpp"

namespace trestle::vbi {

class VehicleSeries final : public VbiObserver {
 public:
  VehicleSeries(const std::string& dir, FrameSchedule schedule, double body_exaggeration = 1.0);
  void observe(const CoupledRun& run) override;
  // Writes vehicles.pvd and road.vtp; returns their paths.
  std::vector<std::string> finish() const;
  std::size_t frames() const { return series_.size(); }

 private:
  FrameSchedule schedule_;
  double exaggeration_;
  PvdSeries series_;
  // The stretch of road each vehicle was drawn on, in its first wheel's lane coordinates.
  struct RoadStrip {
    std::shared_ptr<const Lane> lane;
    double offset = 0, half_width = 0;  // of the strip's centre from the lane's, and its half width, m
    double s_lo = 1e300, s_hi = -1e300;
  };
  std::vector<RoadStrip> roads_;
  std::string dir_;
};

// Wheel radius drawn for a vehicle: in proportion to its wheelbase or track, within 3-55 cm.
double drawn_wheel_radius(const VehicleModel& vehicle);

}  // namespace trestle::vbi
