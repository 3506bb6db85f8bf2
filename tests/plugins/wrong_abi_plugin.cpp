// A test plugin built for another plugin ABI version: the loader must refuse it before it
// calls the registration function.
#include <cstdlib>

#include "core/plugin_api.hpp"

TRESTLE_PLUGIN_EXPORT int trestle_plugin_abi_version() { return TRESTLE_PLUGIN_ABI_VERSION + 1; }
TRESTLE_PLUGIN_EXPORT void trestle_register_plugin(trestle::Registries*) { std::abort(); }
