#include "solvers/static_solver.hpp"

#include "solvers/cholmod_factor.hpp"
#include "solvers/equation_subset.hpp"
#include "solvers/response_guard.hpp"

namespace trestle {

void factor_stiffness(const SparseMatrix& K, const DofMap& map, CholmodFactor& factor, const EquationSubset* eqs) {
  if (K.rows() == 0) throw ModelError("the model has no free DOFs");
  auto dof = [&](Eigen::Index j) {
    return map.describe(map.free_dof(static_cast<std::size_t>(eqs ? eqs->full(static_cast<int>(j)) : j)));
  };
  double max_diag = 0;
  for (Eigen::Index j = 0; j < K.rows(); ++j) max_diag = std::max(max_diag, std::abs(K.coeff(j, j)));
  for (Eigen::Index j = 0; j < K.rows(); ++j)
    if (K.coeff(j, j) <= 1e-14 * max_diag)
      throw ModelError("no stiffness at " + dof(j) +
                       ": no element or support acts on it; fix it or connect it");
  try {
    factor.factor(K);
  } catch (const NotPositiveDefinite& e) {
    const std::string where =
        e.column() >= 0 ? " near " + dof(e.column()) : "";
    throw ModelError(std::string("the stiffness ") + e.what() + where +
                     ": the model is a mechanism (an unsupported rigid-body motion); check supports and connectivity");
  }
}

StaticResult solve_static(const Model& model, const DofMap& map) {
  const SparseMatrix K = assemble(model, map, MatrixKind::stiffness);
  CholmodFactor factor;
  factor_stiffness(K, map, factor);
  StaticResult r;
  r.displacement = factor.solve(assemble_loads(model, map));
  r.reaction = assemble_fixed_free(model, map, MatrixKind::stiffness) * r.displacement -
               assemble_fixed_loads(model, map);
  check_static_result(model, map, r);
  return r;
}

void check_static_result(const Model& model, const DofMap& map, const StaticResult& r) {
  // A stiffness too small for the loads (an E or an I in the wrong units, a near-mechanism) or a
  // load near the largest double gives a displacement no structure has, or one that overflows.
  const std::string advice = "the stiffness is too small for the loads; check E, A, I and the loads, and their units";
  check_solution(r.displacement, divergence_bound(model),
                 [&map](Eigen::Index i) { return map.describe(map.free_dof(static_cast<std::size_t>(i))); },
                 "the static displacement", advice);
  check_solution(r.reaction, 0, [&map](Eigen::Index i) { return map.describe(map.fixed_dof(static_cast<std::size_t>(i))); },
                 "the support reaction", advice);
}

double dof_value(const DofMap& map, const Eigen::VectorXd& free_values, std::size_t node, Dof dof) {
  const int eq = map.equation(node, dof);
  return eq >= 0 ? free_values[eq] : 0.0;
}

}  // namespace trestle
