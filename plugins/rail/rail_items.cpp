// Deck items of the railway plugin: trains from data and the EN 1991-2 dynamic check settings.
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "core/schema_binding.hpp"
#include "plugins/rail/hslm.hpp"
#include "plugins/rail/rail_check_command.hpp"
#include "plugins/rail/rail_problem.hpp"
#include "plugins/rail/register_rail.hpp"

namespace trestle::rail {

namespace {

constexpr double kmh = 1 / 3.6;  // m/s per km/h

const FieldBinding<TrainAxle>& axle_binding() {
  static const auto b = [] {
    FieldBinding<TrainAxle> s("axle", "One axle of a train: a downward force at a distance behind the leading axle.");
    s.real("x", &TrainAxle::x, "m", "Distance behind the leading axle (the first axle is at 0; non-decreasing).").non_negative();
    s.real("force", &TrainAxle::force, "N", "Axle load (downward).").non_negative();
    return s;
  }();
  return b;
}

const FieldBinding<Train>& train_binding() {
  static const auto b = [] {
    FieldBinding<Train> s("train", "A railway train as moving axle forces (trestle rail-check). A train file is a <fragment> "
                                   "holding <train>s, included in the deck's <model>.");
    s.text("id", &Train::id, "Name of the train, used by <rail_check trains=...>.");
    s.text("source", &Train::source, "Where the axle layout and loads come from (standard and clause, or publication); "
                                     "say so when a value is from a secondary source.");
    s.real("coach_length", &Train::coach_length, "m", "Regular coach length D, for the resonance speeds v = f1 D / i "
                                                      "(0: none, no refined speeds).")
        .defaults_to("0").non_negative();
    s.schema().children.push_back({"axle", std::make_shared<Schema>(axle_binding().schema()), 1, -1});
    return s;
  }();
  return b;
}

void build_train(const ItemInput& in, Model& model) {
  auto& lib = model.extension<RailTrains>();
  Train t = train_binding().read(in.params);
  if (lib.trains.count(t.id)) throw InputError(train_binding().where(in.params, &Train::id), "duplicate train id '" + t.id + "'");
  for (const ItemInput* a : in.children_named("axle")) {
    const TrainAxle axle = axle_binding().read(a->params);
    const double x = axle.x;
    if (!t.axles.empty() && x < t.axles.back().x)
      throw InputError(axle_binding().where(a->params, &TrainAxle::x), "axles are listed from the front: x = " + std::to_string(x) +
                                                 " m is ahead of the previous axle's " + std::to_string(t.axles.back().x) + " m");
    if (t.axles.empty() && x != 0) throw InputError(axle_binding().where(a->params, &TrainAxle::x), "the leading axle is at x = 0");
    t.axles.push_back(axle);
  }
  lib.order.push_back(t.id);
  lib.where[t.id] = in.where;
  const std::string id = t.id;
  lib.trains.emplace(id, std::move(t));
}

// The attributes as written (speeds in km/h); build_rail_check() fills the RailCheckSpec.
struct RailCheckInput {
  std::string from, to;
  std::optional<double> span, damping;
  BridgeType bridge = BridgeType::prestressed_concrete;
  TrackType track = TrackType::ballasted;
  bool additional_damping = true, hslm_a = true;
  double v_min_kmh = 0, v_max_kmh = 0, dv_kmh = 0, fine_dv_kmh = 0, fine_window_kmh = 0, hslm_b_d = 0;
  long hslm_b_n = 0, points = 9;
  std::optional<std::string> trains;
};

const FieldBinding<RailCheckInput>& rail_check_binding() {
  static const auto b = [] {
    using R = RailCheckInput;
    FieldBinding<R> s("rail_check",
                      "The dynamic check of a railway bridge for high-speed traffic (trestle rail-check; EN 1991-2 6.4.6, Annex E; "
                      "EN 1990 A2.4.4.2.1): moving-force passages of the HSLM and of the deck's trains over a speed range, by "
                      "modal superposition over the modes up to max(30 Hz, 1.5 f1, f3).");
    s.reference("from", &R::from, ParamType::node_ref, "Beam line of the track: the node where it starts.");
    s.reference("to", &R::to, ParamType::node_ref, "Beam line of the track: the node where it ends.");
    s.real("span", &R::span, "m", "Span L for Table 6.6, eq. (6.13), Phi2/Phi3 and HSLM's validity (default: the "
                                  "track's length on the deck).")
        .optional().positive();
    s.choice("bridge", &R::bridge,
             {{"steel_composite", BridgeType::steel_composite},
              {"prestressed_concrete", BridgeType::prestressed_concrete},
              {"reinforced_concrete", BridgeType::reinforced_concrete}},
             "Bridge type, for the damping of EN 1991-2 Table 6.6 (reinforced_concrete also covers filler beams).");
    s.choice("track", &R::track, {{"ballasted", TrackType::ballasted}, {"direct_fastening", TrackType::direct_fastening}},
             "Track, for the acceleration limit of EN 1990 A2.4.4.2.1(4)P: 3.5 or 5 m/s^2.");
    s.real("damping", &R::damping, "1", "Damping ratio of every mode, instead of Table 6.6's.").optional().non_negative().below(1);
    s.boolean("additional_damping", &R::additional_damping, "Add EN 1991-2 eq. (6.13)'s damping for spans under 30 m "
                                                            "(6.4.6.3.1(3)).")
        .defaults_to("true");
    s.real("v_min_kmh", &R::v_min_kmh, "km/h", "Lowest speed of the sweep.").defaults_to("100").positive();
    s.real("v_max_kmh", &R::v_max_kmh, "km/h", "Highest speed: 1.2 x the maximum line speed (EN 1991-2 6.4.6.2(1)).").positive();
    s.real("dv_kmh", &R::dv_kmh, "km/h", "Speed step.").defaults_to("1").positive();
    s.real("fine_dv_kmh", &R::fine_dv_kmh, "km/h", "Finer step around each resonance speed f1 D / i (0: none).")
        .defaults_to("0.1").non_negative();
    s.real("fine_window_kmh", &R::fine_window_kmh, "km/h", "Half-width of the refined band around a resonance speed.")
        .defaults_to("3").non_negative();
    s.boolean("hslm_a", &R::hslm_a, "Run HSLM-A1 to A10 (EN 1991-2 6.4.6.1.1, Table 6.4: for spans of 7 m and more).")
        .defaults_to("true");
    s.integer("hslm_b_n", &R::hslm_b_n, "HSLM-B: the number N of 170 kN forces read from EN 1991-2 Figure 6.14 (0: no "
                                        "HSLM-B).")
        .defaults_to("0").non_negative();
    s.real("hslm_b_d", &R::hslm_b_d, "m", "HSLM-B: the force spacing d read from Figure 6.14.").defaults_to("0").non_negative();
    s.text("trains", &R::trains, "Ids of the deck's <train>s to run as well, separated by spaces.").optional();
    s.integer("points", &R::points, "Observed deck points, evenly spaced inside the span (odd: midspan among them).")
        .defaults_to("9").at_least(1).at_most(201);
    return s;
  }();
  return b;
}

void build_rail_check(const ItemInput& in, Model& model) {
  auto& spec = model.extension<RailCheckSpec>();
  if (spec.given) throw InputError(in.where, "a deck has at most one <rail_check>");
  const auto& p = in.params;
  const auto& b = rail_check_binding();
  const RailCheckInput r = b.read(p);
  spec.given = true;
  spec.where = in.where;
  spec.lane = beam_line_lane(model, model.node_index(r.from, b.where(p, &RailCheckInput::from)),
                              model.node_index(r.to, b.where(p, &RailCheckInput::to)), in.where);
  spec.span = r.span ? *r.span : spec.lane->length();
  spec.bridge = r.bridge;
  spec.track = r.track;
  spec.damping = r.damping.value_or(-1.0);
  spec.additional_damping = r.additional_damping;
  spec.v_min = r.v_min_kmh * kmh;
  spec.v_max = r.v_max_kmh * kmh;
  if (spec.v_max < spec.v_min)
    throw InputError(b.where(p, &RailCheckInput::v_max_kmh), "v_max_kmh is below v_min_kmh (" + std::to_string(r.v_min_kmh) + ")");
  spec.dv = r.dv_kmh * kmh;
  if ((spec.v_max - spec.v_min) / spec.dv > 1e6) throw InputError(b.where(p, &RailCheckInput::dv_kmh), "more than a million speeds; take a larger step");
  spec.fine_dv = r.fine_dv_kmh * kmh;
  spec.fine_window = r.fine_window_kmh * kmh;
  if (spec.fine_dv > 0 && spec.fine_window / spec.fine_dv > 1e4)
    throw InputError(b.where(p, &RailCheckInput::fine_dv_kmh), "more than 10^4 refined speeds per resonance; take a larger fine_dv_kmh");
  spec.hslm_a = r.hslm_a;
  spec.hslm_b_n = static_cast<int>(r.hslm_b_n);
  spec.hslm_b_d = r.hslm_b_d;
  if ((spec.hslm_b_n > 0) != (spec.hslm_b_d > 0))
    throw InputError(spec.hslm_b_n > 0 ? b.where(p, &RailCheckInput::hslm_b_d) : b.where(p, &RailCheckInput::hslm_b_n), "HSLM-B needs both hslm_b_n and hslm_b_d");
  if (spec.hslm_b_n > 1000) throw InputError(b.where(p, &RailCheckInput::hslm_b_n), "HSLM-B has a few tens of forces, not " + std::to_string(spec.hslm_b_n));
  std::istringstream ids(r.trains.value_or(std::string()));
  const auto& lib = model.extension<RailTrains>();
  for (std::string id; ids >> id;) {
    if (!lib.trains.count(id)) {
      std::string names;
      for (const auto& n : lib.order) names += (names.empty() ? "" : ", ") + n;
      throw InputError(b.where(p, &RailCheckInput::trains), "no train '" + id + "' (defined: " + (names.empty() ? "none" : names) +
                                              "); define it with <train> in the model, before <analysis>");
    }
    spec.trains.push_back(id);
  }
  if (!spec.hslm_a && spec.hslm_b_n == 0 && spec.trains.empty())
    throw InputError(in.where, "rail_check has no train to run: hslm_a is false, no HSLM-B and no trains=");
  spec.n_points = static_cast<int>(r.points);
}

}  // namespace

void register_rail(Registries& r, const std::string& origin) {
  r.model_items.add("train", {train_binding().schema(), build_train}, origin);
  r.analysis_items.add("rail_check", {rail_check_binding().schema(), build_rail_check}, origin);
  register_rail_check_command(r, origin);
}

}  // namespace trestle::rail
