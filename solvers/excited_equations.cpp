#include "solvers/excited_equations.hpp"

#include <numeric>

namespace trestle {

namespace {
// Union-find over the equations, with path halving.
int root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    auto& p = parent[static_cast<std::size_t>(i)];
    p = parent[static_cast<std::size_t>(p)];
    i = p;
  }
  return i;
}
}  // namespace

std::vector<bool> excited_equations(std::span<const SparseMatrix* const> matrices, const std::vector<int>& seeds) {
  const auto n = matrices.empty() ? Eigen::Index{0} : matrices.front()->rows();
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (const SparseMatrix* A : matrices)
    for (Eigen::Index j = 0; j < A->outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(*A, j); it; ++it)
        if (it.value() != 0) {
          const int a = root(parent, static_cast<int>(it.row())), b = root(parent, static_cast<int>(it.col()));
          if (a != b) parent[static_cast<std::size_t>(a)] = b;
        }
  std::vector<bool> root_excited(static_cast<std::size_t>(n), false);
  for (const int s : seeds) root_excited[static_cast<std::size_t>(root(parent, s))] = true;
  std::vector<bool> mask(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    mask[static_cast<std::size_t>(i)] = root_excited[static_cast<std::size_t>(root(parent, static_cast<int>(i)))];
  return mask;
}

namespace {
// The block of the lower triangles K, M and C over the equations `seeds` reach; each of them
// freed as soon as its block is cut.
ExcitedBlock cut_out(SparseMatrix& K, SparseMatrix& M, SparseMatrix& C, const std::vector<int>& seeds) {
  ExcitedBlock b;
  const SparseMatrix* matrices[] = {&K, &M, &C};
  b.eqs = EquationSubset(excited_equations(matrices, seeds));
  // Swapped in (Eigen 3.4's assignment from a temporary copies), each full matrix freed at once.
  for (auto [full, block] : {std::pair{&K, &b.K}, {&M, &b.M}, {&C, &b.C}}) {
    SparseMatrix cut = b.eqs.restrict(*full);
    block->swap(cut);
    release(*full);
  }
  return b;
}
}  // namespace

ExcitedBlock assemble_excited_block(const Model& model, const DofMap& map, const std::vector<int>& seeds) {
  SparseMatrix K = assemble(model, map, MatrixKind::stiffness, Triangle::lower);
  SparseMatrix M = assemble(model, map, MatrixKind::mass, Triangle::lower);
  SparseMatrix C = assemble(model, map, MatrixKind::damping, Triangle::lower);
  return cut_out(K, M, C, seeds);
}

ExcitedBlock assemble_excited_block(AssembledMatrices& matrices, const std::vector<int>& seeds) {
  SparseMatrix K = lower_triangle(matrices.full(MatrixKind::stiffness));
  SparseMatrix M = lower_triangle(matrices.full(MatrixKind::mass));
  SparseMatrix C = assemble(matrices.model(), matrices.map(), MatrixKind::damping, Triangle::lower);
  return cut_out(K, M, C, seeds);
}

}  // namespace trestle
