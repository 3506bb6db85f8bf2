#include "io/source_text.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace trestle {

SourceText SourceText::load(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError({path, 0, 0}, "cannot open file: not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, std::string("cannot open file: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg()));
  if (size > max_bytes)
    throw InputError({path, 0, 0}, "file is " + std::to_string(size) + " bytes, more than the limit of " +
                                       std::to_string(max_bytes));
  in.seekg(0);
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (!in) throw InputError({path, 0, 0}, "cannot read file");
  return SourceText(path, std::move(text));
}

SourceText::SourceText(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
}

SourceLocation SourceText::location(std::ptrdiff_t offset) const {
  const auto off = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text_.size())));
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), off);
  const auto line = static_cast<int>(it - line_starts_.begin());
  return {path_, line, static_cast<int>(off - line_starts_[static_cast<std::size_t>(line - 1)]) + 1};
}

SourceLocation SourceText::attribute_location(std::ptrdiff_t tag_offset, std::string_view name, int occurrence) const {
  const std::string_view t = text_;
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, tag_offset));
  auto is_name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' || c == '.';
  };
  if (i < t.size() && t[i] == '<') ++i;
  while (i < t.size() && is_name_char(t[i])) ++i;  // the tag name
  while (i < t.size()) {
    while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
    if (i >= t.size() || t[i] == '>' || t[i] == '/') break;
    const std::size_t start = i;
    while (i < t.size() && is_name_char(t[i])) ++i;
    if (t.substr(start, i - start) == name && --occurrence == 0) return location(static_cast<std::ptrdiff_t>(start));
    while (i < t.size() && t[i] != '"' && t[i] != '\'' && t[i] != '>') ++i;
    if (i >= t.size() || t[i] == '>') break;
    const char quote = t[i++];
    while (i < t.size() && t[i] != quote) ++i;
    ++i;
  }
  return location(tag_offset);
}

}  // namespace trestle
