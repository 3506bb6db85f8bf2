// The model items every deck uses: nodes, materials, sections, fixed DOFs and nodal loads.
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/registries.hpp"
#include "core/schema_binding.hpp"

namespace trestle {

namespace {

struct NodeInput {
  std::string id;
  double x = 0, y = 0, z = 0;
};

const FieldBinding<NodeInput>& node_binding() {
  static const auto b = [] {
    FieldBinding<NodeInput> n("node", "A node. Coordinates in the global axes: x along the bridge, y across, z up.");
    n.text("id", &NodeInput::id, "Unique name of the node.");
    n.real("x", &NodeInput::x, "m", "x coordinate.").defaults_to("0");
    n.real("y", &NodeInput::y, "m", "y coordinate (0 in a 2D model).").defaults_to("0");
    n.real("z", &NodeInput::z, "m", "z coordinate.").defaults_to("0");
    return n;
  }();
  return b;
}

void build_node(const ItemInput& in, Model& model) {
  const NodeInput n = node_binding().read(in.params);
  model.add_node({n.id, {n.x, n.y, n.z}, in.where});
}

// Poisson's ratio is no member of Material: build_material turns it into G (nu or G, one of
// them), so it is declared and read under this one name.
constexpr const char* nu_attribute = "nu";

const FieldBinding<Material>& material_binding() {
  static const auto b = [] {
    FieldBinding<Material> m("material", "A linear-elastic isotropic material. Give nu or G (not both).");
    m.text("id", &Material::id, "Unique name of the material.");
    m.real("E", &Material::E, "Pa", "Young's modulus.").positive();
    m.declare(ParamSpec::real(nu_attribute, "1", "Poisson's ratio; G = E / (2 (1 + nu)).").optional().at_least(-0.999).below(0.5));
    m.real("G", &Material::G, "Pa", "Shear modulus.").optional().positive();
    m.real("density", &Material::density, "kg/m^3", "Mass density.").non_negative();
    return m;
  }();
  return b;
}

void build_material(const ItemInput& in, Model& model) {
  const auto& p = in.params;
  const auto& b = material_binding();
  Material m = b.read(p);
  m.where = in.where;
  const bool has_G = b.has(p, &Material::G);
  if (p.has(nu_attribute) && has_G)
    throw InputError(b.where(p, &Material::G), "material '" + m.id + "': give nu or G, not both");
  if (p.has(nu_attribute))
    m.G = m.E / (2.0 * (1.0 + p.real(nu_attribute)));
  else if (!has_G)
    throw InputError(in.where, "material '" + m.id + "': missing attribute 'nu' or 'G' (one is needed)");
  model.add_material(std::move(m));
}

const FieldBinding<Section>& section_binding() {
  static const auto b = [] {
    FieldBinding<Section> s("section", "Properties of a beam cross-section, in the member's local axes.");
    s.text("id", &Section::id, "Unique name of the section.");
    s.real("A", &Section::A, "m^2", "Area.").positive();
    s.real("Iy", &Section::Iy, "m^4", "Second moment about local y: bending in the local x-z plane (vertical for a horizontal member).").positive();
    s.real("Iz", &Section::Iz, "m^4", "Second moment about local z: bending in the local x-y plane (3D only). The default 0 suits beam2d; "
                                      "frame3d members (and a grillage's) need Iz > 0.").defaults_to("0").non_negative();
    s.real("J", &Section::J, "m^4", "Torsion constant (3D only; frame3d members need J > 0).").defaults_to("0").non_negative();
    s.real("Ip", &Section::Ip, "m^4", "Polar second moment for the torsional (rotary) mass of frame3d members, rho Ip per length; "
                                      "default Iy + Iz (the polar moment of the area; some programs use J instead).")
        .optional().positive();
    s.real("Asy", &Section::Asy, "m^2", "Shear area along local y; 0 ignores shear deformation.").defaults_to("0").non_negative();
    s.real("Asz", &Section::Asz, "m^2", "Shear area along local z; 0 ignores shear deformation.").defaults_to("0").non_negative();
    return s;
  }();
  return b;
}

void build_section(const ItemInput& in, Model& model) {
  Section s = section_binding().read(in.params);
  s.where = in.where;
  model.add_section(std::move(s));
}

struct FixInput {
  std::string node;
  std::vector<Dof> dofs;
};

const FieldBinding<FixInput>& fix_binding() {
  static const auto b = [] {
    FieldBinding<FixInput> f("fix", "Fixes DOFs of a node (removes them from the equations).");
    f.reference("node", &FixInput::node, ParamType::node_ref, "The node.");
    f.dof_list("dofs", &FixInput::dofs, "The DOFs to fix, e.g. \"ux uy uz\".");
    return f;
  }();
  return b;
}

void build_fix(const ItemInput& in, Model& model) {
  const auto& p = in.params;
  const FixInput f = fix_binding().read(p);
  const std::size_t node = model.node_index(f.node, fix_binding().where(p, &FixInput::node));
  for (Dof d : f.dofs) model.fix(node, d, fix_binding().where(p, &FixInput::dofs));
}

struct NodalLoadInput {
  std::string node;
  std::optional<double> fx, fy, fz, mx, my, mz;
  std::optional<std::string> function;
  std::string load_case;
};

// Each component's attribute, DOF and member, in one table.
struct LoadComponent {
  const char* name;
  Dof dof;
  std::optional<double> NodalLoadInput::*member;
};
const std::array<LoadComponent, 6> load_components{{{"fx", Dof::ux, &NodalLoadInput::fx},
                                                    {"fy", Dof::uy, &NodalLoadInput::fy},
                                                    {"fz", Dof::uz, &NodalLoadInput::fz},
                                                    {"mx", Dof::rx, &NodalLoadInput::mx},
                                                    {"my", Dof::ry, &NodalLoadInput::my},
                                                    {"mz", Dof::rz, &NodalLoadInput::mz}}};

const FieldBinding<NodalLoadInput>& nodal_load_binding() {
  static const auto b = [] {
    using L = NodalLoadInput;
    FieldBinding<L> s("nodal_load", "A static force and moment at a node, in global axes. Give at least one component.");
    s.reference("node", &L::node, ParamType::node_ref, "The loaded node.");
    for (const LoadComponent& c : load_components)
      s.real(c.name, c.member, is_rotation(c.dof) ? "N*m" : "N",
             std::string(is_rotation(c.dof) ? "Moment about " : "Force along ") + "global " +
                 std::string(dof_name(c.dof)).substr(1) + ".")
          .optional();
    s.text("function", &L::function, "Time function scaling the load in transient analysis (default: constant).").optional();
    s.text("case", &L::load_case, "Load case name, for an initial static state.").defaults_to("main");
    return s;
  }();
  return b;
}

void build_nodal_load(const ItemInput& in, Model& model) {
  const auto& p = in.params;
  const auto& b = nodal_load_binding();
  const NodalLoadInput l = b.read(p);
  const std::size_t node = model.node_index(l.node, b.where(p, &NodalLoadInput::node));
  std::shared_ptr<const TimeFunction> function;
  if (l.function) function = model.time_function(*l.function, b.where(p, &NodalLoadInput::function));
  bool any = false;
  for (const LoadComponent& c : load_components) {
    const std::optional<double>& value = l.*c.member;
    if (!value) continue;
    NodalLoad load = NodalLoad::constant(node, c.dof, *value, p.where(c.name));
    load.function = function;
    load.load_case = l.load_case;
    model.add_load(std::move(load));
    any = true;
  }
  if (!any) throw InputError(in.where, "nodal_load: give at least one of fx, fy, fz, mx, my, mz");
}

}  // namespace

void register_core_items(Registries& r) {
  r.model_items.add("node", {node_binding().schema(), build_node});
  r.model_items.add("material", {material_binding().schema(), build_material});
  r.model_items.add("section", {section_binding().schema(), build_section});
  r.model_items.add("fix", {fix_binding().schema(), build_fix});
  r.model_items.add("nodal_load", {nodal_load_binding().schema(), build_nodal_load});
  register_load_items(r);
  register_integrator_presets(r);
}

}  // namespace trestle
