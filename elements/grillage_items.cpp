// The <grillage> item: a deck generated as a grillage of frame3d members (grillage.hpp), with
// its supports, each a set of fixed DOFs and springs and dashpots per DOF.
#include <numeric>

#include "core/input_limits.hpp"
#include "core/schema_binding.hpp"
#include "elements/grillage.hpp"
#include "elements/item_attributes.hpp"

namespace trestle {

namespace {

using namespace element_items;

struct SupportLineInput {
  double x = 0;
  std::string type;
  std::optional<std::vector<Dof>> fix;
};

const FieldBinding<SupportLineInput>& grillage_support_binding() {
  static const auto b = [] {
    using S = SupportLineInput;
    FieldBinding<S> s("support", "A line support across the grillage at one x position; elastic values are totals for the whole "
                                 "line, shared between its nodes by width.");
    s.real("x", &S::x, "m", "Position along the bridge (absolute x).");
    // The words stay words: support_type_dofs() (elements/grillage.hpp) maps them, for the benches too.
    s.choice("type", &S::type, {{"pin", "pin"}, {"roller", "roller"}, {"fixed", "fixed"}, {"elastic", "elastic"}},
             "pin fixes ux uy uz; roller fixes uy uz; fixed fixes all; elastic fixes none.");
    s.dof_list("fix", &S::fix, "Further DOFs to fix at every node of the line.").optional();
    add_spring_params(s, " (whole support line)");
    return s;
  }();
  return b;
}

struct GrillageInput {
  std::string id, material;
  Vec3 origin{0, 0, 0};
  std::optional<double> length, thickness;
  std::optional<std::vector<double>> spans, stations;
  double width = 0;
  long n_lines = 2, n_div = 1;
  std::optional<std::string> longitudinal_section, edge_section, transverse_section;
  bool transverse_mass = false;
  MassForm mass = MassForm::consistent;
};

const FieldBinding<GrillageInput>& grillage_binding() {
  static const auto b = [] {
    using G = GrillageInput;
    FieldBinding<G> s("grillage", "Generates a rectangular grillage deck of frame3d members (Hambly's grillage analogy for a plate, "
                                  "or explicit member sections).");
    s.text("id", &G::id, "Name; prefixes the generated node and member ids.");
    s.vector3("origin", &G::origin, "m", "Start of the deck on its centre line.").defaults_to("0 0 0");
    s.real("length", &G::length, "m", "Length along x (or give spans).").optional().positive();
    s.real_list("spans", &G::spans, "m", "Span lengths (instead of length): n_div divisions in each span, and a support line at "
                                         "every span end (pin at the first, rollers after it) unless <support>s are given.")
        .optional();
    s.real("width", &G::width, "m", "Width along y (lines from -width/2 to +width/2 about the origin).").positive();
    s.integer("n_lines", &G::n_lines, "Number of longitudinal lines.").at_least(2);
    s.integer("n_div", &G::n_div, "Uniform divisions along the length (of each span, with spans).").at_least(1);
    s.real_list("stations", &G::stations, "m", "Extra x positions that must be node stations.").optional();
    s.reference("material", &G::material, ParamType::material_ref, "Material of the members.");
    s.real("thickness", &G::thickness, "m", "Plate thickness (plate mode).").optional().positive();
    s.reference("longitudinal_section", &G::longitudinal_section, ParamType::section_ref,
                "Section of the longitudinal members (explicit mode).")
        .optional();
    s.reference("edge_section", &G::edge_section, ParamType::section_ref,
                "Section of the two edge members (explicit mode; default longitudinal_section).")
        .optional();
    s.reference("transverse_section", &G::transverse_section, ParamType::section_ref,
                "Section of the transverse members (explicit mode).")
        .optional();
    s.boolean("transverse_mass", &G::transverse_mass, "Explicit mode: give transverse members their own mass.").defaults_to("false");
    s.choice("mass", &G::mass, mass_forms(), "Mass matrix form.").defaults_to("consistent");
    s.schema().children.push_back({"support", std::make_shared<Schema>(grillage_support_binding().schema()), 0, -1});
    return s;
  }();
  return b;
}

void build_grillage(const ItemInput& in, Model& model) {
  using G = GrillageInput;
  const auto& binding = grillage_binding();
  const GrillageInput gi = binding.read(in.params);
  const auto where = [&](auto member) { return binding.where(in.params, member); };
  GrillageSpec g;
  g.id = gi.id;
  g.origin = gi.origin;
  if (gi.length.has_value() == gi.spans.has_value()) throw InputError(in.where, "grillage '" + g.id + "': give either length or spans");
  const std::vector<double> spans = gi.spans.value_or(std::vector<double>{});
  for (double L : spans)
    if (!(L > 0)) throw InputError(where(&G::spans), "grillage '" + g.id + "': every span must be longer than 0");
  g.length = gi.length ? *gi.length : std::accumulate(spans.begin(), spans.end(), 0.0);
  g.width = gi.width;
  // Refused before a node is made: the counts are checked as read, before they become ints.
  const double n_stations = static_cast<double>(gi.n_div) * static_cast<double>(std::max<std::size_t>(1, spans.size())) + 1 +
                            (gi.stations ? static_cast<double>(gi.stations->size()) : 0.0);
  const double n_lines = static_cast<double>(gi.n_lines);
  ModelSize size;  // longitudinal members between stations, transverse ones between lines
  size.nodes = n_lines * n_stations;
  size.elements = n_lines * (n_stations - 1) + (n_lines - 1) * n_stations;
  size.dofs = 6 * size.nodes;
  check_model_size(input_limits(model), size, where(&G::n_div), "grillage '" + g.id + "': n_lines x (n_div + 1)");
  g.n_lines = static_cast<int>(gi.n_lines);
  g.n_div = static_cast<int>(gi.n_div);
  if (gi.stations) g.extra_stations = *gi.stations;
  if (!spans.empty()) {  // each span divided on its own; the generator's own division: the ends only
    double x0 = g.origin[0];
    for (double L : spans) {
      for (int i = 1; i < g.n_div; ++i) g.extra_stations.push_back(x0 + L * i / g.n_div);
      x0 += L;
      g.extra_stations.push_back(x0);
    }
    g.n_div = 1;
  }
  g.material = &model.material(gi.material, where(&G::material));
  if (gi.thickness) g.thickness = *gi.thickness;
  auto section = [&](std::optional<std::string> G::*member) -> const Section* {
    return gi.*member ? &model.section(*(gi.*member), where(member)) : nullptr;
  };
  g.longitudinal = section(&G::longitudinal_section);
  g.edge = section(&G::edge_section);
  g.transverse = section(&G::transverse_section);
  g.transverse_mass = gi.transverse_mass;
  g.mass_form = gi.mass;
  g.where = in.where;
  for (const ItemInput* s : in.children_named("support")) {
    const auto& q = s->params;
    const SupportLineInput si = grillage_support_binding().read(q);
    GrillageSupport sup;
    sup.x = si.x;
    sup.fixed = support_type_dofs(si.type);
    if (si.fix) sup.fixed.insert(sup.fixed.end(), si.fix->begin(), si.fix->end());
    for (std::size_t i = 0; i < 6; ++i) {
      sup.k[i] = q.real(k_names[i]);
      sup.c[i] = q.real(c_names[i]);
    }
    sup.where = s->where;
    g.supports.push_back(std::move(sup));
  }
  if (g.supports.empty() && !spans.empty()) {
    double x = g.origin[0];
    for (std::size_t k = 0; k <= spans.size(); ++k) {
      GrillageSupport sup;
      sup.x = x;
      sup.fixed = support_type_dofs(k == 0 ? "pin" : "roller");
      sup.where = where(&G::spans);
      g.supports.push_back(std::move(sup));
      if (k < spans.size()) x += spans[k];
    }
  }
  generate_grillage(g, model);
}
}  // namespace

void register_grillage(Registries& r) { r.model_items.add("grillage", {grillage_binding().schema(), build_grillage}); }

}  // namespace trestle
