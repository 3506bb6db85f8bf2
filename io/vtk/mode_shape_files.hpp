#pragma once
// Mode shapes for ParaView: modes.vtu holds every mass-normalised shape as point arrays
// (mode_1, mode_1_rotation, ...) with the frequencies in field data; modes_animation.pvd plays
// each mode through one cycle (16 frames a mode, the time value being mode + phase/cycle), its
// displacement array scaled so that the largest translation is 5 % of the model's size, with the
// mode's number and frequency in field data (mode, frequency_hz); modes_deck_ID.pvd plays the
// same on each grillage's deck surface.

#include <string>
#include <vector>

#include "core/dof_map.hpp"
#include "core/model.hpp"
#include "solvers/modal_solver.hpp"

namespace trestle {

inline constexpr int mode_animation_frames = 16;

// Writes DIR/modes.vtu, DIR/modes_animation.pvd (with DIR/modes_animation/) and a
// DIR/modes_deck_ID.pvd a grillage; returns the paths.
std::vector<std::string> write_mode_shape_files(const std::string& dir, const Model& model, const DofMap& map,
                                                const ModalResult& result);

}  // namespace trestle
