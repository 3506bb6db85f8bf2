#include "plugins/vbi/time_step_check.hpp"

#include <cmath>
#include <cstdio>

#include "plugins/vbi/vehicle.hpp"

namespace trestle::vbi {

namespace {

// The largest of 1, 2, 5 x 10^k that does not exceed x.
double round_down_125(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= x) return m * decade;
  return decade;
}

}  // namespace

std::vector<TimeStepAdvice> time_step_advice(const VbiProblem& problem, double dt) {
  std::vector<TimeStepAdvice> out;
  for (const VehiclePlacement& v : problem.vehicles) {
    const Eigen::VectorXd f_all = v.model->rigid_road_frequencies();
    if (f_all.size() == 0) continue;
    const double f = f_all.maxCoeff();
    if (!(f > 0) || dt <= 1 / (10 * f)) continue;
    out.push_back({v.id, f, round_down_125(1 / (20 * f))});
  }
  return out;
}

std::string describe(const TimeStepAdvice& a, double dt) {
  char text[256];
  std::snprintf(text, sizeof text,
                "vehicle '%s': dt = %g s is longer than a tenth of the period of its highest mode on a rigid road "
                "(f = %.4g Hz, 1/(10 f) = %.3g s); "
                "suggested dt = %g s",
                a.vehicle.c_str(), dt, a.highest_hz, 1 / (10 * a.highest_hz), a.suggested_dt);
  return text;
}

}  // namespace trestle::vbi
