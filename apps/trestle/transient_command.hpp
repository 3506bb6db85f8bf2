#pragma once
#include <string>

#include "core/registries.hpp"

namespace trestle::app {
// trestle transient DECK [--out DIR]: runs the deck's <transient> analysis, prints a summary
// and the peaks of every recorded quantity, and writes the recorders' CSV files to DIR.
int run_transient_command(const std::string& deck_path, const std::string& out_dir, const Registries& registries);
}  // namespace trestle::app
