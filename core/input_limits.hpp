#pragma once
// What a deck may ask for: sizes that are refused before anything is allocated, and the files
// it may read. The defaults suit a workstation; a fuzzer, or a service that reads decks it
// does not trust, narrows them. The deck reader keeps them with the model
// (Model::extension<InputLimits>()) so that every deck item's builder can consult them.

#include <string>

#include "core/errors.hpp"

namespace trestle {

class Model;

struct InputLimits {
  double max_nodes = 5e7;  // a cap for services and fuzzers; the memory estimate binds first
  // Memory a model may need to be built and analysed, bytes; 0: this machine's physical memory.
  double max_model_bytes = 0;
  double max_steps = 1e9;  // a time step a microsecond over a quarter of an hour
  // Memory the recorded histories may take, bytes; 0: this machine's physical memory.
  double max_history_bytes = 0;
  // Includes a deck may expand in all (an <include> counts each time it is expanded), and the
  // bytes of text they may add: without them eight small files can expand exponentially.
  double max_includes = 1000;
  double max_included_bytes = 256.0 * (1 << 20);  // as one file (SourceText::load)
  // When not empty, every file a deck reads (includes, vehicle files, road profiles, a study's
  // deck) must lie under this directory, and the deck may load no plugin.
  std::string file_root;
};

// Counts the includes one deck (or study) expands against the limits.
class IncludeBudget {
 public:
  explicit IncludeBudget(const InputLimits& limits) : limits_(limits) {}
  // Charges one more include of `bytes` bytes of text, before it is read; throws InputError at
  // `where` (the include that crosses a bound).
  void charge(double bytes, const SourceLocation& where);

 private:
  const InputLimits& limits_;
  double includes_ = 0, bytes_ = 0;
};

// The limits kept with `model`, or the defaults.
const InputLimits& input_limits(const Model& model);

// The file `relative` names, relative to the directory of `base_file`, checked against the
// limits before it is opened: inside file_root when one is set (after resolving "..", and
// symbolic links), and a regular file (not a device or a pipe that would block the reader).
// Throws InputError at `where` otherwise.
std::string input_file_path(const InputLimits& limits, const std::string& base_file, const std::string& relative,
                            const SourceLocation& where);

// The memory a model needs, at least, to be built and analysed statically: its nodes and
// elements, and per DOF the assembled K and M, the factor of K and the vectors. Measured on
// plate grillages (docs/robustness.md, "Limits"); a wider grillage's factor fills in more.
struct ModelSize {
  double nodes = 0, elements = 0, dofs = 0;
  static constexpr double bytes_per_node = 300, bytes_per_element = 680, bytes_per_dof = 570;
  double bytes() const { return bytes_per_node * nodes + bytes_per_element * elements + bytes_per_dof * dofs; }
};

// Throws InputError at `where` when `what` ("grillage 'deck': n_lines x (n_div + 1)") asks for
// more nodes than max_nodes, or for a model whose estimate exceeds the memory limit
// (max_model_bytes, else this machine's memory), with the estimate. Called before the model
// is generated where its size is known from its parameters.
void check_model_size(const InputLimits& limits, const ModelSize& size, const SourceLocation& where, const std::string& what);

// Bytes as "8 TB", "512 MB".
std::string describe_bytes(double bytes);

// This machine's physical memory in bytes (a large number when it cannot be told).
double physical_memory_bytes();

}  // namespace trestle
