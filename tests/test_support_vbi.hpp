#pragma once
// The built-in registries with the vehicle-bridge plugin, for the tests that read decks with
// vehicles (they link trestle::vbi).

#include "plugins/vbi/register_vbi.hpp"
#include "test_support.hpp"

namespace trestle::test {

inline const Registries& with_vbi() {
  static const Registries r = [] {
    Registries x;
    register_core_items(x);
    register_elements(x);
    vbi::register_vbi(x);
    return x;
  }();
  return r;
}

}  // namespace trestle::test
