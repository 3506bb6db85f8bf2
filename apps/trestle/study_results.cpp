#include "study_results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>


namespace trestle::app {

namespace {

std::size_t channel_of(const HistoryRecorder& h, const StudyResult& r) {
  std::size_t k = 0;
  if (r.channel.empty()) {
    if (h.channels().size() != 1)
      throw InputError(r.where, "history '" + r.history + "' has " + std::to_string(h.channels().size()) +
                                    " channels: name one with channel=\"...\"");
  } else {
    while (k < h.channels().size() && h.channels()[k].name != r.channel) ++k;
    if (k == h.channels().size()) {
      std::string names;
      for (const auto& c : h.channels()) names += (names.empty() ? "" : ", ") + c.name;
      throw InputError(r.where, "history '" + r.history + "' has no channel '" + r.channel + "' (it has " + names + ")");
    }
  }
  return k;
}

const Amplification& daf_entry(const HistoryRecorder& h, std::size_t k, const StudyResult& r,
                               const std::vector<Amplification>& dafs) {
  const std::string name = h.name() + ":" + h.channels()[k].name;
  for (const auto& d : dafs)
    if (d.channel == name) {
      if (d.static_peak == 0) throw std::runtime_error("'" + name + "' has no DAF: its static crawl peak is 0");
      return d;
    }
  throw InputError(r.where, "peak=\"daf\": '" + name + "' is not a bridge response of a vehicle run with a static "
                            "counterpart (a node_history of displacement, a reaction_history or element_forces)");
}

// The interval of a result's window other than the deck's.
std::pair<double, double> window_of(const StudyResult& r, const FinishedCase& run) {
  const TransientSettings& s = run.settings;
  switch (r.window) {
    case StudyResult::Window::deck: return run.deck_window;
    case StudyResult::Window::run: return {s.t0, s.t0 + s.dt * static_cast<double>(s.n_steps)};
    case StudyResult::Window::times: return {r.t0, r.t1};
    case StudyResult::Window::on_bridge: break;
  }
  const auto on_bridge = run.analysis.loaded_interval();
  if (!on_bridge) throw InputError(r.where, "window=\"on_bridge\" needs a vehicle run; the deck places no vehicles");
  return *on_bridge;
}

// Peak of channel k over the recorded rows within [t0, t1] (a step's time within 1e-9 dt counts).
Peak rows_peak(const HistoryRecorder& h, std::size_t k, std::pair<double, double> w, const StudyResult& r, double dt) {
  const double eps = 1e-9 * dt;
  Peak p;
  bool any = false;
  for (const auto& row : h.rows())
    if (row[0] >= w.first - eps && row[0] <= w.second + eps) {
      p.update(row[k + 1], row[0]);
      any = true;
    }
  if (!any) {
    char text[160];
    std::snprintf(text, sizeof text, "history '%s' has no recorded row within t = %g to %g s", h.name().c_str(), w.first, w.second);
    throw InputError(r.where, text);
  }
  return p;
}

// Channel k at time t, linear between the recorded rows that bracket it.
double value_at(const HistoryRecorder& h, std::size_t k, double t, const StudyResult& r, double dt) {
  const auto& rows = h.rows();
  const double eps = 1e-9 * dt;
  if (rows.empty() || t < rows.front()[0] - eps || t > rows.back()[0] + eps) {
    char text[160];
    std::snprintf(text, sizeof text, "at = %g s is outside the recorded run (t = %g to %g s)", t,
                  rows.empty() ? 0.0 : rows.front()[0], rows.empty() ? 0.0 : rows.back()[0]);
    throw InputError(r.where, text);
  }
  const auto after = std::lower_bound(rows.begin(), rows.end(), t, [](HistoryRows::Row row, double x) { return row[0] < x; });
  if (after == rows.end()) return rows.back()[k + 1];
  if (after == rows.begin() || (*after)[0] - t <= eps) return (*after)[k + 1];
  const HistoryRows::Row a = *(after - 1), b = *after;
  return a[k + 1] + (t - a[0]) / (b[0] - a[0]) * (b[k + 1] - a[k + 1]);
}

double result_of(const StudyResult& r, const FinishedCase& run) {
  const auto found = run.histories.find(r.history);
  if (found == run.histories.end()) throw InputError(r.where, "the deck records no history '" + r.history + "'");
  const HistoryRecorder& h = *found->second;
  const std::size_t k = channel_of(h, r);
  const double dt = run.settings.dt;
  if (r.at) return value_at(h, k, *r.at, r, dt);
  if (r.peak == StudyResult::Peak::daf) {
    if (!run.analysis.has_amplifications())
      throw InputError(r.where, "peak=\"daf\" needs a vehicle run; the deck places no vehicles");
    if (r.window == StudyResult::Window::deck) return daf_entry(h, k, r, run.deck_dafs).daf().value();
    // Over another window: the crawl's static peak there, and the dynamic peak of its sign.
    const auto w = window_of(r, run);
    const auto dafs = run.analysis.amplifications_over(w);
    const double s = daf_entry(h, k, r, dafs).static_peak;
    const Peak p = rows_peak(h, k, w, r, dt);
    return (s < 0 ? p.min : p.max) / s;
  }
  const Peak p = r.window == StudyResult::Window::deck ? h.peaks()[k] : rows_peak(h, k, window_of(r, run), r, dt);
  switch (r.peak) {
    case StudyResult::Peak::max: return p.max;
    case StudyResult::Peak::min: return p.min;
    case StudyResult::Peak::abs:
    case StudyResult::Peak::daf: break;
  }
  return std::max(std::abs(p.max), std::abs(p.min));
}

}  // namespace

bool wants_deck_dafs(const StudySpec& study) {
  return std::any_of(study.results.begin(), study.results.end(), [](const StudyResult& r) {
    return r.peak == StudyResult::Peak::daf && r.window == StudyResult::Window::deck && !r.at;
  });
}

std::vector<double> case_results(const StudySpec& study, const FinishedCase& run) {
  std::vector<double> out;
  for (const StudyResult& r : study.results) out.push_back(result_of(r, run));
  return out;
}

}  // namespace trestle::app
