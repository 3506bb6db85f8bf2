#include "plugins/vbi/vbi_analysis.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "io/analysis.hpp"
#include "io/vtk/structure_series.hpp"
#include "plugins/vbi/bridge_dafs.hpp"
#include "plugins/vbi/deck_passage.hpp"
#include "plugins/vbi/peak_window.hpp"
#include "plugins/vbi/shared_bridge.hpp"
#include "plugins/vbi/time_step_check.hpp"
#include "plugins/vbi/vbi_results.hpp"
#include "plugins/vbi/vehicle_series.hpp"

namespace trestle::vbi {

namespace {

std::string peak_window_text(const PeakWindow& w, std::pair<double, double> t) {
  char text[160];
  std::snprintf(text, sizeof text, "%s, t = %g to %g s", peak_window_name(w), t.first, t.second);
  return text;
}

// events.csv (lift-offs and landings) as an output writer of the run.
class EventsWriter final : public OutputWriter {
 public:
  explicit EventsWriter(const std::unique_ptr<CoupledRun>& run) : run_(run) {}
  void observe(const ResponseView&) override {}
  std::vector<std::string> write(const ResultSet& results) const override { return {write_events(results, *run_)}; }
  double bytes_bound(long) const override { return 0; }  // within final_writes_bound's margin, as before

 private:
  const std::unique_ptr<CoupledRun>& run_;
};

// The vehicles' ParaView series (vehicle_series.hpp) as an output writer of the run.
class VehicleFrames final : public OutputWriter {
 public:
  VehicleFrames(const std::string& dir, FrameSchedule schedule, double exaggeration) : series_(dir, schedule, exaggeration) {}
  void observe(const ResponseView& step) override { series_.VbiObserver::observe(step); }  // the run, from the step
  std::vector<std::string> write(const ResultSet&) const override { return series_.finish(); }
  double bytes_bound(long) const override { return 0; }  // counted with the frames, final_writes_bound()
  std::size_t frames() const { return series_.frames(); }

 private:
  VehicleSeries series_;
};

class CoupledAnalysis final : public Analysis {
 public:
  explicit CoupledAnalysis(const AnalysisSetup& setup)
      : deck_(setup.deck), map_(setup.map), settings_(setup.settings),
        problem_(*deck_.model->find_extension<VbiProblem>()),
        bridges_(setup.cache ? &setup.cache->get<SharedBridges>() : nullptr),
        crawls_(setup.cache ? &setup.cache->get<StaticCrawls>() : nullptr), matrices_(setup.matrices), events_(run_),
        summary_([this](const ResultSet& results) {
          return vbi::write_summary(results, summary(results.status()), *run_, histories());
        }) {
    auto warn = [&](const std::string& w) {
      if (setup.warn) setup.warn(w);
    };
    for (const TimeStepAdvice& a : time_step_advice(problem_, settings_.dt)) warn(describe(a, settings_.dt));
    // A vehicle that never meets the deck is an error (thrown here); a short passage a warning.
    for (const DeckPassage& p : check_deck_passages(problem_, settings_.dt, settings_.n_steps))
      if (p.steps_on_deck < min_steps_on_deck) warn(describe_short_passage(p, settings_.dt));
    for (const std::string& w : road_coverage_warnings(problem_)) warn(w);
    recorders_ = make_recorders(deck_, map_, setup.rayleigh);
    run_histories_ = make_run_histories(problem_);
    deck_writers_ = make_output_writers({deck_, map_, settings_});
    window_ = vbi::peak_interval(problem_, settings_);
    for (auto& r : recorders_) r->set_peak_window(window_.first, window_.second);
    for (auto& r : run_histories_) r->set_peak_window(window_.first, window_.second);
  }

  void add_frames(const FrameOutput& frames) override {
    structure_vtk_ = std::make_unique<StructureSeries>(*deck_.model, map_, frames.dir, frames.schedule);
    vehicle_vtk_ = std::make_unique<VehicleFrames>(frames.dir, frames.schedule, frames.vehicle_exaggeration);
  }

  // Factors the bridge, or finds its modes (or takes them from the study's shared bridges).
  void prepare() override {
    run_ = std::make_unique<CoupledRun>(*deck_.model, map_, problem_, settings_, bridges_, matrices_);
  }

  double bytes_bound(long frames) const override {
    double bytes = final_writes_bound(histories(), settings_.n_steps, frames);
    for (const auto& w : deck_writers_) bytes += w->bytes_bound(settings_.n_steps);
    return bytes;
  }

  RunEnd run(std::span<StepObserver* const> more, StopToken stop) override {
    if (!run_) prepare();
    // Every step, in this order: the bridge's recorders, the deck's registered writers, the
    // structure's frames; then what reads the coupled run (its histories, the vehicles'
    // frames), and the command's (the progress line).
    std::vector<StepObserver*> observers;
    for (auto& r : recorders_) observers.push_back(r.get());
    for (auto& w : deck_writers_) observers.push_back(w.get());
    if (structure_vtk_) observers.push_back(structure_vtk_.get());
    for (auto& r : run_histories_) observers.push_back(r.get());
    if (vehicle_vtk_) observers.push_back(vehicle_vtk_.get());
    observers.insert(observers.end(), more.begin(), more.end());
    const CoupledStats st = run_->run(observers, {}, stop);
    return {st.steps, st.t_end, st.interrupted_by};
  }

  // DAF of every recorded bridge response with a static counterpart, each against its own
  // quasi-static crawl over the peak window (a run stopped early has none).
  void after_run(bool complete) override {
    if (complete) dafs_ = bridge_dafs(deck_, map_, problem_, recorders_, window_, crawls_, matrices_);
  }

  void report(bool complete, const std::string& status) const override {
    const CoupledStats& st = run_->stats();
    std::printf("\nVehicle-bridge run: %s coupling, dt = %g s, %ld steps to t = %g s%s%s\n", problem_.coupling.method.c_str(),
                settings_.dt, st.steps, st.t_end, complete ? "" : ": ", complete ? "" : status.c_str());
    std::printf("  iterations per step: mean %.2f, max %d; steps not converged: %ld\n",
                static_cast<double>(st.total_iterations) / static_cast<double>(std::max<long>(1, st.steps)),
                st.max_iterations, st.unconverged_steps);
    std::printf("  wall time %.3f s (%.1f us a step), bridge factored %d time(s), %ld bridge solves\n", st.wall_seconds,
                1e6 * st.wall_seconds / static_cast<double>(std::max<long>(1, st.steps)), st.factorizations,
                st.bridge_solves);
    if (st.bridge_modes > 0)
      std::printf("  modal bridge: %d modes found in %.3f s, the highest at %.4g Hz%s\n", st.bridge_modes, st.setup_seconds,
                  st.bridge_top_hz, settings_.static_correction ? ", static correction at the wheels" : ", no static correction");
    std::printf("\n");
    std::cout << summary_markdown(summary(status), *run_, histories());
  }

  std::vector<const OutputWriter*> frame_writers() const override {
    if (!structure_vtk_) return {};
    return {structure_vtk_.get(), vehicle_vtk_.get()};
  }
  std::size_t frames() const override { return structure_vtk_ ? structure_vtk_->frames() : 0; }

  std::vector<const OutputWriter*> writers() const override {
    std::vector<const OutputWriter*> out;  // the histories, the deck's registered writers, events.csv, the summary
    for (const HistoryRecorder* h : histories()) out.push_back(h);
    for (const auto& w : deck_writers_) out.push_back(w.get());
    out.push_back(&events_);
    out.push_back(&summary_);
    return out;
  }

  std::vector<const HistoryRecorder*> histories() const override {
    std::vector<const HistoryRecorder*> out;  // the bridge's, then the run's
    for (const auto& r : recorders_) out.push_back(r.get());
    for (const auto& r : run_histories_) out.push_back(&r->history());
    return out;
  }
  std::pair<double, double> peak_interval() const override { return window_; }
  // summary.json and summary.md as `trestle run` writes them (the DAFs after_run found, if any),
  // saying the case folder's status ("complete").
  std::vector<std::string> write_case_summary(const ResultSet& results) const override { return summary_.write(results); }
  std::vector<const OutputWriter*> deck_writers() const override {
    std::vector<const OutputWriter*> out;
    for (const auto& w : deck_writers_) out.push_back(w.get());
    return out;
  }
  std::optional<std::pair<double, double>> loaded_interval() const override {
    VbiProblem on_bridge_only;  // peak_interval reads the vehicles and the window kind only
    on_bridge_only.vehicles = problem_.vehicles;
    on_bridge_only.peaks.kind = PeakWindow::Kind::on_bridge;
    return vbi::peak_interval(on_bridge_only, settings_);
  }
  bool has_amplifications() const override { return true; }
  std::vector<Amplification> amplifications() const override { return dafs_; }
  std::vector<Amplification> amplifications_over(std::pair<double, double> window) const override {
    return bridge_dafs(deck_, map_, problem_, recorders_, window, crawls_, matrices_);
  }

 private:
  RunSummary summary(const std::string& status) const {
    RunSummary s;
    s.deck = deck_.title.empty() ? deck_.path : deck_.title;
    s.status = status;
    s.stats = run_->stats();
    s.dt = settings_.dt;
    s.coupling = problem_.coupling.method;
    s.peak_window = peak_window_text(problem_.peaks, window_);
    s.dafs = dafs_;
    return s;
  }

  const Deck& deck_;
  const DofMap& map_;
  const TransientSettings& settings_;
  const VbiProblem& problem_;
  SharedBridges* bridges_;
  StaticCrawls* crawls_;  // the study's, shared by its cases (static_crawls.hpp), or none
  AssembledMatrices* matrices_;  // the study case's, or none
  std::vector<std::unique_ptr<HistoryRecorder>> recorders_;
  std::vector<std::unique_ptr<RunHistory>> run_histories_;
  std::vector<std::unique_ptr<OutputWriter>> deck_writers_;
  std::pair<double, double> window_;
  std::unique_ptr<StructureSeries> structure_vtk_;
  std::unique_ptr<VehicleFrames> vehicle_vtk_;
  std::unique_ptr<CoupledRun> run_;
  EventsWriter events_;
  SummaryWriter summary_;  // summary.json and summary.md, last
  std::vector<RunSummary::Daf> dafs_;
};

}  // namespace

void register_vbi_analysis(Registries& registries, const std::string& origin) {
  AnalysisType type;
  type.command = "run";
  type.claim = "the deck places vehicles";
  type.unclaimed = "the deck places no <vehicle> on the bridge: nothing to run";
  type.no_time_step = "the deck has no <analysis><transient dt=... duration=.../> for the time step";
  type.claims = [](const Deck& deck) {
    const auto* problem = deck.model->find_extension<VbiProblem>();
    return problem && !problem->vehicles.empty();
  };
  type.create = [](const AnalysisSetup& setup) -> std::unique_ptr<Analysis> { return std::make_unique<CoupledAnalysis>(setup); };
  register_analysis(registries, "vbi", std::move(type), origin);
}

}  // namespace trestle::vbi
