#pragma once
// The registries a deck is read against. Each module adds its classes with a register_*()
// function; the program (or a test) owns one Registries and passes it by reference, so there
// is no global state and two independent sets can coexist.

#include <functional>
#include <memory>

#include "core/element.hpp"
#include "core/model.hpp"
#include "core/parameter.hpp"
#include "core/registry.hpp"

namespace trestle {

// A class of element: built from one validated deck item and the model it joins (for node
// coordinates and property lookups). The reader adds the element to the model.
struct ElementType {
  Schema schema;
  std::function<std::unique_ptr<Element>(const ItemInput&, const Model&)> create;
};

// Any other model item (node, material, support, load, generator): it edits the model itself.
struct ModelItemType {
  Schema schema;
  std::function<void(const ItemInput&, Model&)> build;
};

struct Registries {
  Registry<ElementType> elements{"element"};
  Registry<ModelItemType> model_items{"model item"};
  // Items a plugin adds inside <analysis> (its settings, stored with Model::extension()).
  Registry<ModelItemType> analysis_items{"analysis item"};
};

// Nodes, materials, sections, fixed DOFs and nodal loads.
void register_core_items(Registries& registries);
// Time functions and moving loads (called by register_core_items).
void register_load_items(Registries& registries);

}  // namespace trestle
