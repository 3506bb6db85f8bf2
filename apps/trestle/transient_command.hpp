#pragma once
#include <string>

#include "core/input_limits.hpp"
#include "core/registries.hpp"
#include "paraview_options.hpp"

namespace trestle::app {
// trestle transient DECK [--out DIR]: runs the deck's <transient> analysis, prints a summary
// and the peaks of every recorded quantity, and writes the recorders' CSV files to DIR (and the
// ParaView files to DIR/paraview).
int run_transient_command(const std::string& deck_path, const std::string& out_dir, const ParaviewOverrides& paraview,
                          const Registries& registries, const InputLimits& limits = {});
}  // namespace trestle::app
