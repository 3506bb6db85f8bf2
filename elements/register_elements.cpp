#include "elements/register_elements.hpp"

#include "core/input_limits.hpp"
#include "core/schema_binding.hpp"
#include "elements/beam2d.hpp"
#include "elements/beam_line.hpp"
#include "elements/rail_track.hpp"
#include "elements/frame3d.hpp"
#include "elements/grillage.hpp"
#include "elements/item_attributes.hpp"
#include "elements/point_mass.hpp"
#include "elements/spring_dashpot.hpp"

namespace trestle {

namespace {

using namespace element_items;



struct BeamAttributes {
  std::string id, n1, n2, material, section;
  MassForm mass = MassForm::consistent;
  Vec3 vecxz{0, 0, 1};
};

FieldBinding<BeamAttributes> beam_binding(const char* name, const char* doc) {
  using B = BeamAttributes;
  FieldBinding<B> b(name, doc);
  b.text("id", &B::id, "Unique name of the element.");
  b.reference("n1", &B::n1, ParamType::node_ref, "First node.");
  b.reference("n2", &B::n2, ParamType::node_ref, "Second node.");
  b.reference("material", &B::material, ParamType::material_ref, "Material.");
  b.reference("section", &B::section, ParamType::section_ref, "Section.");
  b.choice("mass", &B::mass, mass_forms(), "Mass matrix form.").defaults_to("consistent");
  return b;
}

const FieldBinding<BeamAttributes>& beam2d_binding() {
  static const auto b = beam_binding("beam2d", "2D beam in the x-z plane (ux, uz, ry): bar plus Euler-Bernoulli bending with the section's Iy; Timoshenko when Asz > 0.");
  return b;
}

const FieldBinding<BeamAttributes>& frame3d_binding() {
  static const auto b = [] {
    auto f = beam_binding("frame3d", "3D 12-DOF frame member with torsion; Euler-Bernoulli bending, Timoshenko where the section gives shear areas.");
    f.vector3("vecxz", &BeamAttributes::vecxz, "1", "A vector in the local x-z plane (OpenSees convention): local y = vecxz x local x.")
        .defaults_to("0 0 1");
    return f;
  }();
  return b;
}

// Node indices, coordinates and properties shared by both beams.
struct BeamInput {
  BeamAttributes a;
  std::size_t n1, n2;
  BeamProperties props;
};
BeamInput beam_input(const FieldBinding<BeamAttributes>& binding, const ItemInput& in, const Model& model) {
  const auto& p = in.params;
  using B = BeamAttributes;
  const B a = binding.read(p);
  const auto where = [&](std::string B::*member) { return binding.where(p, member); };
  return {a, model.node_index(a.n1, where(&B::n1)), model.node_index(a.n2, where(&B::n2)),
          BeamProperties::from(model.material(a.material, where(&B::material)), model.section(a.section, where(&B::section)),
                               a.mass)};
}

template <class Fn>
auto located(const ItemInput& in, Fn&& make) {
  try {
    auto e = make();
    e->set_where(in.where);
    return e;
  } catch (const ModelError& err) {
    throw InputError(in.where, err.what());
  }
}

std::unique_ptr<Element> create_beam2d(const ItemInput& in, const Model& model) {
  const auto b = beam_input(beam2d_binding(), in, model);
  return located(in, [&] {
    return std::make_unique<Beam2d>(b.a.id, b.n1, b.n2, model.nodes()[b.n1].x,
                                    model.nodes()[b.n2].x, b.props);
  });
}

std::unique_ptr<Element> create_frame3d(const ItemInput& in, const Model& model) {
  if (model.dimension() != 3) throw InputError(in.where, "frame3d needs a 3D model (dimension=\"3\")");
  const auto b = beam_input(frame3d_binding(), in, model);
  const auto& sec = model.section(b.a.section);
  if (sec.Iz <= 0 || sec.J <= 0)
    throw InputError(frame3d_binding().where(in.params, &BeamAttributes::section), "frame3d '" + b.a.id + "': section '" + sec.id +
                                                     "' needs Iz > 0 and J > 0 in a 3D frame");
  return located(in, [&] {
    return std::make_unique<Frame3d>(b.a.id, b.n1, b.n2, model.nodes()[b.n1].x,
                                     model.nodes()[b.n2].x, b.a.vecxz, b.props);
  });
}

struct SpringInput {
  std::string id, n1;
  std::optional<std::string> n2;
  Dof dof = Dof::ux;
  double k = 0, c = 0;
};

const FieldBinding<SpringInput>& spring_binding() {
  static const auto b = [] {
    FieldBinding<SpringInput> s("spring", "A linear spring-dashpot on one global DOF, between two nodes or from a node to the ground (the role of ANSYS COMBIN14).");
    s.text("id", &SpringInput::id, "Unique name of the element.");
    s.reference("n1", &SpringInput::n1, ParamType::node_ref, "First node.");
    s.reference("n2", &SpringInput::n2, ParamType::node_ref, "Second node; omit for a spring to the ground.").optional();
    s.choice("dof", &SpringInput::dof,
             {{"ux", Dof::ux}, {"uy", Dof::uy}, {"uz", Dof::uz}, {"rx", Dof::rx}, {"ry", Dof::ry}, {"rz", Dof::rz}},
             "The global DOF the spring acts on.");
    s.real("k", &SpringInput::k, "N/m", "Stiffness (N*m/rad on a rotation).").defaults_to("0").non_negative();
    s.real("c", &SpringInput::c, "N*s/m", "Dashpot coefficient (N*m*s/rad on a rotation).").defaults_to("0").non_negative();
    return s;
  }();
  return b;
}

std::unique_ptr<Element> create_spring(const ItemInput& in, const Model& model) {
  const auto& p = in.params;
  const auto& b = spring_binding();
  const SpringInput s = b.read(p);
  const std::size_t n1 = model.node_index(s.n1, b.where(p, &SpringInput::n1));
  std::optional<std::size_t> n2;
  if (s.n2) n2 = model.node_index(*s.n2, b.where(p, &SpringInput::n2));
  if (s.k == 0 && s.c == 0) throw InputError(in.where, "spring '" + s.id + "': give k or c");
  return located(in, [&] { return std::make_unique<SpringDashpot>(s.id, n1, n2, s.dof, s.k, s.c); });
}

struct PointMassInput {
  std::string id, node;
  double mass = 0, Ixx = 0, Iyy = 0, Izz = 0;
};

const FieldBinding<PointMassInput>& point_mass_binding() {
  static const auto b = [] {
    using P = PointMassInput;
    FieldBinding<P> s("point_mass", "A lumped mass at a node with optional rotary inertias about the global axes (the role of ANSYS MASS21).");
    s.text("id", &P::id, "Unique name of the element.");
    s.reference("node", &P::node, ParamType::node_ref, "The node.");
    s.real("mass", &P::mass, "kg", "Translational mass.").non_negative();
    s.real("Ixx", &P::Ixx, "kg*m^2", "Rotary inertia about global x (3D only).").defaults_to("0").non_negative();
    s.real("Iyy", &P::Iyy, "kg*m^2", "Rotary inertia about global y.").defaults_to("0").non_negative();
    s.real("Izz", &P::Izz, "kg*m^2", "Rotary inertia about global z (3D only).").defaults_to("0").non_negative();
    return s;
  }();
  return b;
}

std::unique_ptr<Element> create_point_mass(const ItemInput& in, const Model& model) {
  const auto& p = in.params;
  using P = PointMassInput;
  const auto& b = point_mass_binding();
  const P m = b.read(p);
  if (model.dimension() == 2)
    for (double P::*inertia : {&P::Ixx, &P::Izz})
      if (m.*inertia != 0)
        throw InputError(b.where(p, inertia), b.name_of(inertia) + " has no DOF to act on in a 2D model");
  return located(in, [&] {
    return std::make_unique<PointMass>(m.id, model.node_index(m.node, b.where(p, &P::node)), model.dimension(), m.mass,
                                       Vec3{m.Ixx, m.Iyy, m.Izz});
  });
}


struct SupportedNode {
  std::string node;
};

const FieldBinding<SupportedNode>& elastic_support_binding() {
  static const auto b = [] {
    FieldBinding<SupportedNode> s("elastic_support", "Springs and dashpots from a node to the ground, per DOF (an elastic bearing).");
    s.reference("node", &SupportedNode::node, ParamType::node_ref, "The supported node.");
    add_spring_params(s, "");
    return s;
  }();
  return b;
}

void build_elastic_support(const ItemInput& in, Model& model) {
  const auto& p = in.params;
  const auto& b = elastic_support_binding();
  const std::size_t node = model.node_index(b.read(p).node, b.where(p, &SupportedNode::node));
  bool any = false;
  for (std::size_t i = 0; i < 6; ++i) {
    const double k = p.real(k_names[i]), c = p.real(c_names[i]);
    if (k == 0 && c == 0) continue;
    const Dof d = static_cast<Dof>(i);
    if (!model.has_dof(d))
      throw InputError(p.where(p.given(k_names[i]) ? k_names[i] : c_names[i]),
                       "elastic_support on DOF " + dof_names[i] + ", which a 2D model does not have");
    auto e = std::make_unique<SpringDashpot>(model.nodes()[node].id + ".support." + dof_names[i], node,
                                             std::nullopt, d, k, c);
    e->set_where(in.where);
    model.add_element(std::move(e));
    any = true;
  }
  if (!any) throw InputError(in.where, "elastic_support: give at least one stiffness or dashpot");
}

}  // namespace

void register_elements(Registries& r) {
  r.elements.add("beam2d", {beam2d_binding().schema(), create_beam2d});
  r.elements.add("frame3d", {frame3d_binding().schema(), create_frame3d});
  r.elements.add("spring", {spring_binding().schema(), create_spring});
  r.elements.add("point_mass", {point_mass_binding().schema(), create_point_mass});
  r.model_items.add("elastic_support", {elastic_support_binding().schema(), build_elastic_support});
  register_grillage(r);
  register_beam_line(r);
  register_rail_track(r);
}

}  // namespace trestle
