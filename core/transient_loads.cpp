#include "core/transient_loads.hpp"

#include <span>

namespace trestle {

void SparseLoad::clear() {
  free_eq.clear();
  free_value.clear();
  fixed_index.clear();
  fixed_value.clear();
  point_forces.clear();
}

void SparseLoad::scatter(Eigen::VectorXd& f) const {
  for (std::size_t k = 0; k < free_eq.size(); ++k) f[free_eq[k]] += free_value[k];
}

TransientLoads::TransientLoads(const Model& model, const DofMap& map, double gravity)
    : model_(model), map_(map), gravity_(gravity) {
  for (const auto& m : model.moving_loads()) has_masses_ = has_masses_ || m->has_mass();
}

namespace {
void add_dof(const DofMap& map, std::size_t node, Dof dof, double v, SparseLoad& out) {
  if (v == 0) return;
  if (int eq = map.equation(node, dof); eq >= 0) {
    out.free_eq.push_back(eq);
    out.free_value.push_back(v);
  } else {
    out.fixed_index.push_back(map.fixed_index(node, dof));
    out.fixed_value.push_back(v);
  }
}
}  // namespace

void add_deck_point_force(const DofMap& map, const DeckPoint& p, double force_down, SparseLoad& out) {
  for (const auto& part : p.parts) {
    const Eigen::MatrixXd N = part.element->interpolation(part.xi);
    const Eigen::VectorXd f = N.row(2).transpose() * (-force_down * part.weight);
    const auto& dofs = part.element->dofs();
    for (std::size_t i = 0; i < dofs.size(); ++i) add_dof(map, dofs[i].node, dofs[i].dof, f[static_cast<Eigen::Index>(i)], out);
  }
  add_deck_point_forces(p, force_down, out.point_forces);
}

void add_deck_point_forces(const DeckPoint& p, double force_down, std::vector<ElementPointForce>& out) {
  for (const auto& part : p.parts) out.push_back({part.element, part.xi, {0.0, 0.0, -force_down * part.weight}});
}

void TransientLoads::evaluate(double t, SparseLoad& out) const {
  out.clear();
  for (const auto& load : model_.loads())
    add_dof(map_, load.node, load.dof, load.value * (load.function ? (*load.function)(t) : 1.0), out);
  DeckPoint p;
  for (const auto& m : model_.moving_loads())
    for (std::size_t k = 0; k < m->axles().size(); ++k) {
      m->lane().locate(m->axle_position(k, t), p);
      if (!p.on_deck()) continue;
      const Axle& a = m->axles()[k];
      add_deck_point_force(map_, p, a.force + a.mass * gravity_, out);
    }
}

void TransientLoads::evaluate_case(const std::string& load_case, SparseLoad& out) const {
  out.clear();
  for (const auto& load : model_.loads())
    if (load.load_case == load_case) add_dof(map_, load.node, load.dof, load.value, out);
}

void TransientLoads::add_loaded_equations(std::vector<int>& eqs) const {
  for (const auto& load : model_.loads())
    if (const int eq = map_.equation(load.node, load.dof); eq >= 0) eqs.push_back(eq);
  for (const auto& m : model_.moving_loads()) add_lane_equations(map_, m->lane(), eqs);
}

void add_lane_equations(const DofMap& map, const Lane& lane, std::vector<int>& eqs) {
  // Two points an element reach all of its nonzero shape functions (Hermite's vanish only at
  // the ends).
  DeckPoint p;
  DeckPointRows rows;
  for (const Element* e : lane.elements())
    for (const double xi : {0.3, 0.7}) {
      p.parts = {{e, xi, 1.0, 1.0}};
      deck_point_rows(map, p, rows);
      eqs.insert(eqs.end(), rows.eq.begin(), rows.eq.end());
    }
}

void deck_point_rows(const DofMap& map, const DeckPoint& p, DeckPointRows& r) {
  r.eq.clear(), r.shape.clear(), r.slope.clear(), r.curvature.clear();
  r.fixed_index.clear(), r.fixed_shape.clear();
  // Each part's three vertical rows, side by side; a line element has at most a few dozen DOFs,
  // so this is the only allocation, and only for a larger element than any seen before.
  thread_local std::vector<double> rows;
  for (const auto& part : p.parts) {
    const auto& dofs = part.element->dofs();
    const std::size_t n = dofs.size();
    if (rows.size() < 3 * n) rows.resize(3 * n);
    const std::span<double> N(rows.data(), n), dN(rows.data() + n, n), d2N(rows.data() + 2 * n, n);
    if (!part.element->vertical_rows(part.xi, N, dN, d2N)) continue;
    // d/ds = dN/dx * dx/ds, and dx/ds = +-1 as the lane runs with or against the element.
    const double sign = part.dxi_ds >= 0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double shape = N[i] * part.weight;
      const double slope = dN[i] * part.weight * sign;
      const double curvature = d2N[i] * part.weight;
      if (shape == 0 && slope == 0 && curvature == 0) continue;
      if (const int eq = map.equation(dofs[i].node, dofs[i].dof); eq >= 0) {
        r.eq.push_back(eq);
        r.shape.push_back(shape);
        r.slope.push_back(slope);
        r.curvature.push_back(curvature);
      } else if (shape != 0) {
        r.fixed_index.push_back(map.fixed_index(dofs[i].node, dofs[i].dof));
        r.fixed_shape.push_back(shape);
      }
    }
  }
}

void TransientLoads::attached_masses(double t, std::vector<AttachedMass>& out) const {
  out.clear();
  DeckPoint p;
  for (const auto& m : model_.moving_loads())
    for (std::size_t k = 0; k < m->axles().size(); ++k) {
      const Axle& a = m->axles()[k];
      if (a.mass <= 0) continue;
      m->lane().locate(m->axle_position(k, t), p);
      if (!p.on_deck()) continue;
      AttachedMass am;
      am.mass = a.mass;
      am.speed = m->speed();
      am.point = p;
      deck_point_rows(map_, p, am);
      out.push_back(std::move(am));
    }
}

}  // namespace trestle
