#pragma once
#include <string>

#include "core/registries.hpp"
#include "plugins/vbi/vehicle.hpp"

namespace trestle::vbi {
// Adds the vehicle-bridge plugin's deck items: vehicle types (quarter_car, half_car, full_car,
// truck, moving_force, moving_mass), <road>, <vehicle>, and <analysis><vbi>.
void register_vbi(Registries& registries, const std::string& origin = "trestle::vbi");

// For vehicle templates, here and in other plugins: builds `spec` into a VehicleModel and adds
// it to the deck's vehicle types, so that <vehicle type="spec.id"> can place it. Throws
// InputError at in.where for a duplicate id or a spec VehicleModel rejects.
void add_vehicle_type(const ItemInput& in, Model& model, VehicleSpec spec);
}  // namespace trestle::vbi
