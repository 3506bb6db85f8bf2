#pragma once
// Where in a run the peaks are taken: the whole run, the steps while a wheel of some vehicle is
// on the bridge, or a given time window (<vbi peaks=...>).

#include <utility>

#include "plugins/vbi/vbi_problem.hpp"
#include "solvers/transient.hpp"

namespace trestle::vbi {

// [t0, t1] of the peaks for a run with `settings`. on_bridge: from the first to the last step at
// which some wheel is on the deck (ModelError if none ever is). window: the deck's times,
// InputError at their place if they miss the run.
std::pair<double, double> peak_interval(const VbiProblem& problem, const TransientSettings& settings);

// "the whole run", "while the vehicles are on the bridge (t = 0.1 to 2.3 s)", "t = 1 to 2 s".
const char* peak_window_name(const PeakWindow& w);

}  // namespace trestle::vbi
