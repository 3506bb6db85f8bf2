#include "plugins/vbi/deck_passage.hpp"

#include <algorithm>
#include <cstdio>

#include "core/errors.hpp"

namespace trestle::vbi {

std::vector<DeckPassage> check_deck_passages(const VbiProblem& problem, double dt, long n_steps) {
  std::vector<DeckPassage> out;
  for (const VehiclePlacement& v : problem.vehicles) {
    DeckPassage p{v.id, 0, 0};
    double previous = v.travelled(0);
    for (long step = 0; step <= n_steps; ++step) {
      const double t = dt * static_cast<double>(step);
      const double travelled = v.travelled(t);
      p.max_step_move = std::max(p.max_step_move, travelled - previous);
      previous = travelled;
      for (std::size_t k = 0; k < v.wheel_lanes.size(); ++k) {
        const double s = v.wheel_position(k, t);
        if (s >= 0 && s <= v.wheel_lanes[k]->length()) {
          ++p.steps_on_deck;
          break;
        }
      }
    }
    if (p.steps_on_deck == 0) {
      char text[400];
      std::snprintf(text, sizeof text,
                    "vehicle '%s' has no wheel on the deck at any of the run's %ld time points (0 to %g s): it travels "
                    "from %g m to %g m along its lane%s, and moves up to %g m a step; check its start, speed and the "
                    "run's duration",
                    v.id.c_str(), n_steps + 1, dt * static_cast<double>(n_steps), v.travelled(0),
                    v.travelled(dt * static_cast<double>(n_steps)), v.backward ? " (from its far end)" : "",
                    p.max_step_move);
      throw InputError(v.where, text);
    }
    out.push_back(p);
  }
  return out;
}

std::string describe_short_passage(const DeckPassage& p, double dt) {
  char text[300];
  std::snprintf(text, sizeof text,
                "vehicle '%s' is on the deck at only %ld of the run's time points (it moves up to %g m a step of %g s): "
                "the crossing is not resolved; shorten dt, or check the speed",
                p.vehicle.c_str(), p.steps_on_deck, p.max_step_move, dt);
  return text;
}

std::vector<std::string> road_coverage_warnings(const VbiProblem& problem) {
  std::vector<std::string> out;
  for (const VehiclePlacement& v : problem.vehicles) {
    if (!v.road) continue;
    for (int track = 0; track < 2; ++track) {
      const RoadProfile* profile = track == 0 ? v.road->left.get() : v.road->right.get();
      double deck = 0;  // the longest deck part among the wheels on this track
      for (std::size_t k = 0; k < v.wheel_lanes.size(); ++k)
        if (v.track[k] == track) deck = std::max(deck, v.wheel_lanes[k]->length());
      if (!profile || deck == 0) continue;
      const auto [from, to] = profile->given_range();
      if (from <= 0 && to >= deck) continue;
      const double covered = std::max(0.0, std::min(to, deck) - std::max(from, 0.0));
      char text[320];
      std::snprintf(text, sizeof text,
                    "vehicle '%s': its road's %s track is given from x = %g to %g m, which covers %.3g %% of the deck's 0 "
                    "to %g m along its lane; beyond, the profile is held at its end values",
                    v.id.c_str(), track == 0 ? "left" : "right", from, to, 100 * covered / deck, deck);
      out.emplace_back(text);
      if (v.road->left == v.road->right) break;  // one profile for both tracks: one warning
    }
  }
  return out;
}

}  // namespace trestle::vbi
