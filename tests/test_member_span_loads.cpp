// Element end forces with a load standing inside the recorded member: K u less the member's
// fixed-end forces are its true end forces. Checked against the simply supported beam's closed
// forms (written here) for loads at every position, inside the member included, in 2D (beam2d)
// and 3D (frame3d), statically (influence lines, trestle static's placed vehicles, the DAF's
// crawl) and along slow crossings (trestle transient's <moving_load>, trestle run's vehicle).
#include <catch2/catch.hpp>

#include <cmath>

#include "io/recorders.hpp"
#include "io/transient_setup.hpp"
#include "plugins/vbi/bridge_dafs.hpp"
#include "plugins/vbi/coupled_solver.hpp"
#include "plugins/vbi/influence.hpp"
#include "plugins/vbi/peak_window.hpp"
#include "plugins/vbi/static_responses.hpp"
#include "test_support_vbi.hpp"

using namespace trestle;
using namespace trestle::vbi;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

const double L = 10;

// A simply supported 10 m beam of ten 1 m members e0..e9 (nodes 0..10), beam2d in 2D or
// frame3d in 3D (torsion and lateral motion held at the supports). e4 runs from 4 to 5 m.
std::string beam(int dim, const std::string& model, const std::string& analysis, const std::string& recorders) {
  std::string s = "<trestle version=\"1\"><model dimension=\"" + std::to_string(dim) + "\">\n"
                  "<material id=\"steel\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/>\n"
                  "<section id=\"rect\" A=\"0.02\" Iy=\"6.666666666666667e-05\" Iz=\"1e-5\" J=\"2e-5\"/>\n";
  for (int i = 0; i <= 10; ++i) s += "<node id=\"" + std::to_string(i) + "\" x=\"" + std::to_string(i) + "\"/>\n";
  for (int i = 0; i < 10; ++i)
    s += std::string(dim == 2 ? "<beam2d" : "<frame3d") + " id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) +
         "\" n2=\"" + std::to_string(i + 1) + "\" material=\"steel\" section=\"rect\"/>\n";
  s += dim == 2 ? "<fix node=\"0\" dofs=\"ux uz\"/><fix node=\"10\" dofs=\"uz\"/>\n"
                : "<fix node=\"0\" dofs=\"ux uy uz rx\"/><fix node=\"10\" dofs=\"uy uz rx\"/>\n";
  return s + model + "</model>\n<analysis>" + analysis + "</analysis>\n<recorders>" + recorders + "</recorders></trestle>\n";
}

Deck vbi_deck(const std::string& text) { return read_deck_text("span.xml", text, test::with_vbi()); }

// Sagging moment at x of the simply supported beam under a downward P at a: P a b / L at the
// load, P b x / L left of it, P a (L - x) / L right of it (b = L - a).
double moment(double P, double a, double x) { return x <= a ? P * (L - a) * x / L : P * a * (L - x) / L; }
// Shear at x (the force of the part left of x on the part right of it, upwards).
double shear(double P, double a, double x) { return x < a ? -P * (L - a) / L : P * a / L; }

// The channel index of `name` (as "recorder:channel") in an influence result.
std::size_t channel(const InfluenceResult& r, const std::string& name) {
  const auto it = std::find(r.channels.begin(), r.channels.end(), name);
  REQUIRE(it != r.channels.end());
  return static_cast<std::size_t>(it - r.channels.begin());
}

// The channel labels of member e4: the beam2d's M is the frame3d's My (both theta = -dw/dx).
struct Labels {
  std::string V1, M1, M2;
};
Labels labels(int dim) { return dim == 2 ? Labels{"e4_V1", "e4_M1", "e4_M2"} : Labels{"e4_Vz1", "e4_My1", "e4_My2"}; }

}  // namespace

TEST_CASE("influence lines of a member's end forces equal the closed forms with the load inside the member") {
  for (int dim : {2, 3}) {
    INFO("dimension " << dim);
    // A step of 0.05 m: 19 positions strictly inside e4 (4 to 5 m), at every xi.
    const Deck d = vbi_deck(beam(dim, "", "<influence><line id=\"u\" step=\"0.05\" from=\"0\" to=\"10\"/></influence>",
                                 "<element_forces name=\"f\" element=\"e4\"/>"));
    const DofMap map(*d.model);
    const auto recs = make_recorders(d, map, {});
    const auto lines = compute_influence(d, map, recs);
    REQUIRE(lines.size() == 1);
    const InfluenceResult& r = lines[0];
    const Labels c = labels(dim);
    const auto V1 = channel(r, "f:" + c.V1), M1 = channel(r, "f:" + c.M1), M2 = channel(r, "f:" + c.M2);
    int inside = 0;
    for (std::size_t i = 0; i < r.positions.size(); ++i) {
      const double a = r.positions[i];
      inside += a > 4 + 1e-9 && a < 5 - 1e-9;
      INFO("load at " << a << " m");
      // Sagging moment = M1 at end 1 (x = 4) and -M2 at end 2 (x = 5); the end-1 shear is the
      // force the node (the part left of x = 4) applies to the member, upwards.
      CHECK_THAT(r.values[i][M1], WithinAbs(moment(1, a, 4), 1e-9));
      CHECK_THAT(-r.values[i][M2], WithinAbs(moment(1, a, 5), 1e-9));
      // (At a = 4 m the force is on node 4, which the lane may give to e3 or to e4.)
      if (std::abs(a - 4) > 1e-9) CHECK_THAT(r.values[i][V1], WithinAbs(-shear(1, a, 4), 1e-9));
    }
    CHECK(inside == 19);
  }
}

TEST_CASE("a placed vehicle's static end forces and the DAF's crawl see the load inside the member") {
  const double P = 1e4;
  for (int dim : {2, 3}) {
    INFO("dimension " << dim);
    // A single force parked at 4.3 m: inside e4 (xi = 0.3), the midspan section at its end 2.
    const Deck d = vbi_deck(beam(dim, "<moving_force id=\"f\"><axle force=\"10000\"/></moving_force>\n"
                                      "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"10\" speed=\"0\" start=\"4.3\"/>\n",
                                 "", "<element_forces name=\"f\" element=\"e4\"/>"));
    const DofMap map(*d.model);
    const auto recs = make_recorders(d, map, {});
    const auto& problem = *d.model->find_extension<VbiProblem>();
    StaticResponses statics(*d.model, map);
    for (double travel : {0.0, 0.2, 0.45, 0.7, 1.0}) {
      const double a = 4.3 + travel;
      INFO("load at " << a << " m");
      SparseLoad load;
      add_static_wheel_loads(map, problem, [&](std::size_t) { return problem.vehicles[0].start + travel; }, load);
      const ResponseView& view = statics.solve(load);
      const auto& ch = recs[0]->channels();
      const Labels c = labels(dim);
      auto value = [&](const std::string& n) {
        for (const auto& x : ch)
          if (x.name == n) return x.value(view);
        FAIL("no channel " << n);
        return 0.0;
      };
      CHECK_THAT(value(c.M1), WithinAbs(moment(P, a, 4), 1e-9 * P));
      CHECK_THAT(-value(c.M2), WithinAbs(moment(P, a, 5), 1e-9 * P));
      CHECK_THAT(value(c.V1), WithinAbs(-shear(P, a, 4), 1e-9 * P));
    }
  }
}

TEST_CASE("the DAF's static crawl takes its peaks with the load inside the member") {
  const double P = 1e4;
  const Deck d = vbi_deck(beam(2, "<moving_force id=\"f\"><axle force=\"10000\"/></moving_force>\n"
                                  "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"10\" speed=\"1\" start=\"4.3\"/>\n",
                               "<transient dt=\"0.01\" duration=\"0.5\"/>", "<element_forces name=\"f\" element=\"e4\"/>"));
  const DofMap map(*d.model);
  const auto recs = make_recorders(d, map, {});
  const auto dafs = bridge_dafs(d, map, *d.model->find_extension<VbiProblem>(), recs, {0.0, 0.5});
  // Over [0, 0.5] s the force runs from 4.3 to 4.8 m, inside e4 all the time: the sagging
  // moment at x = 4 (M1) is largest with it at 4.3 m, the one at x = 5 (-M2) at 4.8 m.
  int found = 0;
  for (const auto& x : dafs) {
    if (x.channel == "f:e4_M1") {
      ++found;
      CHECK_THAT(x.static_peak, WithinRel(moment(P, 4.3, 4), 1e-9));
    }
    if (x.channel == "f:e4_M2") {
      ++found;
      CHECK_THAT(x.static_peak, WithinRel(-moment(P, 4.8, 5), 1e-9));
    }
  }
  CHECK(found == 2);
}

TEST_CASE("end forces along a slow crossing equal the static closed form, loads inside the member included") {
  // A force crossing at 0.5 m/s: the speed parameter v / (2 f1 L) is about 0.005, and 5 %
  // Rayleigh damping at the first two modes (4.58 and 18.3 Hz) settles what the entry sets
  // ringing, so the response is quasi-static to 0.04 % of P L / 4 (measured). Without the
  // fixed-end forces the moment at the member's ends is off by up to P Le / 8 = P L / 80 (5 %
  // of P L / 4) while the force is inside e4.
  const double P = 1e4, v = 0.5;
  const std::string damping = "<transient dt=\"0.01\" duration=\"20\"/><rayleigh zeta=\"0.05\" f1=\"4.58\" f2=\"18.3\"/>";
  const std::string recorders = "<element_forces name=\"f\" element=\"e4\"/>";
  auto check_history = [&](const HistoryRecorder& rec, int dim) {
    const Labels c = labels(dim);
    std::size_t M1 = 0, M2 = 0;
    for (std::size_t k = 0; k < rec.channels().size(); ++k) {
      if (rec.channels()[k].name == c.M1) M1 = k + 1;  // + 1: the rows start with the time
      if (rec.channels()[k].name == c.M2) M2 = k + 1;
    }
    REQUIRE(M1 > 0);
    REQUIRE(M2 > 0);
    int inside = 0;
    for (const auto& row : rec.rows()) {
      const double a = v * row[0];
      if (a < 2 || a > 8) continue;  // after the entry's ringing has died down
      INFO("t = " << row[0] << " s, load at " << a << " m");
      inside += a > 4 && a < 5;
      CHECK_THAT(row[M1], WithinAbs(moment(P, a, 4), 0.001 * P * L / 4));
      CHECK_THAT(-row[M2], WithinAbs(moment(P, a, 5), 0.001 * P * L / 4));
    }
    CHECK(inside > 150);
  };
  for (int dim : {2, 3}) {
    INFO("dimension " << dim);
    SECTION("trestle transient with a <moving_load>, dimension " + std::to_string(dim)) {
      const Deck k = vbi_deck(beam(dim, "<moving_load id=\"m\" from=\"0\" to=\"10\" force=\"10000\" speed=\"0.5\"/>\n", damping,
                                   recorders));
      const DofMap map(*k.model);
      const TransientSettings s = transient_settings(k, map, resolve_rayleigh(k, map));
      auto recs = make_recorders(k, map, s.rayleigh);
      std::vector<StepObserver*> obs{recs[0].get()};
      run_transient(*k.model, map, s, obs);
      check_history(*recs[0], dim);
    }
    SECTION("trestle run with a moving_force vehicle, dimension " + std::to_string(dim)) {
      const Deck d = vbi_deck(beam(dim, "<moving_force id=\"f\"><axle force=\"10000\"/></moving_force>\n"
                                        "<vehicle id=\"v\" type=\"f\" from=\"0\" to=\"10\" speed=\"0.5\"/>\n",
                                   damping, recorders));
      const DofMap map(*d.model);
      const TransientSettings s = transient_settings(d, map, resolve_rayleigh(d, map));
      auto recs = make_recorders(d, map, s.rayleigh);
      std::vector<StepObserver*> obs{recs[0].get()};
      CoupledRun(*d.model, map, *d.model->find_extension<VbiProblem>(), s).run(obs, {});
      check_history(*recs[0], dim);
    }
  }
}

TEST_CASE("a moving mass's inertia stands on the member too: the kernel's <moving_load mass> equals a moving_mass vehicle") {
  // Two routes to the same physics (Newmark: both weight the inertia alike): the kernel puts the
  // mass in the equations, the run takes it through a rigid contact force m (g + z''). Both
  // must give the same end forces of e4 while the mass crosses it; at 20 m/s m z'' is a few
  // percent of m g, so leaving the inertia out of either route's fixed-end forces would show.
  const std::string analysis = "<transient dt=\"0.0005\" duration=\"0.5\"/><vbi coupling=\"monolithic\"/>";
  const std::string lane = "from=\"0\" to=\"10\" speed=\"20\" start=\"0\"";
  const std::string recorders = "<element_forces name=\"f\" element=\"e4\"/>";
  const Deck kernel = vbi_deck(beam(2, "<moving_load id=\"m\" " + lane + " mass=\"2000\"/>\n", analysis, recorders));
  const DofMap kmap(*kernel.model);
  auto krecs = make_recorders(kernel, kmap, {});
  std::vector<StepObserver*> kobs{krecs[0].get()};
  run_transient(*kernel.model, kmap, transient_settings(kernel, kmap, {}), kobs);

  const Deck run = vbi_deck(beam(2, "<moving_mass id=\"mm\"><axle mass=\"2000\"/></moving_mass>\n<vehicle id=\"v\" type=\"mm\" " +
                                        lane + "/>\n", analysis, recorders));
  const DofMap map(*run.model);
  auto recs = make_recorders(run, map, {});
  std::vector<StepObserver*> obs{recs[0].get()};
  CoupledRun coupled(*run.model, map, *run.model->find_extension<VbiProblem>(), transient_settings(run, map, {}));
  // The contact force while the mass is inside e4 (4 to 5 m: 0.2 to 0.25 s), against m g.
  struct Force final : VbiObserver {
    double largest_inertia = 0;
    void observe(const CoupledRun& r) override {
      const double x = r.contacts()[0].position;
      if (x > 4 && x < 5) largest_inertia = std::max(largest_inertia, std::abs(r.contacts()[0].force - 2000 * 9.81));
    }
  } force;
  std::vector<VbiObserver*> vobs{&force};
  coupled.run(obs, vobs);
  CHECK(force.largest_inertia > 0.01 * 2000 * 9.81);

  const auto& a = krecs[0]->rows();
  const auto& b = recs[0]->rows();
  REQUIRE(a.size() == b.size());
  double scale = 0, worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 1; k < a[i].size(); ++k) scale = std::max(scale, std::abs(a[i][k]));
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 1; k < a[i].size(); ++k) worst = std::max(worst, std::abs(a[i][k] - b[i][k]));
  CHECK(worst <= 1e-9 * scale);
}

TEST_CASE("a load between two grillage lines: each line's member takes its share, by its own equilibrium") {
  // The lane 0.05 m from line 3 (y = 0) towards line 4 (y = 0.2): 0.75 of the load on line 3,
  // 0.25 on line 4 (linear across), none on line 2. A member's end forces (the forces its
  // nodes apply to it) balance the loads standing on it: Vz1 + Vz2 = its share of the 1 N
  // while the load is inside it (1.6 to 1.7 m), 0 elsewhere. K u alone always sums to 0.
  const Deck d = vbi_deck(R"(<trestle version="1"><model>
  <material id="steel" E="2.06e11" nu="0.3" density="7850"/>
  <grillage id="plate" length="3.0" width="0.8" n_lines="5" n_div="30" thickness="0.012" material="steel">
    <support x="0.1" type="pin"/><support x="2.9" type="roller"/></grillage>
</model><analysis><influence><line id="u" step="0.01" grillage="plate" offset="0.05"/></influence></analysis>
<recorders><element_forces name="l2" element="plate.L2.17"/><element_forces name="l3" element="plate.L3.17"/>
  <element_forces name="l4" element="plate.L4.17"/></recorders></trestle>)");
  const DofMap map(*d.model);
  const auto recs = make_recorders(d, map, {});
  const auto lines = compute_influence(d, map, recs);
  REQUIRE(lines.size() == 1);
  const InfluenceResult& r = lines[0];
  int inside = 0;
  for (const auto& [line, share] : {std::pair{"l2:plate.L2.17", 0.0}, std::pair{"l3:plate.L3.17", 0.75},
                                     std::pair{"l4:plate.L4.17", 0.25}}) {
    const auto V1 = channel(r, std::string(line) + "_Vz1"), V2 = channel(r, std::string(line) + "_Vz2");
    for (std::size_t i = 0; i < r.positions.size(); ++i) {
      const double s = r.positions[i];
      const bool on = s > 1.6 + 1e-9 && s < 1.7 - 1e-9;
      if (std::abs(s - 1.6) < 1e-9 || std::abs(s - 1.7) < 1e-9) continue;  // on a node: either member's
      inside += on;
      INFO(line << ", load at " << s << " m");
      CHECK_THAT(r.values[i][V1] + r.values[i][V2], WithinAbs(on ? share : 0.0, 1e-9));
    }
  }
  CHECK(inside == 3 * 9);
}
