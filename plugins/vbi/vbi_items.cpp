// Deck items of the vehicle-bridge plugin: vehicles placed on lanes and the <vbi> coupling
// settings, and register_vbi(), which adds them with the vehicle types
// (vehicle_type_items.cpp), the roads (road_items.cpp) and the plugin's other items.
#include <cstdio>
#include <filesystem>

#include "core/input_limits.hpp"
#include "core/registries.hpp"
#include "core/schema_binding.hpp"
#include "plugins/vbi/vbi_analysis.hpp"
#include "plugins/vbi/coupling_scheme.hpp"
#include "plugins/vbi/influence_items.hpp"
#include "plugins/vbi/rail_irregularity.hpp"
#include "plugins/vbi/rail_items.hpp"
#include "plugins/vbi/register_vbi.hpp"
#include "plugins/vbi/road_items.hpp"
#include "plugins/vbi/vbi_problem.hpp"

namespace trestle::vbi {

namespace {

VbiProblem& problem(Model& m) { return m.extension<VbiProblem>(); }

std::string seconds(double t) {
  char text[48];
  std::snprintf(text, sizeof text, "%g s", t);
  return text;
}

const FieldBinding<VehicleSensor>& sensor_binding() {
  static const auto b = [] {
    FieldBinding<VehicleSensor> s("sensor", "A point on the vehicle body whose vertical acceleration is recorded.");
    s.text("name", &VehicleSensor::name, "Name of the channel.");
    s.real("x", &VehicleSensor::x, "m", "Ahead of the centre of mass (a tractor's, for either body).").defaults_to("0");
    s.real("y", &VehicleSensor::y, "m", "Left of the centre of mass.").defaults_to("0");
    s.choice("body", &VehicleSensor::body, {{"tractor", 0}, {"trailer", 1}},
             "The body the point is on: trailer only for a tractor_semitrailer; tractor means the vehicle's body.")
        .defaults_to("tractor");
    return s;
  }();
  return b;
}

struct SpeedPoint {
  double t = 0, speed = 0;
};

const FieldBinding<SpeedPoint>& speed_point_binding() {
  static const auto b = [] {
    FieldBinding<SpeedPoint> s("speed_point", "A point of a speed profile: the speed changes linearly from the previous point (at "
                                              "first, speed at t = 0) to this one, and stays at the last point's after it.");
    s.real("t", &SpeedPoint::t, "s", "Time.").positive();
    s.real("speed", &SpeedPoint::speed, "m/s", "Speed at that time.").non_negative();
    return s;
  }();
  return b;
}

}  // namespace

// The wheels of a vehicle at `offset` must all run between the grillage's outer lines: the
// error names the offset as written and the range its track allows.
void check_vehicle_offset(const VehiclePlacement& v, const DeckGrid& grid, double offset, const SourceLocation& where,
                          const std::string& label) {
  double left = 0, right = 0;  // the wheels' extremes about the vehicle's centre line, as they run on the road
  for (const auto& w : v.model->wheels()) {
    const double y = v.backward ? -w.y : w.y;
    left = std::max(left, y);
    right = std::min(right, y);
  }
  const double lo = grid.lines.front() - grid.axis_y - right, hi = grid.lines.back() - grid.axis_y - left;
  const double tol = 1e-9 * (grid.lines.back() - grid.lines.front());
  if (offset >= lo - tol && offset <= hi + tol) return;
  char text[400];
  std::snprintf(text, sizeof text,
                "%s '%s': offset %g m puts its wheels outside grillage '%s' (outer lines at %g and %g m from its "
                "centre line); with wheels from %g to %g m about its own centre line, the offset must lie between %g and %g m",
                label.c_str(), v.id.c_str(), offset, grid.id.c_str(), grid.lines.front() - grid.axis_y, grid.lines.back() - grid.axis_y,
                right, left, lo, hi);
  throw InputError(where, text);
}

FieldBinding<LaneInput> lane_binding(const std::string& offset_doc) {
  FieldBinding<LaneInput> b("", "");
  b.reference("from", &LaneInput::from, ParamType::node_ref, "Beam line: the node where the lane starts.").optional();
  b.reference("to", &LaneInput::to, ParamType::node_ref, "Beam line: the node where the lane ends.").optional();
  b.text("grillage", &LaneInput::grillage, "Grillage lane: the grillage's id.").optional();
  b.real("offset", &LaneInput::offset, "m", offset_doc).defaults_to("0");
  return b;
}

FieldBinding<LaneInput> direction_binding(const std::string& doc) {
  FieldBinding<LaneInput> b("", "");
  b.choice("direction", &LaneInput::backward, {{"forward", false}, {"backward", true}}, doc).defaults_to("forward");
  return b;
}

const FieldBinding<LaneInput>& lane_locator() {
  static const auto b = lane_binding("");
  return b;
}

void place_on_lane(VehiclePlacement& v, const LaneInput& lane_input, const ItemInput& in, const Model& model) {
  const auto& p = in.params;
  const auto& b = lane_locator();
  const LaneInput& l = lane_input;
  v.backward = l.backward;
  const bool beam = l.from || l.to;
  if (beam == l.grillage.has_value())
    throw InputError(in.where, in.tag + " '" + v.id + "': give either from and to (a beam line) or grillage (a lane)");
  const auto& wheels = v.model->wheels();
  if (beam) {
    if (!l.from || !l.to) throw InputError(in.where, in.tag + " '" + v.id + "': a beam line needs from and to");
    auto lane = beam_line_lane(model, model.node_index(*l.from, b.where(p, &LaneInput::from)),
                               model.node_index(*l.to, b.where(p, &LaneInput::to)), in.where);
    v.wheel_lanes.assign(wheels.size(), lane);
  } else {
    const DeckGrid& grid = model.deck_grid(*l.grillage, b.where(p, &LaneInput::grillage));
    const SourceLocation offset_where = b.where(p, &LaneInput::offset);
    check_vehicle_offset(v, grid, l.offset, offset_where, in.tag);
    for (const auto& w : wheels) {
      const double y = l.offset + (v.backward ? -w.y : w.y);
      v.wheel_lanes.push_back(grillage_lane(model, grid, y, offset_where));
    }
  }
  // Tracks are the road's: a wheel on the left of a backward vehicle runs on the right track.
  for (const auto& w : wheels) v.track.push_back((v.backward ? -w.y : w.y) >= 0 ? 0 : 1);
}

namespace {

struct VehicleInput {
  std::string id, type;
  LaneInput lane;
  double speed = 0, acceleration = 0, start = 0, added_mass = 0;
  std::optional<std::string> road;
};

const FieldBinding<VehicleInput>& vehicle_binding() {
  static const auto b = [] {
    using V = VehicleInput;
    const auto lane = [](V& v) -> LaneInput& { return v.lane; };
    FieldBinding<V> s("vehicle", "A vehicle of a given type travelling along a lane: a beam line (from, to) or a grillage lane (grillage, offset).");
    s.text("id", &V::id, "Name of this vehicle.");
    s.text("type", &V::type, "The vehicle type (a sprung_mass, quarter_car, half_car, full_car, truck, tractor_semitrailer, moving_force, moving_mass, coach or coach_train id).");
    s.include(lane_binding("Grillage lane: transverse position of the vehicle's centre line from the grillage's centre "
                           "line (its origin's y; positive to the left, +y)."),
              lane);
    s.real("speed", &V::speed, "m/s", "Speed at t = 0.").non_negative();
    s.real("acceleration", &V::acceleration, "m/s^2", "Constant acceleration (negative: braking, until the vehicle stops; it then stays).")
        .defaults_to("0");
    s.real("start", &V::start, "m", "Distance travelled by the centre of mass at t = 0, counted from where the vehicle enters the lane "
                                    "(forward: the lane's start; backward: its end); negative: on the approach road. trestle static parks the "
                                    "vehicle here on its static axle loads (--travel D: D m further on).")
        .defaults_to("0");
    s.include(direction_binding("forward: from the lane's start (from, or the grillage's x origin) to its "
                                "end; backward: from its end to its start, start counted from the end, "
                                "the vehicle's left on the deck's right."),
              lane);
    s.text("road", &V::road, "The road profile (a <road> id); default smooth.").optional();
    s.real("added_mass", &V::added_mass, "kg",
           "Counterweight at the body's centre of mass (negative: a lighter body); changes the static wheel loads.")
        .defaults_to("0");
    s.schema().children.push_back({"sensor", std::make_shared<Schema>(sensor_binding().schema()), 0, -1});
    s.schema().children.push_back({"speed_point", std::make_shared<Schema>(speed_point_binding().schema()), 0, -1});
    return s;
  }();
  return b;
}

void build_vehicle(const ItemInput& in, Model& model) {
  const auto& p = in.params;
  const auto& b = vehicle_binding();
  const VehicleInput input = b.read(p);
  VbiProblem& prob = problem(model);
  VehiclePlacement v;
  v.id = input.id;
  v.where = in.where;
  for (const auto& other : prob.vehicles)
    if (other.id == v.id) throw InputError(b.where(p, &VehicleInput::id), "duplicate vehicle id '" + v.id + "'");
  auto type = prob.vehicle_types.find(input.type);
  if (type == prob.vehicle_types.end()) {
    std::string names;
    for (const auto& [n, t] : prob.vehicle_types) names += (names.empty() ? "" : ", ") + n;
    throw InputError(b.where(p, &VehicleInput::type), "no vehicle type '" + input.type + "'; defined: " + (names.empty() ? "(none)" : names));
  }
  v.model = type->second;
  if (const double added = input.added_mass; added != 0) {
    VehicleSpec spec = v.model->spec();
    if (spec.contact != ContactKind::tyre || spec.rail)
      throw InputError(b.where(p, &VehicleInput::added_mass), "added_mass needs a vehicle type with a body (not " + spec.template_name + ")");
    if (!(spec.body_mass + added > 0))
      throw InputError(b.where(p, &VehicleInput::added_mass), "added_mass " + std::to_string(added) + " kg leaves the body of '" +
                                                  spec.id + "' (" + std::to_string(spec.body_mass) + " kg) without mass");
    spec.body_mass += added;  // a point mass at the centre of mass adds no pitch or roll inertia
    v.model = v.model->with_spec(std::move(spec), CouplingSettings::gravity);  // keeps a derived vehicle's kind
  }
  const auto speed_points = in.children_named("speed_point");
  if (speed_points.empty()) {
    v.motion = SpeedProfile::constant_acceleration(input.speed, input.acceleration);
  } else {
    if (b.given(p, &VehicleInput::acceleration))
      throw InputError(b.where(p, &VehicleInput::acceleration), "vehicle '" + v.id + "': give either acceleration or <speed_point>s, not both");
    std::vector<std::pair<double, double>> points;
    double t_prev = 0;  // SpeedProfile checks the order too; here the error names the point
    for (const ItemInput* sp : speed_points) {
      const SpeedPoint point = speed_point_binding().read(sp->params);
      const double t = point.t;
      if (!(t > t_prev))
        throw InputError(speed_point_binding().where(sp->params, &SpeedPoint::t), "speed points must come at increasing times (t = " + seconds(t) +
                                                    " after t = " + seconds(t_prev) + ")");
      points.emplace_back(t, point.speed);
      t_prev = t;
    }
    v.motion = SpeedProfile::through_points(input.speed, points);
  }
  v.start = input.start;
  place_on_lane(v, input.lane, in, model);
  if (input.road) {
    auto r = prob.roads.find(*input.road);
    if (r == prob.roads.end()) throw InputError(b.where(p, &VehicleInput::road), "no road with id '" + *input.road + "'");
    v.road = r->second;
    v.road_id = *input.road;
    v.road_where = b.where(p, &VehicleInput::road);
  } else {
    auto smooth = std::make_shared<TwoTrackProfile>();
    smooth->left = smooth->right = smooth_road();
    smooth->smooth = true;
    v.road = smooth;
  }
  for (const ItemInput* s : in.children_named("sensor")) {
    const VehicleSensor sensor = sensor_binding().read(s->params);
    if (sensor.body == 1 && !v.model->spec().trailer)
      throw InputError(sensor_binding().where(s->params, &VehicleSensor::body), "vehicle '" + v.id + "': its type '" + v.model->id() + "' has no trailer");
    v.sensors.push_back(sensor);
  }
  prob.vehicles.push_back(std::move(v));
}

// Declared in the binding and read by build_vbi with its checks (two times T1 > T0, and only with
// peaks="window"): PeakWindow keeps the times as t0, t1, which no list binds to, so the name is
// this constant.
constexpr const char* peak_window = "peak_window";

const FieldBinding<CouplingSettings>& coupling_binding() {
  static const auto b = [] {
    using C = CouplingSettings;
    FieldBinding<C> c("", "");
    c.text("coupling", &C::method,
           "The coupling scheme, by its registered name: iterative (the seed paper's separation iteration on the contact forces), "
           "monolithic (vehicles and bridge solved together each step), or one a plugin registers.")
        .defaults_to("iterative");
    c.real("tolerance", &C::tolerance, "1", "Iterative: the relative error of the bridge displacement that ends the iteration (the change of the last iteration, or less once the contraction ratio estimates the error left).").defaults_to("1e-8").positive();
    c.integer("max_iterations", &C::max_iterations, "Iterative: iterations allowed per step.").defaults_to("50").at_least(1).at_most(1000000);
    c.choice("relaxation", &C::relaxation, {{"none", C::Relaxation::none}, {"fixed", C::Relaxation::fixed}, {"aitken", C::Relaxation::aitken}},
             "Under-relaxation of the contact forces between iterations.")
        .defaults_to("none");
    c.real("omega", &C::omega, "1", "Fixed relaxation factor (Aitken: the first one).").defaults_to("1").positive().at_most(1);
    c.choice("on_failure", &C::stop_on_failure, {{"stop", true}, {"warn", false}}, "A step that does not converge stops the run, or warns and goes on.").defaults_to("stop");
    c.choice("initial", &C::initial_static, {{"rest", false}, {"static", true}},
             "rest: the bridge at rest, vehicles settled on the road; static: vehicles and bridge in static equilibrium together (a parked vehicle).")
        .defaults_to("rest");
    c.integer("static_samples", &C::static_samples, "Vehicle positions of the quasi-static crawl that gives the DAF's static reference.")
        .defaults_to("400").at_least(2).at_most(100000);
    return c;
  }();
  return b;
}

const FieldBinding<PeakWindow>& peak_binding() {
  static const auto b = [] {
    using W = PeakWindow;
    FieldBinding<W> w("", "");
    w.choice("peaks", &W::kind, {{"run", W::Kind::run}, {"on_bridge", W::Kind::on_bridge}, {"window", W::Kind::window}},
             "Where peaks and DAFs are taken: the whole run; the steps while some wheel is on the bridge; or "
             "peak_window. The DAF's static crawl covers the same times.")
        .defaults_to("run");
    w.declare(ParamSpec::real_list(peak_window, "s", "peaks=\"window\": the times T0 T1.").optional());
    return w;
  }();
  return b;
}

const FieldBinding<VbiProblem>& vbi_binding() {
  static const auto b = [] {
    using C = CouplingSettings;
    using W = PeakWindow;
    FieldBinding<VbiProblem> v("vbi", "Vehicle-bridge coupling (trestle run). Time step, duration and integrator come from <transient>; bridge damping from <rayleigh>.");
    v.include(coupling_binding(), [](VbiProblem& p) -> C& { return p.coupling; });
    v.include(peak_binding(), [](VbiProblem& p) -> W& { return p.peaks; });
    return v;
  }();
  return b;
}

void build_vbi(const ItemInput& in, Model& model) {
  const auto& p = in.params;
  VbiProblem& prob = problem(model);
  vbi_binding().fill(p, prob);
  auto& c = prob.coupling;
  // The schemes of the registries the deck is read with (its plugins' included).
  const auto* extensions = model.find_extension<ExtensionRegistries>();
  const CouplingSchemes* schemes = extensions ? extensions->find<CouplingSchemes>() : nullptr;
  const SourceLocation coupling_where = coupling_binding().where(p, &CouplingSettings::method);
  if (!schemes) throw InputError(coupling_where, "no coupling schemes are registered (register_vbi() adds them)");
  c.create_scheme = schemes->get(c.method, coupling_where).create;
  PeakWindow& w = prob.peaks;
  w.where = peak_binding().where(p, &PeakWindow::kind);
  if ((w.kind == PeakWindow::Kind::window) != p.has(peak_window))
    throw InputError(p.has(peak_window) ? p.where(peak_window) : w.where,
                     std::string(peak_window) + " T0 T1 goes with peaks=\"window\", and only with it");
  if (p.has(peak_window)) {
    const auto& t = p.reals(peak_window);
    if (t.size() != 2 || !(t[1] > t[0]))
      throw InputError(p.where(peak_window), std::string(peak_window) + " needs two times T0 T1 with T1 > T0");
    w.t0 = t[0], w.t1 = t[1];
    w.where = p.where(peak_window);
  }
}

}  // namespace

void register_vbi(Registries& r, const std::string& origin) {
  register_vehicle_types(r, origin);
  register_roads(r, origin);
  r.model_items.add("vehicle", {vehicle_binding().schema(), build_vehicle}, origin);
  // Coupling schemes, one line each; <vbi coupling="..."> picks one of them or a plugin's.
  CouplingSchemes& schemes = coupling_schemes(r);
  schemes.add("iterative", iterative_coupling(), origin);
  schemes.add("monolithic", monolithic_coupling(), origin);
  r.analysis_items.add("vbi", {vbi_binding().schema(), build_vbi}, origin);
  register_influence(r, origin);
  register_rail_vehicles(r, origin);
  register_program_items(r, origin);
  register_vbi_analysis(r, origin);  // the coupled analysis, for the decks that place vehicles
}

}  // namespace trestle::vbi
