#include "core/time_function.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace trestle {

namespace {

class Constant final : public TimeFunction {
 public:
  explicit Constant(double v) : v_(v) {}
  double operator()(double) const override { return v_; }

 private:
  double v_;
};

class Table final : public TimeFunction {
 public:
  Table(std::vector<double> t, std::vector<double> v) : t_(std::move(t)), v_(std::move(v)) {}
  double operator()(double t) const override {
    if (t <= t_.front()) return v_.front();
    if (t >= t_.back()) return v_.back();
    const auto i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
    const double w = (t - t_[i - 1]) / (t_[i] - t_[i - 1]);
    return (1 - w) * v_[i - 1] + w * v_[i];
  }

 private:
  std::vector<double> t_, v_;
};

class Harmonic final : public TimeFunction {
 public:
  Harmonic(double a, double f, double phase, double offset) : a_(a), w_(2 * std::numbers::pi * f), p_(phase), c_(offset) {}
  double operator()(double t) const override { return a_ * std::sin(w_ * t + p_) + c_; }

 private:
  double a_, w_, p_, c_;
};

class Ramp final : public TimeFunction {
 public:
  Ramp(double t0, double t1) : t0_(t0), t1_(t1) {}
  double operator()(double t) const override {
    if (t < t0_) return 0;
    if (t >= t1_) return 1;
    return (t - t0_) / (t1_ - t0_);
  }

 private:
  double t0_, t1_;
};

}  // namespace

std::shared_ptr<const TimeFunction> constant_function(double value) { return std::make_shared<Constant>(value); }

std::shared_ptr<const TimeFunction> table_function(std::vector<double> times, std::vector<double> values) {
  if (times.empty() || times.size() != values.size())
    throw std::invalid_argument("a table needs as many times as values, at least one");
  for (std::size_t i = 1; i < times.size(); ++i)
    if (!(times[i] > times[i - 1])) throw std::invalid_argument("table times must increase strictly");
  return std::make_shared<Table>(std::move(times), std::move(values));
}

std::shared_ptr<const TimeFunction> harmonic_function(double amplitude, double frequency_hz, double phase_rad,
                                                      double offset) {
  return std::make_shared<Harmonic>(amplitude, frequency_hz, phase_rad, offset);
}

std::shared_ptr<const TimeFunction> step_function(double t0) { return std::make_shared<Ramp>(t0, t0); }

std::shared_ptr<const TimeFunction> ramp_function(double t0, double t1) {
  if (!(t1 > t0)) throw std::invalid_argument("a ramp needs t1 > t0");
  return std::make_shared<Ramp>(t0, t1);
}

}  // namespace trestle
