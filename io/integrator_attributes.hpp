#pragma once
// The integrator attributes of <transient>: `integrator` names a registered preset
// (Registries::integrators, core/integrator_preset.hpp), and the attributes of every preset
// are attributes of <transient>, each read only by the preset that declares it.

#include "core/registries.hpp"

namespace trestle {

// Adds `integrator` (a choice among the registered presets) and the presets' attributes, as
// optional ones (a preset's own required attributes are checked by read_integrator). Throws
// InputError when two presets declare one attribute name differently.
void add_integrator_attributes(Schema& transient, const Registries& registries);

struct IntegratorChoice {
  std::string preset;  // its registered name
  IntegratorParameters parameters;
};

// The preset that <transient> names, and its parameters. Throws InputError at the attribute when
// it belongs to another preset only, or at <transient> when the preset's required attribute
// is missing or its values are out of range together.
IntegratorChoice read_integrator(const ItemInput& transient, const Registries& registries);

}  // namespace trestle
