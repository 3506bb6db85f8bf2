#pragma once
// Some of a system's equations renumbered into one contiguous block, in their original order:
// the ones a load can set in motion (excited_equations.hpp). A system integrated on the block
// does its products, solves and vector updates over it alone, and the dropped equations stay
// exactly at rest. Loads come in, and responses and diagnostics go out, through this map.

#include <Eigen/Core>
#include <vector>

#include "core/assembly.hpp"
#include "core/transient_loads.hpp"

namespace trestle {

class EquationSubset {
 public:
  EquationSubset() = default;
  // Keeps the equations whose entry in `kept` is true.
  explicit EquationSubset(const std::vector<bool>& kept);
  static EquationSubset all(Eigen::Index n) { return EquationSubset(std::vector<bool>(static_cast<std::size_t>(n), true)); }

  Eigen::Index size() const { return static_cast<Eigen::Index>(full_.size()); }
  Eigen::Index full_size() const { return static_cast<Eigen::Index>(local_.size()); }
  // The block index of equation `eq`, or -1 when it is dropped.
  int local(int eq) const { return local_[static_cast<std::size_t>(eq)]; }
  // The equation of block index `k`.
  int full(int k) const { return full_[static_cast<std::size_t>(k)]; }

  // The kept rows and columns of A (over all equations; the same triangle as A is stored).
  // Throws std::logic_error when a nonzero entry couples a kept equation to a dropped one.
  SparseMatrix restrict(const SparseMatrix& A) const;
  // The kept entries of x; throws std::logic_error when a dropped entry is not zero.
  Eigen::VectorXd restrict(const Eigen::VectorXd& x) const;
  // Adds the free-DOF loads into f over the block; a load on a dropped equation throws
  // std::logic_error (it would set in motion what was assumed at rest).
  void scatter(const SparseLoad& load, Eigen::VectorXd& f) const;
  // Renumbers deck-point rows into the block, removing entries of dropped equations, which must
  // carry zero weights (std::logic_error otherwise).
  void to_local(DeckPointRows& rows) const;

 private:
  std::vector<int> local_, full_;
};

}  // namespace trestle
