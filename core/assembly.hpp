#pragma once
// Sparse assembly of the global matrices from element contributions (triplets summed into
// compressed-column storage). Both triangles are stored unless the lower one is asked for: the
// time-stepping systems keep only it, which halves their memory.

#include <Eigen/Sparse>

#include "core/dof_map.hpp"
#include "core/model.hpp"

namespace trestle {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
// Frees A's storage now (Eigen's resize keeps it allocated).
inline void release(SparseMatrix& A) { SparseMatrix().swap(A); }
// True when A and B store the same entries with the same values, bit for bit: what the keys a
// study's cases share things by (Rayleigh modes, the DAF's crawl) compare.
bool identical(const SparseMatrix& A, const SparseMatrix& B);

enum class MatrixKind { stiffness, mass, damping };
enum class Triangle { both, lower };

// The free-free block of K, M or C (all symmetric): both triangles, or the lower one with the
// diagonal.
SparseMatrix assemble(const Model& model, const DofMap& map, MatrixKind kind, Triangle part = Triangle::both);
// The fixed-rows, free-columns block of K: reactions are K_cf u_f minus loads on fixed DOFs.
SparseMatrix assemble_fixed_free(const Model& model, const DofMap& map, MatrixKind kind);
// Nodal loads on free DOFs.
Eigen::VectorXd assemble_loads(const Model& model, const DofMap& map);
// Nodal loads on fixed DOFs (they go straight into the supports).
Eigen::VectorXd assemble_fixed_loads(const Model& model, const DofMap& map);
// True when any element contributes damping.
bool model_has_damping(const Model& model);

}  // namespace trestle
