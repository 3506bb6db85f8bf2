#include "transient_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "core/dof_map.hpp"
#include "io/deck.hpp"
#include "io/recorders.hpp"
#include "reports.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/transient.hpp"

namespace trestle::app {

namespace {

// Steps done, simulated time, wall time and time left, on one refreshed line of a terminal.
class Progress final : public StepObserver {
 public:
  Progress(long n_steps, double t_end) : n_(n_steps), t_end_(t_end), on_(isatty(STDERR_FILENO) != 0) {}
  ~Progress() override {
    if (on_ && shown_) std::fprintf(stderr, "\r%*s\r", 78, "");
  }
  void observe(const ResponseView& r) override {
    if (!on_ || r.step == 0) return;
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    if (wall - last_ < 0.5 && r.step != n_) return;
    last_ = wall;
    shown_ = true;
    const double left = wall / static_cast<double>(r.step) * static_cast<double>(n_ - r.step);
    std::fprintf(stderr, "\r  step %ld/%ld  t = %.4g/%.4g s  wall %.1f s  left %.1f s   ", r.step, n_, r.t, t_end_, wall,
                 left);
    std::fflush(stderr);
  }

 private:
  long n_;
  double t_end_;
  bool on_;
  bool shown_ = false;
  double last_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

RayleighDamping resolve_rayleigh(const Deck& deck, const DofMap& map) {
  const auto& r = deck.rayleigh;
  if (!r.given) return {};
  if (r.alpha != 0 || r.beta != 0) return {r.alpha, r.beta};
  if (r.f1 > 0) return RayleighDamping::from_ratio(r.zeta, 2 * std::numbers::pi * r.f1, 2 * std::numbers::pi * r.f2);
  ModalOptions o;
  o.n_modes = std::max(r.mode1, r.mode2);
  const ModalResult modes = solve_modal(*deck.model, map, o);
  return RayleighDamping::from_ratio(r.zeta, std::sqrt(modes.omega_squared[r.mode1 - 1]),
                                     std::sqrt(modes.omega_squared[r.mode2 - 1]));
}

std::vector<std::pair<int, double>> equations(const std::vector<TransientDeckSettings::NodeValue>& values,
                                              const DofMap& map, const SourceLocation& where) {
  std::vector<std::pair<int, double>> out;
  for (const auto& v : values) {
    const int eq = map.equation(v.node, v.dof);
    if (eq < 0) throw InputError(where, "an initial value is given on " + map.describe({v.node, v.dof}) + ", which is fixed");
    out.emplace_back(eq, v.value);
  }
  return out;
}

TransientSettings settings_from(const Deck& deck, const DofMap& map, const RayleighDamping& rayleigh) {
  const auto& d = deck.transient;
  TransientSettings s;
  s.dt = d.dt;
  s.n_steps = d.n_steps;
  s.integrator = d.integrator == "generalized_alpha" ? IntegratorParameters::generalized_alpha(d.rho_inf)
                                                     : IntegratorParameters::newmark(d.beta, d.gamma);
  s.method = d.method == "modal" ? TransientMethod::modal : TransientMethod::direct;
  s.n_modes = d.n_modes;
  s.static_correction = d.static_correction;
  s.rayleigh = rayleigh;
  for (auto [mode, zeta] : deck.modal_damping) s.modal_damping.emplace_back(mode - 1, zeta);
  s.initial.kind = d.initial == "static" ? InitialCondition::Kind::static_equilibrium : InitialCondition::Kind::rest;
  s.initial.load_case = d.initial_case;
  s.initial.displacement = equations(d.initial_displacement, map, d.where);
  s.initial.velocity = equations(d.initial_velocity, map, d.where);
  return s;
}

}  // namespace

int run_transient_command(const std::string& deck_path, const std::string& out_dir, const Registries& registries) {
  const Deck deck = read_deck(deck_path, registries);
  if (!deck.transient.given)
    throw InputError({deck_path, 0, 0}, "the deck has no <analysis><transient .../></analysis> to run");
  const DofMap map(*deck.model);
  print_model_summary(std::cout, deck, map);
  const RayleighDamping rayleigh = resolve_rayleigh(deck, map);
  const TransientSettings s = settings_from(deck, map, rayleigh);
  auto recorders = make_recorders(deck, map, rayleigh);
  Progress progress(s.n_steps, s.t0 + s.dt * static_cast<double>(s.n_steps));
  std::vector<StepObserver*> observers;
  for (auto& r : recorders) observers.push_back(r.get());
  observers.push_back(&progress);

  const TransientStats stats = run_transient(*deck.model, map, s, observers);
  std::printf("\nTransient analysis: %s, %s, dt = %g s, %ld steps to t = %g s\n",
              s.method == TransientMethod::modal ? "modal superposition" : "direct integration",
              deck.transient.integrator == "generalized_alpha" ? "generalized-alpha" : "Newmark", s.dt, stats.steps,
              s.dt * static_cast<double>(stats.steps));
  if (rayleigh.any()) std::printf("  Rayleigh damping: alpha = %.6g 1/s, beta = %.6g s\n", rayleigh.alpha, rayleigh.beta);
  if (s.method == TransientMethod::modal)
    std::printf("  %d modes, %.4g to %.4g Hz\n", stats.n_modes, stats.modal_frequencies_hz.front(),
                stats.modal_frequencies_hz.back());
  else
    std::printf("  effective matrix factored %d time(s)\n", stats.factorizations);
  std::printf("  wall time %.3f s (%.1f us a step)\n", stats.wall_seconds,
              1e6 * stats.wall_seconds / static_cast<double>(stats.steps));
  if (!recorders.empty()) {
    std::printf("\n  %-28s %-9s %13s %10s %13s %10s\n", "peaks", "unit", "max", "at t (s)", "min", "at t (s)");
    for (const auto& r : recorders)
      for (std::size_t k = 0; k < r->channels().size(); ++k) {
        const Peak& p = r->peaks()[k];
        std::printf("  %-28s %-9s %13.6g %10.4f %13.6g %10.4f\n", (r->name() + ":" + r->channels()[k].name).c_str(),
                    r->channels()[k].unit.c_str(), p.max, p.t_max, p.min, p.t_min);
      }
  }
  if (!out_dir.empty()) {
    for (const auto& r : recorders) std::cout << "  wrote " << r->write_csv(out_dir) << "\n";
    std::cout << "  wrote " << write_peaks_csv(out_dir, recorders) << "\n";
  }
  return 0;
}

}  // namespace trestle::app
