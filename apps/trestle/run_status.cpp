#include "run_status.hpp"

#include <csignal>
#include <cstdio>

#include "core/interrupt.hpp"

namespace trestle::app {

RunStatus RunStatus::after_run(int signal, long step, double t) {
  if (signal == 0) return {};
  char text[128];
  std::snprintf(text, sizeof text, "interrupted by %s at step %ld, t = %.6g s",
                signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal", step, t);
  return {Kind::interrupted, text, signal};
}

RunStatus RunStatus::failed(const std::string& message) { return {Kind::failed, "failed: " + message, 0}; }

int RunStatus::exit_code() const { return kind == Kind::interrupted ? interrupted_exit_code(signal) : 0; }

void RunStatus::report_interruption(const std::string& out_dir) const {
  if (kind != Kind::interrupted) return;
  std::fprintf(stderr, "trestle: %s; %s\n", text.c_str(),
               out_dir.empty() ? "no --out directory, nothing written" : ("the results so far are in " + out_dir).c_str());
}

}  // namespace trestle::app
