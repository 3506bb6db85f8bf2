// The deck item <analysis><influence>: influence lines of a unit load or an axle train along
// lanes (plugins/vbi/influence.hpp; computed by trestle influence).
#include "plugins/vbi/influence_items.hpp"

#include "plugins/vbi/influence.hpp"
#include "plugins/vbi/register_vbi.hpp"

namespace trestle::vbi {

namespace {

std::shared_ptr<Schema> line_schema() {
  auto s = std::make_shared<Schema>(
      "line", "One influence line: the load moved along a lane, a beam line (from, to) or a grillage lane (grillage, offset), "
              "in steps from where its first wheel enters the deck to where its last leaves it.");
  s->add(ParamSpec::text("id", "Name of the line: its files are influence_ID.csv, envelope_ID.csv and influence_ID.svg."));
  s->add(ParamSpec::text("load", "unit: a downward force of 1 N (responses per newton); or a vehicle type id: its static axle "
                                 "loads (rigid-road shares), a position being the travel of its centre of mass.")
             .defaults_to("unit"));
  s->add(ParamSpec::real("step", "m", "Distance between positions.").positive());
  s->add(ParamSpec::reference("from", ParamType::node_ref, "Beam line: the node where the lane starts.").optional());
  s->add(ParamSpec::reference("to", ParamType::node_ref, "Beam line: the node where the lane ends.").optional());
  s->add(ParamSpec::text("grillage", "Grillage lane: the grillage's id.").optional());
  s->add(ParamSpec::real("offset", "m", "Grillage lane: position of the load's centre line from the grillage's centre line.")
             .defaults_to("0"));
  s->add(ParamSpec::choice("direction", {"forward", "backward"}, "forward: from the lane's start; backward: from its end "
                                                                 "(positions counted from the end).")
             .defaults_to("forward"));
  s->add(ParamSpec::boolean("surface", "Grillage, unit load: also sweep every longitudinal line of the deck, the influence "
                                       "surface (paraview/influence_ID.vts).")
             .defaults_to("false"));
  return s;
}

Schema influence_schema() {
  Schema s("influence", "Influence lines and surfaces of the deck's recorded responses (trestle influence): displacements and "
                        "rotations, reactions, element end forces, each as a function of the load's position.");
  s.children.push_back({"line", line_schema(), 1, -1});
  return s;
}

void build_influence(const ItemInput& in, Model& model) {
  auto& specs = model.extension<InfluenceSpecs>();
  const VbiProblem& problem = model.extension<VbiProblem>();
  for (const ItemInput* l : in.children_named("line")) {
    const auto& p = l->params;
    InfluenceLineSpec spec;
    spec.id = p.text("id");
    for (const auto& other : specs.lines)
      if (other.id == spec.id) throw InputError(p.where("id"), "duplicate influence line id '" + spec.id + "'");
    spec.load = p.text("load");
    spec.step = p.real("step");
    spec.where = l->where;
    if (spec.load == "unit") {
      VehicleSpec unit;
      unit.id = "unit";
      unit.template_name = "moving_force";
      unit.contact = ContactKind::force;
      WheelSpec w;
      w.force = 1;
      unit.wheels.push_back(w);
      spec.train.model = std::make_shared<const VehicleModel>(unit, CouplingSettings::gravity);
    } else {
      auto type = problem.vehicle_types.find(spec.load);
      if (type == problem.vehicle_types.end()) {
        std::string names;
        for (const auto& [n, t] : problem.vehicle_types) names += ", " + n;
        throw InputError(p.where("load"), "load is unit or a vehicle type; no vehicle type '" + spec.load + "' (defined: unit" +
                                              names + ")");
      }
      spec.train.model = type->second;
    }
    spec.train.id = spec.id;
    place_on_lane(spec.train, *l, model);
    if (p.boolean("surface")) {
      if (!p.has("grillage")) throw InputError(p.where("surface"), "an influence surface needs a grillage lane (grillage=...)");
      if (spec.load != "unit") throw InputError(p.where("surface"), "an influence surface is of a unit load (load=\"unit\")");
      spec.surface = true;
    }
    if (p.has("grillage")) spec.grid = &model.deck_grid(p.text("grillage"), p.where("grillage"));
    specs.lines.push_back(std::move(spec));
  }
}

}  // namespace

void register_influence(Registries& r, const std::string& origin) {
  r.analysis_items.add("influence", {influence_schema(), build_influence}, origin);
}

}  // namespace trestle::vbi
