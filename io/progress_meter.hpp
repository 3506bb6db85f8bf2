#pragma once
// A one-line progress report for long runs on a terminal: steps done, simulated time, elapsed
// wall time and an estimate of the time left, rewritten in place at most every half second.
// Quiet (writes nothing at all) when its stream is null: a run whose stderr is not a terminal,
// or under --quiet, so that logs and pipes get no carriage returns.

#include <iosfwd>
#include <string>

namespace trestle {

// "0:07", "12:34", "1:02:03" (hours only when needed); "--:--" for a negative or non-finite time.
std::string format_duration(double seconds);

class ProgressMeter {
 public:
  // out: where the line goes (nullptr: quiet). n_steps: the steps of the whole run.
  ProgressMeter(std::ostream* out, long n_steps, double min_interval_s = 0.5);
  // After step `step` at simulated time t, elapsed_s wall seconds into the run. The estimate of
  // the time left assumes the remaining steps cost what the done ones did on average.
  void update(long step, double t, double elapsed_s);
  // Ends the line (if one was written).
  void finish();
  // The text update() writes for this state (without the leading carriage return).
  std::string line(long step, double t, double elapsed_s) const;

  // Whether a command should report progress: not under --quiet, and stderr a terminal.
  static bool wanted(bool quiet);

 private:
  std::ostream* out_;
  long n_steps_;
  double min_interval_, last_ = -1e300;
  bool written_ = false;
};

}  // namespace trestle
