#pragma once
// Linear static analysis: K u = f on the free DOFs, reactions on the fixed ones.

#include <Eigen/Core>

#include "core/assembly.hpp"
#include "core/dof_map.hpp"
#include "core/model.hpp"

namespace trestle {

struct StaticResult {
  Eigen::VectorXd displacement;  // free DOFs, by equation number
  Eigen::VectorXd reaction;      // fixed DOFs, by fixed index: force the support exerts
};

// Throws ModelError naming a node and DOF when K is singular (a mechanism) or a DOF has no
// stiffness at all.
StaticResult solve_static(const Model& model, const DofMap& map);

// Throws SolverError naming the node and DOF when a displacement is not finite or beyond the
// divergence bound (1e6 x the model's size, solvers/response_guard.hpp), or a reaction is not
// finite: the stiffness is far too small for the loads, or a load is near the largest double.
void check_static_result(const Model& model, const DofMap& map, const StaticResult& r);

// Checks that every free DOF has stiffness and that K is positive definite, and returns its
// factor. Shared by the static and modal solvers so that both explain a mechanism the same way.
// K may be stored by its lower triangle, and may be over a block of the equations (`eqs`).
class CholmodFactor;
class EquationSubset;
void factor_stiffness(const SparseMatrix& K, const DofMap& map, CholmodFactor& factor,
                      const EquationSubset* eqs = nullptr);

// Displacement of one DOF from a free-DOF vector (0 for fixed DOFs).
double dof_value(const DofMap& map, const Eigen::VectorXd& free_values, std::size_t node, Dof dof);

}  // namespace trestle
