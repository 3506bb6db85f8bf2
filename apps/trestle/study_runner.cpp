#include "study_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "core/assembled_matrices.hpp"
#include "core/dof_map.hpp"
#include "core/interrupt.hpp"
#include "io/analysis.hpp"
#include "io/deck.hpp"
#include "io/transient_analysis.hpp"
#include "io/transient_setup.hpp"
#include "solvers/modal_solver.hpp"
#include "study_results.hpp"

namespace trestle::app {

namespace {


// A case cut short has no peaks to report: its row must say so, not show partial ones.
[[noreturn]] void throw_interrupted(int signal, long steps, const TransientSettings& s) {
  char text[128];
  std::snprintf(text, sizeof text, "interrupted by signal %d at step %ld, t = %.6g s", signal, steps,
                s.t0 + s.dt * static_cast<double>(steps));
  throw std::runtime_error(text);
}

// The eigenvalues Rayleigh damping from modes reads, shared by a study's cases (AnalysisCache):
// cases that differ only in vehicles, roads or speeds solve the same eigenproblem. Keyed on
// the exact K and M and the number of modes, so a case gets the bits it would compute alone.
class RayleighModes {
 public:
  Eigen::VectorXd omega_squared(AssembledMatrices& matrices, int n_modes) {
    const SparseMatrix& K = matrices.full(MatrixKind::stiffness);
    const SparseMatrix& M = matrices.full(MatrixKind::mass);
    {
      const std::lock_guard<std::mutex> hold(lock_);
      for (const Entry& k : known_)
        if (k.n_modes == n_modes && identical(k.K, K) && identical(k.M, M)) return k.omega_squared;
    }
    ModalOptions o;
    o.n_modes = n_modes;
    Entry e{K, M, n_modes, solve_modal(matrices.model(), matrices.map(), K, M, o).omega_squared};
    const std::lock_guard<std::mutex> hold(lock_);
    known_.push_back(e);
    return e.omega_squared;
  }

 private:
  struct Entry {
    SparseMatrix K, M;
    int n_modes;
    Eigen::VectorXd omega_squared;
  };
  std::mutex lock_;
  std::vector<Entry> known_;
};

// resolve_rayleigh(deck, map), the eigenvalues of mode1 and mode2 taken from the study's cache.
RayleighDamping case_rayleigh(const Deck& deck, AssembledMatrices& matrices, AnalysisCache* cache) {
  const auto& r = deck.rayleigh;
  if (!cache || !r.given || r.kind != RayleighDeckSettings::Kind::modes) return resolve_rayleigh(deck, matrices.map());
  const Eigen::VectorXd w2 = cache->get<RayleighModes>().omega_squared(matrices, std::max(r.mode1, r.mode2));
  return RayleighDamping::from_ratio(r.zeta, std::sqrt(w2[r.mode1 - 1]), std::sqrt(w2[r.mode2 - 1]));
}

// A case's own folder beside its deck: case_001.xml keeps its summary in case_001/.
std::string case_folder(const std::string& deck_path) {
  const std::string dir = (std::filesystem::path(deck_path).parent_path() / std::filesystem::path(deck_path).stem()).string();
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs one case deck through its analysis (io/analysis.hpp): a vehicle crossing when it places
// vehicles, else its transient analysis. Its folder gets the analysis's case summary and the
// files of the deck's registered writers.
std::vector<double> run_case(const StudySpec& study, const std::string& deck_path, const Registries& registries,
                             const InputLimits& limits, AnalysisCache* cache, const StopToken& stop) {
  const Deck deck = read_deck(deck_path, registries, limits);
  if (!deck.transient.given) throw InputError({deck_path, 0, 0}, "the deck has no <analysis><transient> to run");
  const DofMap map(*deck.model);
  // K and M, assembled once for the sharing keys (Rayleigh modes, bridge, crawl) and the bridge block.
  AssembledMatrices matrices(*deck.model, map);
  const RayleighDamping rayleigh = case_rayleigh(deck, matrices, cache);
  const TransientSettings settings = transient_settings(deck, map, rayleigh);
  const std::unique_ptr<Analysis> analysis = make_analysis({deck, map, rayleigh, settings, cache, &matrices});
  analysis->prepare();
  const RunEnd end = analysis->run({}, stop);
  if (end.stopped_by != 0) throw_interrupted(end.stopped_by, end.steps, settings);
  // The static crawl only when a column needs it: a study without DAFs runs as fast as before,
  // and its case summaries list no DAFs.
  if (wants_deck_dafs(study)) analysis->after_run(true);
  FinishedCase finished{*analysis, settings, {}, analysis->peak_interval(), analysis->amplifications()};
  for (const HistoryRecorder* h : analysis->histories()) finished.histories[h->name()] = h;
  const ResultSet case_files(case_folder(deck_path));
  analysis->write_case_summary(case_files);
  for (const OutputWriter* w : analysis->deck_writers()) w->write(case_files);
  return case_results(study, finished);
}

}  // namespace

CaseOutcome run_study_case(const StudySpec& study, const StudyCase& c, const Registries& registries,
                           const InputLimits& limits, AnalysisCache* cache, StopToken stop) {
  const auto start = std::chrono::steady_clock::now();
  CaseOutcome o;
  try {
    o.results = run_case(study, c.deck_path, registries, limits, cache, stop);
    o.ok = true;
  } catch (const std::exception& e) {
    o.message = e.what();
    o.interrupted = stop.stop_requested();  // cut short (or failing as the signal came): run it again
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return o;
}

void run_scheduled_cases(const StudySpec& study, const std::vector<StudyCase>& cases, std::size_t threads,
                         const Registries& registries, const InputLimits& limits, const CaseSchedule& schedule,
                         bool share_bridges, StopToken stop) {
  AnalysisCache cache;  // one per process: the threads' cases share equal bridges (the VBI analysis's)
  std::mutex lock;
  auto worker = [&] {
    for (;;) {
      std::optional<std::size_t> k;
      {
        const std::lock_guard<std::mutex> hold(lock);
        k = schedule.next();
      }
      if (!k) return;
      CaseOutcome o;
      if (stop.stop_requested()) {
        o.message = "not run: the study was interrupted";
        o.interrupted = true;
      } else {
        o = run_study_case(study, cases[*k], registries, limits, share_bridges ? &cache : nullptr, stop);
      }
      const std::lock_guard<std::mutex> hold(lock);
      schedule.done(*k, o);
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < std::max<std::size_t>(1, threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

void print_case_outcome(const StudyCase& c, std::size_t n_cases, const CaseOutcome& o) {
  std::printf("  case %zu/%zu %s (%.2f s)%s%s\n", c.index, n_cases, o.ok ? "ok" : "FAILED", o.seconds, o.ok ? "" : ": ",
              o.message.c_str());
  std::fflush(stdout);
}

std::vector<CaseOutcome> run_study_cases(const StudySpec& study, const std::vector<StudyCase>& cases,
                                         std::size_t threads, const Registries& registries, bool verbose,
                                         const InputLimits& limits, bool share_bridges) {
  // Cases are independent: each thread takes the next one; a failure stays in its own row.
  std::vector<CaseOutcome> outcomes(cases.size());
  std::size_t next = 0;
  CaseSchedule schedule;
  schedule.next = [&]() -> std::optional<std::size_t> {
    if (next < cases.size()) return next++;
    return std::nullopt;
  };
  schedule.done = [&](std::size_t k, const CaseOutcome& o) {
    outcomes[k] = o;
    if (verbose) print_case_outcome(cases[k], cases.size(), o);
  };
  run_scheduled_cases(study, cases, threads, registries, limits, schedule, share_bridges);
  return outcomes;
}

}  // namespace trestle::app
