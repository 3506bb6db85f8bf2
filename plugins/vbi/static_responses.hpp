#pragma once
// Static responses of the bridge to vehicles standing on it: K factored once, one solve per
// arrangement of the loads, every response read through the recorders' channels (the same
// functions that read a dynamic step read a static solution: no motion, the loads that act).
// The DAF's quasi-static crawl, trestle static with vehicles and trestle influence use it.

#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/dof_map.hpp"
#include "core/model.hpp"
#include "core/transient_loads.hpp"
#include "plugins/vbi/vbi_problem.hpp"
#include "solvers/transient.hpp"

namespace trestle::vbi {

using ChannelValue = std::function<double(const ResponseView&)>;

class StaticResponses {
 public:
  // Factors K; throws ModelError for a mechanism (static_solver.hpp).
  StaticResponses(const Model& model, const DofMap& map);
  ~StaticResponses();
  // The static solution under `load` (free and fixed DOFs), as seen at time t. Each call is a
  // step of its own, so that channels that cache per step recompute. Valid until the next call.
  const ResponseView& solve(const SparseLoad& load, double t = 0);
  const Eigen::VectorXd& displacement() const { return u_; }

 private:
  class View;
  const DofMap& map_;
  double bound_;  // divergence_bound(model): a displacement beyond it is no structure's
  struct Factor;
  std::unique_ptr<Factor> factor_;
  Eigen::VectorXd f_, u_;
  std::unique_ptr<View> view_;
  SparseLoad load_;
  long count_ = 0;
};

// Adds the static wheel loads (rigid-road shares) of every vehicle of `problem` whose wheels
// are on the deck when each vehicle's centre of mass has travelled `travelled(v)` along its
// lane (VehiclePlacement::travelled() at some t, or start + d). Returns the wheels on the deck.
std::size_t add_static_wheel_loads(const DofMap& map, const VbiProblem& problem,
                                   const std::function<double(std::size_t)>& travelled, SparseLoad& load);

// For each channel, the static value of largest magnitude (with its sign) while the vehicles
// crawl along their paths over [t0, t1]: their static wheel loads where the run puts them, with
// the deck's own loads of the same instant, at `samples` instants and then refined by
// golden-section search between the samples around every local extreme of |value|. With one
// vehicle and no loads of the deck's own, the samples are `samples` travelled distances over
// crawl_distances() instead: the same peak, found independently of the speed.
std::vector<double> crawl_static_peaks(const Model& model, const DofMap& map, const VbiProblem& problem,
                                       std::pair<double, double> window, int samples,
                                       const std::vector<ChannelValue>& channels);

// The travelled distances of the centre of mass the crawl over `window` samples when it can go
// by position: one vehicle, a deck without loads of its own (none in time, no moving masses),
// and the part of the window with a wheel on its lane. nullopt: the crawl goes by time.
std::optional<std::pair<double, double>> crawl_distances(const Model& model, const DofMap& map, const VbiProblem& problem,
                                                         std::pair<double, double> window);

}  // namespace trestle::vbi
