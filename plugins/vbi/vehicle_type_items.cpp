// Vehicle types of the vehicle-bridge plugin, the contents of vehicle files: sprung_mass,
// quarter_car, half_car, full_car, truck, tractor_semitrailer, moving_force and moving_mass
// (the bilinear quarter car has a file of its own), and add_vehicle_type(), which every vehicle
// type, here and in other plugins, goes through.
#include <cstdio>

#include "core/registries.hpp"
#include "core/schema_binding.hpp"
#include "plugins/vbi/bilinear_quarter_car.hpp"
#include "plugins/vbi/register_vbi.hpp"
#include "plugins/vbi/vbi_problem.hpp"

namespace trestle::vbi {

namespace {

VbiProblem& problem(Model& m) { return m.extension<VbiProblem>(); }

const char* id_doc() { return "Name of the vehicle type, used by <vehicle type=...>."; }

// Suspension and tyre of one wheel (or axle).
FieldBinding<WheelSpec> suspension_binding() {
  FieldBinding<WheelSpec> b("", "");
  b.real("ks", &WheelSpec::suspension_k, "N/m", "Suspension stiffness.").positive();
  b.real("cs", &WheelSpec::suspension_c, "N*s/m", "Suspension damping.").defaults_to("0").non_negative();
  b.real("wheel_mass", &WheelSpec::mass, "kg", "Unsprung mass.").positive();
  b.real("kt", &WheelSpec::tyre_k, "N/m", "Tyre stiffness.").positive();
  b.real("ct", &WheelSpec::tyre_c, "N*s/m", "Tyre damping.").defaults_to("0").non_negative();
  return b;
}

// Position and suspension of a wheel (or axle).
FieldBinding<WheelSpec> wheel_binding(bool with_position_y) {
  FieldBinding<WheelSpec> b("", "");
  b.real("x", &WheelSpec::x, "m", "Position ahead of the body's centre of mass (negative: behind).");
  if (with_position_y)
    b.real("y", &WheelSpec::y, "m", "Position to the left of the centre of mass (negative: right).").defaults_to("0");
  b.include(suspension_binding(), [](WheelSpec& w) -> WheelSpec& { return w; });
  return b;
}

// `share` of the springs, dashpots and mass (an axle's wheel takes half).
WheelSpec shared(WheelSpec w, double share) {
  w.suspension_k *= share;
  w.suspension_c *= share;
  w.mass *= share;
  w.tyre_k *= share;
  w.tyre_c *= share;
  return w;
}

// The body of a vehicle type: its id, mass and the inertias of the rotations it has.
FieldBinding<VehicleSpec> body_binding(const char* name, const char* doc, bool pitch, bool roll) {
  FieldBinding<VehicleSpec> b(name, doc);
  b.text("id", &VehicleSpec::id, id_doc());
  b.real("body_mass", &VehicleSpec::body_mass, "kg", "Sprung (body) mass.").positive();
  if (pitch) b.real("pitch_inertia", &VehicleSpec::pitch_inertia, "kg*m^2", "Body inertia about the transverse axis.").positive();
  if (roll) b.real("roll_inertia", &VehicleSpec::roll_inertia, "kg*m^2", "Body inertia about the longitudinal axis.").positive();
  return b;
}

// A vehicle type's spec as its binding fills it, with the template's fixed flags.
VehicleSpec body_spec(const FieldBinding<VehicleSpec>& b, const ItemInput& in, bool pitch, bool roll, VehicleSpec v = {}) {
  b.fill(in.params, v);
  v.template_name = b.schema().name;
  v.pitch = pitch;
  v.roll = roll;
  return v;
}

WheelSpec& first_wheel(VehicleSpec& v) { return v.wheels.at(0); }

const FieldBinding<VehicleSpec>& quarter_car_binding() {
  static const auto b = [] {
    auto q = body_binding("quarter_car", "Vehicle type: a body mass on one suspended wheel (2 DOFs: body bounce, wheel hop).", false, false);
    q.include(suspension_binding(), first_wheel);  // under the body's centre of mass
    return q;
  }();
  return b;
}

void build_quarter_car(const ItemInput& in, Model& model) {
  VehicleSpec v;
  v.wheels.resize(1);
  add_vehicle_type(in, model, body_spec(quarter_car_binding(), in, false, false, std::move(v)));
}

const FieldBinding<VehicleSpec>& sprung_mass_binding() {
  static const auto b = [] {
    FieldBinding<VehicleSpec> s("sprung_mass",
                                "Vehicle type: one mass on a spring and dashpot that stand on the road (1 DOF: bounce; Biggs' "
                                "sprung mass, Yang and Yau's sprung mass model). Its static load is m g.");
    s.text("id", &VehicleSpec::id, id_doc());
    s.real("mass", &VehicleSpec::body_mass, "kg", "The sprung mass.").positive();
    FieldBinding<WheelSpec> w("", "");
    w.real("k", &WheelSpec::tyre_k, "N/m", "Spring stiffness between the mass and the road.").positive();
    w.real("c", &WheelSpec::tyre_c, "N*s/m", "Dashpot between the mass and the road.").defaults_to("0").non_negative();
    s.include(w, first_wheel);
    return s;
  }();
  return b;
}

void build_sprung_mass(const ItemInput& in, Model& model) {
  VehicleSpec v;
  v.wheels.resize(1);
  v.body_on_tyre = true;
  add_vehicle_type(in, model, body_spec(sprung_mass_binding(), in, false, false, std::move(v)));
}

// An <axle>: a wheel on the centre line, or (track > 0) two sharing the axle's totals.
struct AxleInput {
  WheelSpec wheel;
  double track = 0;
};

FieldBinding<AxleInput> axle_binding(bool track, bool on_trailer = false) {
  FieldBinding<AxleInput> b("axle", track ? "An axle: one wheel (track 0) or two at +-track/2; its springs, dashpots and wheel mass are the axle's totals, shared equally by its wheels."
                                          : "An axle (one wheel on the vehicle's centre line).");
  b.include(wheel_binding(false), [](AxleInput& a) -> WheelSpec& { return a.wheel; });
  if (track) b.real("track", &AxleInput::track, "m", "Distance between the axle's two wheels; 0: one wheel.").defaults_to("0").non_negative();
  if (on_trailer) {
    FieldBinding<WheelSpec> body("", "");
    body.choice("body", &WheelSpec::body, {{"tractor", 0}, {"trailer", 1}},
                "The body the axle's suspension carries (x is still from the tractor's centre of mass).")
        .defaults_to("tractor");
    b.include(body, [](AxleInput& a) -> WheelSpec& { return a.wheel; });
  }
  return b;
}

const FieldBinding<AxleInput>& axle_on_trailer_binding() {
  static const auto b = axle_binding(true, true);
  return b;
}

const FieldBinding<VehicleSpec>& half_car_binding() {
  static const auto b = body_binding("half_car", "Vehicle type: a body with bounce and pitch on two axles (4 DOFs).", true, false);
  return b;
}

Schema half_car_schema() {
  Schema s = half_car_binding().schema();
  s.children.push_back({"axle", std::make_shared<Schema>(axle_binding(false).schema()), 2, 2});
  return s;
}

void build_half_car(const ItemInput& in, Model& model) {
  VehicleSpec v = body_spec(half_car_binding(), in, true, false);
  static const FieldBinding<WheelSpec> axle = wheel_binding(false);
  for (const ItemInput* a : in.children_named("axle")) v.wheels.push_back(axle.read(a->params));
  add_vehicle_type(in, model, std::move(v));
}

const FieldBinding<VehicleSpec>& full_car_binding() {
  static const auto b = body_binding("full_car",
                                     "Vehicle type: a body with bounce, pitch and roll on four wheels (7 DOFs; with the four contact "
                                     "points, the seed paper's 11).",
                                     true, true);
  return b;
}

Schema full_car_schema() {
  Schema s = full_car_binding().schema();
  auto wheel = std::make_shared<Schema>(wheel_binding(true).schema());
  wheel->name = "wheel";
  wheel->doc = "A wheel with its suspension and tyre.";
  s.children.push_back({"wheel", wheel, 4, 4});
  return s;
}

void build_full_car(const ItemInput& in, Model& model) {
  VehicleSpec v = body_spec(full_car_binding(), in, true, true);
  static const FieldBinding<WheelSpec> wheel = wheel_binding(true);
  for (const ItemInput* w : in.children_named("wheel")) v.wheels.push_back(wheel.read(w->params));
  add_vehicle_type(in, model, std::move(v));
}

const FieldBinding<VehicleSpec>& truck_binding() {
  static const auto b = body_binding(
      "truck", "Vehicle type: a rigid body with bounce, pitch and roll on any number of axles of one or two wheels.", true, true);
  return b;
}

Schema truck_schema() {
  Schema s = truck_binding().schema();
  s.children.push_back({"axle", std::make_shared<Schema>(axle_binding(true).schema()), 2, -1});
  return s;
}

// The wheels of <axle> children with a track: one on the centre line, or two sharing the axle.
void add_axles(const ItemInput& in, VehicleSpec& v) {
  for (const ItemInput* a : in.children_named("axle")) {
    const AxleInput axle = axle_on_trailer_binding().read(a->params);  // a truck's axle has no body=: tractor
    if (axle.track == 0) {
      v.wheels.push_back(axle.wheel);
      continue;
    }
    for (double side : {0.5, -0.5}) {
      WheelSpec w = shared(axle.wheel, 0.5);
      w.y = side * axle.track;
      v.wheels.push_back(w);
    }
  }
}

void build_truck(const ItemInput& in, Model& model) {
  VehicleSpec v = body_spec(truck_binding(), in, true, true);
  add_axles(in, v);
  add_vehicle_type(in, model, std::move(v));
}

std::string with_unit(double x, const char* unit) {
  char text[48];
  std::snprintf(text, sizeof text, "%g %s", x, unit);
  return text;
}
std::string metres(double x) { return with_unit(x, "m"); }

const FieldBinding<TrailerSpec>& trailer_binding() {
  static const auto b = [] {
    FieldBinding<TrailerSpec> trailer("", "");
    trailer.real("hitch_x", &TrailerSpec::hitch_x, "m", "Fifth wheel (kingpin) on the centre line, ahead of the tractor's centre of mass (negative: behind).");
    trailer.real("trailer_mass", &TrailerSpec::mass, "kg", "Sprung mass of the trailer (load included).").positive();
    trailer.real("trailer_x", &TrailerSpec::x, "m", "The trailer's centre of mass, behind the hitch.");
    trailer.real("trailer_pitch_inertia", &TrailerSpec::pitch_inertia, "kg*m^2", "Trailer inertia about the transverse axis, at its centre of mass.").positive();
    trailer.real("trailer_roll_inertia", &TrailerSpec::roll_inertia, "kg*m^2", "Trailer inertia about the longitudinal axis.").positive();
    return trailer;
  }();
  return b;
}

const FieldBinding<VehicleSpec>& tractor_semitrailer_binding() {
  static const auto b = [] {
    auto t = body_binding("tractor_semitrailer",
                          "Vehicle type: a tractor and a semi-trailer, two bodies with bounce, pitch and roll hinged at the fifth "
                          "wheel (vertical force passes, rotations are free); every x is from the tractor's centre of mass, the "
                          "vehicle straight.",
                          true, true);
    t.include(trailer_binding(), [](VehicleSpec& v) -> TrailerSpec& { return *v.trailer; });
    return t;
  }();
  return b;
}

Schema tractor_semitrailer_schema() {
  Schema s = tractor_semitrailer_binding().schema();
  s.children.push_back({"axle", std::make_shared<Schema>(axle_on_trailer_binding().schema()), 2, -1});
  return s;
}

void build_tractor_semitrailer(const ItemInput& in, Model& model) {
  const auto& p = in.params;
  VehicleSpec v;
  v.trailer.emplace();
  v = body_spec(tractor_semitrailer_binding(), in, true, true, std::move(v));
  const TrailerSpec& t = *v.trailer;
  // VehicleModel checks these too (for types built in code); here the error names the attribute.
  if (!(t.x < t.hitch_x))
    throw InputError(trailer_binding().where(p, &TrailerSpec::x), "trailer_x = " + metres(t.x) + " must lie behind hitch_x = " + metres(t.hitch_x) +
                                               " (the trailer hangs on its hitch)");
  static const FieldBinding<WheelSpec> wheel = wheel_binding(false);  // an axle's x is its wheel's
  for (const ItemInput* a : in.children_named("axle"))
    if (const AxleInput axle = axle_on_trailer_binding().read(a->params); axle.wheel.body == 1 && !(axle.wheel.x < t.hitch_x))
      throw InputError(wheel.where(a->params, &WheelSpec::x), "a trailer axle must lie behind hitch_x = " + metres(t.hitch_x));
  add_axles(in, v);
  add_vehicle_type(in, model, std::move(v));
}

// An <axle> of a moving force or moving mass: an offset, and its force or its mass.
FieldBinding<WheelSpec> point_axle_binding(bool force) {
  FieldBinding<WheelSpec> b("axle", std::string("One ") + (force ? "force" : "mass") + " at a fixed offset from the reference point.");
  b.real("x", &WheelSpec::x, "m", "Position ahead of the reference point (negative: behind).").defaults_to("0");
  b.real("y", &WheelSpec::y, "m", "Position to the left of the reference point.").defaults_to("0");
  if (force) b.real("force", &WheelSpec::force, "N", "Downward force.").positive();
  else b.real("mass", &WheelSpec::mass, "kg", "Mass (its weight presses on the deck).").positive();
  return b;
}

FieldBinding<VehicleSpec> point_vehicle_binding(ContactKind kind) {
  const bool force = kind == ContactKind::force;
  FieldBinding<VehicleSpec> b(force ? "moving_force" : "moving_mass",
                              force ? "Vehicle type: constant forces at fixed spacing (no DOFs, never leaves the deck)."
                                    : "Vehicle type: masses that follow the deck (rigid contact, no tyre).");
  b.text("id", &VehicleSpec::id, id_doc());
  return b;
}

Schema point_vehicle_schema(ContactKind kind) {
  Schema s = point_vehicle_binding(kind).schema();
  s.children.push_back({"axle", std::make_shared<Schema>(point_axle_binding(kind == ContactKind::force).schema()), 1, -1});
  return s;
}

void build_point_vehicle(const ItemInput& in, Model& model, ContactKind kind) {
  static const FieldBinding<WheelSpec> force = point_axle_binding(true), mass = point_axle_binding(false);
  static const FieldBinding<VehicleSpec> force_body = point_vehicle_binding(ContactKind::force),
                                          mass_body = point_vehicle_binding(ContactKind::rigid);
  const FieldBinding<VehicleSpec>& body = kind == ContactKind::force ? force_body : mass_body;
  VehicleSpec v = body.read(in.params);
  v.template_name = body.schema().name;
  v.contact = kind;
  for (const ItemInput* a : in.children_named("axle"))
    v.wheels.push_back((kind == ContactKind::force ? force : mass).read(a->params));
  add_vehicle_type(in, model, std::move(v));
}

}  // namespace

void add_vehicle_type(const ItemInput& in, Model& model, VehicleSpec spec) {
  const std::string id = spec.id;
  add_vehicle_type(in, model, id, [&] { return std::make_shared<const VehicleModel>(std::move(spec), CouplingSettings::gravity); });
}

void add_vehicle_type(const ItemInput& in, Model& model, const std::string& id,
                      const std::function<std::shared_ptr<const VehicleModel>()>& build) {
  auto& types = problem(model).vehicle_types;
  if (types.count(id)) throw InputError(in.where, "duplicate vehicle type id '" + id + "'");
  try {
    types.emplace(id, build());
  } catch (const std::invalid_argument& e) {
    throw InputError(in.where, e.what());
  }
}

void register_vehicle_types(Registries& r, const std::string& origin) {
  r.model_items.add("quarter_car", {quarter_car_binding().schema(), build_quarter_car}, origin);
  register_bilinear_quarter_car(r, origin);
  r.model_items.add("sprung_mass", {sprung_mass_binding().schema(), build_sprung_mass}, origin);
  r.model_items.add("half_car", {half_car_schema(), build_half_car}, origin);
  r.model_items.add("full_car", {full_car_schema(), build_full_car}, origin);
  r.model_items.add("truck", {truck_schema(), build_truck}, origin);
  r.model_items.add("tractor_semitrailer", {tractor_semitrailer_schema(), build_tractor_semitrailer}, origin);
  r.model_items.add("moving_force", {point_vehicle_schema(ContactKind::force), [](const ItemInput& in, Model& m) {
                      build_point_vehicle(in, m, ContactKind::force);
                    }}, origin);
  r.model_items.add("moving_mass", {point_vehicle_schema(ContactKind::rigid), [](const ItemInput& in, Model& m) {
                      build_point_vehicle(in, m, ContactKind::rigid);
                    }}, origin);
}

}  // namespace trestle::vbi
