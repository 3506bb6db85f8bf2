#pragma once
// The structure-aware mutator shared by the fuzz targets that start from valid decks (the
// corpus of examples): it replaces attribute values by numbers that break assumptions (0, -1,
// 1e308, nan, inf, huge counts, empty), drops or duplicates whole elements, and only sometimes
// mutates bytes. Most of its inputs stay well-formed XML, so they reach the validation, the
// model builders and the analyses rather than stopping at the XML parser. Include it in one
// translation unit of a target: it defines libFuzzer's LLVMFuzzerCustomMutator.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace trestle::fuzz {

using Span = std::pair<std::size_t, std::size_t>;  // [begin, end)

// The text between the quotes of every attribute value.
inline std::vector<Span> attribute_values(const std::string& s) {
  std::vector<Span> out;
  for (std::size_t i = s.find("=\""); i != std::string::npos; i = s.find("=\"", i + 1)) {
    const std::size_t end = s.find('"', i + 2);
    if (end == std::string::npos) break;
    out.emplace_back(i + 2, end);
  }
  return out;
}

// Every element written as one self-closing tag, "<node .../>", with the line it starts on.
inline std::vector<Span> empty_elements(const std::string& s) {
  std::vector<Span> out;
  for (std::size_t i = s.find('<'); i != std::string::npos; i = s.find('<', i + 1)) {
    const std::size_t close = s.find('>', i);
    if (close == std::string::npos) break;
    if (close > i + 1 && s[close - 1] == '/' && s[i + 1] != '?' && s[i + 1] != '!') out.emplace_back(i, close + 1);
  }
  return out;
}

inline const char* const odd_values[] = {"0", "-1", "1", "1e308", "-1e308", "1e-308", "nan", "inf", "-inf", "4294967296",
                                  "9223372036854775807", "1e12", "1e9", "2147483648", "", " ", "0 0 0", "1e308 1e308 1e308",
                                  "x", "1,2", "0x10", "1e", "-0", "true", "ux uy uz rx ry rz"};

inline std::string mutate(std::string s, std::minstd_rand& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  switch (pick(4)) {
    case 0: {
      const auto values = attribute_values(s);
      if (values.empty()) break;
      const auto [b, e] = values[pick(values.size())];
      return s.replace(b, e - b, odd_values[pick(std::size(odd_values))]);
    }
    case 1: {
      const auto elements = empty_elements(s);
      if (elements.empty()) break;
      const auto [b, e] = elements[pick(elements.size())];
      return s.erase(b, e - b);
    }
    case 2: {
      const auto elements = empty_elements(s);
      if (elements.empty()) break;
      const auto [b, e] = elements[pick(elements.size())];
      return s.insert(e, "\n" + s.substr(b, e - b));
    }
    default: break;
  }
  return s;  // unchanged: the caller mutates bytes instead
}


}  // namespace trestle::fuzz

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
  std::minstd_rand rng(seed);
  const std::string before(reinterpret_cast<const char*>(data), size);
  const std::string after = trestle::fuzz::mutate(before, rng);
  if (after == before || after.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, after.data(), after.size());
  return after.size();
}
