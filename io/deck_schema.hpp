#pragma once
// The schemas and field bindings of the deck's own elements: the root <trestle>, <model>,
// <plugin>, <include>, <analysis> (<modal>, <transient>, <rayleigh>, <modal_damping>),
// <recorders> and <references>. The deck reader (deck_reader.cpp) validates a deck against
// them and reads it through them; the deck reference is generated from them. Registered items
// (elements, loads, plugins' items) have their schemas in their registries instead.
#include <string>
#include <utility>
#include <vector>

#include "core/registries.hpp"
#include "core/schema_binding.hpp"
#include "io/deck.hpp"

namespace trestle::deck_items {

// The root's version is checked when a file is opened (XmlReader::open), before its elements
// are validated and for fragments too; its one name is this.
inline constexpr const char* version_attribute = "version";

struct RootInput {
  std::string title;
};
struct ModelInput {
  int dimension = 3;
};
// <plugin> and <include>: a file, relative to the file that names it.
struct FileInput {
  std::string file;
};
using NodeValue = TransientDeckSettings::NodeValue;
using ModalDamping = std::pair<int, double>;  // (1-based mode, ratio), as Deck::modal_damping

// With registries, the schemas include the items and attributes they add (analysis items,
// output writers, integrator presets); without, the built-in ones only.
const FieldBinding<RootInput>& root_binding();
Schema root_schema(const Registries* registries);
const FieldBinding<ModelInput>& model_binding();
Schema model_schema();
const FieldBinding<FileInput>& plugin_binding();
Schema plugin_schema();
const FieldBinding<FileInput>& include_binding();
Schema include_schema();

const FieldBinding<ModalSettings>& modal_binding();
const FieldBinding<NodeValue>& initial_displacement_binding();
const FieldBinding<NodeValue>& initial_velocity_binding();
// read_transient turns duration or n_steps (one of them) into the number of steps.
FieldBinding<TransientDeckSettings> transient_binding(const Registries* registries);
const FieldBinding<RayleighDeckSettings>& rayleigh_binding();
const FieldBinding<ModalDamping>& modal_damping_binding();
Schema analysis_schema(const Registries* registries);

// The built-in recorders, in the order of recorder_types().
const std::vector<FieldBinding<RecorderSpec>>& recorder_bindings();
const FieldBinding<ParaviewSettings>& paraview_binding();
Schema recorders_schema(const Registries* registries);

const FieldBinding<DisplacementReference>& displacement_ref_binding();
const FieldBinding<FrequencyReference>& frequency_ref_binding();
Schema references_schema();

}  // namespace trestle::deck_items
