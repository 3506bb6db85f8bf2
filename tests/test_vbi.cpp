// The vehicle-bridge plugin against independent results: static wheel loads, a parked
// vehicle, the moving-force template against the kernel's moving force, stiff vehicles
// against the moving mass, iterative against monolithic coupling, convergence in dt, a wheel
// thrown by a bump, and reproducible roughness.
#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <thread>

#include "core/assembly.hpp"
#include "core/interrupt.hpp"
#include "io/recorders.hpp"
#include "io/transient_setup.hpp"
#include "io/run_file_names.hpp"
#include "io/static_arrangements.hpp"
#include "plugins/vbi/deck_passage.hpp"
#include "plugins/vbi/static_vehicles.hpp"
#include "plugins/vbi/time_step_check.hpp"
#include "plugins/vbi/vbi_results.hpp"
#include "solvers/cholmod_factor.hpp"
#include "solvers/static_solver.hpp"
#include "test_support_vbi.hpp"

using namespace trestle;
using namespace trestle::vbi;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

const Registries& registries() { return test::with_vbi(); }

Deck vbi_deck(const std::string& text) { return read_deck_text("vbi.xml", text, registries()); }

// A 2D simply supported 10 m beam of 20 elements (nodes 0..20) with `model` and `analysis` inserted.
std::string beam(const std::string& model, const std::string& analysis, const std::string& recorders = "") {
  std::string s = "<trestle version=\"1\"><model dimension=\"2\">\n"
                  "<material id=\"steel\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/>\n"
                  "<section id=\"rect\" A=\"0.02\" Iy=\"6.666666666666667e-05\"/>\n";
  for (int i = 0; i <= 20; ++i) s += "<node id=\"" + std::to_string(i) + "\" x=\"" + test::num(0.5 * i) + "\"/>\n";
  for (int i = 0; i < 20; ++i)
    s += "<beam2d id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) + "\" n2=\"" + std::to_string(i + 1) +
         "\" material=\"steel\" section=\"rect\"/>\n";
  s += "<fix node=\"0\" dofs=\"ux uz\"/><fix node=\"20\" dofs=\"uz\"/>\n" + model + "</model>\n<analysis>" + analysis +
       "</analysis>\n<recorders><node_history name=\"mid\" node=\"10\" dofs=\"uz\"/>" + recorders + "</recorders></trestle>\n";
  return s;
}

const std::string half_car =
    "<half_car id=\"hc\" body_mass=\"800\" pitch_inertia=\"900\">\n"
    "<axle x=\"1.2\" ks=\"6e4\" cs=\"2e3\" wheel_mass=\"60\" kt=\"4e5\" ct=\"500\"/>\n"
    "<axle x=\"-1.8\" ks=\"8e4\" cs=\"2e3\" wheel_mass=\"70\" kt=\"4e5\" ct=\"500\"/></half_car>\n";

struct Result {
  std::vector<std::vector<double>> mid;              // bridge midspan rows (t, uz)
  std::vector<std::vector<double>> forces, vehicle;  // contact forces, first vehicle's history
  CoupledStats stats;
  std::vector<Contact> contacts;
};

Result run(const Deck& d) {
  const DofMap map(*d.model);
  const RayleighDamping r = resolve_rayleigh(d, map);
  auto recs = make_recorders(d, map, r);
  auto hist = make_run_histories(*d.model->find_extension<VbiProblem>());
  std::vector<StepObserver*> bo{recs[0].get()};
  std::vector<VbiObserver*> vo;
  for (auto& h : hist) vo.push_back(h.get());
  CoupledRun run(*d.model, map, *d.model->find_extension<VbiProblem>(), transient_settings(d, map, r));
  Result out;
  out.stats = run.run(bo, vo);
  out.mid = recs[0]->rows();
  out.forces = hist[0]->history().rows();
  if (hist.size() > 2) out.vehicle = hist[1]->history().rows();
  out.contacts = run.contacts();
  return out;
}

double max_abs_difference(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 1; j < a[i].size(); ++j) worst = std::max(worst, std::abs(a[i][j] - b[i][j]));
  return worst;
}

// Replaces the one occurrence of `what` in `text`.
void replace(std::string& text, const std::string& what, const std::string& with) {
  const auto at = text.find(what);
  REQUIRE(at != std::string::npos);
  text.replace(at, what.size(), with);
}

double max_abs(const std::vector<std::vector<double>>& a) {
  double m = 0;
  for (const auto& r : a)
    for (std::size_t j = 1; j < r.size(); ++j) m = std::max(m, std::abs(r[j]));
  return m;
}

}  // namespace

TEST_CASE("static wheel loads are the weight shares") {
  SECTION("the seed's lab vehicle: four equal shares of 45.24 kg") {
    const Deck d = vbi_deck("<trestle version=\"1\"><model><include file=\"" +
                            test::source_path("examples/vehicles/seed-lab-vehicle.xml") + "\"/></model></trestle>");
    const auto& v = *d.model->find_extension<VbiProblem>()->vehicle_types.at("seed-lab-vehicle");
    CHECK_THAT(v.total_mass(), WithinRel(45.24, 1e-12));
    for (std::size_t k = 0; k < 4; ++k) CHECK_THAT(v.static_load(k), WithinRel(45.24 * 9.81 / 4, 1e-12));
  }
  SECTION("a three-axle truck (statically indeterminate): loads balance weight and moment") {
    const Deck d = vbi_deck(
        "<trestle version=\"1\"><model><truck id=\"t\" body_mass=\"20000\" pitch_inertia=\"1e5\" roll_inertia=\"2e4\">"
        "<axle x=\"3.5\" track=\"2\" ks=\"4e5\" wheel_mass=\"600\" kt=\"1.5e6\"/>"
        "<axle x=\"-1.5\" track=\"2\" ks=\"1e6\" wheel_mass=\"1000\" kt=\"3e6\"/>"
        "<axle x=\"-2.8\" track=\"2\" ks=\"1e6\" wheel_mass=\"1000\" kt=\"3e6\"/></truck></model></trestle>");
    const auto& v = *d.model->find_extension<VbiProblem>()->vehicle_types.at("t");
    double sum = 0, moment = 0, body_moment = 0;
    for (std::size_t k = 0; k < v.n_wheels(); ++k) {
      sum += v.static_load(k);
      moment += v.static_load(k) * v.wheel(k).x;
      body_moment += v.wheel(k).mass * 9.81 * v.wheel(k).x;  // wheel weights act at the wheels
    }
    CHECK_THAT(sum, WithinRel(v.total_mass() * 9.81, 1e-12));
    CHECK_THAT(moment, WithinAbs(body_moment, 1e-6 * sum));
    CHECK_THAT(v.static_load(0), WithinRel(v.static_load(1), 1e-12));  // left = right
  }
}

TEST_CASE("a parked vehicle: contact forces equal the axle loads and the deck deflection the static one") {
  const Deck d = vbi_deck(beam(half_car + "<vehicle id=\"car\" type=\"hc\" from=\"0\" to=\"20\" speed=\"0\" start=\"4.6\"/>\n",
                               "<transient dt=\"0.002\" n_steps=\"300\"/><vbi initial=\"static\"/>"));
  const Result r = run(d);
  // Axle loads by the lever rule: the body's 800 kg splits 1.8 : 1.2 between the axles at +1.2
  // and -1.8 m, and each axle adds its wheel.
  const double g = 9.81, W1 = (800 * 1.8 / 3.0 + 60) * g, W2 = (800 * 1.2 / 3.0 + 70) * g;
  CHECK_THAT(r.contacts[0].W, WithinRel(W1, 1e-12));
  CHECK_THAT(r.contacts[1].W, WithinRel(W2, 1e-12));
  for (const auto& row : r.forces) {
    CHECK_THAT(row[1], WithinRel(W1, 1e-9));
    CHECK_THAT(row[2], WithinRel(W2, 1e-9));
  }
  // Midspan deflection of the simply supported 10 m beam under point loads at 5.8 and 2.8 m
  // (Euler-Bernoulli; Hermite elements with consistent loads are exact at the nodes):
  //   load P at a, b = L - a:  w(x) = P b x (L^2 - b^2 - x^2) / (6 L EI) for x <= a,
  //                            w(x) = P a (L - x) (2 L x - x^2 - a^2) / (6 L EI) for x >= a.
  const double L = 10, EI = 2e11 * 6.666666666666667e-05, x = 5;
  const double front = W1 * (L - 5.8) * x * (L * L - 4.2 * 4.2 - x * x) / (6 * L * EI);
  const double rear = W2 * 2.8 * (L - x) * (2 * L * x - x * x - 2.8 * 2.8) / (6 * L * EI);
  for (const auto& row : r.mid) CHECK_THAT(row[1], WithinRel(-(front + rear), 1e-9));
}

TEST_CASE("the moving-force vehicle reproduces the kernel's moving force exactly") {
  const std::string analysis = "<transient dt=\"0.001\" duration=\"0.6\"/><rayleigh zeta=\"0.02\" f1=\"4\" f2=\"40\"/>";
  const Deck kernel = vbi_deck(beam("<moving_load id=\"m\" from=\"0\" to=\"20\" speed=\"25\" start=\"-1\">"
                                    "<axle offset=\"0\" force=\"1e4\"/><axle offset=\"-3\" force=\"2e4\"/></moving_load>\n",
                                    analysis));
  const DofMap map(*kernel.model);
  const RayleighDamping rd = resolve_rayleigh(kernel, map);
  auto recs = make_recorders(kernel, map, rd);
  std::vector<StepObserver*> obs{recs[0].get()};
  run_transient(*kernel.model, map, transient_settings(kernel, map, rd), obs);
  for (const char* coupling : {"iterative", "monolithic"}) {
    const Deck vbi = vbi_deck(beam("<moving_force id=\"mf\"><axle x=\"0\" force=\"1e4\"/><axle x=\"-3\" force=\"2e4\"/></moving_force>\n"
                                   "<vehicle id=\"v\" type=\"mf\" from=\"0\" to=\"20\" speed=\"25\" start=\"-1\"/>\n",
                                   analysis + "<vbi coupling=\"" + coupling + "\"/>"));
    INFO(coupling);
    CHECK(max_abs_difference(run(vbi).mid, recs[0]->rows()) <= 1e-12 * max_abs(recs[0]->rows()));
  }
}

TEST_CASE("a moving-mass vehicle matches the kernel's moving mass, and stiff vehicles tend to it") {
  // Monolithic coupling: a mass heavier than the beam's modal mass makes the iteration on the
  // contact forces diverge (the added-mass effect of partitioned schemes). Both moving-mass
  // models include the convective accelerations of the moving point (2 v dw'/dt + v^2 w''),
  // which a wheel on a stiff tyre feels since it follows the deflected deck.
  const std::string analysis = "<transient dt=\"0.001\" duration=\"5\"/><vbi coupling=\"monolithic\"/>";
  const std::string lane = "from=\"0\" to=\"20\" speed=\"2\" start=\"0\"";
  const Deck kernel = vbi_deck(beam("<moving_load id=\"m\" " + lane + " mass=\"2000\"/>\n", analysis));
  const DofMap map(*kernel.model);
  auto recs = make_recorders(kernel, map, {});
  std::vector<StepObserver*> obs{recs[0].get()};
  run_transient(*kernel.model, map, transient_settings(kernel, map, {}), obs);
  const auto& reference = recs[0]->rows();

  const Deck mass = vbi_deck(beam("<moving_mass id=\"mm\"><axle mass=\"2000\"/></moving_mass>\n<vehicle id=\"v\" type=\"mm\" " +
                                  lane + "/>\n", analysis));
  CHECK(max_abs_difference(run(mass).mid, reference) <= 1e-9 * max_abs(reference));

  // A quarter car of the same total mass with ever stiffer springs and a light wheel; its own
  // vibration, far above what the step resolves, is damped critically so that the trapezoidal
  // rule does not keep it ringing. At 2 m/s it converges to the moving mass.
  std::vector<double> against_mass;
  for (double k : {1e7, 1e8, 1e9, 1e10}) {
    const std::string c = test::num(2 * std::sqrt(k * 10));
    const Deck car = vbi_deck(beam("<quarter_car id=\"q\" body_mass=\"1990\" wheel_mass=\"10\" ks=\"" + test::num(k) +
                                   "\" cs=\"" + c + "\" kt=\"" + test::num(k) + "\" ct=\"" + c + "\"/>\n<vehicle id=\"v\" type=\"q\" " +
                                   lane + "/>\n", analysis));
    against_mass.push_back(max_abs_difference(run(car).mid, reference) / max_abs(reference));
  }
  INFO("differences from the moving mass " << against_mass[0] << " " << against_mass[1] << " " << against_mass[2] << " "
                                           << against_mass[3]);
  for (std::size_t i = 1; i < against_mass.size(); ++i) CHECK(against_mass[i] < against_mass[i - 1]);
  CHECK(against_mass.back() < 1e-3);
}

TEST_CASE("at 20 m/s a stiff car follows the moving mass until its wheel leaves the deck") {
  // Near the exit the rebounding beam would pull on a moving mass (a bilateral contact); a
  // tyre cannot pull, so the stiff car's wheel lifts off there, and the two part ways.
  const std::string analysis = "<transient dt=\"0.0005\" duration=\"0.5\"/><vbi coupling=\"monolithic\"/>";
  const std::string lane = "from=\"0\" to=\"20\" speed=\"20\" start=\"0\"";
  const Result mass = run(vbi_deck(beam("<moving_mass id=\"mm\"><axle mass=\"2000\"/></moving_mass>\n<vehicle id=\"v\" type=\"mm\" " +
                                        lane + "/>\n", analysis)));
  const std::string c = test::num(2 * std::sqrt(1e10 * 10));
  const Result car = run(vbi_deck(beam("<quarter_car id=\"q\" body_mass=\"1990\" wheel_mass=\"10\" ks=\"1e10\" cs=\"" + c +
                                       "\" kt=\"1e10\" ct=\"" + c + "\"/>\n<vehicle id=\"v\" type=\"q\" " + lane + "/>\n",
                                       analysis)));
  REQUIRE(car.contacts[0].lift_offs >= 1);
  std::size_t lift = 0;
  while (lift < car.forces.size() && car.forces[lift][1] > 0) ++lift;
  double min_mass_force = 1e30;
  for (std::size_t i = lift; i < mass.forces.size(); ++i) min_mass_force = std::min(min_mass_force, mass.forces[i][1]);
  CHECK(min_mass_force < 0);  // the moving mass does pull where the wheel left
  double worst = 0;
  for (std::size_t i = 0; i < lift; ++i) worst = std::max(worst, std::abs(car.mid[i][1] - mass.mid[i][1]));
  INFO("lift-off at t = " << car.forces[lift][0] << " s; difference before it " << worst / max_abs(mass.mid));
  CHECK(worst < 1e-3 * max_abs(mass.mid));
}

// Every recorded response of a run, channel by channel: the deck's recorders, the contact
// forces and the vehicles' histories (DOFs, their accelerations and the body sensors).
struct Channel {
  std::string name;
  std::vector<double> values;
};

std::vector<Channel> all_channels(const Deck& d) {
  const DofMap map(*d.model);
  const RayleighDamping rd = resolve_rayleigh(d, map);
  auto recs = make_recorders(d, map, rd);
  const auto& prob = *d.model->find_extension<VbiProblem>();
  auto hist = make_run_histories(prob);
  std::vector<StepObserver*> bo;
  for (auto& r : recs) bo.push_back(r.get());
  std::vector<VbiObserver*> vo;
  for (auto& h : hist) vo.push_back(h.get());
  CoupledRun run(*d.model, map, prob, transient_settings(d, map, rd));
  run.run(bo, vo);
  std::vector<Channel> out;
  auto add = [&](const HistoryRecorder& h) {
    for (std::size_t c = 0; c < h.channels().size(); ++c) {
      Channel ch{h.name() + ":" + h.channels()[c].name, {}};
      for (const auto& row : h.rows()) ch.values.push_back(row[c + 1]);
      out.push_back(std::move(ch));
    }
  };
  for (auto& r : recs) add(*r);
  for (auto& h : hist)
    if (h->history().name() != "iterations") add(h->history());
  return out;
}

// Each channel of `a` within `tolerance` of `b`'s peak of that channel.
void check_channels_agree(const std::vector<Channel>& a, const std::vector<Channel>& b, double tolerance) {
  REQUIRE(a.size() == b.size());
  for (std::size_t c = 0; c < a.size(); ++c) {
    REQUIRE(a[c].values.size() == b[c].values.size());
    double peak = 0, diff = 0;
    for (std::size_t i = 0; i < a[c].values.size(); ++i) {
      peak = std::max(peak, std::abs(b[c].values[i]));
      diff = std::max(diff, std::abs(a[c].values[i] - b[c].values[i]));
    }
    INFO(a[c].name << ": peak " << peak << ", largest difference " << diff);
    CHECK(peak > 0);
    CHECK(diff <= tolerance * peak);
  }
}

TEST_CASE("iterative and monolithic coupling agree on the lab crossing with a rough road, in every response") {
  // The shipped deck at its tolerance, the whole crossing, on a road whose two tracks differ so
  // that the body rolls; each channel is compared against its own peak.
  auto deck = [](const std::string& coupling) {
    std::ifstream in(test::source_path("examples/seed-lab/lab-crossing.xml"));
    std::string text((std::istreambuf_iterator<char>(in)), {});
    replace(text, "<road id=\"floor\" type=\"smooth\"/>",
            "<road id=\"floor\" type=\"iso8608\" class=\"C\" seed=\"7\" tracks=\"independent\"/>");
    replace(text, "coupling=\"iterative\"", "coupling=\"" + coupling + "\"");
    return read_deck_text(test::source_path("examples/seed-lab/lab-crossing.xml"), text, registries());
  };
  const auto it = all_channels(deck("iterative")), mono = all_channels(deck("monolithic"));
  CHECK(it.size() == 2 + 4 + 2 * 7 + 3 + 1);  // midspan u and a, four wheels, seven DOFs and their accelerations, three sensors, cg_x
  check_channels_agree(it, mono, 1e-6);
}

// Iterations after a step's first bridge solve update the bridge by superposing its kept unit
// responses; an independent check is that every committed state satisfies the bridge's own
// equation of motion, M a + C v + K u = f, with the contact forces that acted (Newmark).
struct BridgeBalance : VbiObserver {
  SparseMatrix K, M, C;
  double worst = 0;
  long steps = 0;
  void observe(const CoupledRun& run) override {
    const DynamicState& s = run.bridge_state();
    if (s.t == 0) return;
    const Eigen::VectorXd Ma = M * s.a, Cv = C * s.v, Ku = K * s.u;
    const double scale = std::max({Ma.lpNorm<Eigen::Infinity>(), Cv.lpNorm<Eigen::Infinity>(),
                                   Ku.lpNorm<Eigen::Infinity>(), s.f.lpNorm<Eigen::Infinity>()});
    if (scale > 0) worst = std::max(worst, (Ma + Cv + Ku - s.f).lpNorm<Eigen::Infinity>() / scale);
    ++steps;
  }
};

TEST_CASE("every iterative step leaves the bridge in balance with the contact forces that acted") {
  std::ifstream in(test::source_path("examples/seed-lab/lab-crossing.xml"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  replace(text, "<road id=\"floor\" type=\"smooth\"/>", "<road id=\"floor\" type=\"iso8608\" class=\"C\" seed=\"7\"/>");
  replace(text, "duration=\"4.5\"", "duration=\"1.5\"");
  const Deck d = read_deck_text(test::source_path("examples/seed-lab/lab-crossing.xml"), text, registries());
  const DofMap map(*d.model);
  const RayleighDamping rd = resolve_rayleigh(d, map);
  const TransientSettings settings = transient_settings(d, map, rd);
  REQUIRE(settings.integrator.alpha_f == 0);
  REQUIRE(settings.integrator.alpha_m == 0);
  CoupledRun run(*d.model, map, *d.model->find_extension<VbiProblem>(), settings);
  const EquationSubset& eqs = run.bridge_equations();
  BridgeBalance balance;
  balance.K = eqs.restrict(assemble(*d.model, map, MatrixKind::stiffness));
  balance.M = eqs.restrict(assemble(*d.model, map, MatrixKind::mass));
  balance.C = eqs.restrict(assemble(*d.model, map, MatrixKind::damping));
  balance.C += rd.alpha * balance.M + rd.beta * balance.K;
  std::vector<VbiObserver*> observers{&balance};
  const CoupledStats stats = run.run({}, observers);
  REQUIRE(stats.total_iterations > 2 * stats.steps);  // most steps iterate past their first solve
  CHECK(stats.bridge_solves < stats.total_iterations / 2);  // those iterations superposed, not solved
  CHECK(balance.steps == stats.steps);
  // Round-off in the Newmark updates of u and v grows with the steps: 4e-12 after 1.2 s, the
  // same as with a fresh bridge solve each iteration. An error in the superposition would
  // show at the iteration's tolerance, 1e-9.
  INFO("worst relative imbalance " << balance.worst);
  CHECK(balance.worst < 1e-10);
}

TEST_CASE("three vehicles on a grillage, a convoy and opposite directions, agree under both couplings") {
  // The library's 3-axle truck and tractor with semi-trailer in opposite directions on two
  // lanes, a half car following the truck, on a rough road whose tracks differ: wheels between
  // the grillage's lines, several vehicles with DOFs on the deck together. Every channel of
  // either coupling against its own peak.
  auto vehicle_type = [](const std::string& file, const std::string& tag) {
    std::ifstream in(test::source_path("examples/vehicles/" + file));
    std::string text((std::istreambuf_iterator<char>(in)), {});
    return text.substr(text.find("<" + tag), text.find("</fragment>") - text.find("<" + tag));
  };
  auto deck = [&](const std::string& coupling) {
    return vbi_deck(
        "<trestle version=\"1\"><model>\n<material id=\"c\" E=\"3.45e10\" nu=\"0.2\" density=\"2500\"/>\n"
        "<section id=\"girder\" A=\"0.6\" Iy=\"0.2\" Iz=\"0.05\" J=\"0.02\"/>\n"
        "<section id=\"slab\" A=\"0.05\" Iy=\"1e-4\" Iz=\"0.01\" J=\"2e-4\"/>\n"
        "<grillage id=\"deck\" length=\"30\" width=\"10\" n_lines=\"5\" n_div=\"30\" material=\"c\" "
        "longitudinal_section=\"girder\" transverse_section=\"slab\"><support x=\"0\" type=\"pin\"/>"
        "<support x=\"30\" type=\"roller\"/></grillage>\n" +
        vehicle_type("three-axle-truck.xml", "truck") + vehicle_type("five-axle-tractor-semitrailer.xml", "tractor_semitrailer") +
        half_car +
        "<road id=\"r\" type=\"iso8608\" class=\"B\" seed=\"11\" tracks=\"independent\"/>\n"
        "<vehicle id=\"truck\" type=\"three-axle-truck\" grillage=\"deck\" offset=\"-1.6\" speed=\"20\" start=\"-1\" road=\"r\"/>\n"
        "<vehicle id=\"car\" type=\"hc\" grillage=\"deck\" offset=\"-1.6\" speed=\"20\" start=\"-12\" road=\"r\"/>\n"
        "<vehicle id=\"semi\" type=\"five-axle-tractor-semitrailer\" grillage=\"deck\" offset=\"1.7\" speed=\"15\" "
        "start=\"-1\" direction=\"backward\" road=\"r\"><sensor name=\"hitch_tractor\" x=\"-2.204615\"/>"
        "<sensor name=\"hitch_trailer\" x=\"-2.204615\" body=\"trailer\"/><sensor name=\"rear\" x=\"-13\" body=\"trailer\"/>"
        "</vehicle>\n"
        "</model><analysis><transient dt=\"0.002\" duration=\"1.5\"/><rayleigh zeta=\"0.02\" mode1=\"1\" mode2=\"3\"/>"
        "<vbi coupling=\"" + coupling + "\" tolerance=\"1e-10\"/></analysis>"
        "<recorders><node_history name=\"mid\" node=\"@15,-2.5,0\" dofs=\"uz\"/>"
        "<node_history name=\"mid_acc\" node=\"@15,2.5,0\" dofs=\"uz\" quantity=\"acceleration\"/></recorders></trestle>");
  };
  const auto it = all_channels(deck("iterative")), mono = all_channels(deck("monolithic"));
  // Two deck recorders; 18 wheels; per vehicle its DOFs and their accelerations, its sensors and cg_x.
  CHECK(it.size() == 2 + (6 + 2 + 10) + 2 * (3 + 6) + 1 + 1 + 2 * (2 + 2) + 1 + 1 + 2 * (5 + 10) + 3 + 1);
  check_channels_agree(it, mono, 1e-6);
  // The hinge: a sensor at the fifth wheel reads the same on either body.
  auto channel = [&](const std::string& name) {
    for (const Channel& c : it)
      if (c.name == name) return c.values;
    FAIL("no channel " << name);
    return std::vector<double>{};
  };
  const auto tractor = channel("vehicle_semi:hitch_tractor_az"), trailer = channel("vehicle_semi:hitch_trailer_az"),
             rear = channel("vehicle_semi:rear_az");
  double peak = 0, diff = 0, rear_diff = 0;
  for (std::size_t i = 0; i < tractor.size(); ++i) {
    peak = std::max(peak, std::abs(tractor[i]));
    diff = std::max(diff, std::abs(trailer[i] - tractor[i]));
    rear_diff = std::max(rear_diff, std::abs(rear[i] - tractor[i]));
  }
  CHECK(peak > 0);
  CHECK(diff <= 1e-12 * peak);
  CHECK(rear_diff > 0.1 * peak);
}

TEST_CASE("examples/seed-lab/lab-crossing: the midspan deflection peak against the paper's measurement") {
  // The paper's Table 4 at 1.0 m/s: 8.437 mm measured. examples/seed-lab/README.md quotes
  // Trestle's peaks to the digits given there (8.455 mm, 0.2 % above the measurement; 2.10 and
  // 0.78 m/s^2), the static crawl's 8.17 mm and the DAF 1.035: they must stay true.
  const Deck d = read_deck(test::source_path("examples/seed-lab/lab-crossing.xml"), registries());
  const auto channels = all_channels(d);
  auto peak_of = [&](const std::string& name) {
    for (const Channel& c : channels)
      if (c.name == name) {
        double m = 0;
        for (double v : c.values) m = std::max(m, std::abs(v));
        return m;
      }
    FAIL("no channel " << name);
    return 0.0;
  };
  const double deflection = peak_of("midspan:plate.3.16_uz");
  CHECK(std::abs(deflection / 8.437e-3 - 1) < 0.0025);
  CHECK(std::abs(deflection - 8.455e-3) <= 0.0005e-3);
  CHECK(std::abs(peak_of("midspan_acc:plate.3.16_uz") - 2.10) <= 0.005);
  CHECK(std::abs(peak_of("vehicle_car:body_az") - 0.78) <= 0.005);
  const DofMap map(*d.model);
  const auto static_peak = crawl_static_peaks(*d.model, map, *d.model->find_extension<VbiProblem>(),
                                              transient_settings(d, map, {}),
                                              {map.equation(d.model->node_index("@1.5,0,0"), Dof::uz)});
  CHECK(std::abs(-static_peak[0] - 8.17e-3) <= 0.005e-3);
  CHECK(std::abs(deflection / -static_peak[0] - 1.035) <= 0.0005);
}

TEST_CASE("both couplings converge at second order in dt") {
  for (const char* coupling : {"iterative", "monolithic"}) {
    // Second order shows where the motion is smooth and every excited mode is resolved. A load
    // crossing a node has a kink in time (its share moves to the next element's shape
    // functions), and a moving point load excites high beam modes that no step resolves and the
    // trapezoidal rule does not damp; either lowers the observed order of any FE moving-load
    // run (about 1.5 for the kernel's moving force). So the vehicle starts in static
    // equilibrium on the beam, its axles roll inside one element each (5.05 -> 5.45 m,
    // 2.05 -> 2.45 m), and Rayleigh damping quiets the high modes (with it the kernel's moving
    // force shows ratios 3.9 and 4.1).
    std::vector<std::vector<double>> runs;
    for (int refine : {1, 2, 4, 8}) {
      const double dt = 0.002 / refine;
      const Deck d = vbi_deck(beam(half_car + "<vehicle id=\"car\" type=\"hc\" from=\"0\" to=\"20\" speed=\"1\" start=\"3.85\"/>\n",
                                   "<transient dt=\"" + test::num(dt) + "\" duration=\"0.4\"/><rayleigh zeta=\"0.02\" f1=\"4\" f2=\"40\"/>"
                                   "<vbi initial=\"static\" coupling=\"" +
                                       std::string(coupling) + "\" tolerance=\"1e-12\"/>"));
      std::vector<double> u;
      const auto rows = run(d).mid;
      for (std::size_t i = 0; i < rows.size(); i += static_cast<std::size_t>(refine)) u.push_back(rows[i][1]);
      runs.push_back(u);
    }
    auto difference = [&](std::size_t a, std::size_t b) {
      double worst = 0;
      for (std::size_t i = 0; i < runs[a].size(); ++i) worst = std::max(worst, std::abs(runs[a][i] - runs[b][i]));
      return worst;
    };
    const double r1 = difference(0, 1) / difference(1, 2), r2 = difference(1, 2) / difference(2, 3);
    INFO(coupling << ": error ratios " << r1 << ", " << r2 << "; differences " << difference(0, 1) << " " << difference(1, 2) << " " << difference(2, 3) << " of " << runs[3].back());
    CHECK_THAT(r1, WithinAbs(4.0, 0.5));
    CHECK_THAT(r2, WithinAbs(4.0, 0.5));
  }
}

// The energy of a one-wheel vehicle on an undamped tyre, step by step. With the trapezoidal
// rule (Newmark 1/4, 1/2) a linear vehicle's discrete energy obeys, exactly,
//   H(n+1) - H(n) = (P(n) + P(n+1))/2 (zc(n+1) - zc(n)) - D(n),
//   H = v'Mv/2 + u'Kv u/2 + W uw + P^2/(2 kt),  D(n) = dt/4 (v(n) + v(n+1))' C (v(n) + v(n+1)),
// with u measured from static equilibrium, Kv the suspension alone, W the static wheel load and
// zc the contact point's elevation (deck plus road): the work of the contact, less what the
// dampers take. It holds wherever the wheel is in contact, or in the air, at both ends of a
// step; a step in which the wheel lands or leaves breaks it by the energy that the switch makes.
struct WheelEnergy : VbiObserver {
  double dt = 0;
  double H0 = 0, zc0 = 0, P0 = 0;
  Eigen::VectorXd v0;
  bool first = true;
  double worst_smooth = 0, largest = 0;
  int switches = 0, switches_beyond_bound = 0;
  void observe(const CoupledRun& run) override {
    const VehicleModel& vm = *run.problem().vehicles[0].model;
    const Contact& c = run.contacts()[0];
    const DynamicState& s = run.vehicle_state(0);
    const DynamicState& b = run.bridge_state();
    double zc = c.road;
    for (std::size_t i = 0; i < c.eq.size(); ++i) zc += c.shape[i] * b.u[c.eq[i]];
    const double P = c.force;
    const double H = 0.5 * s.v.dot(vm.M() * s.v) + 0.5 * s.u.dot(vm.K() * s.u) + c.W * s.u[c.dof] + P * P / (2 * c.kt);
    largest = std::max(largest, std::abs(H));
    if (!first) {
      const Eigen::VectorXd vs = v0 + s.v;
      const double imbalance = H - H0 - 0.5 * (P0 + P) * (zc - zc0) + dt / 4 * vs.dot(vm.C() * vs);
      if ((P0 > 0) == (P > 0)) {
        worst_smooth = std::max(worst_smooth, std::abs(imbalance));
      } else {
        // Within the step the force reached zero part-way, which the trapezoid does not see:
        // an error of the order of the tyre's energy at the step's one loaded end.
        ++switches;
        const double P_end = std::max(P0, P);
        if (std::abs(imbalance) > P_end * P_end / (2 * c.kt)) ++switches_beyond_bound;
      }
    }
    first = false;
    H0 = H, zc0 = zc, P0 = P, v0 = s.v;
  }
};

TEST_CASE("a bump throws a wheel: forces never pull, lift-off and landing are reported, energy balances") {
  const auto dir = std::filesystem::temp_directory_path() / "trestle-vbi-bump";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "bump.csv");
    f << "x_m,r_m\n-10,0\n2.0,0\n2.05,0.04\n2.25,0.04\n2.3,0\n30,0\n";  // a 4 cm block with 5 cm ramps
  }
  const std::string text =
      beam("<road id=\"bump\" type=\"csv\" file=\"bump.csv\"/>\n<quarter_car id=\"q\" body_mass=\"400\" wheel_mass=\"50\" "
           "ks=\"2e4\" cs=\"1e3\" kt=\"2e5\" ct=\"0\"/>\n<vehicle id=\"v\" type=\"q\" from=\"0\" to=\"20\" speed=\"20\" start=\"0\" road=\"bump\"/>\n",
           "<transient dt=\"0.0002\" duration=\"0.45\"/><vbi tolerance=\"1e-10\"/>");
  const Deck d = read_deck_text((dir / "deck.xml").string(), text, registries());
  const Result r = run(d);
  double lowest = 1e30;
  for (const auto& row : r.forces) lowest = std::min(lowest, row[1]);
  CHECK(lowest >= 0.0);
  CHECK(lowest == 0.0);  // it did leave the deck
  CHECK(r.contacts[0].lift_offs >= 1);
  CHECK(r.contacts[0].landings >= 1);
  // The monolithic coupling finds the same lift-off and landing, with extra passes over the
  // set of wheels in contact in those steps (reported as its iterations).
  std::string mono_text = text;
  replace(mono_text, "<vbi tolerance=\"1e-10\"/>", "<vbi coupling=\"monolithic\"/>");
  const Result mono = run(read_deck_text((dir / "deck.xml").string(), mono_text, registries()));
  CHECK(mono.contacts[0].lift_offs == r.contacts[0].lift_offs);
  CHECK(mono.contacts[0].landings == r.contacts[0].landings);
  CHECK(mono.stats.max_iterations >= 2);
  CHECK(mono.stats.unconverged_steps == 0);
  // Energy sensible on landing: the discrete balance holds wherever the wheel stays on or off
  // the deck, and the two switches make or take no more than one step's tyre energy.
  const DofMap map(*d.model);
  const TransientSettings settings = transient_settings(d, map, {});
  REQUIRE((settings.integrator.beta == 0.25 && settings.integrator.gamma == 0.5));
  REQUIRE((settings.integrator.alpha_f == 0 && settings.integrator.alpha_m == 0));
  CoupledRun energy_run(*d.model, map, *d.model->find_extension<VbiProblem>(), settings);
  WheelEnergy energy;
  energy.dt = settings.dt;
  std::vector<VbiObserver*> observers{&energy};
  energy_run.run({}, observers);
  const Contact& wheel = energy_run.contacts()[0];
  CHECK(energy.switches == wheel.lift_offs + wheel.landings);
  CHECK(energy.switches_beyond_bound == 0);
  INFO("largest energy " << energy.largest << " J, worst imbalance in contact or in the air " << energy.worst_smooth << " J");
  CHECK(energy.worst_smooth < 1e-9 * energy.largest);
  std::filesystem::remove_all(dir);
}

TEST_CASE("the same roughness seed gives identical results, another seed does not") {
  auto result = [&](int seed) {
    return run(vbi_deck(beam("<road id=\"r\" type=\"iso8608\" class=\"B\" seed=\"" + std::to_string(seed) + "\"/>\n" + half_car +
                             "<vehicle id=\"car\" type=\"hc\" from=\"0\" to=\"20\" speed=\"15\" start=\"-3\" road=\"r\"/>\n",
                             "<transient dt=\"0.001\" duration=\"0.5\"/>")));
  };
  const Result a = result(3), b = result(3), c = result(4);
  CHECK(a.mid == b.mid);  // bit for bit
  CHECK(a.forces == b.forces);
  CHECK_FALSE(a.forces == c.forces);
}

TEST_CASE("vehicle deck errors name the place") {
  CHECK_THROWS_WITH(vbi_deck(beam("<vehicle id=\"v\" type=\"nope\" from=\"0\" to=\"20\" speed=\"1\"/>\n", "")),
                    Contains("vbi.xml:") && Contains("no vehicle type 'nope'"));
  CHECK_THROWS_WITH(vbi_deck(beam(half_car + "<vehicle id=\"v\" type=\"hc\" speed=\"1\"/>\n", "")),
                    Contains("give either from and to"));
  CHECK_THROWS_WITH(vbi_deck(beam("<half_car id=\"h\" body_mass=\"1\" pitch_inertia=\"1\"><axle x=\"1\" ks=\"1\" wheel_mass=\"1\" kt=\"1\"/></half_car>\n", "")),
                    Contains("needs at least 2 <axle>"));
  CHECK_THROWS_WITH(vbi_deck(beam(half_car + "<vehicle id=\"v\" type=\"hc\" from=\"0\" to=\"20\" speed=\"1\" road=\"x\"/>\n", "")),
                    Contains("no road with id 'x'"));
}

TEST_CASE("speed profiles: constant acceleration, braking to a stop, and speed points") {
  // Braking from 5 m/s at 5 m/s^2 stops after 1 s and 2.5 m, and stays stopped.
  const SpeedProfile brake = SpeedProfile::constant_acceleration(5, -5);
  CHECK_THAT(brake.distance(0.5), WithinAbs(5 * 0.5 - 2.5 * 0.25, 1e-15));
  CHECK_THAT(brake.speed(0.5), WithinAbs(2.5, 1e-15));
  CHECK(brake.acceleration(0.5) == -5);
  for (double t : {1.0, 1.5, 10.0}) {
    CHECK_THAT(brake.distance(t), WithinAbs(2.5, 1e-15));
    CHECK(brake.speed(t) == 0);
    CHECK(brake.acceleration(t) == 0);
  }
  const SpeedProfile accelerate = SpeedProfile::constant_acceleration(2, 3);
  CHECK_THAT(accelerate.distance(4), WithinAbs(2 * 4 + 1.5 * 16, 1e-13));
  // From rest to 10 m/s in 2 s, steady until 5 s, to rest at 7 s.
  const SpeedProfile trip = SpeedProfile::through_points(0, {{2, 10}, {5, 10}, {7, 0}});
  CHECK_THAT(trip.distance(1), WithinAbs(2.5, 1e-14));
  CHECK_THAT(trip.distance(2), WithinAbs(10, 1e-14));
  CHECK_THAT(trip.distance(4), WithinAbs(30, 1e-14));
  CHECK_THAT(trip.distance(6), WithinAbs(40 + 10 - 2.5, 1e-13));
  CHECK_THAT(trip.distance(9), WithinAbs(50, 1e-13));
  CHECK(trip.acceleration(1) == 5);
  CHECK(trip.acceleration(3) == 0);
  CHECK(trip.acceleration(6) == -5);
  CHECK(trip.speed(8) == 0);
  CHECK_THROWS_AS(SpeedProfile::through_points(1, {{2, 1}, {2, 3}}), std::invalid_argument);
  CHECK_THROWS_AS(SpeedProfile::through_points(1, {{2, -1}}), std::invalid_argument);

  // In a deck: <speed_point>s, and their errors.
  const Deck d = vbi_deck(beam("<moving_force id=\"f\"><axle x=\"0\" force=\"1e4\"/></moving_force>\n"
                               "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"0\" start=\"1\">"
                               "<speed_point t=\"2\" speed=\"10\"/><speed_point t=\"5\" speed=\"10\"/></vehicle>\n",
                               ""));
  const VehiclePlacement& v = d.model->find_extension<VbiProblem>()->vehicles[0];
  CHECK_THAT(v.wheel_position(0, 4), WithinAbs(1 + 30, 1e-13));
  CHECK_THAT(v.wheel_rate_change(1), WithinAbs(5, 1e-15));
  CHECK_THROWS_WITH(vbi_deck(beam("<moving_force id=\"f\"><axle x=\"0\" force=\"1e4\"/></moving_force>\n"
                                  "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"1\">"
                                  "<speed_point t=\"2\" speed=\"3\"/><speed_point t=\"1\" speed=\"3\"/></vehicle>\n",
                                  "")),
                    Contains("vbi.xml:") && Contains("speed points must come at increasing times (t = 1 s after t = 2 s)"));
  CHECK_THROWS_WITH(vbi_deck(beam("<moving_force id=\"f\"><axle x=\"0\" force=\"1e4\"/></moving_force>\n"
                                  "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"1\" acceleration=\"2\">"
                                  "<speed_point t=\"2\" speed=\"3\"/></vehicle>\n",
                                  "")),
                    Contains("vbi.xml:") && Contains("give either acceleration or <speed_point>s"));
}

TEST_CASE("a force that brakes to a stop at midspan leaves the beam at the static deflection") {
  // 4 m/s, braking at 2 m/s^2 from x = 1 m: it stops at x = 5 m after 2 s and stays. The
  // Rayleigh damping gives 4.5 % at the first mode (28.7 rad/s), which takes the vibration
  // left by the stop (its overshoot is 4 % of the deflection) down by exp(-0.045 x 28.7 x 10)
  // = 2.5e-6 in the 10 s that follow: 1e-7 of the deflection, well inside 1e-6.
  const Deck d = vbi_deck(beam("<moving_force id=\"f\"><axle x=\"0\" force=\"1e4\"/></moving_force>\n"
                               "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"4\" acceleration=\"-2\" start=\"1\"/>\n",
                               "<transient dt=\"0.005\" duration=\"12\"/><rayleigh zeta=\"0.05\" f1=\"4\" f2=\"40\"/>"));
  const Result r = run(d);
  const VehiclePlacement& v = d.model->find_extension<VbiProblem>()->vehicles[0];
  for (double t : {2.0, 3.0, 12.0}) CHECK_THAT(v.wheel_position(0, t), WithinAbs(5, 1e-14));
  const double EI = 2e11 * 6.666666666666667e-05, at_rest = -1e4 * 1000 / (48 * EI);  // P L^3 / (48 EI)
  CHECK_THAT(r.mid.back()[1], WithinRel(at_rest, 1e-6));
  double deepest = 0;
  for (const auto& row : r.mid) deepest = std::min(deepest, row[1]);
  CHECK(deepest < at_rest);  // it overshot on stopping
}

TEST_CASE("a measured road in a deck: two tracks, a tyre patch, and options that do not apply") {
  const auto dir = std::filesystem::temp_directory_path() / "trestle-vbi-csv-road";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "two.csv") << "x_m,left_m,right_m\n0,0,0\n1,0.01,-0.02\n3,-0.01,0\n";
  const std::string deck = (dir / "deck.xml").string();
  auto road = [&](const std::string& attributes) {
    return read_deck_text(deck, beam("<road id=\"r\" type=\"csv\" file=\"two.csv\" " + attributes + "/>\n", ""), registries());
  };
  const Deck d = road("contact_length=\"0.5\"");
  const TwoTrackProfile& r = *d.model->find_extension<VbiProblem>()->roads.at("r");
  CHECK_THAT(r.left->elevation(1.0), WithinAbs(0.00875, 1e-17));
  CHECK_THAT(r.right->elevation(1.0), WithinAbs(-0.018125, 1e-17));
  CHECK_THROWS_WITH(road("tracks=\"independent\""), Contains("deck.xml:") && Contains("tracks come from its file"));
  CHECK_THROWS_WITH(road("seed=\"3\""), Contains("deck.xml:") && Contains("seed does not apply to a road of type csv"));
  CHECK_THROWS_WITH(read_deck_text(deck, beam("<road id=\"r\" type=\"smooth\" class=\"C\"/>\n", ""), registries()),
                    Contains("class does not apply to a road of type smooth"));
  CHECK_THROWS_WITH(read_deck_text(deck, beam("<road id=\"r\" type=\"iso8608\" file=\"two.csv\"/>\n", ""), registries()),
                    Contains("file does not apply to a road of type iso8608"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("the DAF's static reference: the crawl's peak is the closed-form one, the deck's loads included") {
  // A 10 kN force crossing the 10 m beam: at midspan P L^3 / (48 EI). 137 samples put none at
  // midspan; the refinement between them finds it. A constant 4 kN at midspan adds its own.
  const double EI = 2e11 * 6.666666666666667e-05, unit = 1000.0 / (48 * EI);
  for (const bool nodal : {false, true}) {
    const std::string loads = nodal ? "<nodal_load node=\"10\" fz=\"-4000\"/>\n" : "";
    const Deck d = vbi_deck(beam(loads + "<moving_force id=\"f\"><axle x=\"0\" force=\"1e4\"/></moving_force>\n"
                                 "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"3.7\" start=\"-0.3\"/>\n",
                                 "<transient dt=\"0.001\" duration=\"3\"/><vbi static_samples=\"137\"/>"));
    const DofMap map(*d.model);
    const auto peak = crawl_static_peaks(*d.model, map, *d.model->find_extension<VbiProblem>(), transient_settings(d, map, {}),
                                         {map.equation(10, Dof::uz)});
    INFO("with the nodal load: " << nodal);
    CHECK_THAT(peak[0], WithinRel(-(1e4 + (nodal ? 4000 : 0)) * unit, 1e-12));
  }
  // Two forces, one after the other: the first (10 kN) is at midspan on a sample, the second
  // (10.001 kN) half-way between two, where the samples read it 0.4 % low. The crawl's peak is
  // the second's, found between its samples though another sample is larger.
  const Deck d = vbi_deck(beam("<moving_force id=\"a\"><axle x=\"0\" force=\"1e4\"/></moving_force>\n"
                               "<moving_force id=\"b\"><axle x=\"0\" force=\"1.0001e4\"/></moving_force>\n"
                               "<vehicle id=\"first\" type=\"a\" from=\"0\" to=\"20\" speed=\"10\" start=\"0\"/>\n"
                               "<vehicle id=\"second\" type=\"b\" from=\"0\" to=\"20\" speed=\"10\" start=\"-15.25\"/>\n",
                               "<transient dt=\"0.001\" duration=\"3\"/><vbi static_samples=\"61\"/>"));
  const DofMap map(*d.model);
  const auto peak = crawl_static_peaks(*d.model, map, *d.model->find_extension<VbiProblem>(), transient_settings(d, map, {}),
                                       {map.equation(10, Dof::uz)});
  CHECK_THAT(peak[0], WithinRel(-1.0001e4 * unit, 1e-12));
}

TEST_CASE("a quarter car parked at midspan equals the same springs and masses built in the kernel") {
  // The vehicle starts in its static equilibrium on an undeflected beam at rest. In the kernel
  // the body and wheel are point masses on springs attached to midspan node 10, loaded by their
  // weights and starting where that equilibrium puts them.
  const double u_w = -(80 + 900) * 9.81 / 6e5, u_b = u_w - 900 * 9.81 / 5e4;
  const std::string analysis = "<transient dt=\"0.001\" duration=\"0.5\"/>";
  const std::string kernel_analysis = "<transient dt=\"0.001\" duration=\"0.5\"><initial_displacement node=\"w\" dof=\"uz\" value=\"" +
                                      test::num(u_w) + "\"/><initial_displacement node=\"b\" dof=\"uz\" value=\"" + test::num(u_b) +
                                      "\"/></transient>";
  const Deck vbi = vbi_deck(beam("<quarter_car id=\"q\" body_mass=\"900\" wheel_mass=\"80\" ks=\"5e4\" cs=\"1500\" kt=\"6e5\" ct=\"300\"/>\n"
                                 "<vehicle id=\"v\" type=\"q\" from=\"0\" to=\"20\" speed=\"0\" start=\"5\"/>\n",
                                 analysis));
  const Deck kernel = vbi_deck(beam(
      "<node id=\"w\" x=\"5\"/><node id=\"b\" x=\"5\"/><fix node=\"w\" dofs=\"ux ry\"/><fix node=\"b\" dofs=\"ux ry\"/>\n"
      "<spring id=\"tyre\" n1=\"10\" n2=\"w\" dof=\"uz\" k=\"6e5\" c=\"300\"/>\n"
      "<spring id=\"susp\" n1=\"w\" n2=\"b\" dof=\"uz\" k=\"5e4\" c=\"1500\"/>\n"
      "<point_mass id=\"mw\" node=\"w\" mass=\"80\"/><point_mass id=\"mb\" node=\"b\" mass=\"900\"/>\n"
      "<nodal_load node=\"w\" fz=\"" + test::num(-80 * 9.81) + "\"/><nodal_load node=\"b\" fz=\"" + test::num(-900 * 9.81) + "\"/>\n",
      kernel_analysis));
  const Result a = run(vbi);
  const DofMap map(*kernel.model);
  auto recs = make_recorders(kernel, map, {});
  std::vector<StepObserver*> obs{recs[0].get()};
  run_transient(*kernel.model, map, transient_settings(kernel, map, {}), obs);
  CHECK(max_abs_difference(a.mid, recs[0]->rows()) <= 1e-9 * max_abs(a.mid));
}

TEST_CASE("Aitken relaxation makes the iteration converge where plain iteration diverges") {
  // A moving mass heavier than the beam's modal mass: plain fixed-point iteration on the contact
  // force diverges (added mass), and the run stops with the step and time.
  auto deck = [](const std::string& vbi) {
    return vbi_deck(beam("<moving_mass id=\"mm\"><axle mass=\"2000\"/></moving_mass>\n"
                         "<vehicle id=\"v\" type=\"mm\" from=\"0\" to=\"20\" speed=\"20\" start=\"0\"/>\n",
                         "<transient dt=\"0.0005\" duration=\"0.5\"/>" + vbi));
  };
  CHECK_THROWS_WITH(run(deck("<vbi tolerance=\"1e-8\" max_iterations=\"50\"/>")),
                    Contains("coupling did not converge at step") && Contains(", t = ") && Contains("tolerance 1e-08"));
  const Result aitken = run(deck("<vbi tolerance=\"1e-8\" max_iterations=\"50\" relaxation=\"aitken\" omega=\"0.3\"/>"));
  const Result mono = run(deck("<vbi coupling=\"monolithic\"/>"));
  CHECK(aitken.stats.unconverged_steps == 0);
  CHECK(max_abs_difference(aitken.mid, mono.mid) <= 1e-6 * max_abs(mono.mid));
}

TEST_CASE("fixed under-relaxation reaches the same answer in more iterations") {
  auto deck = [](const std::string& vbi) {
    return vbi_deck(beam(half_car + "<vehicle id=\"car\" type=\"hc\" from=\"0\" to=\"20\" speed=\"15\" start=\"-2\"/>\n",
                         "<transient dt=\"0.002\" duration=\"0.8\"/>" + vbi));
  };
  const Result plain = run(deck("<vbi tolerance=\"1e-11\"/>"));
  const Result fixed = run(deck("<vbi tolerance=\"1e-11\" max_iterations=\"200\" relaxation=\"fixed\" omega=\"0.5\"/>"));
  CHECK(fixed.stats.unconverged_steps == 0);
  CHECK(fixed.stats.total_iterations > plain.stats.total_iterations);
  CHECK(max_abs_difference(fixed.mid, plain.mid) <= 1e-8 * max_abs(plain.mid));
}

TEST_CASE("on_failure=warn goes on past a step that does not converge") {
  const Result r = run(vbi_deck(beam(half_car + "<vehicle id=\"car\" type=\"hc\" from=\"0\" to=\"20\" speed=\"15\" start=\"-2\"/>\n",
                                     "<transient dt=\"0.002\" duration=\"0.2\"/><vbi tolerance=\"1e-14\" max_iterations=\"1\" on_failure=\"warn\"/>")));
  CHECK(r.stats.unconverged_steps > 0);
  CHECK(r.mid.size() == 101);  // every step was taken and recorded
}

TEST_CASE("two vehicles on a grillage, opposite directions and lanes, superpose") {
  // Moving forces on a linear bridge: the run with both vehicles is the sum of the runs with
  // each, exactly. Exercises lane offsets, a backward vehicle, an accelerating one and the
  // approach roads.
  const std::string deck_head =
      "<trestle version=\"1\"><model>\n<material id=\"s\" E=\"2.06e11\" nu=\"0.3\" density=\"7850\"/>\n"
      "<grillage id=\"g\" length=\"12\" width=\"4\" n_lines=\"5\" n_div=\"24\" thickness=\"0.3\" material=\"s\">"
      "<support x=\"0\" type=\"pin\"/><support x=\"12\" type=\"roller\"/></grillage>\n"
      "<moving_force id=\"two\"><axle x=\"1.5\" y=\"0.8\" force=\"3e4\"/><axle x=\"1.5\" y=\"-0.8\" force=\"3e4\"/>"
      "<axle x=\"-1.5\" y=\"0.8\" force=\"5e4\"/><axle x=\"-1.5\" y=\"-0.8\" force=\"5e4\"/></moving_force>\n";
  const std::string east = "<vehicle id=\"east\" type=\"two\" grillage=\"g\" offset=\"-0.9\" speed=\"12\" start=\"-3\"/>\n";
  const std::string west =
      "<vehicle id=\"west\" type=\"two\" grillage=\"g\" offset=\"1.0\" speed=\"6\" acceleration=\"4\" start=\"-2\" direction=\"backward\"/>\n";
  const std::string tail = "</model><analysis><transient dt=\"0.002\" duration=\"1.0\"/></analysis>"
                           "<recorders><node_history name=\"mid\" node=\"@6,0,0\" dofs=\"uz\"/></recorders></trestle>";
  const Result both = run(vbi_deck(deck_head + east + west + tail));
  const Result a = run(vbi_deck(deck_head + east + tail)), b = run(vbi_deck(deck_head + west + tail));
  double worst = 0;
  for (std::size_t i = 0; i < both.mid.size(); ++i) worst = std::max(worst, std::abs(both.mid[i][1] - a.mid[i][1] - b.mid[i][1]));
  CHECK(max_abs(both.mid) > 0);
  CHECK(worst <= 1e-12 * max_abs(both.mid));

  // And each vehicle alone is the kernel's moving loads on the lanes its wheels follow:
  // forward at y = -0.9 -+ 0.8; backward (no acceleration here) at y = 1.0 -+ 0.8, its front
  // axle the one nearer the lane's start.
  const std::string kernel_east =
      "<moving_load id=\"l\" grillage=\"g\" offset=\"-0.1\" speed=\"12\" start=\"-3\"><axle offset=\"1.5\" force=\"3e4\"/><axle offset=\"-1.5\" force=\"5e4\"/></moving_load>\n"
      "<moving_load id=\"r\" grillage=\"g\" offset=\"-1.7\" speed=\"12\" start=\"-3\"><axle offset=\"1.5\" force=\"3e4\"/><axle offset=\"-1.5\" force=\"5e4\"/></moving_load>\n";
  const std::string west_steady =
      "<vehicle id=\"west\" type=\"two\" grillage=\"g\" offset=\"1.0\" speed=\"6\" start=\"-2\" direction=\"backward\"/>\n";
  const std::string kernel_west =
      "<moving_load id=\"l\" grillage=\"g\" offset=\"0.2\" speed=\"-6\" start=\"14\"><axle offset=\"-1.5\" force=\"3e4\"/><axle offset=\"1.5\" force=\"5e4\"/></moving_load>\n"
      "<moving_load id=\"r\" grillage=\"g\" offset=\"1.8\" speed=\"-6\" start=\"14\"><axle offset=\"-1.5\" force=\"3e4\"/><axle offset=\"1.5\" force=\"5e4\"/></moving_load>\n";
  // The two agree to round-off. The backward vehicle's wheel positions are measured from the
  // other end of the lane than the kernel's load positions, so each of its loads differs in the
  // last bits; the effective matrix (CHOLMOD's condition estimate 1.3e3) amplifies that and 500
  // steps accumulate it, to 1.0e-12 of the peak against 0.7e-12 forward: it gets 1e-11.
  struct Case {
    const std::string &vehicle, &loads;
    double tolerance;
  };
  for (const Case& c : {Case{east, kernel_east, 1e-12}, Case{west_steady, kernel_west, 1e-11}}) {
    const Result v = run(vbi_deck(deck_head + c.vehicle + tail));
    const Deck k = vbi_deck(deck_head + c.loads + tail);
    const DofMap map(*k.model);
    auto recs = make_recorders(k, map, {});
    std::vector<StepObserver*> obs{recs[0].get()};
    run_transient(*k.model, map, transient_settings(k, map, {}), obs);
    CHECK(max_abs_difference(v.mid, recs[0]->rows()) <= c.tolerance * max_abs(v.mid));
  }
}

TEST_CASE("the vehicle library's static axle loads are the stated ones") {
  auto axle_loads = [](const std::string& file, const std::string& id) {
    const Deck d = vbi_deck("<trestle version=\"1\"><model><include file=\"" + test::source_path("examples/vehicles/" + file) +
                            "\"/></model></trestle>");
    const VehicleModel& v = *d.model->find_extension<VbiProblem>()->vehicle_types.at(id);
    std::vector<double> kn;  // the two wheels of an axle, summed, in kN
    for (std::size_t k = 0; k + 1 < v.n_wheels(); k += 2) kn.push_back((v.static_load(k) + v.static_load(k + 1)) / 1000);
    return kn;
  };
  const double t = 9.81;  // kN per tonne
  // The files give 4-5 digits, chosen for the stated loads: they come out within 4e-4.
  const auto two = axle_loads("two-axle-truck.xml", "two-axle-truck");
  CHECK_THAT(two[0], WithinRel(7.0 * t, 5e-4));
  CHECK_THAT(two[1], WithinRel(11.5 * t, 5e-4));
  const auto three = axle_loads("three-axle-truck.xml", "three-axle-truck");
  CHECK_THAT(three[0], WithinRel(35.6, 5e-4));
  CHECK_THAT(three[1], WithinRel(142.3, 5e-4));
  CHECK_THAT(three[2], WithinRel(142.3, 5e-4));
  const auto five = axle_loads("five-axle-tractor-semitrailer.xml", "five-axle-tractor-semitrailer");
  // Its springs settle both bodies level, so the tridem shares its 21.5 t equally; the inputs
  // have 7 digits.
  CHECK_THAT(five[0], WithinRel(7.0 * t, 1e-6));
  CHECK_THAT(five[1], WithinRel(11.5 * t, 1e-6));
  for (int k = 2; k < 5; ++k) CHECK_THAT(five[static_cast<std::size_t>(k)], WithinRel(21.5 / 3 * t, 1e-6));
}

namespace {

// A tractor on two axles with a trailer on one: statically determinate, since the hinge passes
// no moment. Springs scaled by `stiffer` must not change the axle loads.
std::shared_ptr<const VehicleModel> small_semitrailer(double stiffer) {
  auto axle = [&](double x, double ks, const char* body) {
    return "<axle x=\"" + test::num(x) + "\" track=\"2\" ks=\"" + test::num(ks * stiffer) + "\" cs=\"3e3\" wheel_mass=\"500\" kt=\"" +
           test::num(2e6 * stiffer) + "\" ct=\"1e3\" body=\"" + body + "\"/>";
  };
  const Deck d = vbi_deck("<trestle version=\"1\"><model><tractor_semitrailer id=\"ts\" body_mass=\"6000\" pitch_inertia=\"2e4\" "
                          "roll_inertia=\"7e3\" hitch_x=\"-1.5\" trailer_mass=\"20000\" trailer_x=\"-6\" "
                          "trailer_pitch_inertia=\"3e5\" trailer_roll_inertia=\"2e4\">" +
                          axle(1.5, 6e5, "tractor") + axle(-2, 1.2e6, "tractor") + axle(-9, 9e5, "trailer") +
                          "</tractor_semitrailer></model></trestle>");
  return d.model->find_extension<VbiProblem>()->vehicle_types.at("ts");
}

}  // namespace

TEST_CASE("a tractor with semi-trailer: the hinge passes no moment, so its axle loads follow from statics") {
  const double g = 9.81, hinge = 20000 * g * (-6 - (-9)) / (-1.5 - (-9));  // the trailer on its axle and the hinge
  const double trailer_axle = 20000 * g - hinge + 500 * g;
  // The tractor's two axles carry its weight and the hinge's load.
  const double rear = (6000 * g * (1.5 - 0) + hinge * (1.5 - (-1.5))) / (1.5 - (-2)) + 500 * g;
  const double front = (6000 + 20000 + 3 * 500) * g - rear - trailer_axle;
  for (double stiffer : {1.0, 7.0}) {
    const auto v = small_semitrailer(stiffer);
    REQUIRE(v->n_wheels() == 6);
    REQUIRE(v->n_dofs() == 5 + 6);
    INFO("springs x " << stiffer);
    CHECK_THAT(v->static_load(0) + v->static_load(1), WithinRel(front, 1e-12));
    CHECK_THAT(v->static_load(2) + v->static_load(3), WithinRel(rear, 1e-12));
    CHECK_THAT(v->static_load(4) + v->static_load(5), WithinRel(trailer_axle, 1e-12));
    CHECK_THAT(v->total_mass(), WithinRel(27500, 1e-15));
  }
}

TEST_CASE("a tractor with semi-trailer is two free bodies joined by an infinitely stiff vertical spring") {
  // The same vehicle built another way: both bodies with bounce, pitch and roll about their own
  // centres of mass, wheels on their own bodies, and a spring kh between the tractor's hitch
  // point and the trailer's kingpin. As kh grows its frequencies (tyres on a rigid road) tend
  // to those of the hinged model.
  const auto hinged = small_semitrailer(1.0);
  const VehicleSpec& s = hinged->spec();
  const TrailerSpec& t = *s.trailer;
  const Eigen::Index n = 6 + 6;  // z1 th1 ph1 z2 th2 ph2, six wheels
  auto point = [&](int body, double x, double y) {  // x from the tractor's centre of mass
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    const double local = body == 0 ? x : x - t.x;
    r[3 * body] = 1, r[3 * body + 1] = -local, r[3 * body + 2] = y;
    return r;
  };
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), K = M;
  M.diagonal().head(6) << s.body_mass, s.pitch_inertia, s.roll_inertia, t.mass, t.pitch_inertia, t.roll_inertia;
  for (std::size_t k = 0; k < s.wheels.size(); ++k) {
    const WheelSpec& w = s.wheels[k];
    const auto dof = static_cast<Eigen::Index>(6 + k);
    M(dof, dof) = w.mass;
    Eigen::VectorXd d = point(w.body, w.x, w.y);
    d[dof] -= 1;
    K += w.suspension_k * d * d.transpose();
    K(dof, dof) += w.tyre_k;
  }
  const Eigen::VectorXd hitch = point(0, t.hitch_x, 0) - point(1, t.hitch_x, 0);
  Eigen::MatrixXd Kh = hinged->K();
  for (std::size_t k = 0; k < s.wheels.size(); ++k) Kh(hinged->wheel_dof(k), hinged->wheel_dof(k)) += s.wheels[k].tyre_k;
  const Eigen::VectorXd expected = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(Kh, hinged->M()).eigenvalues();
  REQUIRE(expected.size() == 11);
  std::vector<double> errors;
  for (double kh : {1e9, 1e10, 1e11}) {
    const Eigen::MatrixXd Kp = K + kh * hitch * hitch.transpose();
    const Eigen::VectorXd penalty = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(Kp, M).eigenvalues();
    // The penalty model has one more mode: the two bodies bouncing against the stiff spring.
    errors.push_back(((penalty.head(11) - expected).array() / expected.array()).abs().maxCoeff());
  }
  INFO("relative errors of the squared frequencies " << errors[0] << " " << errors[1] << " " << errors[2]);
  CHECK(errors[1] < errors[0] / 5);
  CHECK(errors[2] < errors[1] / 5);
  CHECK(errors[2] < 1e-5);
}

TEST_CASE("the library's tractor with semi-trailer parked on a grillage starts in equilibrium with the deck") {
  std::ifstream in(test::source_path("examples/vehicles/five-axle-tractor-semitrailer.xml"));
  std::string file((std::istreambuf_iterator<char>(in)), {});
  const std::string vehicle = file.substr(file.find("<tractor_semitrailer"), file.find("</fragment>") - file.find("<tractor_semitrailer"));
  const Deck d = vbi_deck(
      "<trestle version=\"1\"><model>\n<material id=\"c\" E=\"3.45e10\" nu=\"0.2\" density=\"2500\"/>\n"
      "<grillage id=\"g\" length=\"20\" width=\"10\" n_lines=\"5\" n_div=\"40\" thickness=\"0.8\" material=\"c\">"
      "<support x=\"0\" type=\"pin\"/><support x=\"20\" type=\"roller\"/></grillage>\n" +
      vehicle + "<vehicle id=\"v\" type=\"five-axle-tractor-semitrailer\" grillage=\"g\" offset=\"-1.5\" speed=\"0\" start=\"14\"/>\n"
      "</model><analysis><transient dt=\"0.002\" n_steps=\"200\"/><vbi initial=\"static\"/></analysis>"
      "<recorders><node_history name=\"mid\" node=\"@10,-2.5,0\" dofs=\"uz\"/></recorders></trestle>");
  const Result r = run(d);
  // Five axles on two bodies are statically indeterminate: on the deflected deck they share
  // the weight otherwise than on a rigid road, but the vehicle and deck start in equilibrium
  // together, so nothing moves.
  REQUIRE(r.contacts.size() == 10);
  double weight = 0;
  for (const Contact& c : r.contacts) weight += c.W;
  CHECK_THAT(weight, WithinRel(40000 * 9.81, 1e-12));
  const std::vector<double>& first = r.forces.front();
  CHECK_THAT(std::accumulate(first.begin() + 1, first.end(), 0.0), WithinRel(weight, 1e-12));
  for (const auto& row : r.forces)
    for (std::size_t k = 1; k < row.size(); ++k) CHECK_THAT(row[k], WithinRel(first[k], 1e-9));
  CHECK(r.mid.front()[1] < 0);
  for (const auto& row : r.mid) CHECK_THAT(row[1], WithinRel(r.mid.front()[1], 1e-9));
}

TEST_CASE("tractor_semitrailer errors name the place") {
  const std::string head = "<trestle version=\"1\"><model><tractor_semitrailer id=\"ts\" body_mass=\"6000\" pitch_inertia=\"2e4\" "
                           "roll_inertia=\"7e3\" hitch_x=\"-1.5\" trailer_mass=\"20000\" trailer_pitch_inertia=\"3e5\" "
                           "trailer_roll_inertia=\"2e4\" ";
  const std::string axles = "<axle x=\"1.5\" track=\"2\" ks=\"6e5\" wheel_mass=\"500\" kt=\"2e6\"/>"
                            "<axle x=\"-2\" track=\"2\" ks=\"6e5\" wheel_mass=\"500\" kt=\"2e6\"/>";
  const std::string tail = "</tractor_semitrailer></model></trestle>";
  CHECK_THROWS_WITH(vbi_deck(head + "trailer_x=\"-1\">" + axles + "<axle x=\"-9\" track=\"2\" ks=\"6e5\" wheel_mass=\"500\" kt=\"2e6\" body=\"trailer\"/>" + tail),
                    Contains("vbi.xml:1:") && Contains("trailer_x = -1 m must lie behind hitch_x = -1.5 m"));
  CHECK_THROWS_WITH(vbi_deck(head + "trailer_x=\"-6\">" + axles + "<axle x=\"-1\" track=\"2\" ks=\"6e5\" wheel_mass=\"500\" kt=\"2e6\" body=\"trailer\"/>" + tail),
                    Contains("vbi.xml:1:") && Contains("a trailer axle must lie behind hitch_x = -1.5 m"));
  CHECK_THROWS_WITH(vbi_deck(head + "trailer_x=\"-6\">" + axles + tail),
                    Contains("vbi.xml:1:") && Contains("needs axles on both the tractor and the trailer"));
  CHECK_THROWS_WITH(vbi_deck(head + "trailer_x=\"-6\">" + axles + "<axle x=\"-9\" ks=\"6e5\" wheel_mass=\"500\" kt=\"2e6\" body=\"trailer\"/>" + tail),
                    Contains("vbi.xml:1:") && Contains("free to pitch or roll"));
  CHECK_THROWS_WITH(vbi_deck(beam(half_car + "<vehicle id=\"car\" type=\"hc\" from=\"0\" to=\"20\" speed=\"1\">"
                                             "<sensor name=\"s\" body=\"trailer\"/></vehicle>\n", "")),
                    Contains("vbi.xml:") && Contains("its type 'hc' has no trailer"));
}

TEST_CASE("a time step too long for the wheel hop is reported once per vehicle, with a shorter one") {
  // The half car's highest mode is close to the wheel hop of its front axle,
  // sqrt((4e5 + 6e4) / 60) / (2 pi) = 13.94 Hz (the body barely moves in it), so dt must not
  // exceed 1 / (10 f) = 7.2 ms; 1 / (20 f) = 3.6 ms rounds down to 2 ms. test_sprung_mass checks
  // the frequency itself against closed forms.
  const Deck d = vbi_deck(beam(half_car + "<vehicle id=\"car\" type=\"hc\" from=\"0\" to=\"20\" speed=\"15\" start=\"-2\"/>\n"
                                          "<vehicle id=\"car2\" type=\"hc\" from=\"20\" to=\"0\" speed=\"15\" start=\"-2\"/>\n",
                               "<transient dt=\"0.002\" duration=\"0.1\"/>"));
  const VbiProblem& p = *d.model->find_extension<VbiProblem>();
  CHECK(time_step_advice(p, 0.002).empty());
  const auto advice = time_step_advice(p, 0.01);
  REQUIRE(advice.size() == 2);
  CHECK(advice[0].vehicle == "car");
  CHECK_THAT(advice[0].highest_hz, WithinRel(std::sqrt(4.6e5 / 60) / (2 * std::acos(-1.0)), 0.01));
  CHECK(advice[0].suggested_dt == 0.002);
  CHECK_THAT(describe(advice[0], 0.01), Contains("vehicle 'car'") && Contains("dt = 0.01 s") &&
                                            Contains(" Hz") && Contains("suggested dt = 0.002 s"));
}

TEST_CASE("an interrupted coupled run stops at the end of the step, with its histories up to there") {
  const Deck d = vbi_deck(beam(half_car + "<vehicle id=\"car\" type=\"hc\" from=\"0\" to=\"20\" speed=\"15\" start=\"-2\"/>\n",
                               "<transient dt=\"0.002\" duration=\"0.2\"/>"));
  const DofMap map(*d.model);
  const TransientSettings s = transient_settings(d, map, {});
  // An observer in the place of the signal handler: asks to stop during step 7.
  struct Interrupter final : VbiObserver {
    void observe(const CoupledRun& run) override {
      if (run.report().step == 7) request_interrupt(SIGTERM);
    }
  } interrupter;
  auto hist = make_run_histories(*d.model->find_extension<VbiProblem>());
  std::vector<VbiObserver*> vo{&interrupter, hist[0].get()};
  CoupledRun run(*d.model, map, *d.model->find_extension<VbiProblem>(), s);
  const CoupledStats stats = run.run({}, vo, interrupt_token());
  clear_interrupt();
  CHECK(stats.interrupted_by == SIGTERM);
  CHECK(stats.steps == 7);
  CHECK_THAT(stats.t_end, WithinRel(0.014, 1e-12));
  CHECK(hist[0]->history().rows().size() == 8);  // the initial state and steps 1 to 7
}

TEST_CASE("a stop token requested from another thread stops a coupled run at a step boundary, its results whole") {
  const Deck d = vbi_deck(beam(half_car + "<vehicle id=\"car\" type=\"hc\" from=\"0\" to=\"20\" speed=\"15\" start=\"-2\"/>\n",
                               "<transient dt=\"0.002\" duration=\"0.2\"/>"));
  const DofMap map(*d.model);
  const TransientSettings s = transient_settings(d, map, {});
  const VbiProblem& problem = *d.model->find_extension<VbiProblem>();
  // While step 7 is observed a second thread asks to stop, and is joined before the step ends.
  StopSource source;
  struct OtherThread final : VbiObserver {
    StopSource* source = nullptr;
    void observe(const CoupledRun& run) override {
      if (run.report().step == 7) std::thread([this] { source->request_stop(SIGTERM); }).join();
    }
  } other;
  other.source = &source;
  auto cut = make_run_histories(problem);
  auto whole = make_run_histories(problem);
  std::vector<VbiObserver*> cut_obs{cut[0].get(), &other};
  std::vector<VbiObserver*> whole_obs{whole[0].get()};
  CoupledRun stopped_run(*d.model, map, problem, s);
  const CoupledStats stopped = stopped_run.run({}, cut_obs, source.token());
  CoupledRun full_run(*d.model, map, problem, s);
  const CoupledStats full = full_run.run({}, whole_obs);
  CHECK(stopped.interrupted_by == SIGTERM);
  CHECK(stopped.steps == 7);
  CHECK_THAT(stopped.t_end, WithinRel(0.014, 1e-12));
  CHECK(full.steps == 100);
  REQUIRE(cut[0]->history().rows().size() == 8);  // the initial state and steps 1 to 7, whole
  for (std::size_t k = 0; k < 8; ++k) CHECK(std::ranges::equal(cut[0]->history().rows()[k], whole[0]->history().rows()[k]));
}

TEST_CASE("a coupled run that diverges names the step, the time and the bridge DOF") {
  // 1e300 N on the beam: a displacement far beyond 1e6 times the 10 m beam.
  const Deck d = vbi_deck(beam("<moving_force id=\"f\"><axle force=\"1e300\"/></moving_force>\n"
                               "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"20\" start=\"0.1\"/>\n",
                               "<transient dt=\"0.001\" duration=\"0.1\"/>"));
  CHECK_THROWS_WITH(run(d), Contains("bridge displacement at node '") && Contains("' DOF ") && Contains(" grew to ") &&
                                Contains("beyond the divergence bound 1e+07") && Contains("at step 1, t = 0.001 s"));
}

TEST_CASE("a vehicle that never meets the deck in the run is an input error, and a short passage is counted") {
  // The 10 m beam, 2 s at dt = 0.01 s: 201 time points.
  const auto passages = [](const std::string& vehicle) {
    const Deck d = vbi_deck(beam("<moving_force id=\"f\"><axle x=\"0\" force=\"1e4\"/></moving_force>\n" + vehicle,
                                 "<transient dt=\"0.01\" duration=\"2\"/>"));
    return check_deck_passages(*d.model->find_extension<VbiProblem>(), 0.01, 200);
  };
  // 10 m/s from x = -5 m: on the deck [0, 10] m from t = 0.5 s to 1.5 s, 101 points.
  const auto ok = passages("<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"10\" start=\"-5\"/>\n");
  CHECK(ok.at(0).steps_on_deck == 101);
  CHECK_THAT(ok.at(0).max_step_move, WithinAbs(0.1, 1e-12));
  // 1e6 m/s from -5 m: 1e4 m a step, over the 10 m deck between the first two points.
  CHECK_THROWS_WITH(passages("<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"1e6\" start=\"-5\"/>\n"),
                    Contains("vbi.xml:") && Contains("vehicle 'v' has no wheel on the deck at any of the run's 201 time points") &&
                        Contains("moves up to 10000 m a step"));
  // At rest on the approach: it never arrives.
  CHECK_THROWS_WITH(passages("<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"0\" start=\"-5\"/>\n"),
                    Contains("travels from -5 m to -5 m along its lane"));
  // Parked on the deck: every point sees it.
  CHECK(passages("<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"0\" start=\"5\"/>\n").at(0).steps_on_deck == 201);
  // 300 m/s from -5.5 m: 3 m a step, on the deck at x = 0.5, 3.5, 6.5 and 9.5 m only.
  const auto fast = passages("<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"300\" start=\"-5.5\"/>\n");
  CHECK(fast.at(0).steps_on_deck == 4);
  CHECK_THAT(describe_short_passage(fast.at(0), 0.01), Contains("on the deck at only 4 of the run's time points"));
}

TEST_CASE("a measured road that covers only part of the deck is said, per track") {
  const std::string path = (std::filesystem::temp_directory_path() / "trestle_short_road.csv").string();
  const auto warnings = [&](const std::string& csv) {
    std::ofstream(path) << csv;
    const Deck d = vbi_deck(beam("<road id=\"r\" type=\"csv\" file=\"" + path + "\"/>\n"
                                 "<moving_force id=\"f\"><axle x=\"0\" force=\"1e4\"/></moving_force>\n"
                                 "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"10\" start=\"-5\" road=\"r\"/>\n",
                                 "<transient dt=\"0.01\" duration=\"2\"/>"));
    return road_coverage_warnings(*d.model->find_extension<VbiProblem>());
  };
  // 0.2 m of the 10 m deck: 2 %.
  const auto short_road = warnings("x_m,r_m\n4.9,0\n5.1,0.01\n");
  REQUIRE(short_road.size() == 1);
  CHECK_THAT(short_road[0], Contains("vehicle 'v': its road's left track is given from x = 4.9 to 5.1 m, which covers 2 % "
                                     "of the deck's 0 to 10 m along its lane"));
  // From the approach to past the end: nothing to say.
  CHECK(warnings("x_m,r_m\n-6,0\n12,0.01\n").empty());
  std::filesystem::remove(path);
}

TEST_CASE("a vehicle's DOFs say their axis, so their units: the rotations are those a point's motion grows with its lever arm") {
  const Deck d = vbi_deck("<trestle version=\"1\"><model><include file=\"" +
                          test::source_path("examples/vehicles/five-axle-tractor-semitrailer.xml") + "\"/></model></trestle>");
  const VehicleModel& v = *d.model->find_extension<VbiProblem>()->vehicle_types.at("five-axle-tractor-semitrailer");
  REQUIRE(v.n_dofs() == 15);
  // A body DOF moves point (x, y) of its body by a multiple of x or y (a rotation, rad) or by 1
  // (a translation, m); the wheels are translations of their own mass.
  const double x = 1.7, y = 0.6;
  for (std::size_t k = 0; k < 5; ++k) {
    const int body = v.dof_names()[k].starts_with("trailer") ? 1 : 0;
    const double at_origin = v.body_point(0, 0, body)[static_cast<Eigen::Index>(k)];
    const double at_x = v.body_point(x, 0, body)[static_cast<Eigen::Index>(k)] - at_origin;
    const double at_y = v.body_point(0, y, body)[static_cast<Eigen::Index>(k)] - at_origin;
    const bool about_y = std::abs(std::abs(at_x) - x) < 1e-12, about_x = std::abs(std::abs(at_y) - y) < 1e-12;
    const bool rotation = about_y || about_x;
    CAPTURE(v.dof_names()[k]);
    CHECK(is_rotation(v.dof_axis(k)) == rotation);
    if (rotation) CHECK(v.dof_axis(k) == (about_y ? Dof::ry : Dof::rx));
  }
  for (std::size_t k = 5; k < 15; ++k) CHECK(v.dof_axis(k) == Dof::uz);
  // The histories of trestle run carry those units.
  const std::vector<std::string> units{"m", "rad", "rad", "rad", "rad"};
  for (std::size_t k = 0; k < 5; ++k) CHECK(std::string(dof_unit(v.dof_axis(k))) == units[k]);
}

TEST_CASE("the plugin's command, static loads and run file names are registered items the program asks for") {
  const Registries& r = registries();
  REQUIRE(r.commands.find("influence") != nullptr);
  CHECK(r.commands.origin("influence") == "trestle::vbi");
  // A second module taking the name is refused, naming both, as for any registered class.
  Registries other;
  other.commands.add("influence", {"another", {}}, "/abs/other.so");
  Registries copy = r;
  CHECK_THROWS_WITH(copy.absorb(std::move(other), "/abs/other.so"),
                    Contains("command 'influence' is registered twice: by trestle::vbi and by /abs/other.so"));

  std::ifstream in(test::source_path("examples/seed-lab/lab-crossing.xml"));
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const Deck d = read_deck_text(test::source_path("examples/seed-lab/lab-crossing.xml"), text, r);
  const DofMap map(*d.model);
  const auto& extensions = *d.model->find_extension<ExtensionRegistries>();
  // trestle static: the vehicles at two travels, as solve_static_with_vehicles places them.
  const StaticArrangementType& vehicles = *extensions.find<StaticArrangements>()->find("vehicles");
  const auto arrangements = vehicles.arrange(*d.model, map, {0.5, 2});
  REQUIRE(arrangements.has_value());
  REQUIRE(arrangements->size() == 2);
  const auto cases = solve_static_with_vehicles(*d.model, map, *d.model->find_extension<VbiProblem>(), {0.5, 2});
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK((*arrangements)[i].result.displacement == cases[i].result.displacement);
    CHECK((*arrangements)[i].load_down == cases[i].wheel_load);
  }
  CHECK((*arrangements)[1].folder == "travel_2m");
  CHECK_THAT((*arrangements)[1].heading, Contains("Vehicles 2 m beyond their start: 4 of 4 wheels on the deck"));
  // Without vehicles the plugin places nothing, and static solves the nodal loads alone.
  const Deck plain = vbi_deck(test::in_model("<node id=\"a\" x=\"0\" y=\"0\" z=\"0\"/>"));
  CHECK_FALSE(vehicles.arrange(*plain.model, DofMap(*plain.model), {}).has_value());
  // trestle run's files, which no recorder may take: events and the run histories.
  const RunFileNamesType& run = *extensions.find<RunFileNames>()->find("vbi");
  CHECK(run.takes(*d.model));
  CHECK_FALSE(run.takes(*plain.model));
  const auto names = run.names(*d.model);
  std::vector<std::string> expected{"events"};
  for (const auto& h : make_run_histories(*d.model->find_extension<VbiProblem>())) expected.push_back(h->history().name());
  CHECK(names == expected);
  CHECK(std::find(names.begin(), names.end(), "contact_forces") != names.end());
}
