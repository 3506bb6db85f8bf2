// <rail_track>: the discretely supported track of railway dynamics (e.g. Zhai, Vehicle-Track
// Coupled Dynamics, Springer 2020, ch. 2; Knothe and Grassie, Vehicle System Dynamics 22, 1993):
// the rail as Euler-Bernoulli beams, at every sleeper a rail pad (spring-dashpot) down to the
// sleeper's mass, and the ballast (spring-dashpot) from the sleeper down to the deck node under
// it, or to the ground off the deck. The generated rail is a beam line like any other, so
// vehicles run on it (<vehicle from="ID.r0" to="ID.rN">) through the usual coupling.
#include "elements/rail_track.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "core/input_limits.hpp"
#include "core/schema_binding.hpp"
#include "elements/beam2d.hpp"
#include "elements/beam_properties.hpp"
#include "elements/point_mass.hpp"
#include "elements/spring_dashpot.hpp"

namespace trestle {

namespace {

struct TrackInput {
  std::string id, rail_material, rail_section;
  Vec3 start{};
  double length = 0, sleeper_spacing = 0, pad_k = 0, pad_c = 0, sleeper_mass = 0, ballast_k = 0, ballast_c = 0;
  long rail_div = 2;
  std::optional<std::string> deck_from, deck_to;
};

const FieldBinding<TrackInput>& rail_track_binding() {
  static const auto b = [] {
    using T = TrackInput;
    FieldBinding<T> s("rail_track",
                      "Generates a ballasted track along +x (2D models): rail nodes ID.r0 .. ID.rN (beam2d elements ID.e1 ..), a "
                      "sleeper every sleeper_spacing with node ID.sK, point mass ID.sleeperK, pad spring ID.padK from the rail to "
                      "the sleeper and ballast spring ID.ballastK from the sleeper down to the deck node at its x (sleepers between "
                      "deck_from and deck_to) or to the ground. Pad, sleeper and ballast values are per sleeper for the whole track "
                      "(both rails); the rail section is both rails'.");
    s.text("id", &T::id, "Name; prefixes the generated node and element ids.");
    s.vector3("start", &T::start, "m", "The rail's first point (at the first sleeper).");
    s.real("length", &T::length, "m", "Length of the track along x: a whole number of sleeper spacings.").positive();
    s.real("sleeper_spacing", &T::sleeper_spacing, "m", "Distance between sleepers.").positive();
    s.integer("rail_div", &T::rail_div, "Rail elements between two sleepers.").defaults_to("2").at_least(1).at_most(100);
    s.reference("rail_material", &T::rail_material, ParamType::material_ref, "Rail material.");
    s.reference("rail_section", &T::rail_section, ParamType::section_ref, "Section of the rails together (A, Iy, mass from the density).");
    s.real("pad_k", &T::pad_k, "N/m", "Rail pad stiffness per sleeper (both rails).").positive();
    s.real("pad_c", &T::pad_c, "N*s/m", "Rail pad damping per sleeper.").defaults_to("0").non_negative();
    s.real("sleeper_mass", &T::sleeper_mass, "kg", "Mass of one sleeper (with the ballast that moves with it, if wanted).").positive();
    s.real("ballast_k", &T::ballast_k, "N/m", "Ballast stiffness per sleeper.").positive();
    s.real("ballast_c", &T::ballast_c, "N*s/m", "Ballast damping per sleeper.").defaults_to("0").non_negative();
    s.reference("deck_from", &T::deck_from, ParamType::node_ref,
                "First node of the straight deck line the track rests on (omit: all on the ground).")
        .optional();
    s.reference("deck_to", &T::deck_to, ParamType::node_ref, "Last node of that deck line.").optional();
    return s;
  }();
  return b;
}

std::string metres(double x) {
  char t[32];
  std::snprintf(t, sizeof t, "%g m", x);
  return t;
}

void build_rail_track(const ItemInput& in, Model& model) {
  using T = TrackInput;
  const auto& binding = rail_track_binding();
  const TrackInput track = binding.read(in.params);
  const auto where = [&](auto member) { return binding.where(in.params, member); };
  const std::string& id = track.id;
  if (model.dimension() != 2) throw InputError(in.where, "rail_track '" + id + "' needs a 2D model (dimension=\"2\")");
  const double a = track.sleeper_spacing, length = track.length;
  const double bays = std::round(length / a);
  if (bays < 1 || std::abs(bays * a - length) > 1e-9 * length)
    throw InputError(where(&T::length), "rail_track '" + id + "': length " + metres(length) + " is not a whole number of sleeper spacings (" +
                                            metres(a) + ")");
  const long n_bays = static_cast<long>(bays), div = track.rail_div;
  ModelSize size;
  size.nodes = static_cast<double>(n_bays * div + 1 + n_bays + 1);
  size.elements = static_cast<double>(n_bays * div + 3 * (n_bays + 1));
  size.dofs = 3 * size.nodes;
  check_model_size(input_limits(model), size, where(&T::length), "rail_track '" + id + "'");
  if (track.deck_from.has_value() != track.deck_to.has_value()) throw InputError(in.where, "rail_track '" + id + "': give deck_from and deck_to together");
  double deck_x0 = 1, deck_x1 = 0;  // an empty range: all on the ground
  Vec3 deck{};
  if (track.deck_from) {
    const Vec3 f = model.nodes()[model.node_index(*track.deck_from, where(&T::deck_from))].x;
    const Vec3 t = model.nodes()[model.node_index(*track.deck_to, where(&T::deck_to))].x;
    if (std::abs(f[2] - t[2]) > 1e-9 || std::abs(f[1] - t[1]) > 1e-9 || !(t[0] > f[0]))
      throw InputError(where(&T::deck_to), "rail_track '" + id + "': the deck line must be straight along +x from deck_from to deck_to");
    deck = f, deck_x0 = f[0], deck_x1 = t[0];
  }
  const Vec3& start = track.start;
  const BeamProperties rail = BeamProperties::from(model.material(track.rail_material, where(&T::rail_material)),
                                                   model.section(track.rail_section, where(&T::rail_section)), MassForm::consistent);
  // Rail: nodes at every sleeper and between; only uz and ry of the rail carry the load, its
  // axial DOF is held (no axial force reaches it in a linear 2D model).
  std::vector<std::size_t> rail_nodes;
  for (long i = 0; i <= n_bays * div; ++i) {
    const double x = start[0] + length * static_cast<double>(i) / static_cast<double>(n_bays * div);
    rail_nodes.push_back(model.add_node({id + ".r" + std::to_string(i), {x, start[1], start[2]}, in.where}));
    model.fix(rail_nodes.back(), Dof::ux, in.where);
  }
  for (std::size_t i = 0; i + 1 < rail_nodes.size(); ++i) {
    auto e = std::make_unique<Beam2d>(id + ".e" + std::to_string(i + 1), rail_nodes[i], rail_nodes[i + 1], model.nodes()[rail_nodes[i]].x,
                                      model.nodes()[rail_nodes[i + 1]].x, rail);
    e->set_where(in.where);
    model.add_element(std::move(e));
  }
  const double tol = 1e-6;
  for (long k = 0; k <= n_bays; ++k) {
    const std::size_t r = rail_nodes[static_cast<std::size_t>(k * div)];
    const double x = model.nodes()[r].x[0];
    std::optional<std::size_t> below;
    double z_below = start[2] - 0.5;
    if (x >= deck_x0 - tol && x <= deck_x1 + tol) {
      const std::size_t n = model.node_at({x, deck[1], deck[2]}, tol);
      if (n == Model::npos)
        throw InputError(where(&T::deck_from), "rail_track '" + id + "': no deck node under the sleeper at x = " + metres(x) +
                                                   " (give the deck a node at every sleeper, e.g. n_div or stations of its beam_line)");
      below = n;
      z_below = deck[2];
    }
    const std::string k_id = std::to_string(k);
    const std::size_t s = model.add_node({id + ".s" + k_id, {x, start[1], 0.5 * (start[2] + z_below)}, in.where});
    model.fix(s, Dof::ux, in.where);
    model.fix(s, Dof::ry, in.where);
    const auto add = [&](std::unique_ptr<Element> e) {
      e->set_where(in.where);
      model.add_element(std::move(e));
    };
    add(std::make_unique<PointMass>(id + ".sleeper" + k_id, s, 2, track.sleeper_mass, Vec3{0, 0, 0}));
    add(std::make_unique<SpringDashpot>(id + ".pad" + k_id, r, s, Dof::uz, track.pad_k, track.pad_c));
    add(std::make_unique<SpringDashpot>(id + ".ballast" + k_id, s, below, Dof::uz, track.ballast_k, track.ballast_c));
  }
}

}  // namespace

void register_rail_track(Registries& r) { r.model_items.add("rail_track", {rail_track_binding().schema(), build_rail_track}); }

}  // namespace trestle
