#include "elements/grillage.hpp"

#include <algorithm>
#include <cmath>

#include "elements/frame3d.hpp"
#include "elements/spring_dashpot.hpp"

namespace trestle {

std::vector<Dof> support_type_dofs(const std::string& type) {
  if (type == "pin") return {Dof::ux, Dof::uy, Dof::uz};
  if (type == "roller") return {Dof::uy, Dof::uz};
  if (type == "fixed") return {all_dofs_3d.begin(), all_dofs_3d.end()};
  return {};
}

namespace {

std::vector<double> make_stations(const GrillageSpec& spec) {
  const double x0 = spec.origin[0], L = spec.length;
  std::vector<double> xs;
  for (int i = 0; i <= spec.n_div; ++i) xs.push_back(x0 + L * i / spec.n_div);
  for (const auto& s : spec.supports) xs.push_back(s.x);
  for (double x : spec.extra_stations) xs.push_back(x);
  std::sort(xs.begin(), xs.end());
  const double tol = 1e-9 * L;
  std::vector<double> merged;
  for (double x : xs)
    if (merged.empty() || x - merged.back() > tol) merged.push_back(x);
  return merged;
}

// Tributary share of each point in a sorted list: half the gap to each neighbour.
std::vector<double> tributary(const std::vector<double>& pos) {
  std::vector<double> share(pos.size(), 0.0);
  for (std::size_t i = 0; i + 1 < pos.size(); ++i) {
    const double half = 0.5 * (pos[i + 1] - pos[i]);
    share[i] += half;
    share[i + 1] += half;
  }
  return share;
}

BeamProperties plate_strip(const Material& m, double t, double b, bool with_mass, MassForm form) {
  BeamProperties p;
  p.E = m.E;
  p.G = m.G;
  p.A = b * t;
  p.Iy = b * t * t * t / 12.0;
  p.Iz = t * b * b * b / 12.0;
  p.J = b * t * t * t / 6.0;
  if (with_mass) {
    p.mass_per_length = m.density * p.A;
    p.rotary_mass_per_length = m.density * (p.Iy + p.Iz);
  }
  p.mass_form = form;
  return p;
}

void check(const GrillageSpec& spec) {
  auto fail = [&](const std::string& what) { throw InputError(spec.where, "grillage '" + spec.id + "': " + what); };
  if (spec.n_lines < 2) fail("n_lines must be at least 2");
  if (spec.n_div < 1) fail("n_div must be at least 1");
  if (!spec.material) fail("a material is needed");
  const bool plate = spec.thickness.has_value();
  const bool sections = spec.longitudinal || spec.transverse;
  if (plate == sections) fail("give either thickness (a plate) or longitudinal_section and transverse_section");
  if (sections && !(spec.longitudinal && spec.transverse))
    fail("explicit sections need both longitudinal_section and transverse_section");
  const double x0 = spec.origin[0];
  for (double x : spec.extra_stations)
    if (x < x0 - 1e-9 * spec.length || x > x0 + spec.length * (1 + 1e-9))
      fail("station x = " + std::to_string(x) + " lies off the deck (x from " + std::to_string(x0) + " to " +
           std::to_string(x0 + spec.length) + ")");
  for (const Section* s : {spec.longitudinal, spec.edge, spec.transverse})
    if (s && (s->Iz <= 0 || s->J <= 0)) fail("section '" + s->id + "' needs Iz > 0 and J > 0 for frame3d members");
  for (const auto& s : spec.supports)
    if (s.x < x0 - 1e-9 * spec.length || s.x > x0 + spec.length * (1 + 1e-9))
      throw InputError(s.where, "support at x = " + std::to_string(s.x) + " lies off grillage '" +
                                    spec.id + "' (x from " + std::to_string(x0) + " to " +
                                    std::to_string(x0 + spec.length) + ")");
}

}  // namespace

GrillageLayout generate_grillage(const GrillageSpec& spec, Model& model) {
  check(spec);
  if (model.dimension() != 3) throw InputError(spec.where, "a grillage needs a 3D model (dimension=\"3\")");
  GrillageLayout g;
  g.stations = make_stations(spec);
  for (int j = 0; j < spec.n_lines; ++j)
    g.lines.push_back(spec.origin[1] - spec.width / 2 + spec.width * j / (spec.n_lines - 1));
  const auto width_share = tributary(g.lines);
  const auto length_share = tributary(g.stations);
  const std::size_t n_st = g.stations.size();
  const int n_lines = spec.n_lines;

  g.node.assign(static_cast<std::size_t>(n_lines), std::vector<std::size_t>(n_st));
  for (int j = 0; j < n_lines; ++j)
    for (std::size_t i = 0; i < n_st; ++i) {
      Node n{spec.id + "." + std::to_string(j + 1) + "." + std::to_string(i + 1),
             {g.stations[i], g.lines[static_cast<std::size_t>(j)], spec.origin[2]}, spec.where};
      g.node[static_cast<std::size_t>(j)][i] = model.add_node(std::move(n));
    }

  const Material& mat = *spec.material;
  DeckGrid grid{spec.id, g.stations, g.lines, g.node, {}, spec.origin[1]};
  grid.members.resize(static_cast<std::size_t>(n_lines));
  auto add_member = [&](std::string id, std::size_t a, std::size_t b, const BeamProperties& p) -> const Element* {
    auto e = std::make_unique<Frame3d>(std::move(id), a, b, model.nodes()[a].x, model.nodes()[b].x,
                                       Vec3{0, 0, 1}, p);
    e->set_where(spec.where);
    const Element* raw = e.get();
    model.add_element(std::move(e));
    return raw;
  };

  for (int j = 0; j < n_lines; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    const bool edge = j == 0 || j == n_lines - 1;
    BeamProperties p;
    if (spec.thickness)
      p = plate_strip(mat, *spec.thickness, width_share[jj], true, spec.mass_form);
    else
      p = BeamProperties::from(mat, edge && spec.edge ? *spec.edge : *spec.longitudinal, spec.mass_form);
    for (std::size_t i = 0; i + 1 < n_st; ++i)
      grid.members[jj].push_back(add_member(spec.id + ".L" + std::to_string(j + 1) + "." + std::to_string(i + 1),
                                            g.node[jj][i], g.node[jj][i + 1], p));
  }
  for (std::size_t i = 0; i < n_st; ++i) {
    BeamProperties p;
    if (spec.thickness) {
      p = plate_strip(mat, *spec.thickness, length_share[i], false, spec.mass_form);
    } else {
      p = BeamProperties::from(mat, *spec.transverse, spec.mass_form);
      if (!spec.transverse_mass) p.mass_per_length = p.rotary_mass_per_length = 0;
    }
    for (int j = 0; j + 1 < n_lines; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      add_member(spec.id + ".T" + std::to_string(j + 1) + "." + std::to_string(i + 1), g.node[jj][i],
                 g.node[jj + 1][i], p);
    }
  }

  for (const auto& s : spec.supports) {
    const auto it = std::min_element(g.stations.begin(), g.stations.end(),
                                     [&](double a, double b) { return std::abs(a - s.x) < std::abs(b - s.x); });
    const auto i = static_cast<std::size_t>(it - g.stations.begin());
    for (int j = 0; j < n_lines; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const std::size_t node = g.node[jj][i];
      for (Dof d : s.fixed) model.fix(node, d, s.where);
      // The support line's stiffness is shared in proportion to each node's width share.
      const double share = width_share[jj] / spec.width;
      for (Dof d : all_dofs_3d) {
        const auto k = static_cast<std::size_t>(d);
        if (s.k[k] == 0 && s.c[k] == 0) continue;
        auto e = std::make_unique<SpringDashpot>(model.nodes()[node].id + ".support." + std::string(dof_name(d)),
                                                 node, std::nullopt, d, s.k[k] * share, s.c[k] * share);
        e->set_where(s.where);
        model.add_element(std::move(e));
      }
    }
  }
  model.add_deck_grid(std::move(grid));
  return g;
}

}  // namespace trestle
