#pragma once
// Scalar functions of time that scale nodal loads: constant, table (linear interpolation,
// constant beyond its ends), harmonic, step and ramp.

#include <memory>
#include <string>
#include <vector>

namespace trestle {

class TimeFunction {
 public:
  virtual ~TimeFunction() = default;
  virtual double operator()(double t) const = 0;
};

std::shared_ptr<const TimeFunction> constant_function(double value);
// times strictly increasing, same length as values (>= 1). Throws std::invalid_argument.
std::shared_ptr<const TimeFunction> table_function(std::vector<double> times, std::vector<double> values);
// amplitude * sin(2 pi frequency t + phase) + offset
std::shared_ptr<const TimeFunction> harmonic_function(double amplitude, double frequency_hz, double phase_rad,
                                                      double offset);
// 0 before t0, 1 from t0 on
std::shared_ptr<const TimeFunction> step_function(double t0);
// 0 before t0, rising linearly to 1 at t1, 1 after
std::shared_ptr<const TimeFunction> ramp_function(double t0, double t1);

}  // namespace trestle
