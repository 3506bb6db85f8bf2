// libFuzzer target with a structure-aware mutator (deck_mutator.hpp): starting from valid
// decks, it reads and validates mutated ones.
#include <cstddef>
#include <cstdint>
#include <string>

#include "deck_mutator.hpp"
#include "fuzz_deck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  trestle::fuzz::read_and_validate(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
