#include "core/assembled_matrices.hpp"

namespace trestle {

const SparseMatrix& AssembledMatrices::full(MatrixKind kind) {
  auto& m = full_[static_cast<std::size_t>(kind)];
  if (!m) m = assemble(model_, map_, kind);
  return *m;
}

SparseMatrix lower_triangle(const SparseMatrix& A) {
  SparseMatrix L(A.rows(), A.cols());
  Eigen::Index nnz = 0;
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) nnz += it.row() >= j;
  L.reserve(nnz);
  for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
    L.startVec(j);
    for (SparseMatrix::InnerIterator it(A, j); it; ++it)
      if (it.row() >= j) L.insertBack(it.row(), j) = it.value();
  }
  L.finalize();
  return L;
}

}  // namespace trestle
