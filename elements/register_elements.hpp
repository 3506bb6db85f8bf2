#pragma once
#include "core/registries.hpp"

namespace trestle {
// Adds the built-in elements (beam2d, frame3d, spring, point_mass) and the model items that
// build elements (elastic_support, grillage).
void register_elements(Registries& registries);
}  // namespace trestle
