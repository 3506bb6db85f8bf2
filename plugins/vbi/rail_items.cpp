// Deck items of the rail vehicle types: <coach> (the 10-DOF coach) and <coach_train> (a rake of
// such coaches, coupled or articulated, as one vehicle model).
#include "plugins/vbi/rail_items.hpp"

#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/schema_binding.hpp"
#include "plugins/vbi/rail_vehicle.hpp"
#include "plugins/vbi/register_vbi.hpp"

namespace trestle::vbi {

namespace {

struct CoachInput {
  std::string id;
  CoachSpec coach;
};

const FieldBinding<CoachInput>& coach_binding() {
  static const auto b = [] {
    FieldBinding<CoachInput> s("coach",
                               "Vehicle type: a railway coach, the 10-DOF model (car body and two bogies in bounce and pitch, four "
                               "wheelsets; Yang, Yau and Wu 2004 ch. 8, Zhai 2020 ch. 2). x = 0 at the car body's centre; suspension "
                               "values are totals for both sides.");
    s.text("id", &CoachInput::id, "Name of the vehicle type, used by <vehicle type=...> and <coach_train coach=...>.");
    using C = CoachSpec;
    FieldBinding<C> c("", "");
    c.real("car_mass", &C::car_mass, "kg", "Car body mass (with its payload).").positive();
    c.real("car_pitch_inertia", &C::car_pitch_inertia, "kg*m^2", "Car body inertia about the transverse axis.").positive();
    c.real("bogie_mass", &C::bogie_mass, "kg", "Mass of one bogie frame (without its wheelsets).").positive();
    c.real("bogie_pitch_inertia", &C::bogie_pitch_inertia, "kg*m^2", "Bogie frame inertia about the transverse axis.").positive();
    c.real("wheelset_mass", &C::wheelset_mass, "kg", "Mass of one wheelset.").positive();
    c.real("k1", &C::k1, "N/m", "Primary suspension stiffness per wheelset.").positive();
    c.real("c1", &C::c1, "N*s/m", "Primary suspension damping per wheelset.").defaults_to("0").non_negative();
    c.real("k2", &C::k2, "N/m", "Secondary suspension stiffness per bogie.").positive();
    c.real("c2", &C::c2, "N*s/m", "Secondary suspension damping per bogie.").defaults_to("0").non_negative();
    c.real("bogie_spacing", &C::bogie_spacing, "m", "Distance between the two bogie pivots (2 l_c).").positive();
    c.real("wheelbase", &C::wheelbase, "m", "Distance between a bogie's two wheelsets (2 l_t).").positive();
    c.real("contact_k", &C::contact_k, "N/m", "Linearised wheel-rail contact stiffness per wheelset (Hertz: about 1e9 to 2e9 N/m).")
        .defaults_to("1.5e9").positive();
    c.real("contact_c", &C::contact_c, "N*s/m", "Wheel-rail contact damping per wheelset.").defaults_to("0").non_negative();
    s.include(c, [](CoachInput& in) -> CoachSpec& { return in.coach; });
    return s;
  }();
  return b;
}

// The coach's data, kept with its type so that <coach_train> can repeat it.
struct CoachTypes {
  std::map<std::string, CoachSpec> coaches;
};

void build_coach(const ItemInput& in, Model& model) {
  const CoachInput c = coach_binding().read(in.params);
  VehicleSpec v;
  try {
    v = coach_spec(c.id, c.coach);
  } catch (const std::invalid_argument& e) {
    throw InputError(in.where, e.what());
  }
  add_vehicle_type(in, model, std::move(v));
  model.extension<CoachTypes>().coaches[c.id] = c.coach;
}

struct CoachTrainInput {
  std::string id, coach;
  long cars = 1;
  TrainLayout layout = TrainLayout::coupled;
  std::optional<double> car_length;
};

const FieldBinding<CoachTrainInput>& coach_train_binding() {
  static const auto b = [] {
    using T = CoachTrainInput;
    FieldBinding<T> s("coach_train",
                      "Vehicle type: a rake of identical coaches (a <coach> type) as one vehicle. coupled: coaches on bogies of "
                      "their own, car_length apart, not joined; articulated: car bodies bogie_spacing apart, neighbours sharing a "
                      "bogie (Jacobs bogie), each car end on its own secondary suspension. x = 0 at the leading car body's centre; "
                      "wheels numbered from the front.");
    s.text("id", &T::id, "Name of the vehicle type.");
    s.text("coach", &T::coach, "The <coach> type repeated.");
    s.integer("cars", &T::cars, "Number of car bodies.").at_least(1).at_most(100);
    s.choice("layout", &T::layout, {{"coupled", TrainLayout::coupled}, {"articulated", TrainLayout::articulated}},
             "coupled: independent coaches; articulated: shared bogies.");
    s.real("car_length", &T::car_length, "m", "coupled: distance between the centres of neighbouring coaches (length over couplers).")
        .optional()
        .positive();
    return s;
  }();
  return b;
}

void build_coach_train(const ItemInput& in, Model& model) {
  const auto& p = in.params;
  const auto& b = coach_train_binding();
  const CoachTrainInput t = b.read(p);
  const auto& coaches = model.extension<CoachTypes>().coaches;
  const auto coach = coaches.find(t.coach);
  if (coach == coaches.end()) {
    std::string names;
    for (const auto& [n, c] : coaches) names += (names.empty() ? "" : ", ") + n;
    throw InputError(b.where(p, &CoachTrainInput::coach), "no coach type '" + t.coach + "' defined before this train; coaches: " +
                                           (names.empty() ? "(none)" : names));
  }
  const bool articulated = t.layout == TrainLayout::articulated;
  if (articulated && t.car_length)
    throw InputError(b.where(p, &CoachTrainInput::car_length), "an articulated train's cars are the coach's bogie_spacing apart: car_length does not apply");
  if (!articulated && !t.car_length) throw InputError(in.where, "a coupled train needs car_length");
  VehicleSpec v;
  try {
    v = coach_train_spec(t.id, coach->second, static_cast<int>(t.cars), t.layout, t.car_length.value_or(0.0));
  } catch (const std::invalid_argument& e) {
    throw InputError(t.car_length ? b.where(p, &CoachTrainInput::car_length) : in.where, e.what());
  }
  add_vehicle_type(in, model, std::move(v));
}

}  // namespace

void register_rail_vehicles(Registries& r, const std::string& origin) {
  r.model_items.add("coach", {coach_binding().schema(), build_coach}, origin);
  r.model_items.add("coach_train", {coach_train_binding().schema(), build_coach_train}, origin);
}

}  // namespace trestle::vbi
