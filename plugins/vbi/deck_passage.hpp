#pragma once
// Does a vehicle cross the deck at all within the run, and is it seen there by enough time
// steps? A speed of 1e6 m/s jumps over the deck between two steps, a vehicle at rest on the
// approach never reaches it, and a duration too short ends the run before it arrives: each
// gives a bridge response of exactly zero, which would pass for an answer.

#include <string>
#include <vector>

#include "plugins/vbi/vbi_problem.hpp"

namespace trestle::vbi {

struct DeckPassage {
  std::string vehicle;
  long steps_on_deck = 0;     // time points 0, dt, ..., n dt with a wheel on its lane's deck part
  double max_step_move = 0;   // m: the longest distance it moves in one step
};

// The fewest time points on the deck that resolve a crossing: a passing load excites the deck
// over the time it takes to cross it, and ten points sample that at least as finely as the
// wheel-hop check asks of a vehicle's fastest motion.
inline constexpr long min_steps_on_deck = 10;

// One entry per vehicle. Throws InputError at the vehicle's <vehicle> when a vehicle has no
// wheel on the deck at any time point of the run.
std::vector<DeckPassage> check_deck_passages(const VbiProblem& problem, double dt, long n_steps);

// "vehicle 'car' is on the deck at only 3 of the run's time points (it moves up to 0.5 m a step); ..."
std::string describe_short_passage(const DeckPassage& p, double dt);

// One warning per vehicle and wheel track whose road profile is given over less than the deck
// part of the wheels' lanes, e.g. "vehicle 'car': its road's left track is given from x = 0 to
// 0.2 m of the deck's 0 to 5 m along its lane (4 %); beyond, it is held at its end values".
// A short table may be meant (one bump), so it is a warning, not an error.
std::vector<std::string> road_coverage_warnings(const VbiProblem& problem);

}  // namespace trestle::vbi
