// libFuzzer target, end to end: mutated decks (deck_mutator.hpp) read, checked and analysed
// on small models, static, modal, a few transient or vehicle-bridge steps, with every writer
// (fuzz_analysis.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "deck_mutator.hpp"
#include "fuzz_analysis.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  trestle::fuzz::read_and_analyse(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
