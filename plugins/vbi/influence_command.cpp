#include "plugins/vbi/influence_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <memory>
#include <cstdio>
#include <iostream>

#include "core/dof_map.hpp"
#include "io/csv_writer.hpp"
#include "io/deck.hpp"
#include "io/recorders.hpp"
#include "io/svg_plot.hpp"
#include "io/vtk/surface_file.hpp"
#include "io/reports.hpp"
#include "plugins/vbi/influence.hpp"

namespace trestle::vbi {

namespace {

std::vector<std::string> write_line(const std::string& dir, const InfluenceResult& r, bool paraview, double deck_z) {
  std::vector<std::string> files;
  std::vector<std::string> header{"position_m"};
  for (std::size_t k = 0; k < r.channels.size(); ++k) header.push_back(r.channels[k] + "_" + r.units[k]);
  CsvWriter lines(dir + "/influence_" + r.id + ".csv", header);
  for (std::size_t i = 0; i < r.positions.size(); ++i) {
    lines.cell(r.positions[i]);
    for (double v : r.values[i]) lines.cell(v);
    lines.end_row();
  }
  files.push_back(lines.close());
  CsvWriter env(dir + "/envelope_" + r.id + ".csv", {"channel", "unit", "max", "at_m", "min", "at_m"});
  for (const auto& e : envelope(r)) {
    env.cell(e.channel).cell(e.unit).cell(e.max).cell(e.at_max).cell(e.min).cell(e.at_min);
    env.end_row();
  }
  files.push_back(env.close());
  std::vector<PlotSeries> series;
  for (std::size_t k = 0; k < r.channels.size(); ++k) {
    PlotSeries s{r.channels[k], r.units[k] + (r.load == "unit" ? " per N" : ""), r.positions, {}};
    for (const auto& row : r.values) s.y.push_back(row[k]);
    // A channel the load never moves (a frame's axial force under vertical loads) gets no panel.
    if (std::any_of(s.y.begin(), s.y.end(), [](double v) { return v != 0; })) series.push_back(std::move(s));
  }
  files.push_back(write_svg_plot(dir + "/influence_" + r.id + ".svg", "Influence lines '" + r.id + "' (load: " + r.load + ")",
                                 "position (m)", series));
  if (paraview && !r.surface.empty()) {
    const std::string path = dir + "/paraview/influence_" + r.id + ".vtp";
    write_surface_file(path, r.surface_x, r.surface_y, deck_z, r.channels, r.surface);
    files.push_back(path);
  }
  return files;
}

}  // namespace

int run_influence_command(const std::string& deck_path, const std::string& out_dir, bool paraview,
                          const Registries& registries, const InputLimits& limits) {
  const Deck deck = read_deck(deck_path, registries, limits);
  const DofMap map(*deck.model);
  print_model_summary(std::cout, deck, map);
  const auto recorders = make_recorders(deck, map, {});
  const auto results = compute_influence(deck, map, recorders);
  if (results.empty())
    throw InputError({deck_path, 0, 0}, "the deck has no <analysis><influence><line .../></influence>: nothing to compute");
  if (results.front().channels.empty())
    throw InputError({deck_path, 0, 0}, "the deck records no response with an influence line: add a node_history of "
                                        "displacement, a reaction_history or element_forces to <recorders>");
  for (const RecorderSpec& r : deck.recorders)
    if (r.type == RecorderType::node_history && r.quantity != RecordedQuantity::displacement)
      std::printf("note: recorder '%s' records %s, which has no influence line; left out\n", r.name.c_str(),
                  recorded_quantities().name(r.quantity).c_str());
  const double deck_z = deck.model->nodes().empty() ? 0.0 : deck.model->nodes().front().x[2];
  for (const auto& r : results) {
    std::printf("\nInfluence line '%s' (load %s): %zu positions from %g to %g m\n", r.id.c_str(), r.load.c_str(),
                r.positions.size(), r.positions.front(), r.positions.back());
    std::printf("| response | unit | max | at (m) | min | at (m) |\n|---|---|---:|---:|---:|---:|\n");
    for (const auto& e : envelope(r))
      std::printf("| %s | %s | %.6g | %.4g | %.6g | %.4g |\n", e.channel.c_str(), e.unit.c_str(), e.max, e.at_max, e.min,
                  e.at_min);
    if (out_dir.empty()) continue;
    for (const auto& f : write_line(out_dir, r, paraview, deck_z)) std::cout << "  wrote " << f << "\n";
  }
  return 0;
}

void register_influence_command(Registries& registries, const std::string& origin) {
  CommandType command;
  command.help = "Influence lines (and surfaces) of the recorded responses: <analysis><influence>";
  command.configure = [](CLI::App& c) -> CommandRun {
    struct Options {
      std::string deck, out_dir;
      bool no_paraview = false;
    };
    auto o = std::make_shared<Options>();
    c.add_option("DECK", o->deck, "Input deck (XML) with <analysis><influence> and <recorders>")->required();
    c.add_option("--out", o->out_dir, "Directory for influence_ID.csv, envelope_ID.csv, influence_ID.svg and paraview/");
    c.add_flag("--no-paraview", o->no_paraview, "Do not write the ParaView (VTK) files");
    return [o](const Registries& r, const InputLimits& limits) {
      return run_influence_command(o->deck, o->out_dir, !o->no_paraview, r, limits);
    };
  };
  registries.commands.add("influence", std::move(command), origin);
}

}  // namespace trestle::vbi
