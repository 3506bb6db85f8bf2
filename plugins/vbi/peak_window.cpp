#include "plugins/vbi/peak_window.hpp"

#include <cstdio>
#include <string>

namespace trestle::vbi {

std::pair<double, double> peak_interval(const VbiProblem& problem, const TransientSettings& s) {
  const double t_end = s.t0 + s.dt * static_cast<double>(s.n_steps);
  const PeakWindow& w = problem.peaks;
  switch (w.kind) {
    case PeakWindow::Kind::run: return {s.t0, t_end};
    case PeakWindow::Kind::window: {
      if (w.t1 < s.t0 || w.t0 > t_end) {
        char text[160];
        std::snprintf(text, sizeof text, "the peak window t = %g to %g s lies outside the run (t = %g to %g s)", w.t0, w.t1,
                      s.t0, t_end);
        throw InputError(w.where, text);
      }
      return {w.t0, w.t1};
    }
    case PeakWindow::Kind::on_bridge: break;
  }
  // The steps at which some wheel is on the deck: the peaks are taken at steps.
  DeckPoint point;
  double first = 0, last = 0;
  bool any = false;
  for (long step = 0; step <= s.n_steps; ++step) {
    const double t = s.t0 + s.dt * static_cast<double>(step);
    bool on = false;
    for (const VehiclePlacement& v : problem.vehicles)
      for (std::size_t k = 0; k < v.model->n_wheels() && !on; ++k) {
        v.wheel_lanes[k]->locate(v.wheel_position(k, t), point);
        on = point.on_deck();
      }
    if (!on) continue;
    if (!any) first = t;
    last = t;
    any = true;
  }
  if (!any) throw ModelError("peaks=\"on_bridge\": no wheel of any vehicle is on the bridge during the run");
  return {first, last};
}

const char* peak_window_name(const PeakWindow& w) {
  switch (w.kind) {
    case PeakWindow::Kind::run: return "the whole run";
    case PeakWindow::Kind::on_bridge: return "while a vehicle is on the bridge";
    case PeakWindow::Kind::window: return "the given time window";
  }
  return "";
}

}  // namespace trestle::vbi
