#include "core/input_limits.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/model.hpp"

namespace trestle {

const InputLimits& input_limits(const Model& model) {
  static const InputLimits defaults;
  const InputLimits* l = model.find_extension<InputLimits>();
  return l ? *l : defaults;
}

std::string input_file_path(const InputLimits& limits, const std::string& base_file, const std::string& relative,
                            const SourceLocation& where) {
  namespace fs = std::filesystem;
  const fs::path file = fs::path(base_file).parent_path() / relative;
  std::error_code ec;
  if (!limits.file_root.empty()) {
    const fs::path root = fs::weakly_canonical(limits.file_root, ec);
    const fs::path full = fs::weakly_canonical(file, ec);
    const auto [end, ignored] = std::mismatch(root.begin(), root.end(), full.begin(), full.end());
    if (ec || end != root.end())
      throw InputError(where, "'" + relative + "' is outside " + limits.file_root + ", the only directory this deck may read");
  }
  if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
    throw InputError(where, "'" + file.string() + "' is not a regular file");
  return file.string();
}

void IncludeBudget::charge(double bytes, const SourceLocation& where) {
  char text[200];
  if (includes_ + 1 > limits_.max_includes) {
    std::snprintf(text, sizeof text, "more than %.0f includes expanded in one deck (each <include> counts every time "
                  "it is expanded); merge fragments, or include them once", limits_.max_includes);
    throw InputError(where, text);
  }
  if (bytes_ + bytes > limits_.max_included_bytes) {
    std::snprintf(text, sizeof text, "the includes would add %s of text to the deck, more than the limit of %s",
                  describe_bytes(bytes_ + bytes).c_str(), describe_bytes(limits_.max_included_bytes).c_str());
    throw InputError(where, text);
  }
  includes_ += 1;
  bytes_ += bytes;
}

std::string describe_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000 && u < 6) bytes /= 1000, ++u;
  char text[48];
  std::snprintf(text, sizeof text, "%.3g %s", bytes, units[u]);
  return text;
}

void check_model_size(const InputLimits& limits, const ModelSize& size, const SourceLocation& where, const std::string& what) {
  const double memory = limits.max_model_bytes > 0 ? limits.max_model_bytes : physical_memory_bytes();
  const double bytes = size.bytes();
  if (size.nodes <= limits.max_nodes && bytes <= memory) return;
  char text[400];
  const int n = std::snprintf(text, sizeof text, " asks for %.3g nodes, %.3g elements and %.3g DOFs: at least %s to build and "
                              "analyse (%.0f B a node, %.0f B an element, %.0f B a DOF)", size.nodes, size.elements, size.dofs,
                              describe_bytes(bytes).c_str(), ModelSize::bytes_per_node, ModelSize::bytes_per_element,
                              ModelSize::bytes_per_dof);
  if (size.nodes > limits.max_nodes)
    std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), "; the limit is %.3g nodes", limits.max_nodes);
  else
    std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), ", more than the %s %s", describe_bytes(memory).c_str(),
                  limits.max_model_bytes > 0 ? "allowed" : "this machine has");
  throw InputError(where, what + text);
}

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 1e18;
}

}  // namespace trestle
