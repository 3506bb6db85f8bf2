// A test plugin that registers a name marker_plugin also registers: loading both must fail
// naming both files.
#include "core/plugin_api.hpp"

namespace {

void register_clash(trestle::Registries& r) {
  r.model_items.add("test_marker", {trestle::Schema("test_marker", "Clashes with marker_plugin."),
                                    [](const trestle::ItemInput&, trestle::Model&) {}});
}

}  // namespace

TRESTLE_PLUGIN(register_clash)
