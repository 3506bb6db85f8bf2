#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/registries.hpp"
#include "core/schema_binding.hpp"
#include "plugins/vbi/vbi_problem.hpp"
#include "plugins/vbi/vehicle.hpp"

namespace trestle::vbi {
// Adds the vehicle-bridge plugin's deck items: vehicle types (sprung_mass, quarter_car, half_car, full_car,
// truck, moving_force, moving_mass), <road>, <vehicle>, and <analysis><vbi>.
void register_vbi(Registries& registries, const std::string& origin = "trestle::vbi");
// What the plugin adds to the trestle program (called by register_vbi): the command
// `influence`, its vehicles as the loads of `trestle static`, and the names of the files
// `trestle run` writes (for the check of recorder names).
void register_program_items(Registries& registries, const std::string& origin);
// The vehicle types (called by register_vbi; vehicle_type_items.cpp).
void register_vehicle_types(Registries& registries, const std::string& origin);

// For vehicle templates, here and in other plugins: builds `spec` into a VehicleModel and adds
// it to the deck's vehicle types, so that <vehicle type="spec.id"> can place it. Throws
// InputError at in.where for a duplicate id or a spec VehicleModel rejects.
void add_vehicle_type(const ItemInput& in, Model& model, VehicleSpec spec);
// The same for a vehicle type of a class of its own (a nonlinear vehicle): build() makes it,
// and may throw std::invalid_argument, reported at in.where.
void add_vehicle_type(const ItemInput& in, Model& model, const std::string& id,
                      const std::function<std::shared_ptr<const VehicleModel>()>& build);

// The lane a <vehicle> or an influence <line> names: from and to (a beam line), or grillage and
// offset, with direction. Its attributes, declared once for both: from, to, grillage and offset
// (offset_doc says what the offset places), and direction (with its own doc).
struct LaneInput {
  std::optional<std::string> from, to, grillage;
  double offset = 0;
  bool backward = false;
};
FieldBinding<LaneInput> lane_binding(const std::string& offset_doc);
FieldBinding<LaneInput> direction_binding(const std::string& doc);
// lane_binding's parameters, to find a lane attribute's location by member (the docs do not matter).
const FieldBinding<LaneInput>& lane_locator();
// Puts v (its model set) on `lane`, read from `in`; sets v's wheel lanes, tracks and direction.
// Throws InputError at the attribute at fault, an offset that puts a wheel off the grillage
// naming the offsets allowed.
void place_on_lane(VehiclePlacement& v, const LaneInput& lane, const ItemInput& in, const Model& model);
// label: what v is in the message ("vehicle").
void check_vehicle_offset(const VehiclePlacement& v, const DeckGrid& grid, double offset, const SourceLocation& where,
                          const std::string& label);
}  // namespace trestle::vbi
