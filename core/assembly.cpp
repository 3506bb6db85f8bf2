#include "core/assembly.hpp"

#include <algorithm>
#include <vector>

namespace trestle {

namespace {
Eigen::MatrixXd element_matrix(const Element& e, MatrixKind kind) {
  switch (kind) {
    case MatrixKind::stiffness: return e.stiffness();
    case MatrixKind::mass: return e.mass();
    case MatrixKind::damping: return e.damping();
  }
  return {};
}

bool contributes(const Element& e, MatrixKind kind) {
  return kind == MatrixKind::stiffness || (kind == MatrixKind::mass && e.has_mass()) ||
         (kind == MatrixKind::damping && e.has_damping());
}

// Sums element entries whose row DOF maps through row_index and column DOF through col_index
// (each returns -1 for DOFs outside the block). Triplets are summed in chunks so that their
// list, not the matrix, never dominates memory: a large deck has some 150 element entries per
// stored nonzero.
template <class RowIndex, class ColIndex>
SparseMatrix assemble_block(const Model& model, MatrixKind kind, Eigen::Index rows, Eigen::Index cols,
                            RowIndex row_index, ColIndex col_index, bool lower_only = false) {
  constexpr std::size_t chunk = 1u << 18;
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(chunk);
  SparseMatrix m(rows, cols);
  auto flush = [&] {
    if (triplets.empty()) return;
    SparseMatrix part(rows, cols);
    part.setFromTriplets(triplets.begin(), triplets.end());
    m = m.nonZeros() ? SparseMatrix(m + part) : std::move(part);
    triplets.clear();
  };
  std::vector<int> r, c;
  for (const auto& e : model.elements()) {
    if (!contributes(*e, kind)) continue;
    const auto& dofs = e->dofs();
    r.resize(dofs.size());
    c.resize(dofs.size());
    for (std::size_t i = 0; i < dofs.size(); ++i) {
      r[i] = row_index(dofs[i]);
      c[i] = col_index(dofs[i]);
    }
    const Eigen::MatrixXd ke = element_matrix(*e, kind);
    for (std::size_t j = 0; j < dofs.size(); ++j) {
      if (c[j] < 0) continue;
      for (std::size_t i = 0; i < dofs.size(); ++i) {
        const double v = ke(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        if (r[i] >= 0 && v != 0.0 && (!lower_only || r[i] >= c[j])) triplets.emplace_back(r[i], c[j], v);
      }
    }
    if (triplets.size() >= chunk) flush();
  }
  flush();
  m.makeCompressed();
  return m;
}
}  // namespace

bool identical(const SparseMatrix& A, const SparseMatrix& B) {
  if (!A.isCompressed() || !B.isCompressed()) {
    SparseMatrix a = A, b = B;
    a.makeCompressed(), b.makeCompressed();
    return identical(a, b);
  }
  if (A.rows() != B.rows() || A.cols() != B.cols() || A.nonZeros() != B.nonZeros()) return false;
  return std::equal(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1, B.outerIndexPtr()) &&
         std::equal(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros(), B.innerIndexPtr()) &&
         std::equal(A.valuePtr(), A.valuePtr() + A.nonZeros(), B.valuePtr());
}

SparseMatrix assemble(const Model& model, const DofMap& map, MatrixKind kind, Triangle part) {
  const auto n = static_cast<Eigen::Index>(map.n_free());
  auto eq = [&](const DofRef& d) { return map.equation(d.node, d.dof); };
  return assemble_block(model, kind, n, n, eq, eq, part == Triangle::lower);
}

SparseMatrix assemble_fixed_free(const Model& model, const DofMap& map, MatrixKind kind) {
  auto eq = [&](const DofRef& d) { return map.equation(d.node, d.dof); };
  auto fx = [&](const DofRef& d) { return map.fixed_index(d.node, d.dof); };
  return assemble_block(model, kind, static_cast<Eigen::Index>(map.n_fixed()),
                        static_cast<Eigen::Index>(map.n_free()), fx, eq);
}

Eigen::VectorXd assemble_loads(const Model& model, const DofMap& map) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(map.n_free()));
  for (const auto& load : model.loads())
    if (int eq = map.equation(load.node, load.dof); eq >= 0) f[eq] += load.value;
  return f;
}

Eigen::VectorXd assemble_fixed_loads(const Model& model, const DofMap& map) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(map.n_fixed()));
  for (const auto& load : model.loads())
    if (int k = map.fixed_index(load.node, load.dof); k >= 0) f[k] += load.value;
  return f;
}

bool model_has_damping(const Model& model) {
  for (const auto& e : model.elements())
    if (e->has_damping()) return true;
  return false;
}

}  // namespace trestle
