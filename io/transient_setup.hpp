#pragma once
// Turns a deck's <transient>, <rayleigh> and <modal_damping> into solver settings.

#include "core/dof_map.hpp"
#include "io/deck.hpp"
#include "solvers/rayleigh.hpp"
#include "solvers/transient.hpp"

namespace trestle {

// Rayleigh coefficients from the deck: explicit, from two frequencies, or from two modes
// (which runs a modal analysis for them). Zero when the deck gives none.
RayleighDamping resolve_rayleigh(const Deck& deck, const DofMap& map);
// Throws InputError when an initial value is given on a fixed DOF.
TransientSettings transient_settings(const Deck& deck, const DofMap& map, const RayleighDamping& rayleigh);

}  // namespace trestle
