#pragma once
// A deck after reading: the model, analysis settings and reference values to compare with.

#include <memory>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/registries.hpp"

namespace trestle {

// The deck format version this build reads (the `version` attribute of <trestle>).
inline constexpr int deck_format_version = 1;

struct ModalSettings {
  int n_modes = 6;
  std::string method = "automatic";  // automatic, sparse, dense
};

// A published or independent value to print beside Trestle's result.
struct DisplacementReference {
  std::string label;
  std::size_t node = 0;
  std::string node_ref;  // as written, for printing
  Dof dof = Dof::uz;
  double value = 0;  // m or rad
};

struct FrequencyReference {
  std::string label;
  int mode = 0;        // 1-based mode number, or 0 to pick by direction
  int direction = -1;  // 0 x, 1 y, 2 z: the rank-th mode dominated by this direction
  int rank = 1;
  double value = 0;    // Hz
};

struct Deck {
  std::string path;
  std::string title;
  std::unique_ptr<Model> model;
  ModalSettings modal;
  std::vector<DisplacementReference> displacement_refs;
  std::vector<FrequencyReference> frequency_refs;
};

// Reads and validates a deck, building its model with the classes in `registries`. Throws
// InputError (file:line:column: message) on any problem in the file or the files it includes.
Deck read_deck(const std::string& path, const Registries& registries);
// The same from text in memory; `name` stands for the file in messages and is the base of
// relative include paths.
Deck read_deck_text(const std::string& name, std::string text, const Registries& registries);

// Schemas of the deck's own structure (root, model, include, analysis, references), for the
// generated reference.
std::vector<Schema> deck_structure_schemas();

}  // namespace trestle
