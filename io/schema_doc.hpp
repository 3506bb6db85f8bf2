#pragma once
// Generates the deck reference (docs/deck-reference.md) from the parameter schemas, so the
// documentation cannot drift from what the reader accepts.

#include <string>

#include "core/registries.hpp"

namespace trestle {
std::string deck_reference_markdown(const Registries& registries);
}
