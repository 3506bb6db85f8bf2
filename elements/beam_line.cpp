#include "elements/beam_line.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "core/input_limits.hpp"
#include "elements/beam2d.hpp"
#include "elements/frame3d.hpp"

namespace trestle {

namespace {

std::shared_ptr<Schema> support_schema() {
  auto s = std::make_shared<Schema>("support", "A support at one station of the line.");
  s->add(ParamSpec::real("x", "m", "Distance from the line's start."));
  s->add(ParamSpec::choice("type", {"pin", "roller", "fixed"},
                           "2D: pin fixes ux uz, roller uz, fixed ux uz ry. 3D: pin fixes ux uy uz rx, roller uy uz rx "
                           "(a bearing pair restrains torsion), fixed all six."));
  s->add(ParamSpec::dof_list("fix", "Further DOFs to fix there.").optional());
  return s;
}

std::shared_ptr<Schema> station_schema() {
  auto s = std::make_shared<Schema>("station", "A named node of the line: its id is LINE.NAME.");
  s->add(ParamSpec::text("name", "Name of the station."));
  s->add(ParamSpec::real("x", "m", "Distance from the line's start."));
  return s;
}

Schema beam_line_schema() {
  Schema s("beam_line",
           "Generates a straight line of beam2d (2D) or frame3d (3D) elements along +x: nodes LINE.0, LINE.1, ... at every "
           "station in order (a named station's node is LINE.NAME), elements LINE.e1, LINE.e2, ...");
  s.add(ParamSpec::text("id", "Name; prefixes the generated node and element ids."));
  s.add(ParamSpec::vector3("start", "m", "The line's first point.").defaults_to("0 0 0"));
  s.add(ParamSpec::real("length", "m", "Length along x (or give spans).").optional().positive());
  s.add(ParamSpec::real_list("spans", "m", "Span lengths: a support at every span end (pin at the first, rollers after it) "
                                           "unless <support>s are given, which then replace them.")
            .optional());
  s.add(ParamSpec::integer("n_div", "Uniform divisions of each span (of the length without spans).").at_least(1));
  s.add(ParamSpec::choice("element", {"beam2d", "frame3d"}, "Element type; default: beam2d in a 2D model, frame3d in 3D.").optional());
  s.add(ParamSpec::reference("material", ParamType::material_ref, "Material."));
  s.add(ParamSpec::reference("section", ParamType::section_ref, "Section."));
  s.add(ParamSpec::vector3("vecxz", "1", "frame3d: a vector in the local x-z plane.").defaults_to("0 0 1"));
  s.add(ParamSpec::choice("mass", {"consistent", "lumped"}, "Mass matrix form.").defaults_to("consistent"));
  s.children.push_back({"support", support_schema(), 0, -1});
  s.children.push_back({"station", station_schema(), 0, -1});
  return s;
}

std::vector<Dof> support_dofs(const std::string& type, bool three_d) {
  if (!three_d) {
    if (type == "pin") return {Dof::ux, Dof::uz};
    if (type == "roller") return {Dof::uz};
    return {Dof::ux, Dof::uz, Dof::ry};
  }
  if (type == "pin") return {Dof::ux, Dof::uy, Dof::uz, Dof::rx};
  if (type == "roller") return {Dof::uy, Dof::uz, Dof::rx};
  return {all_dofs_3d.begin(), all_dofs_3d.end()};
}

void fix_all(Model& model, std::size_t node, const std::vector<Dof>& dofs, const SourceLocation& where) {
  for (Dof d : dofs) model.fix(node, d, where);
}

std::string metres(double x) {
  char t[32];
  std::snprintf(t, sizeof t, "%g m", x);
  return t;
}

void build_beam_line(const ItemInput& in, Model& model) {
  const auto& p = in.params;
  const std::string id = p.text("id");
  const bool three_d = model.dimension() == 3;
  const std::string type = p.has("element") ? p.text("element") : three_d ? "frame3d" : "beam2d";
  if (type == "frame3d" && !three_d) throw InputError(p.where("element"), "frame3d needs a 3D model (dimension=\"3\")");
  if (type == "beam2d" && three_d) throw InputError(p.where("element"), "beam2d needs a 2D model (dimension=\"2\")");
  if (p.has("length") == p.has("spans")) throw InputError(in.where, "beam_line '" + id + "': give either length or spans");
  std::vector<double> spans = p.has("spans") ? p.reals("spans") : std::vector<double>{p.real("length")};
  for (double L : spans)
    if (!(L > 0)) throw InputError(p.where("spans"), "beam_line '" + id + "': every span must be longer than 0");
  const double length = std::accumulate(spans.begin(), spans.end(), 0.0), tol = 1e-9 * length;
  const auto n_div = p.integer("n_div");
  // Refused before a node is made, by the memory the line would need (core/input_limits.hpp).
  ModelSize size;
  size.nodes = static_cast<double>(n_div) * static_cast<double>(spans.size()) + 1;
  size.elements = size.nodes - 1;
  size.dofs = (three_d ? 6 : 3) * size.nodes;
  check_model_size(input_limits(model), size, p.where("n_div"), "beam_line '" + id + "': spans x n_div + 1");
  // Stations: the uniform divisions of each span, the supports and the named stations.
  std::vector<double> xs;
  double x0 = 0;
  for (double L : spans) {
    for (long i = 0; i < n_div; ++i) xs.push_back(x0 + L * static_cast<double>(i) / static_cast<double>(n_div));
    x0 += L;
  }
  xs.push_back(length);
  auto on_line = [&](const ItemInput& c) {
    const double x = c.params.real("x");
    if (x < -tol || x > length + tol)
      throw InputError(c.params.where("x"), "x = " + metres(x) + " lies off beam_line '" + id + "' (0 to " + metres(length) + ")");
    return std::clamp(x, 0.0, length);
  };
  for (const ItemInput* c : in.children_named("support")) xs.push_back(on_line(*c));
  for (const ItemInput* c : in.children_named("station")) xs.push_back(on_line(*c));
  std::sort(xs.begin(), xs.end());
  std::vector<double> st;
  for (double x : xs)
    if (st.empty() || x - st.back() > tol) st.push_back(x);
  const auto station_of = [&](double x) {
    return static_cast<std::size_t>(std::min_element(st.begin(), st.end(), [&](double a, double b) {
                                      return std::abs(a - x) < std::abs(b - x);
                                    }) - st.begin());
  };
  std::vector<std::string> names(st.size());
  for (std::size_t i = 0; i < st.size(); ++i) names[i] = id + "." + std::to_string(i);
  for (const ItemInput* c : in.children_named("station")) names[station_of(c->params.real("x"))] = id + "." + c->params.text("name");
  const Vec3 start = p.vector3("start");
  std::vector<std::size_t> nodes;
  for (std::size_t i = 0; i < st.size(); ++i) {
    nodes.push_back(model.add_node({names[i], {start[0] + st[i], start[1], start[2]}, in.where}));
  }
  const Section& sec = model.section(p.text("section"), p.where("section"));
  if (type == "frame3d" && (sec.Iz <= 0 || sec.J <= 0))
    throw InputError(p.where("section"), "beam_line '" + id + "': section '" + sec.id + "' needs Iz > 0 and J > 0 for frame3d");
  const BeamProperties props = BeamProperties::from(model.material(p.text("material"), p.where("material")), sec,
                                                    p.text("mass") == "lumped" ? MassForm::lumped : MassForm::consistent);
  for (std::size_t i = 0; i + 1 < st.size(); ++i) {
    const std::string eid = id + ".e" + std::to_string(i + 1);
    const Vec3 &a = model.nodes()[nodes[i]].x, &b = model.nodes()[nodes[i + 1]].x;
    std::unique_ptr<Element> e;
    if (type == "beam2d") e = std::make_unique<Beam2d>(eid, nodes[i], nodes[i + 1], a, b, props);
    else e = std::make_unique<Frame3d>(eid, nodes[i], nodes[i + 1], a, b, p.vector3("vecxz"), props);
    e->set_where(in.where);
    model.add_element(std::move(e));
  }
  const auto supports = in.children_named("support");
  if (supports.empty() && p.has("spans")) {
    double x = 0;
    fix_all(model, nodes[station_of(0)], support_dofs("pin", three_d), p.where("spans"));
    for (double L : spans) fix_all(model, nodes[station_of(x += L)], support_dofs("roller", three_d), p.where("spans"));
  }
  for (const ItemInput* c : supports) {
    std::vector<Dof> dofs = support_dofs(c->params.text("type"), three_d);
    if (c->params.has("fix"))
      for (Dof d : c->params.dofs("fix")) dofs.push_back(d);
    fix_all(model, nodes[station_of(c->params.real("x"))], dofs, c->where);
  }
}

}  // namespace

void register_beam_line(Registries& r) { r.model_items.add("beam_line", {beam_line_schema(), build_beam_line}); }

}  // namespace trestle
