#pragma once
// One model's free-free matrices, each assembled when first asked for and then kept. A study's
// case asks for K several times: the keys that let it share the Rayleigh modes, the bridge and
// the DAF's crawl with other cases, and the bridge block it integrates; each assembly of the
// seed-lab plate costs about half a millisecond, some 0.5 % of its crossing.

#include <array>
#include <optional>

#include "core/assembly.hpp"

namespace trestle {

class AssembledMatrices {
 public:
  // Keeps references: the model and map outlive this.
  AssembledMatrices(const Model& model, const DofMap& map) : model_(model), map_(map) {}
  const Model& model() const { return model_; }
  const DofMap& map() const { return map_; }
  // Both triangles, as assemble(model, map, kind) gives them.
  const SparseMatrix& full(MatrixKind kind);

 private:
  const Model& model_;
  const DofMap& map_;
  std::array<std::optional<SparseMatrix>, 3> full_;
};

// The lower triangle of A with its diagonal (the storage the time-stepping systems keep).
SparseMatrix lower_triangle(const SparseMatrix& A);

}  // namespace trestle
