// libFuzzer target: arbitrary bytes as a deck.
#include <cstddef>
#include <cstdint>

#include "fuzz_deck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  trestle::fuzz::read_and_validate(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
