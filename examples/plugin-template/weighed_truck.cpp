#include "weighed_truck.hpp"

#include <stdexcept>

namespace example {

trestle::vbi::VehicleSpec half_car_from_axle_loads(const WeighedTruck& t, double g) {
  const double wheel_weight = t.axle.mass * g;
  const double body_front = t.front_axle_load - wheel_weight;  // the body's weight on each axle, N
  const double body_rear = t.rear_axle_load - wheel_weight;
  if (!(body_front > 0 && body_rear > 0))
    throw std::invalid_argument("weighed_truck '" + t.id + "': each axle load must exceed the axle's own weight wheel_mass g = " +
                                std::to_string(wheel_weight) + " N");
  trestle::vbi::VehicleSpec v;
  v.id = t.id;
  v.template_name = "weighed_truck";
  v.body_mass = (body_front + body_rear) / g;
  v.pitch = true;
  v.pitch_inertia = v.body_mass * t.radius_of_gyration * t.radius_of_gyration;
  // Moments about the centre of mass: body_front a = body_rear b with a + b = wheelbase.
  const double a = t.wheelbase * body_rear / (body_front + body_rear);  // front axle ahead of it
  trestle::vbi::WheelSpec front = t.axle, rear = t.axle;
  front.x = a;
  rear.x = a - t.wheelbase;
  v.wheels = {front, rear};
  return v;
}

}  // namespace example
