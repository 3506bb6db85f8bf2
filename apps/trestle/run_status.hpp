#pragma once
// How a time-history run ended, for its summary, its last line on stderr and its exit status.

#include <string>

namespace trestle::app {

struct RunStatus {
  enum class Kind { complete, interrupted, failed } kind = Kind::complete;
  // "complete", "interrupted by SIGINT at step 120, t = 0.12 s",
  // "failed at step 40: <the solver's message>".
  std::string text = "complete";
  int signal = 0;  // interrupted: the signal

  // After a run that was not stopped by an error: complete, or interrupted by `signal`.
  static RunStatus after_run(int signal, long step, double t);
  static RunStatus failed(const std::string& message);
  bool complete() const { return kind == Kind::complete; }
  // 0 when complete, 128 + signal when interrupted (as a shell reports a killed process).
  int exit_code() const;
  // Prints the stderr line of an interrupted run (nothing otherwise).
  void report_interruption(const std::string& out_dir) const;
};

}  // namespace trestle::app
