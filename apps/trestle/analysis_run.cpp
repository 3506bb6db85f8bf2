#include "analysis_run.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "core/dof_map.hpp"
#include "core/interrupt.hpp"
#include "io/progress_meter.hpp"
#include "io/result_set.hpp"
#include "io/transient_analysis.hpp"
#include "io/transient_setup.hpp"
#include "io/reports.hpp"
#include "run_status.hpp"

namespace trestle::app {

namespace {

// Feeds the progress line from the committed steps.
class ProgressObserver final : public StepObserver {
 public:
  explicit ProgressObserver(ProgressMeter& m) : meter_(m), start_(std::chrono::steady_clock::now()) {}
  void observe(const ResponseView& r) override {
    meter_.update(r.step, r.t, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }

 private:
  ProgressMeter& meter_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

int run_deck_analysis(const Deck& deck, const std::string& deck_path, const std::string& out_dir,
                      const ParaviewOverrides& paraview, const std::string& kind, TimeCommand command, bool quiet) {
  const DofMap map(*deck.model);
  print_model_summary(std::cout, deck, map);
  const RayleighDamping rayleigh = resolve_rayleigh(deck, map);
  const TransientSettings settings = transient_settings(deck, map, rayleigh);
  auto warn = [](const std::string& w) { std::fprintf(stderr, "trestle: warning: %s\n", w.c_str()); };
  const std::unique_ptr<Analysis> analysis = make_analysis({deck, map, rayleigh, settings, nullptr, nullptr, warn});
  check_recorder_names(deck, command);

  // The folder is claimed once the deck is known to be sound: a bad deck leaves the last result.
  ResultSet results(out_dir, kind, deck_path);
  RunFolder* folder = results.folder();
  const ParaviewPlan plan = plan_paraview(deck, paraview, results, settings.n_steps);
  if (plan.write) analysis->add_frames({plan.dir, plan.schedule, plan.vehicle_exaggeration});
  analysis->prepare();
  ProgressMeter meter(ProgressMeter::wanted(quiet) ? &std::cerr : nullptr, settings.n_steps);
  ProgressObserver progress(meter);
  StepObserver* const more[] = {&progress};
  if (folder) reserve_for_final_writes(*folder, analysis->bytes_bound(settings.n_steps / plan.schedule.every + 2));

  // What the run has computed, complete or not: the ParaView collections first (quick, and
  // they list the frames on disk), then each writer's files in turn, the summary last. A file
  // that cannot be written does not stop the others (a full disk may have room for the small
  // ones); the first such failure is returned ("" if none), and the summary says it: a writer
  // that reports the status is told the run's, or that failure when the run was complete.
  auto write_results = [&](const RunStatus& status) {
    if (folder) folder->release_reserve();
    WriteAttempts attempt;
    if (plan.write) attempt([&] {
        std::vector<std::string> files;
        for (const OutputWriter* w : analysis->frame_writers())
          for (const std::string& f : w->write(results)) files.push_back(f);
        print_paraview(files, analysis->frames(), plan);
      });
    if (!results.writing()) return attempt.first_failure();
    for (const OutputWriter* w : analysis->writers()) {
      if (w->reports_status())
        results.set_status(attempt.first_failure().empty() || !status.complete() ? status.text
                                                                                  : RunStatus::failed(attempt.first_failure()).text);
      attempt([&] {
        for (const std::string& f : w->write(results)) std::cout << "  wrote " << f << "\n";
      });
    }
    return attempt.first_failure();
  };
  // The steps before a failure are kept: they show how the response went wrong (and a full
  // disk keeps the histories it has room for).
  auto keep_after = [&](const std::exception& e) {
    meter.finish();
    const RunStatus failed = RunStatus::failed(e.what());
    if (const std::string more = write_results(failed); !more.empty())
      std::fprintf(stderr, "trestle: warning: %s\n", more.c_str());
    if (folder) folder->finish(failed.text, false);
  };
  // From here a signal stops the run at the end of a step and the results so far are written.
  const InterruptibleSection interruptible;
  const StopToken stop = interrupt_token();
  RunEnd end;
  try {
    end = analysis->run(more, stop);
    meter.finish();
  } catch (const SolverError& e) {
    keep_after(e);
    throw;
  } catch (const OutputError& e) {
    keep_after(e);
    throw;
  }
  const RunStatus status = RunStatus::after_run(end.stopped_by, end.steps, end.t_end);
  analysis->after_run(status.complete());
  analysis->report(status.complete(), status.text);
  if (const std::string failure = write_results(status); !failure.empty()) {
    if (folder) folder->finish("failed: " + failure, false);
    throw OutputError(failure);
  }
  // A signal during the final writes (or what followed the run, such as the VBI static crawl):
  // the results are whole, but the user asked to stop, and the summary says so.
  const RunStatus final_status = RunStatus::after_results(status, stop);
  if (results.writing() && final_status.text != status.text) {
    results.set_status(final_status.text);
    for (const OutputWriter* w : analysis->writers())
      if (w->reports_status())
        for (const std::string& f : w->write(results)) std::cout << "  wrote " << f << "\n";
  }
  if (folder) folder->finish(final_status.text, final_status.results_whole);
  final_status.report_interruption(results.dir());
  return final_status.exit_code();
}

}  // namespace trestle::app
