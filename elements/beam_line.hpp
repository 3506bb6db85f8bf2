#pragma once
// <beam_line>: a straight line of beam2d or frame3d elements along +x, generated from its
// length (or its spans), its divisions, its supports and its named stations, so that a simply
// supported or continuous beam is a few lines of a deck.

#include "core/registries.hpp"

namespace trestle {

// Adds the <beam_line> model item (register_elements() calls it).
void register_beam_line(Registries& registries);

}  // namespace trestle
