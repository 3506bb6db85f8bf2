#pragma once
// Is the time step short enough for the vehicles? The fastest motion of a vehicle is its
// highest natural mode standing on a rigid road (vehicle.hpp, rigid_road_frequencies()): the
// wheel hop of a car or truck, the bounce f = sqrt(k/m)/(2 pi) of a sprung mass. Newmark's
// average acceleration is stable at any step but has a period error of about 3% at dt = T/10
// and loses the motion altogether at dt ~ T/2, so a step longer than a tenth of that mode's
// period is worth a warning.

#include <string>
#include <vector>

#include "plugins/vbi/vbi_problem.hpp"

namespace trestle::vbi {

struct TimeStepAdvice {
  std::string vehicle;
  double highest_hz = 0;     // its highest natural frequency on a rigid road
  double suggested_dt = 0;   // s: 1/(20 f) rounded down to 1, 2 or 5 times a power of ten
};

// One entry per vehicle with DOFs whose highest frequency needs dt <= 1/(10 f).
std::vector<TimeStepAdvice> time_step_advice(const VbiProblem& problem, double dt);

// "vehicle 'truck': dt = 0.01 s is longer than a tenth of the period of its highest mode on a rigid road (f = 12.3 Hz, ...); suggested dt = 0.002 s"
std::string describe(const TimeStepAdvice& advice, double dt);

}  // namespace trestle::vbi
