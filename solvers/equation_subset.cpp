#include "solvers/equation_subset.hpp"

#include <stdexcept>
#include <string>

namespace trestle {

namespace {
[[noreturn]] void dropped_but_loaded(int eq) {
  throw std::logic_error("equation " + std::to_string(eq) +
                         " was dropped as never loaded, but a load or a deck point reaches it");
}
}  // namespace

EquationSubset::EquationSubset(const std::vector<bool>& kept) : local_(kept.size(), -1) {
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (kept[i]) {
      local_[i] = static_cast<int>(full_.size());
      full_.push_back(static_cast<int>(i));
    }
}

SparseMatrix EquationSubset::restrict(const SparseMatrix& A) const {
  SparseMatrix B(size(), size());
  Eigen::Index nnz = 0;
  for (const int j : full_)
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) nnz += local(static_cast<int>(it.row())) >= 0;
  B.reserve(nnz);
  for (Eigen::Index k = 0; k < size(); ++k) {
    B.startVec(k);
    for (SparseMatrix::InnerIterator it(A, full(static_cast<int>(k))); it; ++it) {
      const int i = local(static_cast<int>(it.row()));
      if (i >= 0) B.insertBack(i, k) = it.value();
      else if (it.value() != 0)
        throw std::logic_error("EquationSubset::restrict: a dropped equation is coupled to a kept one");
    }
  }
  B.finalize();
  // Entries of dropped columns in kept rows are the transposes of those checked above, except in
  // a matrix stored with one triangle: check those columns too.
  for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
    if (local(static_cast<int>(j)) >= 0) continue;
    for (SparseMatrix::InnerIterator it(A, j); it; ++it)
      if (local(static_cast<int>(it.row())) >= 0 && it.value() != 0)
        throw std::logic_error("EquationSubset::restrict: a dropped equation is coupled to a kept one");
  }
  return B;
}

Eigen::VectorXd EquationSubset::restrict(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y(size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const int k = local(static_cast<int>(i));
    if (k >= 0) y[k] = x[i];
    else if (x[i] != 0) dropped_but_loaded(static_cast<int>(i));
  }
  return y;
}

void EquationSubset::scatter(const SparseLoad& load, Eigen::VectorXd& f) const {
  for (std::size_t k = 0; k < load.free_eq.size(); ++k) {
    const int i = local(load.free_eq[k]);
    if (i >= 0) f[i] += load.free_value[k];
    else if (load.free_value[k] != 0) dropped_but_loaded(load.free_eq[k]);
  }
}

void EquationSubset::to_local(DeckPointRows& r) const {
  std::size_t kept = 0;
  for (std::size_t k = 0; k < r.eq.size(); ++k) {
    const int i = local(r.eq[k]);
    if (i < 0) {
      if (r.shape[k] != 0 || r.slope[k] != 0 || r.curvature[k] != 0) dropped_but_loaded(r.eq[k]);
      continue;
    }
    r.eq[kept] = i, r.shape[kept] = r.shape[k], r.slope[kept] = r.slope[k], r.curvature[kept] = r.curvature[k];
    ++kept;
  }
  r.eq.resize(kept), r.shape.resize(kept), r.slope.resize(kept), r.curvature.resize(kept);
}

}  // namespace trestle
