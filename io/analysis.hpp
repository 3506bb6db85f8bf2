#pragma once
// One analysis pipeline for the time-history commands (`transient`, `run`, `study`). The
// command reads the deck, chooses its Analysis (choose_analysis), builds it from the deck, and
// then drives every analysis the same way: frames, set-up, run (with a stop token), report,
// and the final writes, one loop over the analysis's writers, the summary last (apps/trestle/analysis_run.cpp).
// The kernel's analysis is the plain transient one (transient_analysis.hpp, where
// make_analysis() builds the deck's analysis); a plugin
// registers its own by name (register_analysis), with the decks it claims: the VBI plugin's
// coupled analysis claims the decks that place vehicles (plugins/vbi/vbi_analysis.cpp).

#include <any>
#include <optional>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <typeindex>
#include <vector>

#include "core/assembled_matrices.hpp"
#include "core/dof_map.hpp"
#include "core/registries.hpp"
#include "core/registry.hpp"
#include "core/stop_token.hpp"
#include "io/deck.hpp"
#include "io/output_writer.hpp"
#include "io/recorders.hpp"
#include "io/result_set.hpp"
#include "io/vtk/pvd_collection.hpp"
#include "solvers/rayleigh.hpp"
#include "solvers/transient.hpp"

namespace trestle {

// What the analyses of one process may share (a study's cases): one object per type, created
// on first use and kept for the process; the VBI analysis keeps its shared bridges here. Safe
// to call from the study's threads; what the object does with threads is its own business.
class AnalysisCache {
 public:
  template <class T>
  T& get() {
    const std::lock_guard<std::mutex> hold(lock_);
    std::any& slot = objects_[std::type_index(typeid(T))];
    if (!slot.has_value()) slot = std::make_shared<T>();
    return *std::any_cast<std::shared_ptr<T>&>(slot);
  }

 private:
  std::mutex lock_;
  std::map<std::type_index, std::any> objects_;
};

// What an analysis is built from. The deck, equations and settings outlive the analysis.
struct AnalysisSetup {
  const Deck& deck;
  const DofMap& map;
  const RayleighDamping& rayleigh;
  const TransientSettings& settings;
  AnalysisCache* cache = nullptr;                    // shared with the other cases of a study, or none
  AssembledMatrices* matrices = nullptr;             // a study case's K and M, assembled once, or none
  std::function<void(const std::string&)> warn = {};  // a warning about the deck (none: not shown)
};

// Where the ParaView frames go (the command resolves it from the deck and its options).
struct FrameOutput {
  std::string dir;
  FrameSchedule schedule;
  double vehicle_exaggeration = 1;
};

// How a run's step loop ended (an error ends it by throwing).
struct RunEnd {
  long steps = 0;
  double t_end = 0;
  int stopped_by = 0;  // the stop token's reason, or 0 when every step was taken
};

// A response's dynamic amplification: its dynamic peak against a static counterpart's (the
// dynamic peak of the static one's sign); no factor when the static peak is 0.
struct Amplification {
  std::string channel, unit;  // "recorder:channel"
  double dynamic_peak = 0, static_peak = 0;
  std::optional<double> daf() const {
    return static_peak != 0 ? std::optional<double>(dynamic_peak / static_peak) : std::nullopt;
  }
};

class Analysis {
 public:
  virtual ~Analysis() = default;
  // Writes ParaView frames of the run into `frames.dir` (called before prepare() or not at all).
  virtual void add_frames(const FrameOutput& frames) = 0;
  // The costly set-up (factors, modes), once the command has claimed its output folder.
  virtual void prepare() {}
  // The most bytes the final writes take, with `frames` frames, for the disk reserve.
  virtual double bytes_bound(long frames) const = 0;
  // Runs every step; each step is seen by the analysis's observers, then by `more` (a progress
  // line). Stops at the end of the step during which `stop` is requested.
  virtual RunEnd run(std::span<StepObserver* const> more, StopToken stop) = 0;
  // After a run that was not stopped by an error: what needs the whole run (the VBI DAFs).
  virtual void after_run(bool complete) { (void)complete; }
  // Prints the account of the run (stdout), with `status` when it did not complete.
  virtual void report(bool complete, const std::string& status) const = 0;
  // The ParaView series (add_frames), written first, in one go: their collections, and the
  // frames in them.
  virtual std::vector<const OutputWriter*> frame_writers() const = 0;
  virtual std::size_t frames() const = 0;
  // The result files, in the order they are written (histories, the deck's writers, peaks or
  // events, and the summary last, which says ResultSet::status()); each one that fails does
  // not stop the others.
  virtual std::vector<const OutputWriter*> writers() const = 0;
  // What a study reads. The histories of the run (their peaks over peak_interval()).
  virtual std::vector<const HistoryRecorder*> histories() const = 0;
  // The interval the peaks cover (the VBI peak window, or the whole run).
  virtual std::pair<double, double> peak_interval() const = 0;
  // The files a study case keeps in its folder (VBI: summary.json and .md; transient:
  // peaks.csv), then the deck's registered writers' (deck_writers()).
  virtual std::vector<std::string> write_case_summary(const ResultSet& results) const = 0;
  virtual std::vector<const OutputWriter*> deck_writers() const = 0;
  // While the moving loads (vehicles) are on the structure; none when the analysis has none.
  virtual std::optional<std::pair<double, double>> loaded_interval() const { return std::nullopt; }
  // Whether the responses have static counterparts to amplify (VBI: the quasi-static crawl).
  virtual bool has_amplifications() const { return false; }
  // Those after_run(true) found over peak_interval() (empty before, or when it had none)...
  virtual std::vector<Amplification> amplifications() const { return {}; }
  // ...and over another window.
  virtual std::vector<Amplification> amplifications_over(std::pair<double, double> window) const {
    (void)window;
    return {};
  }
};

// A registered analysis: the decks it claims, and how it is built.
struct AnalysisType {
  std::string command;   // the command that runs it ("run")
  std::string claim;     // what makes a deck its own, for messages ("the deck places vehicles")
  std::string unclaimed; // why `command` refuses a deck it does not claim
  std::string no_time_step;  // why `command` refuses a deck without <analysis><transient>
  std::function<bool(const Deck&)> claims;
  std::function<std::unique_ptr<Analysis>(const AnalysisSetup&)> create;
};
struct AnalysisTypes : Registry<AnalysisType> {
  AnalysisTypes() : Registry<AnalysisType>("analysis") {}
};

// Adds `type` as `name` to the analyses of `registries` (an extension registry).
void register_analysis(Registries& registries, const std::string& name, AnalysisType type,
                       const std::string& origin = "trestle");

// The registered analysis that claims the deck (read from the registries the deck was read
// with, its plugins' included), or nullptr: the kernel's transient analysis then runs it.
// Throws InputError when two claim it.
const AnalysisType* claiming_analysis(const Deck& deck);

// Why each registered analysis of `command` does not claim the deck (AnalysisType::unclaimed).
std::vector<std::string> unclaimed_reasons(const Deck& deck, const std::string& command);

}  // namespace trestle
