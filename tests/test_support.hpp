#pragma once
// Helpers shared by the tests: the built-in registries and decks from text.

#include <cstdio>
#include <string>

#include "core/registries.hpp"
#include "elements/register_elements.hpp"
#include "io/deck.hpp"

namespace trestle::test {

inline const Registries& builtin() {
  static const Registries r = [] {
    Registries x;
    register_core_items(x);
    register_elements(x);
    return x;
  }();
  return r;
}

// A deck from text; `name` appears in error messages.
inline Deck deck(const std::string& text, const std::string& name = "test.xml") {
  return read_deck_text(name, text, builtin());
}

// Wraps model children in a version-1 deck.
inline std::string in_model(const std::string& children, int dimension = 3) {
  return "<trestle version=\"1\">\n<model dimension=\"" + std::to_string(dimension) + "\">\n" + children +
         "</model>\n</trestle>\n";
}

// A number as deck text, with all the digits a double needs.
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string source_path(const std::string& relative) { return std::string(TRESTLE_SOURCE_DIR) + "/" + relative; }

}  // namespace trestle::test
