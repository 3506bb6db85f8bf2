#pragma once
// What the end-to-end fuzz target does with a deck: everything the commands do, on a model
// kept small. It reads the deck (fuzz_deck.hpp's limits: at most 2e4 nodes, example fragments
// only), prints the reports into a sink, and runs static, modal (at most 4 modes), the
// transient analysis or the vehicle-bridge run (at most 12 steps: a longer run keeps its
// duration with a longer time step, so that vehicles still cross), the quasi-static crawl
// and every writer (CSV, summaries, ParaView) into a scratch folder emptied each input.
// A typed error (InputError, ModelError, SolverError) ends an analysis as the program would
// report it; the next analysis of the same deck still runs. Anything else escapes, and
// libFuzzer reports it, as it reports crashes, leaks, undefined behaviour and hangs.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "apps/trestle/paraview_options.hpp"
#include "io/reports.hpp"
#include "fuzz_deck.hpp"
#include "io/recorders.hpp"
#include "io/result_files.hpp"
#include "io/vtk/mode_shape_files.hpp"
#include "io/vtk/structure_series.hpp"
#include "plugins/vbi/coupled_solver.hpp"
#include "plugins/vbi/time_step_check.hpp"
#include "plugins/vbi/vbi_results.hpp"
#include "plugins/vbi/vehicle_series.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/static_solver.hpp"
#include "solvers/transient.hpp"

namespace trestle::fuzz {

constexpr long max_fuzz_steps = 12;
constexpr int max_fuzz_modes = 4;
// A smaller model than the deck-reading targets allow: every input is analysed several times.
constexpr double max_fuzz_nodes = 2e3;

// The scratch folder of this process, emptied before each input.
inline const std::string& scratch_dir() {
  static const std::string dir =
      (std::filesystem::temp_directory_path() / ("trestle-fuzz-" + std::to_string(getpid()))).string();
  return dir;
}

// Runs one analysis; a typed error is an answer, not a finding.
inline void attempt(const std::function<void()>& analysis) {
  try {
    analysis();
  } catch (const InputError&) {
  } catch (const ModelError&) {
  } catch (const SolverError&) {
  }
}

inline void run_static(const Deck& deck, const DofMap& map, std::ostream& sink, const std::string& out) {
  const StaticResult r = solve_static(*deck.model, map);
  print_static_report(sink, deck, map, r);
  (void)write_static_results(ResultSet(out), *deck.model, map, r);
}

inline void run_modal(const Deck& deck, const DofMap& map, std::ostream& sink, const std::string& out) {
  ModalOptions o;
  o.n_modes = std::min(deck.modal.n_modes, max_fuzz_modes);
  o.method = deck.modal.method;
  const ModalResult r = solve_modal(*deck.model, map, o);
  print_modal_report(sink, deck, r);
  (void)write_modal_results(ResultSet(out), *deck.model, map, r);
  (void)write_mode_shape_files(out + "/paraview", *deck.model, map, r);
}

// The transient analysis, or the vehicle-bridge run when the deck places vehicles, with the
// writers of both commands.
inline void run_dynamics(const Deck& deck, const DofMap& map, std::ostream& sink, const std::string& out) {
  const RayleighDamping rayleigh = resolve_rayleigh(deck, map);
  const TransientSettings settings = transient_settings(deck, map, rayleigh);
  auto recorders = make_recorders(deck, map, rayleigh);
  std::vector<StepObserver*> bridge_obs;
  for (auto& r : recorders) bridge_obs.push_back(r.get());
  const app::ParaviewPlan plan = app::plan_paraview(deck, {}, ResultSet(out), settings.n_steps);
  auto structure_vtk = std::make_unique<StructureSeries>(*deck.model, map, out + "/paraview", plan.schedule);
  bridge_obs.push_back(structure_vtk.get());
  const auto* problem = deck.model->find_extension<vbi::VbiProblem>();
  if (!problem || problem->vehicles.empty()) {
    try {
      (void)run_transient(*deck.model, map, settings, bridge_obs);
    } catch (const SolverError&) {  // the command writes what it has, then reports
    }
    for (const auto& r : recorders) (void)r->write_csv(out);
    (void)write_peaks_csv(out, recorders);
    (void)structure_vtk->finish();
    return;
  }
  for (const vbi::TimeStepAdvice& a : vbi::time_step_advice(*problem, settings.dt)) sink << vbi::describe(a, settings.dt);
  auto run_histories = vbi::make_run_histories(*problem);
  std::vector<vbi::VbiObserver*> vbi_obs;
  for (auto& h : run_histories) vbi_obs.push_back(h.get());
  vbi::VehicleSeries vehicle_vtk(out + "/paraview", plan.schedule, plan.vehicle_exaggeration);
  vbi_obs.push_back(&vehicle_vtk);
  vbi::CoupledRun run(*deck.model, map, *problem, settings);
  vbi::RunSummary summary;
  summary.dt = settings.dt;
  bool complete = true;
  try {
    summary.stats = run.run(bridge_obs, vbi_obs);
  } catch (const SolverError& e) {
    summary.stats = run.stats();
    summary.status = e.what();
    complete = false;
  }
  std::vector<const HistoryRecorder*> histories;
  for (auto& r : recorders) histories.push_back(r.get());
  for (auto& h : run_histories) histories.push_back(&h->history());
  if (complete) {
    std::vector<int> eqs;
    for (const RecorderSpec& r : deck.recorders)
      if (r.type == RecorderType::node_history && r.quantity == RecordedQuantity::displacement)
        for (Dof d : r.dofs) eqs.push_back(map.equation(r.node, d));
    if (!eqs.empty()) (void)vbi::crawl_static_peaks(*deck.model, map, *problem, settings, eqs);
  }
  sink << vbi::summary_markdown(summary, run, histories);
  for (const HistoryRecorder* h : histories) (void)h->write_csv(out);
  (void)vbi::write_events(ResultSet(out), run);
  (void)vbi::write_summary(ResultSet(out), summary, run, histories);
  (void)structure_vtk->finish();
  (void)vehicle_vtk.finish();
}

// Keeps a run to a few steps: a longer one keeps its duration with a longer time step, so
// that vehicles still cross the deck; and to a few modes.
inline void shorten(Deck& deck) {
  auto& t = deck.transient;
  if (t.n_steps > max_fuzz_steps) {
    t.dt *= static_cast<double>(t.n_steps) / static_cast<double>(max_fuzz_steps);
    t.n_steps = max_fuzz_steps;
  }
  t.n_modes = std::min(t.n_modes, max_fuzz_modes);
}

inline void read_and_analyse(std::string text) {
  std::error_code ec;
  std::filesystem::remove_all(scratch_dir(), ec);
  std::filesystem::create_directories(scratch_dir());
  InputLimits l = limits();
  l.max_nodes = max_fuzz_nodes;
  Deck deck;
  try {
    deck = read_deck_text(std::string(FUZZ_FILE_ROOT) + "/seed-lab/fuzzed.xml", std::move(text), registries(), l);
  } catch (const InputError&) {
    return;
  }
  shorten(deck);
  std::unique_ptr<DofMap> map;
  attempt([&] { map = std::make_unique<DofMap>(*deck.model); });
  if (!map) return;
  std::ostringstream sink;
  print_model_summary(sink, deck, *map);
  attempt([&] { run_static(deck, *map, sink, scratch_dir()); });
  attempt([&] { run_modal(deck, *map, sink, scratch_dir()); });
  if (deck.transient.given) attempt([&] { run_dynamics(deck, *map, sink, scratch_dir()); });
}

}  // namespace trestle::fuzz
