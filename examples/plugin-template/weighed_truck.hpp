#pragma once
// A vehicle template: a two-axle vehicle described by what a weighbridge and a tape measure
// give (its two static axle loads and its wheelbase) instead of by its body's mass and the
// position of its centre of mass. It builds the same VehicleModel as the VBI plugin's
// half_car, so the kernel couples it to the bridge like any other vehicle.

#include "plugins/vbi/vehicle.hpp"

namespace example {

struct WeighedTruck {
  std::string id;
  double front_axle_load = 0;     // N, static, on a level rigid road
  double rear_axle_load = 0;      // N
  double wheelbase = 0;           // m
  double radius_of_gyration = 0;  // m, of the body about its transverse axis through its centre of mass
  trestle::vbi::WheelSpec axle;   // suspension, tyre and unsprung mass of each axle (x unused)
};

// The half car with these axle loads: body mass (F_front + F_rear) / g - 2 m_wheel, centre of
// mass where the body's weight splits as the axle loads less the wheels' own weights.
// Throws std::invalid_argument unless each axle load exceeds its axle's own weight (which also
// keeps the centre of mass inside the wheelbase).
trestle::vbi::VehicleSpec half_car_from_axle_loads(const WeighedTruck& t, double gravity);

}  // namespace example
