// Deck items for time-dependent loads: time functions and moving loads.
#include <functional>
#include <optional>
#include <string>
#include <stdexcept>
#include <vector>

#include "core/moving_load.hpp"
#include "core/registries.hpp"
#include "core/schema_binding.hpp"

namespace trestle {

namespace {

// One variant per kind, each with only its own attributes, so that an attribute of another
// kind is refused at its line and column instead of being ignored.
struct TimeFunctionKind {
  std::shared_ptr<const Schema> schema;
  std::function<std::shared_ptr<const TimeFunction>(const ParamValues&)> make;
};

// make(input, where): where(&Input::member) is the location of that member's attribute.
template <class Input, class Make>
TimeFunctionKind time_function_kind(FieldBinding<Input> b, Make make) {
  auto binding = std::make_shared<FieldBinding<Input>>(std::move(b));
  return {std::make_shared<Schema>(binding->schema()), [binding, make](const ParamValues& p) {
            return make(binding->read(p), [&](auto member) { return binding->where(p, member); });
          }};
}

struct ConstantInput { double value = 1; };
struct TableInput { std::vector<double> times, values; };
struct HarmonicInput { double amplitude = 1, frequency = 1, phase = 0, offset = 0; };
struct RampInput { double t0 = 0, t1 = 0; };

const std::vector<TimeFunctionKind>& time_function_kinds() {
  static const auto kinds = [] {
    FieldBinding<ConstantInput> c("constant", "The value, at every time.");
    c.real("value", &ConstantInput::value, "1", "The value.").defaults_to("1");
    FieldBinding<TableInput> t("table", "Linear interpolation of values at times, constant beyond the first and last.");
    t.real_list("times", &TableInput::times, "s", "Strictly increasing times.");
    t.real_list("values", &TableInput::values, "1", "Values at those times.");
    FieldBinding<HarmonicInput> h("harmonic", "The value amplitude sin(2 pi frequency t + phase) + offset.");
    h.real("amplitude", &HarmonicInput::amplitude, "1", "Amplitude.").defaults_to("1");
    h.real("frequency", &HarmonicInput::frequency, "Hz", "Frequency.").defaults_to("1").non_negative();
    h.real("phase", &HarmonicInput::phase, "rad", "Phase.").defaults_to("0");
    h.real("offset", &HarmonicInput::offset, "1", "Constant added.").defaults_to("0");
    FieldBinding<RampInput> st("step", "0 before t0, 1 from t0 on.");
    st.real("t0", &RampInput::t0, "s", "Start time.").defaults_to("0");
    FieldBinding<RampInput> r("ramp", "0 before t0, linear to 1 at t1, 1 after.");
    r.real("t0", &RampInput::t0, "s", "Start time.").defaults_to("0");
    r.real("t1", &RampInput::t1, "s", "Time at which the ramp reaches 1 (after t0).");
    return std::vector<TimeFunctionKind>{
        time_function_kind(c, [](const ConstantInput& in, const auto&) { return constant_function(in.value); }),
        time_function_kind(t, [](const TableInput& in, const auto& where) {
          try {
            return table_function(in.times, in.values);
          } catch (const std::invalid_argument& e) {
            throw InputError(where(&TableInput::times), e.what());
          }
        }),
        time_function_kind(h, [](const HarmonicInput& in, const auto&) {
          return harmonic_function(in.amplitude, in.frequency, in.phase, in.offset);
        }),
        time_function_kind(st, [](const RampInput& in, const auto&) { return step_function(in.t0); }),
        time_function_kind(r, [](const RampInput& in, const auto& where) {
          if (!(in.t1 > in.t0)) throw InputError(where(&RampInput::t1), "a ramp needs t1 > t0");
          return ramp_function(in.t0, in.t1);
        }),
    };
  }();
  return kinds;
}

struct TimeFunctionInput {
  std::string id;
};

const FieldBinding<TimeFunctionInput>& time_function_binding() {
  static const auto b = [] {
    FieldBinding<TimeFunctionInput> f("time_function", "A function of time that scales nodal loads (attribute function= of "
                                                       "nodal_load); type= picks the kind, whose attributes follow.");
    f.text("id", &TimeFunctionInput::id, "Unique name.");
    return f;
  }();
  return b;
}

// type= selects the variant (the kind): its choices are the kinds' names, added with them, and
// the builder reads it under the schema's variant_attribute, its one name.
Schema time_function_schema() {
  Schema s = time_function_binding().schema();
  s.variant_attribute = "type";
  s.add(ParamSpec::choice(s.variant_attribute, {}, "The kind of function (below)."));
  for (const TimeFunctionKind& k : time_function_kinds()) s.add_variant(k.schema);
  return s;
}

void build_time_function(const ItemInput& in, Model& model) {
  static const std::string kind = time_function_schema().variant_attribute;  // a copy: the schema is a temporary
  const std::string& type = in.params.text(kind);
  for (const TimeFunctionKind& k : time_function_kinds())
    if (k.schema->name == type) model.add_time_function(time_function_binding().read(in.params).id, k.make(in.params), in.where);
}

const FieldBinding<Axle>& axle_binding() {
  static const auto b = [] {
    FieldBinding<Axle> a("axle", "One force of an axle train, at a fixed offset from the load's reference point.");
    a.real("offset", &Axle::offset, "m", "Distance along the lane from the reference point (negative: behind it).").defaults_to("0");
    a.real("force", &Axle::force, "N", "Downward force.").defaults_to("0").non_negative();
    a.real("mass", &Axle::mass, "kg", "Moving mass: its weight is added to the force and its inertia joins the equations.").defaults_to("0").non_negative();
    return a;
  }();
  return b;
}

struct MovingLoadInput {
  std::string id;
  std::optional<std::string> from, to, grillage;
  double offset = 0, speed = 0, start = 0;
  std::optional<double> force, mass;
};

const FieldBinding<MovingLoadInput>& moving_load_binding() {
  static const auto b = [] {
    using M = MovingLoadInput;
    FieldBinding<M> s("moving_load",
                      "Vertical forces (or masses) moving at constant speed along a lane: a beam line (from, to) or a grillage "
                      "lane (grillage, offset). Give force/mass for one axle, or <axle> children for a train.");
    s.text("id", &M::id, "Name.");
    s.reference("from", &M::from, ParamType::node_ref, "Beam line: the node where the lane starts.").optional();
    s.reference("to", &M::to, ParamType::node_ref, "Beam line: the node where the lane ends.").optional();
    s.text("grillage", &M::grillage, "Grillage lane: the id of the grillage.").optional();
    s.real("offset", &M::offset, "m", "Grillage lane: transverse position of the lane from the grillage's centre line (its origin's y).")
        .defaults_to("0");
    s.real("speed", &M::speed, "m/s", "Speed along the lane (negative: from its end towards its start).");
    s.real("start", &M::start, "m", "Position of the reference point along the lane at t = 0 (negative: before the deck).")
        .defaults_to("0");
    s.real("force", &M::force, "N", "Single axle: downward force.").optional().non_negative();
    s.real("mass", &M::mass, "kg", "Single axle: moving mass.").optional().non_negative();
    s.schema().children.push_back({"axle", std::make_shared<Schema>(axle_binding().schema()), 0, -1});
    return s;
  }();
  return b;
}

void build_moving_load(const ItemInput& in, Model& model) {
  using M = MovingLoadInput;
  const auto& b = moving_load_binding();
  const MovingLoadInput m = b.read(in.params);
  const auto where = [&](auto member) { return b.where(in.params, member); };
  std::shared_ptr<const Lane> lane;
  const bool beam = m.from || m.to;
  if (beam == m.grillage.has_value())
    throw InputError(in.where, "moving_load '" + m.id + "': give either from and to (a beam line) or grillage (a lane)");
  if (beam) {
    if (!m.from || !m.to) throw InputError(in.where, "moving_load '" + m.id + "': a beam line needs from and to");
    lane = beam_line_lane(model, model.node_index(*m.from, where(&M::from)), model.node_index(*m.to, where(&M::to)), in.where);
  } else {
    lane = grillage_lane(model, model.deck_grid(*m.grillage, where(&M::grillage)), m.offset, where(&M::offset));
  }
  std::vector<Axle> axles;
  for (const ItemInput* a : in.children_named("axle"))
    axles.push_back(axle_binding().read(a->params));
  const bool single = m.force || m.mass;
  if (single == !axles.empty())
    throw InputError(in.where, "moving_load '" + m.id + "': give force/mass for one axle or <axle> children, not both or neither");
  if (single) axles.push_back({0.0, m.force.value_or(0.0), m.mass.value_or(0.0)});
  auto load = std::make_shared<MovingLoad>(m.id, lane, std::move(axles), m.speed, m.start);
  load->set_where(in.where);
  model.add_moving_load(std::move(load));
}

}  // namespace

void register_load_items(Registries& r) {
  r.model_items.add("time_function", {time_function_schema(), build_time_function});
  r.model_items.add("moving_load", {moving_load_binding().schema(), build_moving_load});
}

}  // namespace trestle
