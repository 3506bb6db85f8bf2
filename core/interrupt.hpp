#pragma once
// A request to stop a run early (SIGINT from Ctrl-C, SIGTERM from a batch system). The
// handler only records the signal (async-signal-safe); the time loops poll it at the end of
// each step, stop there, and the commands write what the run has so far.

namespace trestle {

// Installs handlers for SIGINT and SIGTERM that record the signal. A second signal, while the
// first is being honoured, ends the process at once (the default action), after the forced-stop
// clean-ups below.
void install_interrupt_handlers();
// A clean-up run by the handler of that second signal just before the process ends: it must be
// async-signal-safe (unlink, write). Up to 8 at once; adding one twice keeps one.
using ForcedStopCleanup = void (*)(int signal);
void add_forced_stop_cleanup(ForcedStopCleanup cleanup);
void remove_forced_stop_cleanup(ForcedStopCleanup cleanup);
// The signal that asked to stop (SIGINT, SIGTERM), or 0.
int interrupt_signal();
// Records a request as a signal would (for tests, and for stopping a run from code).
void request_interrupt(int signal);
void clear_interrupt();
// The exit status of a process stopped by `signal`, as a shell reports it: 128 + signal.
inline int interrupted_exit_code(int signal) { return 128 + signal; }

}  // namespace trestle
