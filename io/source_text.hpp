#pragma once
// The text of one input file, with the byte offsets of its lines, so that positions reported
// by the XML parser become file:line:column.

#include <string>
#include <string_view>
#include <vector>

#include "core/errors.hpp"

namespace trestle {

class SourceText {
 public:
  // Reads the whole file; throws InputError naming the file when it cannot be read or is
  // larger than max_bytes.
  static SourceText load(const std::string& path, std::size_t max_bytes = 256u << 20);
  SourceText(std::string path, std::string text);

  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  SourceLocation location(std::ptrdiff_t offset) const;
  // Location of attribute `name` inside the start tag that begins at or after `tag_offset`;
  // the tag's own location when the attribute is not found there.
  // `occurrence` 1 is the first attribute of that name, 2 a repeated one.
  SourceLocation attribute_location(std::ptrdiff_t tag_offset, std::string_view name, int occurrence = 1) const;

 private:
  std::string path_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
};

}  // namespace trestle
