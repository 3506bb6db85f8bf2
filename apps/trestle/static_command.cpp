#include "static_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "core/dof_map.hpp"
#include "io/deck.hpp"
#include "io/result_files.hpp"
#include "io/run_folder.hpp"
#include "plugins/vbi/static_vehicles.hpp"
#include "reports.hpp"
#include "run_status.hpp"

namespace trestle::app {

namespace {

void print_written(const std::vector<std::string>& files) {
  for (const auto& f : files) std::cout << "  wrote " << f << "\n";
}

std::string travel_folder(const std::string& out_dir, double d) {
  char name[64];
  std::snprintf(name, sizeof name, "travel_%gm", d);
  return (std::filesystem::path(out_dir) / name).string();
}

}  // namespace

int run_static_command(const std::string& deck_path, const std::string& out_dir, const std::vector<double>& travel,
                       const Registries& registries, const InputLimits& limits) {
  const Deck deck = read_deck(deck_path, registries, limits);
  const DofMap map(*deck.model);
  print_model_summary(std::cout, deck, map);
  const auto* problem = deck.model->find_extension<vbi::VbiProblem>();
  if (!problem || problem->vehicles.empty()) {
    if (!travel.empty())
      throw InputError({deck_path, 0, 0}, "--travel moves the deck's vehicles, and the deck places no <vehicle>");
    const StaticResult r = solve_static(*deck.model, map);
    print_static_report(std::cout, deck, map, r);
    if (out_dir.empty()) return 0;
    RunFolder folder(out_dir, "static", deck_path);  // claimed once the results exist
    print_written(write_static_results(out_dir, *deck.model, map, r));
    return finish_complete_run(folder);
  }
  const std::vector<double> d = travel.empty() ? std::vector<double>{0.0} : travel;
  const auto cases = vbi::solve_static_with_vehicles(*deck.model, map, *problem, d);
  std::optional<RunFolder> folder;
  if (!out_dir.empty()) folder.emplace(out_dir, "static", deck_path);
  for (const auto& c : cases) {
    std::printf("\nVehicles %g m beyond their start: %zu of %zu wheels on the deck, %.6g kN\n", c.travel, c.wheels_on_deck,
                c.wheels, c.wheel_load / 1e3);
    std::fflush(stdout);
    print_static_report(std::cout, deck, map, c.result, c.wheel_load);
    if (!folder) continue;
    const std::string dir = cases.size() == 1 ? out_dir : travel_folder(out_dir, c.travel);
    print_written(write_static_results(dir, *deck.model, map, c.result));
  }
  return folder ? finish_complete_run(*folder) : 0;
}

}  // namespace trestle::app
