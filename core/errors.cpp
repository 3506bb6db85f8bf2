#include "core/errors.hpp"

namespace trestle {

std::string SourceLocation::str() const {
  if (file.empty()) return {};
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

namespace {
std::string with_location(const SourceLocation& where, const std::string& message) {
  return where.known() ? where.str() + ": " + message : message;
}
}  // namespace

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(with_location(where, message)),
      where_(std::move(where)),
      message_(message) {}

}  // namespace trestle
