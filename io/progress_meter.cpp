#include "io/progress_meter.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ostream>

namespace trestle {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const auto total = static_cast<long long>(std::llround(seconds));
  const long long h = total / 3600, m = total / 60 % 60, s = total % 60;
  char text[48];
  if (h > 0) std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", h, m, s);
  else std::snprintf(text, sizeof text, "%lld:%02lld", m, s);
  return text;
}

ProgressMeter::ProgressMeter(std::ostream* out, long n_steps, double min_interval_s)
    : out_(out), n_steps_(n_steps), min_interval_(min_interval_s) {}

std::string ProgressMeter::line(long step, double t, double elapsed_s) const {
  const double done = n_steps_ > 0 ? static_cast<double>(step) / static_cast<double>(n_steps_) : 1.0;
  const double left = step > 0 ? elapsed_s * static_cast<double>(n_steps_ - step) / static_cast<double>(step) : -1.0;
  char text[160];
  std::snprintf(text, sizeof text, "step %ld/%ld (%.0f%%), t = %.4g s, elapsed %s, ETA %s", step, n_steps_, 100 * done, t,
                format_duration(elapsed_s).c_str(), format_duration(left).c_str());
  return text;
}

void ProgressMeter::update(long step, double t, double elapsed_s) {
  if (!out_ || (elapsed_s - last_ < min_interval_ && step < n_steps_)) return;
  last_ = elapsed_s;
  // Pad so that a shorter line covers the previous one.
  *out_ << '\r' << line(step, t, elapsed_s) << "   " << std::flush;
  written_ = true;
}

void ProgressMeter::finish() {
  if (out_ && written_) *out_ << '\n' << std::flush;
  written_ = false;
}

bool ProgressMeter::wanted(bool quiet) { return !quiet && isatty(fileno(stderr)) == 1; }

}  // namespace trestle
