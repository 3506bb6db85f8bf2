#pragma once
// Loads plugins (core/plugin_api.hpp) into a set of registries.
//
// Lifetime: a loaded plugin stays loaded until the process ends. Its code backs the entries it
// registered and every element or model item built from them (vtables, std::function targets),
// and these may outlive any one Registries or Model; unloading would leave them dangling.

#include <string>

#include "core/registries.hpp"

namespace trestle {

// Opens the shared library at `path`, checks its ABI version and adds its classes to
// `registries`, each recorded as registered by the file's canonical path. Loading a file already loaded into
// `registries` does nothing. Throws InputError (without a location; the caller adds one) with
// a one-line message naming the file: missing file, not a loadable library, missing entry
// point, wrong ABI version, a name another module or plugin already registered.
void load_plugin(const std::string& path, Registries& registries);

}  // namespace trestle
