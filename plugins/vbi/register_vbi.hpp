#pragma once
#include <string>

#include "core/registries.hpp"

namespace trestle::vbi {
// Adds the vehicle-bridge plugin's deck items: vehicle types (quarter_car, half_car, full_car,
// truck, moving_force, moving_mass), <road>, <vehicle>, and <analysis><vbi>.
void register_vbi(Registries& registries, const std::string& origin = "trestle::vbi");
}  // namespace trestle::vbi
