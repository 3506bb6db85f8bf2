// The deck item <analysis><influence>: influence lines of a unit load or an axle train along
// lanes (plugins/vbi/influence.hpp; computed by trestle influence).
#include "plugins/vbi/influence_items.hpp"

#include "plugins/vbi/influence.hpp"
#include "plugins/vbi/register_vbi.hpp"

namespace trestle::vbi {

namespace {

struct LineInput {
  std::string id, load;
  double step = 0;
  LaneInput lane;
  bool surface = false;
};

const FieldBinding<LineInput>& line_binding() {
  static const auto b = [] {
    using L = LineInput;
    const auto lane = [](L& l) -> LaneInput& { return l.lane; };
    FieldBinding<L> s("line", "One influence line: the load moved along a lane, a beam line (from, to) or a grillage lane (grillage, "
                              "offset), in steps from where its first wheel enters the deck to where its last leaves it.");
    s.text("id", &L::id, "Name of the line: its files are influence_ID.csv, envelope_ID.csv and influence_ID.svg.");
    s.text("load", &L::load, "unit: a downward force of 1 N (responses per newton); or a vehicle type id: its static axle "
                             "loads (rigid-road shares), a position being the travel of its centre of mass.")
        .defaults_to("unit");
    s.real("step", &L::step, "m", "Distance between positions.").positive();
    s.include(lane_binding("Grillage lane: position of the load's centre line from the grillage's centre line."), lane);
    s.include(direction_binding("forward: from the lane's start; backward: from its end (positions counted from the end)."), lane);
    s.boolean("surface", &L::surface, "Grillage, unit load: also sweep every longitudinal line of the deck, the influence "
                                      "surface (paraview/influence_ID.vts).")
        .defaults_to("false");
    return s;
  }();
  return b;
}

Schema influence_schema() {
  Schema s("influence", "Influence lines and surfaces of the deck's recorded responses (trestle influence): displacements and "
                        "rotations, reactions, element end forces, each as a function of the load's position.");
  s.children.push_back({"line", std::make_shared<Schema>(line_binding().schema()), 1, -1});
  return s;
}

void build_influence(const ItemInput& in, Model& model) {
  auto& specs = model.extension<InfluenceSpecs>();
  const VbiProblem& problem = model.extension<VbiProblem>();
  for (const ItemInput* l : in.children_named("line")) {
    const auto& p = l->params;
    const auto& b = line_binding();
    const LineInput line = b.read(p);
    InfluenceLineSpec spec;
    spec.id = line.id;
    for (const auto& other : specs.lines)
      if (other.id == spec.id) throw InputError(b.where(p, &LineInput::id), "duplicate influence line id '" + spec.id + "'");
    spec.load = line.load;
    spec.step = line.step;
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
        throw InputError(b.where(p, &LineInput::load), "load is unit or a vehicle type; no vehicle type '" + spec.load + "' (defined: unit" +
                                              names + ")");
      }
      spec.train.model = type->second;
    }
    spec.train.id = spec.id;
    place_on_lane(spec.train, line.lane, *l, model);
    if (line.surface) {
      if (!line.lane.grillage) throw InputError(b.where(p, &LineInput::surface), "an influence surface needs a grillage lane (grillage=...)");
      if (spec.load != "unit") throw InputError(b.where(p, &LineInput::surface), "an influence surface is of a unit load (load=\"unit\")");
      spec.surface = true;
    }
    if (line.lane.grillage) spec.grid = &model.deck_grid(*line.lane.grillage, lane_locator().where(p, &LaneInput::grillage));
    specs.lines.push_back(std::move(spec));
  }
}

}  // namespace

void register_influence(Registries& r, const std::string& origin) {
  r.analysis_items.add("influence", {influence_schema(), build_influence}, origin);
}

}  // namespace trestle::vbi
