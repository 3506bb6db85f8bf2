// A well-formed test plugin: registers a model item <test_marker count="..."/> that adds
// `count` to a counter kept with the model.
#include "core/plugin_api.hpp"

namespace {

struct MarkerCount {
  long total = 0;
};

void register_marker(trestle::Registries& r) {
  trestle::Schema s("test_marker", "Test plugin item: adds count to a counter kept with the model.");
  s.add(trestle::ParamSpec::integer("count", "What to add.").defaults_to("1").at_least(0));
  r.model_items.add("test_marker", {s, [](const trestle::ItemInput& in, trestle::Model& m) {
                                      m.extension<MarkerCount>().total += in.params.integer("count");
                                    }});
}

}  // namespace

TRESTLE_PLUGIN(register_marker)
