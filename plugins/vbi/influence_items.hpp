#pragma once
#include <string>

#include "core/registries.hpp"

namespace trestle::vbi {
// Adds <analysis><influence> (register_vbi() calls it).
void register_influence(Registries& registries, const std::string& origin);
}  // namespace trestle::vbi
