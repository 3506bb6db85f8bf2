#include "plugins/vbi/static_responses.hpp"

#include <algorithm>
#include <cmath>

#include "core/assembly.hpp"
#include "solvers/cholmod_factor.hpp"
#include "solvers/response_guard.hpp"
#include "solvers/static_solver.hpp"

namespace trestle::vbi {

class StaticResponses::View final : public ResponseView {
 public:
  explicit View(const Eigen::VectorXd& u) : u_(u) {}
  double displacement(int eq) const override { return eq >= 0 ? u_[eq] : 0.0; }
  double velocity(int) const override { return 0; }
  double acceleration(int) const override { return 0; }

 private:
  const Eigen::VectorXd& u_;
};

struct StaticResponses::Factor {
  CholmodFactor K;
};

StaticResponses::StaticResponses(const Model& model, const DofMap& map)
    : map_(map), bound_(divergence_bound(model)), factor_(std::make_unique<Factor>()), view_(std::make_unique<View>(u_)) {
  factor_stiffness(assemble(model, map, MatrixKind::stiffness), map, factor_->K);
  f_.setZero(static_cast<Eigen::Index>(map.n_free()));
}

StaticResponses::~StaticResponses() = default;

const ResponseView& StaticResponses::solve(const SparseLoad& load, double t) {
  f_.setZero(static_cast<Eigen::Index>(map_.n_free()));
  load.scatter(f_);
  factor_->K.solve(f_, u_);
  // Influence lines and the DAF's crawl are static solutions too: guarded like trestle static's.
  check_solution(u_, bound_, [this](Eigen::Index i) { return map_.describe(map_.free_dof(static_cast<std::size_t>(i))); },
                 "the static displacement", "the stiffness is too small for the loads; check E, A, I and the loads, and their units");
  load_ = load;
  view_->step = ++count_;
  view_->t = t;
  view_->load = &load_;
  return *view_;
}

std::size_t add_static_wheel_loads(const DofMap& map, const VbiProblem& problem,
                                   const std::function<double(std::size_t)>& travelled, SparseLoad& load) {
  DeckPoint point;
  std::size_t on_deck = 0;
  for (std::size_t v = 0; v < problem.vehicles.size(); ++v) {
    const VehiclePlacement& p = problem.vehicles[v];
    const double d = travelled(v);
    for (std::size_t k = 0; k < p.model->n_wheels(); ++k) {
      p.wheel_lanes[k]->locate(p.wheel_position_travelled(k, d), point);
      if (!point.on_deck()) continue;
      add_deck_point_force(map, point, p.model->static_load(k), load);
      ++on_deck;
    }
  }
  return on_deck;
}

namespace {

// For each channel, the value of largest magnitude (with its sign) of static_at(x) over
// [x0, x1] (x a time or a travelled distance): `samples` even steps, then golden-section search
// between the samples around every local extreme of |value|.
std::vector<double> crawl_peaks(double x0, double x1, int samples,
                                const std::function<const ResponseView&(double)>& static_at,
                                const std::vector<ChannelValue>& channels) {
  const auto instant = [&](int j) { return samples > 1 ? x0 + (x1 - x0) * j / (samples - 1) : x0; };
  const std::size_t n = channels.size();
  std::vector<std::vector<double>> sampled(n, std::vector<double>(static_cast<std::size_t>(samples), 0.0));
  for (int j = 0; j < samples; ++j) {
    const ResponseView& x = static_at(instant(j));
    for (std::size_t i = 0; i < n; ++i) sampled[i][static_cast<std::size_t>(j)] = channels[i](x);
  }
  // Each peak lies within a sample of a sample that is a local extreme of |value|: golden-section
  // search between its neighbours (to 1e-9 of that interval), for every such sample, so that a
  // peak between two samples is found wherever it falls.
  const double g = (std::sqrt(5.0) - 1) / 2;
  std::vector<double> peak(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double>& u_i = sampled[i];
    for (int j = 0; j < samples; ++j) {
      const double here = std::abs(u_i[static_cast<std::size_t>(j)]);
      if (here > std::abs(peak[i])) peak[i] = u_i[static_cast<std::size_t>(j)];
      const double before = j > 0 ? std::abs(u_i[static_cast<std::size_t>(j - 1)]) : -1.0;
      const double after = j + 1 < samples ? std::abs(u_i[static_cast<std::size_t>(j + 1)]) : -1.0;
      if (here == 0 || here < before || here <= after) continue;  // not a local extreme (ties: the last)
      const auto size = [&](double t) { return std::abs(channels[i](static_at(t))); };
      double a = instant(std::max(j - 1, 0)), b = instant(std::min(j + 1, samples - 1));
      double c = b - g * (b - a), d = a + g * (b - a), fc = size(c), fd = size(d);
      for (int it = 0; it < 45; ++it) {
        if (fc > fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = size(c);
        else a = c, c = d, fc = fd, d = a + g * (b - a), fd = size(d);
      }
      const double x = channels[i](static_at(0.5 * (a + b)));
      if (std::abs(x) > std::abs(peak[i])) peak[i] = x;
    }
  }
  return peak;
}

}  // namespace

std::optional<std::pair<double, double>> crawl_distances(const Model& model, const DofMap& map, const VbiProblem& problem,
                                                         std::pair<double, double> window) {
  if (problem.vehicles.size() != 1) return std::nullopt;
  const TransientLoads other(model, map, CouplingSettings::gravity);
  std::vector<int> loaded;
  other.add_loaded_equations(loaded);
  if (!loaded.empty() || other.has_moving_masses()) return std::nullopt;  // the deck's own loads vary in time
  const VehiclePlacement& p = problem.vehicles.front();
  // A wheel k is on its lane's [0, length] (Lane::locate: off it, no deck point) only while the
  // centre of mass has travelled between -x_k and length - x_k, forward or backward.
  double first = 0, last = 0;
  for (std::size_t k = 0; k < p.model->n_wheels(); ++k) {
    const double x = p.model->wheel(k).x, length = p.wheel_lanes[k]->length();
    first = k == 0 ? -x : std::min(first, -x);
    last = k == 0 ? length - x : std::max(last, length - x);
  }
  // The distance never decreases (speed_profile.hpp), so [t0, t1] visits [d(t0), d(t1)].
  const double d0 = std::max(p.travelled(window.first), first), d1 = std::min(p.travelled(window.second), last);
  if (!(d1 > d0)) return std::nullopt;
  return std::pair{d0, d1};
}

std::vector<double> crawl_static_peaks(const Model& model, const DofMap& map, const VbiProblem& problem,
                                       std::pair<double, double> window, int samples,
                                       const std::vector<ChannelValue>& channels) {
  StaticResponses statics(model, map);
  SparseLoad load;
  // One vehicle on a deck without loads of its own: the static solution depends only on where
  // the vehicle is, so the crawl goes by travelled distance over the part of the window with a
  // wheel on the deck. That part is the same at every speed when the window holds the whole
  // passage, so the crawl (and its peaks) is too, and a study can reuse it (static_crawls.hpp).
  if (const auto distances = crawl_distances(model, map, problem, window)) {
    auto static_at = [&](double d) -> const ResponseView& {
      load.clear();
      add_static_wheel_loads(map, problem, [d](std::size_t) { return d; }, load);
      return statics.solve(load, 0);
    };
    return crawl_peaks(distances->first, distances->second, samples, static_at, channels);
  }
  const TransientLoads other(model, map, CouplingSettings::gravity);
  // The static solution at time t: the deck's own loads at t, and every wheel on the deck
  // pressing with its static load where the run puts it at t.
  auto static_at = [&](double t) -> const ResponseView& {
    other.evaluate(t, load);
    add_static_wheel_loads(map, problem, [&](std::size_t v) { return problem.vehicles[v].travelled(t); }, load);
    return statics.solve(load, t);
  };
  return crawl_peaks(window.first, window.second, samples, static_at, channels);
}

}  // namespace trestle::vbi
