#include "solvers/response_guard.hpp"

#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "solvers/equation_subset.hpp"

namespace trestle {

ResponseGuard::ResponseGuard(std::string subject, double bound, std::function<std::string(Eigen::Index)> describe)
    : subject_(std::move(subject)), bound_(bound), describe_(std::move(describe)) {}

namespace {

// The first entry of v that is not finite or exceeds the bound; -1 if none.
Eigen::Index first_bad(const Eigen::VectorXd& v, double bound) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]) || std::abs(v[i]) > bound) return i;
  return -1;
}

}  // namespace

void ResponseGuard::check(const DynamicState& s, long step) const {
  // The cheap test first, run every step: four vectorised reductions. A sum is finite unless
  // an entry is not (or the sum overflows, which the exact test below then clears).
  if (std::isfinite(s.u.sum() + s.v.sum() + s.a.sum()) && (s.u.size() == 0 || s.u.lpNorm<Eigen::Infinity>() <= bound_))
    return;
  const bool finite = s.u.allFinite() && s.v.allFinite() && s.a.allFinite();
  if (finite && (s.u.size() == 0 || s.u.cwiseAbs().maxCoeff() <= bound_)) return;
  const char* quantity = "displacement";
  // Not finite: the first such entry. Diverging: the largest displacement, where it is worst.
  Eigen::Index i = -1;
  if (finite) s.u.cwiseAbs().maxCoeff(&i);
  else i = first_bad(s.u, INFINITY);
  if (i < 0 && (i = first_bad(s.v, INFINITY)) >= 0) quantity = "velocity";
  if (i < 0 && (i = first_bad(s.a, INFINITY)) >= 0) quantity = "acceleration";
  const double value = quantity[0] == 'd' ? s.u[i] : quantity[0] == 'v' ? s.v[i] : s.a[i];
  char where[96];
  std::snprintf(where, sizeof where, " at step %ld, t = %.6g s", step, s.t);
  if (!std::isfinite(value))
    throw SolverError(subject_ + " " + quantity + " at " + describe_(i) + " became " + (std::isnan(value) ? "NaN" : "infinite") +
                      where + "; the time step may be too large for the model, or a load or parameter is not finite");
  char grow[160];
  std::snprintf(grow, sizeof grow, " grew to %.3g, beyond the divergence bound %.3g (1e6 x the model's size)", value, bound_);
  throw SolverError(subject_ + " " + quantity + " at " + describe_(i) + grow + where +
                    ": the response diverges (a mechanism under load, or an unstable time step)");
}

void check_solution(const Eigen::VectorXd& values, double bound, const std::function<std::string(Eigen::Index)>& describe,
                    const std::string& what, const std::string& advice) {
  if (std::isfinite(values.sum()) && (bound <= 0 || values.size() == 0 || values.lpNorm<Eigen::Infinity>() <= bound))
    return;
  const Eigen::Index bad = first_bad(values, INFINITY);
  if (bad >= 0)
    throw SolverError(what + " at " + describe(bad) + " is " + (std::isnan(values[bad]) ? "NaN" : "infinite") + ": " +
                      advice);
  Eigen::Index i = 0;
  values.cwiseAbs().maxCoeff(&i);
  char text[160];
  std::snprintf(text, sizeof text, " is %.3g, beyond %.3g (1e6 x the model's size), which no linear structure reaches: ",
                values[i], bound);
  throw SolverError(what + " at " + describe(i) + text + advice);
}

double divergence_bound(const Model& model) {
  if (model.n_nodes() == 0) return 1e6;
  Vec3 lo = model.nodes()[0].x, hi = lo;
  for (const Node& n : model.nodes())
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], n.x[k]), hi[k] = std::max(hi[k], n.x[k]);
  double d2 = 0;
  for (int k = 0; k < 3; ++k) d2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
  return 1e6 * std::max(1.0, std::sqrt(d2));
}

ModelError singular_effective_matrix(const DofMap& map, int column) {
  const std::string where = column >= 0 && static_cast<std::size_t>(column) < map.n_free()
                                ? map.describe(map.free_dof(static_cast<std::size_t>(column)))
                                : "an unknown DOF";
  return ModelError("the effective matrix of the time step (M, C and K combined) is singular at " + where +
                    ": the load reaches a DOF that no mass, damping or stiffness acts on; fix it or connect it");
}

ResponseGuard structure_guard(const Model& model, const DofMap& map, std::string subject, const EquationSubset* eqs) {
  return ResponseGuard(std::move(subject), divergence_bound(model), [&map, eqs](Eigen::Index i) {
    return map.describe(map.free_dof(static_cast<std::size_t>(eqs ? eqs->full(static_cast<int>(i)) : i)));
  });
}

}  // namespace trestle
