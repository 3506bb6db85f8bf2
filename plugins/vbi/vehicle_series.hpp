#pragma once
// The vehicles for ParaView: one .vtp a written step (and vehicles.pvd), each vehicle a body
// box and its wheels as discs, placed by the vehicle's DOFs on the displaced deck. A wheel in
// contact stands exactly on the deck surface (its deflection plus the road); a wheel that has
// lifted off is drawn above it by its gap. The body's motion relative to the static position
// can be exaggerated. Cell data: part (0 body, 1 wheel), vehicle, wheel, contact_force (N),
// in_contact (1, 0; -1 for a body); point data: deck_deflection, the deck deflection each point
// rides on, for keeping the vehicles on a deck drawn with exaggerated displacement.

#include <string>

#include "io/vtk/pvd_collection.hpp"
#include "plugins/vbi/coupled_solver.hpp"

namespace trestle::vbi {

class VehicleSeries final : public VbiObserver {
 public:
  VehicleSeries(const std::string& dir, FrameSchedule schedule, double body_exaggeration = 1.0);
  void observe(const CoupledRun& run) override;
  std::string finish() const { return series_.write_collection(); }
  std::size_t frames() const { return series_.size(); }

 private:
  FrameSchedule schedule_;
  double exaggeration_;
  PvdSeries series_;
};

// Wheel radius drawn for a vehicle: in proportion to its wheelbase or track, within 3-55 cm.
double drawn_wheel_radius(const VehicleModel& vehicle);

}  // namespace trestle::vbi
