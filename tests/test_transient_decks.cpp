// Transient decks end to end (deck -> settings -> run -> recorders) on a one-DOF oscillator
// built from a spring and a point mass, against closed-form responses; time functions;
// Rayleigh damping resolved from mode numbers.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/time_function.hpp"
#include "io/recorders.hpp"
#include "io/transient_setup.hpp"
#include "solvers/modal_solver.hpp"
#include "test_support.hpp"

using namespace trestle;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using std::numbers::pi;

namespace {

constexpr double m = 4.0, k = 1600.0;  // omega = 20 rad/s
const double omega = std::sqrt(k / m);

// A 2D node with a vertical spring and a mass; `loads` and `analysis` are inserted.
std::string oscillator(const std::string& loads, const std::string& transient) {
  return "<trestle version=\"1\">\n<model dimension=\"2\">\n<node id=\"a\"/>\n<fix node=\"a\" dofs=\"ux ry\"/>\n"
         "<spring id=\"k\" n1=\"a\" dof=\"uz\" k=\"" + test::num(k) + "\"/>\n<point_mass id=\"m\" node=\"a\" mass=\"" +
         test::num(m) + "\"/>\n" + loads + "</model>\n<analysis>" + transient + "</analysis>\n"
         "<recorders><node_history name=\"u\" node=\"a\" dofs=\"uz\"/></recorders>\n</trestle>\n";
}

// Runs the deck and returns the recorded rows (time, uz).
std::vector<std::vector<double>> run(const std::string& text) {
  const Deck d = test::deck(text);
  const DofMap map(*d.model);
  const RayleighDamping r = resolve_rayleigh(d, map);
  auto recorders = make_recorders(d, map, r);
  std::vector<StepObserver*> obs{recorders[0].get()};
  run_transient(*d.model, map, transient_settings(d, map, r), obs);
  return recorders[0]->rows();
}

}  // namespace

TEST_CASE("time functions: table, harmonic, step, ramp") {
  const auto table = table_function({0, 1, 3}, {0, 2, -2});
  CHECK((*table)(-1) == 0);
  CHECK_THAT((*table)(0.25), WithinRel(0.5, 1e-15));
  CHECK_THAT((*table)(2.0), WithinAbs(0.0, 1e-15));
  CHECK((*table)(5) == -2);
  CHECK_THROWS_AS(table_function({0, 0}, {1, 2}), std::invalid_argument);
  CHECK_THAT((*harmonic_function(3, 0.5, 0.2, 1))(0.7), WithinRel(3 * std::sin(pi * 0.7 + 0.2) + 1, 1e-15));
  CHECK((*step_function(0.5))(0.49) == 0);
  CHECK((*step_function(0.5))(0.5) == 1);
  CHECK_THAT((*ramp_function(1, 3))(2.5), WithinRel(0.75, 1e-15));
  CHECK((*ramp_function(1, 3))(4) == 1);
}

TEST_CASE("a step load on an oscillator: u = F/k (1 - cos w t)") {
  const double F = -80.0;
  const auto rows = run(oscillator("<time_function id=\"on\" type=\"step\" t0=\"0\"/>\n<nodal_load node=\"a\" fz=\"" +
                                       test::num(F) + "\" function=\"on\"/>\n",
                                   "<transient dt=\"0.0005\" duration=\"1\"/>"));
  // The force is on from t = 0 while the oscillator starts at rest (initial="rest").
  double worst = 0;
  for (const auto& r : rows) worst = std::max(worst, std::abs(r[1] - F / k * (1 - std::cos(omega * r[0]))));
  // Average acceleration: phase error (w dt)^2 / 12 per radian; 20 rad over the run.
  CHECK(worst < 1e-3 * std::abs(2 * F / k));
}

TEST_CASE("initial static equilibrium: a constant load gives no start-up transient") {
  const double F = -50.0;
  for (const char* method : {"direct", "modal"}) {
    const auto rows = run(oscillator("<nodal_load node=\"a\" fz=\"" + test::num(F) + "\"/>\n",
                                     std::string("<transient dt=\"0.001\" n_steps=\"500\" initial=\"static\" method=\"") +
                                         method + "\" n_modes=\"1\"/>"));
    for (const auto& r : rows) CHECK_THAT(r[1], WithinRel(F / k, 1e-12));
  }
}

TEST_CASE("initial static state of one load case, then the other loads act") {
  // The dead case holds the mass in equilibrium; a live step load then adds F/k (1 - cos w t).
  const double D = -30.0, F = -10.0;
  const auto rows = run(oscillator("<nodal_load node=\"a\" fz=\"" + test::num(D) + "\" case=\"dead\"/>\n"
                                   "<nodal_load node=\"a\" fz=\"" + test::num(F) + "\" case=\"live\"/>\n",
                                   "<transient dt=\"0.0005\" duration=\"0.5\" initial=\"static\" initial_case=\"dead\"/>"));
  CHECK_THAT(rows.front()[1], WithinRel(D / k, 1e-12));
  double worst = 0;
  for (const auto& r : rows) worst = std::max(worst, std::abs(r[1] - (D / k + F / k * (1 - std::cos(omega * r[0])))));
  CHECK(worst < 1e-3 * std::abs(F / k));
}

TEST_CASE("a given initial displacement: free vibration u0 cos w t") {
  const double u0 = 0.01;
  const auto rows = run(oscillator("", "<transient dt=\"0.0005\" duration=\"1\">"
                                       "<initial_displacement node=\"a\" dof=\"uz\" value=\"0.01\"/></transient>"));
  double worst = 0;
  for (const auto& r : rows) worst = std::max(worst, std::abs(r[1] - u0 * std::cos(omega * r[0])));
  CHECK(worst < 1e-3 * u0);
}

TEST_CASE("Rayleigh damping from two mode numbers gives the ratio at those modes") {
  std::string beam = "<material id=\"s\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/><section id=\"r\" A=\"0.02\" Iy=\"6.7e-5\"/>\n";
  for (int i = 0; i <= 10; ++i) beam += "<node id=\"" + std::to_string(i) + "\" x=\"" + std::to_string(i) + "\"/>\n";
  for (int i = 0; i < 10; ++i)
    beam += "<beam2d id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) + "\" n2=\"" + std::to_string(i + 1) +
            "\" material=\"s\" section=\"r\"/>\n";
  beam += "<fix node=\"0\" dofs=\"ux uz\"/><fix node=\"10\" dofs=\"uz\"/>\n";
  const Deck d = test::deck("<trestle version=\"1\"><model dimension=\"2\">" + beam +
                            "</model><analysis><transient dt=\"0.001\" n_steps=\"1\"/>"
                            "<rayleigh zeta=\"0.04\" mode1=\"1\" mode2=\"3\"/></analysis></trestle>");
  const DofMap map(*d.model);
  const RayleighDamping r = resolve_rayleigh(d, map);
  ModalOptions o;
  o.n_modes = 3;
  const ModalResult modes = solve_modal(*d.model, map, o);
  CHECK_THAT(r.ratio(std::sqrt(modes.omega_squared[0])), WithinRel(0.04, 1e-12));
  CHECK_THAT(r.ratio(std::sqrt(modes.omega_squared[2])), WithinRel(0.04, 1e-12));
}

TEST_CASE("transient deck errors name the place") {
  CHECK_THROWS_WITH(test::deck(oscillator("", "<transient dt=\"0.001\"/>")),
                    Catch::Matchers::Contains("needs duration or n_steps"));
  CHECK_THROWS_WITH(test::deck(oscillator("", "<transient dt=\"0.001\" n_steps=\"5\" initial=\"static\" initial_case=\"x\"/>")),
                    Catch::Matchers::Contains("no nodal_load has case 'x'"));
  CHECK_THROWS_WITH(test::deck(oscillator("", "<transient dt=\"1e-9\" duration=\"10\"/>")),
                    Catch::Matchers::Contains("asks for 1e+10 steps") && Catch::Matchers::Contains("the limit is 1e+09 steps"));
  CHECK_THROWS_WITH(test::deck(oscillator("<nodal_load node=\"a\" fz=\"1\" function=\"nope\"/>\n", "")),
                    Catch::Matchers::Contains("no time function with id 'nope'"));
}

TEST_CASE("modal method: initial static state plus a given displacement, and all modes equal direct") {
  // A 2D beam of 6 elements under a constant load, starting in static equilibrium with an
  // extra initial displacement. With every mode, modal superposition is the direct method.
  std::string model = "<material id=\"s\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/><section id=\"r\" A=\"0.02\" Iy=\"6.7e-5\"/>\n";
  for (int i = 0; i <= 6; ++i) model += "<node id=\"" + std::to_string(i) + "\" x=\"" + std::to_string(i) + "\"/>\n";
  for (int i = 0; i < 6; ++i)
    model += "<beam2d id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) + "\" n2=\"" + std::to_string(i + 1) +
             "\" material=\"s\" section=\"r\"/>\n";
  model += "<fix node=\"0\" dofs=\"ux uz\"/><fix node=\"6\" dofs=\"uz\"/><nodal_load node=\"2\" fz=\"-5e4\"/>\n";
  auto deck = [&](const std::string& method) {
    return "<trestle version=\"1\"><model dimension=\"2\">" + model +
           "</model><analysis><transient dt=\"0.0005\" n_steps=\"400\" initial=\"static\" method=\"" + method +
           "\" n_modes=\"18\"><initial_displacement node=\"3\" dof=\"uz\" value=\"-0.002\"/></transient></analysis>"
           "<recorders><node_history name=\"u\" node=\"3\" dofs=\"uz\"/></recorders></trestle>";
  };
  // 6 elements, 2D: 21 DOFs less 3 fixed = 18 free; 18 modes are all of them.
  const auto direct = run(deck("direct")), modal = run(deck("modal"));
  REQUIRE(direct.size() == modal.size());
  double worst = 0, peak = 0;
  for (std::size_t i = 0; i < direct.size(); ++i) {
    worst = std::max(worst, std::abs(direct[i][1] - modal[i][1]));
    peak = std::max(peak, std::abs(direct[i][1]));
  }
  CHECK(worst <= 1e-9 * peak);
}

TEST_CASE("modal damping: a mode's given ratio sets its free decay") {
  const double zeta = 0.05, u0 = 0.01, wd = omega * std::sqrt(1 - zeta * zeta);
  const auto rows = run(oscillator("", "<transient dt=\"0.0002\" duration=\"1\" method=\"modal\" n_modes=\"1\">"
                                       "<initial_displacement node=\"a\" dof=\"uz\" value=\"0.01\"/></transient>"
                                       "<modal_damping mode=\"1\" zeta=\"0.05\"/>"));
  double worst = 0;
  for (const auto& r : rows)
    worst = std::max(worst, std::abs(r[1] - u0 * std::exp(-zeta * omega * r[0]) *
                                                (std::cos(wd * r[0]) + zeta * omega / wd * std::sin(wd * r[0]))));
  CHECK(worst < 1e-4 * u0);
  CHECK_THROWS_WITH(run(oscillator("", "<transient dt=\"0.001\" n_steps=\"2\" method=\"modal\" n_modes=\"1\"/>"
                                       "<modal_damping mode=\"2\" zeta=\"0.05\"/>")),
                    Catch::Matchers::Contains("modal damping is given for mode 2"));
}
