#include "run_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <set>

#include "core/dof_map.hpp"
#include "io/deck.hpp"
#include "io/recorders.hpp"
#include "io/transient_setup.hpp"
#include "io/vtk/structure_series.hpp"
#include "plugins/vbi/time_step_check.hpp"
#include "plugins/vbi/vbi_results.hpp"
#include "plugins/vbi/vehicle_series.hpp"
#include "reports.hpp"
#include "run_status.hpp"

namespace trestle::app {

int run_vbi_command(const std::string& deck_path, const std::string& out_dir, const ParaviewOverrides& paraview,
                    const Registries& registries, const InputLimits& limits) {
  const Deck deck = read_deck(deck_path, registries, limits);
  const auto* problem = deck.model->find_extension<vbi::VbiProblem>();
  if (!problem || problem->vehicles.empty())
    throw InputError({deck_path, 0, 0}, "the deck places no <vehicle> on the bridge: nothing to run");
  if (!deck.transient.given)
    throw InputError({deck_path, 0, 0}, "the deck has no <analysis><transient dt=... duration=.../> for the time step");
  const DofMap map(*deck.model);
  print_model_summary(std::cout, deck, map);
  const RayleighDamping rayleigh = resolve_rayleigh(deck, map);
  const TransientSettings settings = transient_settings(deck, map, rayleigh);
  for (const vbi::TimeStepAdvice& a : vbi::time_step_advice(*problem, settings.dt))
    std::fprintf(stderr, "trestle: warning: %s\n", vbi::describe(a, settings.dt).c_str());

  auto bridge_recorders = make_recorders(deck, map, rayleigh);
  auto run_histories = vbi::make_run_histories(*problem);
  // A deck recorder's CSV file must not overwrite one of the run's own (or be overwritten).
  std::set<std::string> taken{"events", "summary"};
  for (const auto& h : run_histories) taken.insert(h->history().name());
  for (const RecorderSpec& r : deck.recorders)
    if (taken.count(r.name))
      throw InputError(r.where, "recorder name '" + r.name + "' is taken by a file that trestle run writes (" + r.name +
                                    ".csv or .json); choose another");
  std::vector<StepObserver*> bridge_obs;
  for (auto& r : bridge_recorders) bridge_obs.push_back(r.get());
  std::vector<vbi::VbiObserver*> vbi_obs;
  for (auto& r : run_histories) vbi_obs.push_back(r.get());

  const ParaviewPlan plan = plan_paraview(deck, paraview, out_dir, settings.n_steps);
  std::unique_ptr<StructureSeries> structure_vtk;
  std::unique_ptr<vbi::VehicleSeries> vehicle_vtk;
  if (plan.write) {
    structure_vtk = std::make_unique<StructureSeries>(*deck.model, map, plan.dir, plan.schedule);
    vehicle_vtk = std::make_unique<vbi::VehicleSeries>(plan.dir, plan.schedule, plan.vehicle_exaggeration);
    bridge_obs.push_back(structure_vtk.get());
    vbi_obs.push_back(vehicle_vtk.get());
  }

  vbi::CoupledRun run(*deck.model, map, *problem, settings);
  vbi::RunSummary summary;
  summary.deck = deck.title.empty() ? deck_path : deck.title;
  summary.dt = settings.dt;
  summary.coupling = problem->coupling.method == vbi::CouplingSettings::Method::monolithic ? "monolithic" : "iterative";
  std::vector<const HistoryRecorder*> histories;
  for (auto& r : bridge_recorders) histories.push_back(r.get());
  for (auto& r : run_histories) histories.push_back(&r->history());
  // Whatever stops the run, what it has computed is written.
  auto write_results = [&](const vbi::RunSummary& s) {
    if (!out_dir.empty()) {
      for (const HistoryRecorder* h : histories) std::cout << "  wrote " << h->write_csv(out_dir) << "\n";
      std::cout << "  wrote " << vbi::write_events(out_dir, run) << "\n";
      for (const auto& f : vbi::write_summary(out_dir, s, run, histories)) std::cout << "  wrote " << f << "\n";
    }
    if (structure_vtk) {
      std::vector<std::string> files = structure_vtk->finish();
      files.push_back(vehicle_vtk->finish());
      print_paraview(files, structure_vtk->frames(), plan);
    }
  };
  try {
    summary.stats = run.run(bridge_obs, vbi_obs);
  } catch (const SolverError& e) {
    summary.stats = run.stats();
    summary.status = RunStatus::failed(e.what()).text;
    write_results(summary);
    throw;
  }
  const RunStatus status = RunStatus::after_run(summary.stats.interrupted_by, summary.stats.steps, summary.stats.t_end);
  summary.status = status.text;

  // DAF of every recorded bridge displacement against the quasi-static crawl (of the whole
  // crossing: a run stopped early has none).
  std::vector<int> eqs;
  std::vector<std::pair<const HistoryRecorder*, std::size_t>> channels;
  for (std::size_t i = 0; i < deck.recorders.size() && status.complete(); ++i) {
    const RecorderSpec& r = deck.recorders[i];
    if (r.type != "node_history" || r.quantity != "displacement") continue;
    for (std::size_t k = 0; k < r.dofs.size(); ++k) {
      eqs.push_back(map.equation(r.node, r.dofs[k]));
      channels.emplace_back(bridge_recorders[i].get(), k);
    }
  }
  const std::vector<double> statics =
      eqs.empty() ? std::vector<double>{} : vbi::crawl_static_peaks(*deck.model, map, *problem, settings, eqs);
  for (std::size_t i = 0; i < eqs.size(); ++i) {
    const auto& [rec, k] = channels[i];
    const Peak& p = rec->peaks()[k];
    const double dynamic = statics[i] < 0 ? p.min : p.max;
    summary.dafs.push_back({rec->name() + ":" + rec->channels()[k].name, rec->channels()[k].unit, dynamic, statics[i]});
  }

  const auto& st = summary.stats;
  std::printf("\nVehicle-bridge run: %s coupling, dt = %g s, %ld steps to t = %g s%s%s\n", summary.coupling.c_str(),
              settings.dt, st.steps, st.t_end, status.complete() ? "" : ": ", status.complete() ? "" : status.text.c_str());
  std::printf("  iterations per step: mean %.2f, max %d; steps not converged: %ld\n",
              static_cast<double>(st.total_iterations) / static_cast<double>(std::max<long>(1, st.steps)),
              st.max_iterations, st.unconverged_steps);
  std::printf("  wall time %.3f s (%.1f us a step), bridge factored %d time(s), %ld bridge solves\n\n",
              st.wall_seconds, 1e6 * st.wall_seconds / static_cast<double>(std::max<long>(1, st.steps)),
              st.factorizations, st.bridge_solves);
  std::cout << vbi::summary_markdown(summary, run, histories);
  write_results(summary);
  status.report_interruption(out_dir);
  return status.exit_code();
}

}  // namespace trestle::app
