#include "elements/beam_line.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/input_limits.hpp"
#include "core/schema_binding.hpp"
#include "elements/beam2d.hpp"
#include "elements/frame3d.hpp"

namespace trestle {

namespace {

enum class SupportType { pin, roller, fixed };
enum class LineElement { beam2d, frame3d };

struct SupportInput {
  double x = 0;
  SupportType type = SupportType::pin;
  std::optional<std::vector<Dof>> fix;
};

const FieldBinding<SupportInput>& support_binding() {
  static const auto b = [] {
    FieldBinding<SupportInput> s("support", "A support at one station of the line.");
    s.real("x", &SupportInput::x, "m", "Distance from the line's start.");
    s.choice("type", &SupportInput::type,
             {{"pin", SupportType::pin}, {"roller", SupportType::roller}, {"fixed", SupportType::fixed}},
             "2D: pin fixes ux uz, roller uz, fixed ux uz ry. 3D: pin fixes ux uy uz rx, roller uy uz rx "
             "(a bearing pair restrains torsion), fixed all six.");
    s.dof_list("fix", &SupportInput::fix, "Further DOFs to fix there.").optional();
    return s;
  }();
  return b;
}

struct StationInput {
  std::string name;
  double x = 0;
};

const FieldBinding<StationInput>& station_binding() {
  static const auto b = [] {
    FieldBinding<StationInput> s("station", "A named node of the line: its id is LINE.NAME.");
    s.text("name", &StationInput::name, "Name of the station.");
    s.real("x", &StationInput::x, "m", "Distance from the line's start.");
    return s;
  }();
  return b;
}

struct LineInput {
  std::string id, material, section;
  Vec3 start{0, 0, 0}, vecxz{0, 0, 1};
  std::optional<double> length;
  std::optional<std::vector<double>> spans;
  long n_div = 1;
  std::optional<LineElement> element;
  MassForm mass = MassForm::consistent;
};

const FieldBinding<LineInput>& beam_line_binding() {
  static const auto b = [] {
    using L = LineInput;
    FieldBinding<L> s("beam_line",
                      "Generates a straight line of beam2d (2D) or frame3d (3D) elements along +x: nodes LINE.0, LINE.1, ... at "
                      "every station in order (a named station's node is LINE.NAME), elements LINE.e1, LINE.e2, ...");
    s.text("id", &L::id, "Name; prefixes the generated node and element ids.");
    s.vector3("start", &L::start, "m", "The line's first point.").defaults_to("0 0 0");
    s.real("length", &L::length, "m", "Length along x (or give spans).").optional().positive();
    s.real_list("spans", &L::spans, "m", "Span lengths: a support at every span end (pin at the first, rollers after it) "
                                         "unless <support>s are given, which then replace them.")
        .optional();
    s.integer("n_div", &L::n_div, "Uniform divisions of each span (of the length without spans).").at_least(1);
    s.choice("element", &L::element, {{"beam2d", LineElement::beam2d}, {"frame3d", LineElement::frame3d}},
             "Element type; default: beam2d in a 2D model, frame3d in 3D.")
        .optional();
    s.reference("material", &L::material, ParamType::material_ref, "Material.");
    s.reference("section", &L::section, ParamType::section_ref, "Section.");
    s.vector3("vecxz", &L::vecxz, "1", "frame3d: a vector in the local x-z plane.").defaults_to("0 0 1");
    s.choice("mass", &L::mass, {{"consistent", MassForm::consistent}, {"lumped", MassForm::lumped}}, "Mass matrix form.")
        .defaults_to("consistent");
    s.schema().children.push_back({"support", std::make_shared<Schema>(support_binding().schema()), 0, -1});
    s.schema().children.push_back({"station", std::make_shared<Schema>(station_binding().schema()), 0, -1});
    return s;
  }();
  return b;
}

std::vector<Dof> support_dofs(SupportType type, bool three_d) {
  if (!three_d) {
    if (type == SupportType::pin) return {Dof::ux, Dof::uz};
    if (type == SupportType::roller) return {Dof::uz};
    return {Dof::ux, Dof::uz, Dof::ry};
  }
  if (type == SupportType::pin) return {Dof::ux, Dof::uy, Dof::uz, Dof::rx};
  if (type == SupportType::roller) return {Dof::uy, Dof::uz, Dof::rx};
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
  using Line = LineInput;
  const auto& binding = beam_line_binding();
  const LineInput line = binding.read(in.params);
  const auto where = [&](auto member) { return binding.where(in.params, member); };
  const std::string& id = line.id;
  const bool three_d = model.dimension() == 3;
  const LineElement type = line.element.value_or(three_d ? LineElement::frame3d : LineElement::beam2d);
  if (type == LineElement::frame3d && !three_d) throw InputError(where(&Line::element), "frame3d needs a 3D model (dimension=\"3\")");
  if (type == LineElement::beam2d && three_d) throw InputError(where(&Line::element), "beam2d needs a 2D model (dimension=\"2\")");
  if (line.length.has_value() == line.spans.has_value())
    throw InputError(in.where, "beam_line '" + id + "': give either length or spans");
  const std::vector<double> spans = line.spans ? *line.spans : std::vector<double>{*line.length};
  for (double L : spans)
    if (!(L > 0)) throw InputError(where(&Line::spans), "beam_line '" + id + "': every span must be longer than 0");
  const double length = std::accumulate(spans.begin(), spans.end(), 0.0), tol = 1e-9 * length;
  const long n_div = line.n_div;
  // Refused before a node is made, by the memory the line would need (core/input_limits.hpp).
  ModelSize size;
  size.nodes = static_cast<double>(n_div) * static_cast<double>(spans.size()) + 1;
  size.elements = size.nodes - 1;
  size.dofs = (three_d ? 6 : 3) * size.nodes;
  check_model_size(input_limits(model), size, where(&Line::n_div), "beam_line '" + id + "': spans x n_div + 1");
  // Stations: the uniform divisions of each span, the supports and the named stations.
  std::vector<double> xs;
  double x0 = 0;
  for (double L : spans) {
    for (long i = 0; i < n_div; ++i) xs.push_back(x0 + L * static_cast<double>(i) / static_cast<double>(n_div));
    x0 += L;
  }
  xs.push_back(length);
  auto on_line = [&](double x, const SourceLocation& x_where) {
    if (x < -tol || x > length + tol)
      throw InputError(x_where, "x = " + metres(x) + " lies off beam_line '" + id + "' (0 to " + metres(length) + ")");
    return std::clamp(x, 0.0, length);
  };
  std::vector<std::pair<SupportInput, const ItemInput*>> supports;
  for (const ItemInput* c : in.children_named("support")) supports.emplace_back(support_binding().read(c->params), c);
  std::vector<std::pair<StationInput, const ItemInput*>> named;
  for (const ItemInput* c : in.children_named("station")) named.emplace_back(station_binding().read(c->params), c);
  for (const auto& [s, c] : supports) xs.push_back(on_line(s.x, support_binding().where(c->params, &SupportInput::x)));
  for (const auto& [s, c] : named) xs.push_back(on_line(s.x, station_binding().where(c->params, &StationInput::x)));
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
  for (const auto& [s, c] : named) names[station_of(s.x)] = id + "." + s.name;
  const Vec3& start = line.start;
  std::vector<std::size_t> nodes;
  for (std::size_t i = 0; i < st.size(); ++i) {
    nodes.push_back(model.add_node({names[i], {start[0] + st[i], start[1], start[2]}, in.where}));
  }
  const Section& sec = model.section(line.section, where(&Line::section));
  if (type == LineElement::frame3d && (sec.Iz <= 0 || sec.J <= 0))
    throw InputError(where(&Line::section), "beam_line '" + id + "': section '" + sec.id + "' needs Iz > 0 and J > 0 for frame3d");
  const BeamProperties props = BeamProperties::from(model.material(line.material, where(&Line::material)), sec, line.mass);
  for (std::size_t i = 0; i + 1 < st.size(); ++i) {
    const std::string eid = id + ".e" + std::to_string(i + 1);
    const Vec3 &a = model.nodes()[nodes[i]].x, &b = model.nodes()[nodes[i + 1]].x;
    std::unique_ptr<Element> e;
    if (type == LineElement::beam2d) e = std::make_unique<Beam2d>(eid, nodes[i], nodes[i + 1], a, b, props);
    else e = std::make_unique<Frame3d>(eid, nodes[i], nodes[i + 1], a, b, line.vecxz, props);
    e->set_where(in.where);
    model.add_element(std::move(e));
  }
  if (supports.empty() && line.spans) {
    double x = 0;
    fix_all(model, nodes[station_of(0)], support_dofs(SupportType::pin, three_d), where(&Line::spans));
    for (double L : spans) fix_all(model, nodes[station_of(x += L)], support_dofs(SupportType::roller, three_d), where(&Line::spans));
  }
  for (const auto& [s, c] : supports) {
    std::vector<Dof> dofs = support_dofs(s.type, three_d);
    if (s.fix) dofs.insert(dofs.end(), s.fix->begin(), s.fix->end());
    fix_all(model, nodes[station_of(s.x)], dofs, c->where);
  }
}

}  // namespace

void register_beam_line(Registries& r) { r.model_items.add("beam_line", {beam_line_binding().schema(), build_beam_line}); }

}  // namespace trestle
