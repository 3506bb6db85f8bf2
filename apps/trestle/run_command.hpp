#pragma once
#include <string>

#include "core/input_limits.hpp"
#include "core/registries.hpp"
#include "paraview_options.hpp"

namespace trestle::app {
// trestle run DECK [--out DIR]: the vehicle-bridge crossing of the deck's <vehicle>s with the
// <analysis><transient> time step and the <vbi> coupling; prints the peaks, DAFs and lift-offs,
// and writes the histories, events and summary to DIR, and the ParaView files to DIR/paraview.
// A progress line with an ETA goes to stderr when it is a terminal, unless `quiet`.
int run_vbi_command(const std::string& deck_path, const std::string& out_dir, const ParaviewOverrides& paraview,
                    const Registries& registries, bool quiet = false, const InputLimits& limits = {});
}  // namespace trestle::app
