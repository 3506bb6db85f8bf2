// What trestle run reports beyond the histories: the DAF of reactions and element end forces
// (static crawl against closed forms, dynamic peaks against the kernel's moving load), peak
// windows, the vehicles' position column, and the progress line (its ETA and its silence).
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "io/progress_meter.hpp"
#include "io/recorders.hpp"
#include "io/transient_setup.hpp"
#include "plugins/vbi/bridge_dafs.hpp"
#include "plugins/vbi/peak_window.hpp"
#include "test_support_vbi.hpp"

using namespace trestle;
using namespace trestle::vbi;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

Deck vbi_deck(const std::string& text) { return read_deck_text("run.xml", text, test::with_vbi()); }

// A 2D simply supported 10 m beam of 20 elements (nodes 0..20).
std::string beam(const std::string& model, const std::string& analysis, const std::string& recorders) {
  std::string s = "<trestle version=\"1\"><model dimension=\"2\">\n"
                  "<material id=\"steel\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/>\n"
                  "<section id=\"rect\" A=\"0.02\" Iy=\"6.666666666666667e-05\"/>\n";
  for (int i = 0; i <= 20; ++i) s += "<node id=\"" + std::to_string(i) + "\" x=\"" + test::num(0.5 * i) + "\"/>\n";
  for (int i = 0; i < 20; ++i)
    s += "<beam2d id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) + "\" n2=\"" + std::to_string(i + 1) +
         "\" material=\"steel\" section=\"rect\"/>\n";
  s += "<fix node=\"0\" dofs=\"ux uz\"/><fix node=\"20\" dofs=\"uz\"/>\n" + model + "</model>\n<analysis>" + analysis +
       "</analysis>\n<recorders>" + recorders + "</recorders></trestle>\n";
  return s;
}

const std::string recorders = "<node_history name=\"mid\" node=\"10\" dofs=\"uz\"/>"
                              "<reaction_history name=\"left\" node=\"0\" dofs=\"uz\"/>"
                              "<element_forces name=\"f\" element=\"e9\"/>";

struct Run {
  std::vector<std::unique_ptr<HistoryRecorder>> recorders;
  std::vector<std::unique_ptr<RunHistory>> histories;
  std::pair<double, double> window;
};

Run run(const Deck& d, const DofMap& map) {
  Run r;
  const auto& problem = *d.model->find_extension<VbiProblem>();
  const TransientSettings s = transient_settings(d, map, {});
  r.recorders = make_recorders(d, map, {});
  r.histories = make_run_histories(problem);
  r.window = peak_interval(problem, s);
  std::vector<StepObserver*> bo;
  for (auto& x : r.recorders) x->set_peak_window(r.window.first, r.window.second), bo.push_back(x.get());
  std::vector<VbiObserver*> vo;
  for (auto& h : r.histories) h->set_peak_window(r.window.first, r.window.second), vo.push_back(h.get());
  CoupledRun(*d.model, map, problem, s).run(bo, vo);
  return r;
}

const RunSummary::Daf& daf(const std::vector<RunSummary::Daf>& dafs, const std::string& channel) {
  for (const auto& x : dafs)
    if (x.channel == channel) return x;
  FAIL("no DAF of " << channel);
  return dafs.front();
}

}  // namespace

TEST_CASE("DAFs of a reaction and of element end forces: static crawl by closed form, dynamic peak by the kernel") {
  // The force crosses the right half of the beam only (lane from node 10, midspan, to 20), so
  // every static peak is with it at midspan, at t = 0.
  const double F = 1e4, L = 10;
  const std::string analysis = "<transient dt=\"0.0005\" duration=\"0.3\"/>";
  const Deck d = vbi_deck(beam("<moving_force id=\"f\"><axle force=\"10000\"/></moving_force>\n"
                               "<vehicle id=\"v\" type=\"f\" from=\"10\" to=\"20\" speed=\"20\"/>\n",
                               analysis, recorders));
  const DofMap map(*d.model);
  const Run r = run(d, map);
  const auto dafs = bridge_dafs(d, map, *d.model->find_extension<VbiProblem>(), r.recorders, r.window);
  // Static peaks, all with the force at midspan (t = 0): the left reaction F / 2, the sagging
  // moment F L / 4 there (-M2 of the element left of it), the shear F / 2 at its end (V2: the
  // node pushes down on it), the deflection F L^3 / (48 EI).
  CHECK_THAT(daf(dafs, "left:0_reaction_uz").static_peak, WithinRel(F / 2, 1e-9));
  CHECK_THAT(daf(dafs, "f:e9_M2").static_peak, WithinRel(-F * L / 4, 1e-9));
  CHECK_THAT(daf(dafs, "f:e9_V2").static_peak, WithinRel(-F / 2, 1e-9));
  CHECK_THAT(daf(dafs, "mid:10_uz").static_peak, WithinRel(-F * L * L * L / (48 * 2e11 * 6.666666666666667e-05), 1e-7));
  // The same force as the kernel's <moving_load>: the dynamic peaks of the same channels.
  const Deck k = vbi_deck(beam("<moving_load id=\"m\" from=\"10\" to=\"20\" force=\"10000\" speed=\"20\"/>\n", analysis, recorders));
  const DofMap kmap(*k.model);
  auto krec = make_recorders(k, kmap, {});
  std::vector<StepObserver*> obs;
  for (auto& x : krec) obs.push_back(x.get());
  run_transient(*k.model, kmap, transient_settings(k, kmap, {}), obs);
  const auto& m2 = daf(dafs, "f:e9_M2");
  CHECK_THAT(m2.dynamic_peak, WithinRel(krec[2]->peaks()[5].min, 1e-9));  // N1 V1 M1 N2 V2 M2: the most negative M2, sagging
  const auto& rl = daf(dafs, "left:0_reaction_uz");
  CHECK_THAT(rl.dynamic_peak, WithinRel(krec[1]->peaks()[0].max, 1e-9));
  // The force arrives suddenly at midspan at t = 0 (the run starts at rest): the beam
  // overshoots its static deflection, close to twice it for a step load.
  CHECK(*daf(dafs, "mid:10_uz").daf() > 1.3);
  CHECK(*daf(dafs, "mid:10_uz").daf() < 2.0);
  CHECK(*m2.daf() > 1.0);
}

TEST_CASE("peaks while the vehicles are on the bridge, or in a window, and the crawl over the same times") {
  const std::string model = "<moving_force id=\"f\"><axle force=\"10000\"/></moving_force>\n"
                            "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"20\" speed=\"10\" start=\"-2\"/>\n";
  // The force enters at t = 0.2 s and leaves at 1.2 s.
  const Deck on = vbi_deck(beam(model, "<transient dt=\"0.01\" duration=\"1.5\"/><vbi peaks=\"on_bridge\"/>", recorders));
  const DofMap map(*on.model);
  const auto w = peak_interval(*on.model->find_extension<VbiProblem>(), transient_settings(on, map, {}));
  CHECK_THAT(w.first, WithinAbs(0.2, 1e-12));
  CHECK_THAT(w.second, WithinAbs(1.2, 1e-12));

  const Deck win = vbi_deck(beam(model, "<transient dt=\"0.01\" duration=\"1.5\"/><vbi peaks=\"window\" peak_window=\"0.5 0.7\"/>",
                                 recorders));
  const DofMap wmap(*win.model);
  const Run r = run(win, wmap);
  // The peaks from the rows inside the window, found here.
  double lo = 1e300, hi = -1e300, t_lo = 0;
  for (const auto& row : r.recorders[0]->rows())
    if (row[0] >= 0.5 - 1e-9 && row[0] <= 0.7 + 1e-9) {
      if (row[1] < lo) lo = row[1], t_lo = row[0];
      hi = std::max(hi, row[1]);
    }
  CHECK(r.recorders[0]->peaks()[0].min == lo);
  CHECK(r.recorders[0]->peaks()[0].max == hi);
  CHECK(r.recorders[0]->peaks()[0].t_min == t_lo);
  // The static crawl over [0.5, 0.7] s: the force at 3 to 5 m, so the largest static midspan
  // deflection is with it at 5 m (t = 0.7 s), the closed form F L^3 / (48 EI).
  const auto dafs = bridge_dafs(win, wmap, *win.model->find_extension<VbiProblem>(), r.recorders, r.window);
  CHECK_THAT(daf(dafs, "mid:10_uz").static_peak, WithinRel(-1e4 * 1000 / (48 * 2e11 * 6.666666666666667e-05), 1e-9));

  CHECK_THROWS_WITH(vbi_deck(beam(model, "<transient dt=\"0.01\" duration=\"1.5\"/><vbi peaks=\"window\"/>", recorders)),
                    Contains("run.xml:") && Contains("peak_window"));
  const Deck late = vbi_deck(beam(model, "<transient dt=\"0.01\" duration=\"1.5\"/><vbi peaks=\"window\" peak_window=\"2 3\"/>",
                                  recorders));
  const DofMap lmap(*late.model);
  CHECK_THROWS_WITH(peak_interval(*late.model->find_extension<VbiProblem>(), transient_settings(late, lmap, {})),
                    Contains("run.xml:") && Contains("outside the run"));
}

TEST_CASE("vehicle histories carry the centre of mass's x, forward and backward") {
  const std::string car = "<quarter_car id=\"q\" body_mass=\"900\" wheel_mass=\"80\" ks=\"5e4\" kt=\"6e5\"/>\n";
  const Deck d = vbi_deck(beam(car + "<vehicle id=\"a\" type=\"q\" from=\"0\" to=\"20\" speed=\"8\" start=\"-1\"/>\n"
                                     "<vehicle id=\"b\" type=\"q\" from=\"0\" to=\"20\" speed=\"5\" start=\"2\" direction=\"backward\"/>\n",
                               "<transient dt=\"0.01\" duration=\"0.5\"/>", recorders));
  const DofMap map(*d.model);
  const Run r = run(d, map);
  const HistoryRecorder& a = r.histories[1]->history();
  const HistoryRecorder& b = r.histories[2]->history();
  REQUIRE(a.channels().back().name == "cg_x");
  REQUIRE(b.channels().back().name == "cg_x");
  for (std::size_t i = 0; i < a.rows().size(); ++i) {
    const double t = a.rows()[i][0];
    CHECK_THAT(a.rows()[i].back(), WithinAbs(-1 + 8 * t, 1e-12));
    CHECK_THAT(b.rows()[i].back(), WithinAbs(10 - (2 + 5 * t), 1e-12));  // from the far end, towards x = 0
  }
}

TEST_CASE("the progress line: elapsed time and ETA, at most every half second, silent without a stream") {
  CHECK(format_duration(0) == "0:00");
  CHECK(format_duration(7.4) == "0:07");
  CHECK(format_duration(754) == "12:34");
  CHECK(format_duration(3723) == "1:02:03");
  CHECK(format_duration(-1) == "--:--");
  CHECK(format_duration(std::nan("")) == "--:--");
  // 50 of 200 steps in 10 s: 150 more at 0.2 s a step take 30 s.
  const ProgressMeter m(nullptr, 200);
  CHECK(m.line(50, 0.5, 10) == "step 50/200 (25%), t = 0.5 s, elapsed 0:10, ETA 0:30");
  CHECK(m.line(0, 0, 0) == "step 0/200 (0%), t = 0 s, elapsed 0:00, ETA --:--");
  std::ostringstream out;
  ProgressMeter shown(&out, 200);
  shown.update(1, 0.01, 0.0);
  shown.update(2, 0.02, 0.3);  // within half a second of the last line: not written
  shown.update(3, 0.03, 0.6);
  shown.update(200, 2.0, 0.7);  // the last step is always written
  shown.finish();
  CHECK(out.str() == "\rstep 1/200 (0%), t = 0.01 s, elapsed 0:00, ETA 0:00   "
                     "\rstep 3/200 (2%), t = 0.03 s, elapsed 0:01, ETA 0:39   "
                     "\rstep 200/200 (100%), t = 2 s, elapsed 0:01, ETA 0:00   \n");
  ProgressMeter quiet(nullptr, 10);
  quiet.update(10, 1, 5);
  quiet.finish();  // nothing to write to, nothing written
  CHECK_FALSE(ProgressMeter::wanted(true));  // --quiet
}

TEST_CASE("lane offsets are measured from the grillage's centre line, and a bad one names the offset allowed") {
  // A 10 m x 8 m grillage whose centre line is at y = 4 (lines at y = 0 ... 8).
  auto deck = [](const std::string& vehicle) {
    return vbi_deck("<trestle version=\"1\"><model>\n"
                    "<material id=\"c\" E=\"3e10\" nu=\"0.2\" density=\"2500\"/>\n"
                    "<grillage id=\"g\" origin=\"0 4 0\" length=\"10\" width=\"8\" n_lines=\"5\" n_div=\"10\" thickness=\"0.3\" "
                    "material=\"c\"><support x=\"0\" type=\"pin\"/><support x=\"10\" type=\"roller\"/></grillage>\n"
                    "<truck id=\"t\" body_mass=\"2e4\" pitch_inertia=\"1e5\" roll_inertia=\"2e4\">"
                    "<axle x=\"2\" track=\"2\" ks=\"4e5\" wheel_mass=\"600\" kt=\"1.5e6\"/>"
                    "<axle x=\"-2\" track=\"2\" ks=\"4e5\" wheel_mass=\"600\" kt=\"1.5e6\"/></truck>\n" +
                    vehicle + "</model></trestle>");
  };
  // offset -2: the centre line of the truck at y = 2, its wheels at y = 1 and 3.
  const Deck d = deck("<vehicle id=\"v\" type=\"t\" grillage=\"g\" offset=\"-2\" speed=\"10\"/>\n");
  const auto& v = d.model->find_extension<VbiProblem>()->vehicles[0];
  CHECK_THAT(v.wheel_lanes[0]->position(0)[1], WithinAbs(3, 1e-12));  // the left wheel (+y)
  CHECK_THAT(v.wheel_lanes[1]->position(0)[1], WithinAbs(1, 1e-12));
  // offset -4.5 would put the right wheels at -5.5 m from the centre line: the message names
  // the offset written, the outer lines and the offsets the 2 m track allows.
  CHECK_THROWS_WITH(deck("<vehicle id=\"v\" type=\"t\" grillage=\"g\" offset=\"-4.5\" speed=\"10\"/>\n"),
                    Contains("run.xml:") && Contains("vehicle 'v': offset -4.5 m") && Contains("outer lines at -4 and 4 m") &&
                        Contains("between -3 and 3 m"));
  // The kernel's moving load takes its offset from the same centre line.
  CHECK_THROWS_WITH(deck("<moving_load id=\"m\" grillage=\"g\" offset=\"5\" force=\"1\" speed=\"1\"/>\n"),
                    Contains("run.xml:") && Contains("lane offset 5 m") && Contains("between -4 and 4 m"));
}
