#include "paraview_options.hpp"

#include <algorithm>
#include <iostream>

namespace trestle::app {

ParaviewPlan plan_paraview(const Deck& deck, const ParaviewOverrides& cli, const std::string& out_dir, long n_steps) {
  const ParaviewSettings& d = deck.paraview;
  ParaviewPlan plan;
  plan.write = !out_dir.empty() && d.enabled && !cli.off;
  plan.dir = out_dir + "/paraview";
  const int every = cli.every >= 0 ? cli.every : d.every;
  // Frames are steps 0, k, 2k, ...: at most max_frames of them.
  const long spans = ParaviewSettings::max_frames - 1;
  plan.schedule.every = every > 0 ? every : static_cast<int>(std::max<long>(1, (n_steps + spans - 1) / spans));
  plan.schedule.t_start = cli.window.size() == 2 ? cli.window[0] : d.t_start;
  plan.schedule.t_end = cli.window.size() == 2 ? cli.window[1] : d.t_end;
  plan.vehicle_exaggeration = cli.exaggeration > 0 ? cli.exaggeration : d.vehicle_exaggeration;
  return plan;
}

void print_paraview(const std::vector<std::string>& collections, std::size_t frames, const ParaviewPlan& plan) {
  std::cout << "  ParaView: " << frames << " frames (every " << plan.schedule.every << " steps) in " << plan.dir
            << "; open the .pvd files:\n";
  for (const auto& c : collections) std::cout << "  wrote " << c << "\n";
}

}  // namespace trestle::app
