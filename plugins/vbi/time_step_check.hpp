#pragma once
// Is the time step short enough for the vehicles? The stiffest vehicle motion is a wheel
// bouncing on its tyre (wheel hop): f = sqrt((kt + ks) / m_wheel) / (2 pi), with the
// suspension spring ks in parallel. Newmark's average acceleration is stable at any step but
// has a period error of about 3% at dt = T/10 and loses the motion altogether at dt ~ T/2, so
// a step longer than a tenth of the wheel-hop period is worth a warning.

#include <string>
#include <vector>

#include "plugins/vbi/vbi_problem.hpp"

namespace trestle::vbi {

struct TimeStepAdvice {
  std::string vehicle;
  double wheel_hop_hz = 0;   // the highest of its wheels
  double suggested_dt = 0;   // s: 1/(20 f) rounded down to 1, 2 or 5 times a power of ten
};

// One entry per vehicle (tyre contact only) whose wheel-hop frequency needs dt <= 1/(10 f).
std::vector<TimeStepAdvice> time_step_advice(const VbiProblem& problem, double dt);

// "vehicle 'truck': dt = 0.01 s is longer than a tenth of its wheel-hop period (f = 12.3 Hz); suggested dt = 0.002 s"
std::string describe(const TimeStepAdvice& advice, double dt);

}  // namespace trestle::vbi
