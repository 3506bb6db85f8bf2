// Every example deck reads, and its headline numbers match independent results.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/dof_map.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/static_solver.hpp"
#include "fryba.hpp"
#include "io/recorders.hpp"
#include "solvers/transient.hpp"
#include "test_support.hpp"

using namespace trestle;
using Catch::Matchers::WithinRel;

namespace {
Deck example(const std::string& path) { return read_deck(test::source_path(path), test::builtin()); }
}  // namespace

TEST_CASE("examples/simply-supported-beam: deflection and frequencies match closed form") {
  const Deck d = example("examples/simply-supported-beam/beam.xml");
  const DofMap map(*d.model);
  const auto s = solve_static(*d.model, map);
  // The deck's references are the closed-form values; check against them and recompute them.
  REQUIRE(d.displacement_refs.size() == 1);
  const double E = 2.0e11, I = 0.1 * 0.2 * 0.2 * 0.2 / 12, L = 10, P = 10000, m = 7850 * 0.02;
  CHECK_THAT(d.displacement_refs[0].value, WithinRel(-P * L * L * L / (48 * E * I), 1e-12));
  CHECK_THAT(dof_value(map, s.displacement, d.displacement_refs[0].node, Dof::uz),
             WithinRel(d.displacement_refs[0].value, 1e-9));

  ModalOptions o;
  o.n_modes = d.modal.n_modes;
  const auto r = solve_modal(*d.model, map, o);
  const double f1 = std::pow(std::numbers::pi / L, 2) * std::sqrt(E * I / m) / (2 * std::numbers::pi);
  REQUIRE(d.frequency_refs.size() == 2);
  CHECK_THAT(d.frequency_refs[0].value, WithinRel(f1, 1e-12));
  CHECK_THAT(d.frequency_refs[1].value, WithinRel(9 * f1, 1e-12));
  for (const auto& ref : d.frequency_refs) {
    const auto k = nth_mode_in_direction(r, ref.direction, ref.rank - 1);
    REQUIRE(k >= 0);
    CHECK_THAT(r.frequency_hz(k), WithinRel(ref.value, 1e-4));
  }
}

TEST_CASE("examples/seed-lab/lab-plate: near beam theory, as the grillage tests establish") {
  const Deck d = example("examples/seed-lab/lab-plate.xml");
  const DofMap map(*d.model);
  const auto s = solve_static(*d.model, map);
  const double E = 2.06e11, W = 0.8, t = 0.012, span = 2.8, rho = 7850;
  const double EI = E * W * t * t * t / 12;
  const double u = dof_value(map, s.displacement, d.model->node_index("@1.5,0,0"), Dof::uz);
  // A point load on a plate deflects its load point a little more than a line load across
  // the width would (local transverse bending): within 1 % of beam theory here.
  const double beam = -120.0 * span * span * span / (48 * EI);
  CHECK(u < beam);
  CHECK_THAT(u, WithinRel(beam, 1e-2));
  // First vertical frequency near the simply supported beam of the span; the 0.1 m overhangs
  // and their mass lower it slightly.
  ModalOptions o;
  o.n_modes = d.modal.n_modes;
  const auto r = solve_modal(*d.model, map, o);
  const auto k = nth_mode_in_direction(r, 2);
  const double f_ss = std::pow(std::numbers::pi / span, 2) * std::sqrt(EI / (rho * W * t)) / (2 * std::numbers::pi);
  CHECK(r.frequency_hz(k) < f_ss);
  CHECK_THAT(r.frequency_hz(k), WithinRel(f_ss, 1e-2));
}

TEST_CASE("examples/moving-force: midspan deflection against Fryba's series while the force is on the beam") {
  const Deck d = example("examples/moving-force/beam.xml");
  const DofMap map(*d.model);
  auto recorders = make_recorders(d, map, {});
  TransientSettings s;
  s.dt = d.transient.dt;
  s.n_steps = d.transient.n_steps;
  std::vector<StepObserver*> obs{recorders[0].get()};
  run_transient(*d.model, map, s, obs);
  const test::FrybaBeam beam{10.0, 2.0e11 * 0.1 * 0.2 * 0.2 * 0.2 / 12, 7850 * 0.02};
  const double v = 45.776, P = 1.0e4;
  CHECK_THAT(v / beam.critical_speed(), WithinRel(0.5, 1e-4));
  double peak = 0, peak_exact = 0;
  for (const auto& row : recorders[0]->rows()) {
    if (row[0] > 10.0 / v) break;
    peak = std::min(peak, row[1]);
    peak_exact = std::min(peak_exact, -beam.deflection(P, v, 5.0, row[0]));
  }
  CHECK_THAT(peak, WithinRel(peak_exact, 2e-3));
}
