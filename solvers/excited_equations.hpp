#pragma once
// Which equations a load can set in motion. A linear system that starts at rest and is loaded
// only on some equations moves only in the connected components of its coupling graph (the
// nonzero entries of K, M and C) that contain them; every other equation stays exactly at rest.
// A flat grillage loaded vertically is the common case: its in-plane DOFs (ux, uy, rz) never
// move, and integrating without them halves the work of every step.

#include <span>
#include <vector>

#include "core/assembled_matrices.hpp"
#include "core/assembly.hpp"
#include "core/dof_map.hpp"
#include "core/model.hpp"
#include "solvers/equation_subset.hpp"

namespace trestle {

// mask[eq] is true when eq shares a component with one of `seeds`. Entries that are exactly
// zero do not couple (a frame element aligned with an axis stores them).
std::vector<bool> excited_equations(std::span<const SparseMatrix* const> matrices, const std::vector<int>& seeds);

// The lower triangles of K, M and C over the equations `seeds` can set in motion, renumbered
// as one block. The full matrices live only until the block is cut out of each.
struct ExcitedBlock {
  EquationSubset eqs;
  SparseMatrix K, M, C;
};
ExcitedBlock assemble_excited_block(const Model& model, const DofMap& map, const std::vector<int>& seeds);
// The same with K and M cut from `matrices`' full ones (assembled there once, for every use a
// study's case makes of them) and C assembled here. The lower triangle of a full matrix holds
// the sums of the same element entries, so the block is the same but for the order of
// additions in a model of more than 2^18 element entries (assemble() sums them in chunks).
ExcitedBlock assemble_excited_block(AssembledMatrices& matrices, const std::vector<int>& seeds);

}  // namespace trestle
