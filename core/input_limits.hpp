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
  double max_nodes = 5e7;  // about 50 GB of matrices and factor at 1 kB a node
  double max_steps = 1e9;  // a time step a microsecond over a quarter of an hour
  // Memory the recorded histories may take, bytes; 0: this machine's physical memory.
  double max_history_bytes = 0;
  // Includes a deck may expand in all (an <include> counts each time it is expanded), and the
  // bytes of text they may add: without them eight small files can expand exponentially.
  double max_includes = 1000;
  double max_included_bytes = 256e6;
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

// Throws InputError at `where` when `what` ("grillage 'deck': n_lines x (n_div + 1)") asks for
// more nodes than the limit, with the estimate of the memory they would take.
void check_node_count(const InputLimits& limits, double n_nodes, const SourceLocation& where, const std::string& what);

// Bytes as "8 TB", "512 MB".
std::string describe_bytes(double bytes);

// This machine's physical memory in bytes (a large number when it cannot be told).
double physical_memory_bytes();

}  // namespace trestle
