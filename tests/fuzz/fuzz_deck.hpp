#pragma once
// What both fuzz targets do with a deck: read it with every built-in class registered, then
// run the validation that follows reading in the commands (DOF numbering, transient
// settings), without running an analysis. The only exceptions a deck may raise are
// Trestle's typed errors; anything else escapes and libFuzzer reports it, as it reports
// crashes, leaks, undefined behaviour and hangs.

#include <string>

#include "core/dof_map.hpp"
#include "core/registries.hpp"
#include "elements/register_elements.hpp"
#include "io/deck.hpp"
#include "io/transient_setup.hpp"
#include "plugins/vbi/register_vbi.hpp"

namespace trestle::fuzz {

inline const Registries& registries() {
  static const Registries r = [] {
    Registries x;
    register_core_items(x);
    register_elements(x);
    vbi::register_vbi(x);
    return x;
  }();
  return r;
}

// Decks may include the example fragments (vehicles) and nothing else, load no plugin, and
// stay small enough that a fuzzer's input cannot ask for gigabytes.
inline InputLimits limits() {
  InputLimits l;
  l.file_root = FUZZ_FILE_ROOT;
  l.max_nodes = 2e4;
  l.max_steps = 1e7;
  l.max_history_bytes = 256e6;
  return l;
}

inline void read_and_validate(std::string text) {
  try {
    const Deck deck = read_deck_text(std::string(FUZZ_FILE_ROOT) + "/seed-lab/fuzzed.xml", std::move(text), registries(), limits());
    const DofMap map(*deck.model);
    if (deck.transient.given) (void)transient_settings(deck, map, RayleighDamping{});
  } catch (const InputError&) {
  } catch (const ModelError&) {
  }
}

}  // namespace trestle::fuzz
