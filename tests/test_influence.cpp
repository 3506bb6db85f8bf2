// Influence lines and trestle static with vehicles, against closed forms written here: the
// simply supported beam (deflection, moment, shear, reaction) and the two-span continuous beam
// (middle reaction and moment by Mueller-Breslau, from the deflections of the released beam),
// and against superposition: an axle train's line is the sum of the unit line at its axles,
// and equals the static analysis of the same train placed at the same positions.
#include <catch2/catch.hpp>

#include <cmath>

#include "io/recorders.hpp"
#include "plugins/vbi/influence.hpp"
#include "plugins/vbi/static_vehicles.hpp"
#include "test_support_vbi.hpp"

using namespace trestle;
using namespace trestle::vbi;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

const double EI = 2e11 * 6.666666666666667e-05;

Deck vbi_deck(const std::string& text) { return read_deck_text("il.xml", text, test::with_vbi()); }

// A 2D beam of 0.5 m elements over `spans` (10 m each), supported at every span end.
std::string beam(int spans, const std::string& model, const std::string& analysis, const std::string& recorders) {
  const int n = 20 * spans;
  std::string s = "<trestle version=\"1\"><model dimension=\"2\">\n"
                  "<material id=\"steel\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/>\n"
                  "<section id=\"rect\" A=\"0.02\" Iy=\"6.666666666666667e-05\"/>\n";
  for (int i = 0; i <= n; ++i) s += "<node id=\"" + std::to_string(i) + "\" x=\"" + test::num(0.5 * i) + "\"/>\n";
  for (int i = 0; i < n; ++i)
    s += "<beam2d id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) + "\" n2=\"" + std::to_string(i + 1) +
         "\" material=\"steel\" section=\"rect\"/>\n";
  s += "<fix node=\"0\" dofs=\"ux uz\"/>\n";
  for (int k = 1; k <= spans; ++k) s += "<fix node=\"" + std::to_string(20 * k) + "\" dofs=\"uz\"/>\n";
  return s + model + "</model>\n<analysis>" + analysis + "</analysis>\n<recorders>" + recorders + "</recorders></trestle>\n";
}

struct Lines {
  std::vector<InfluenceResult> results;
  std::size_t channel(std::size_t line, const std::string& name) const {
    const auto& c = results[line].channels;
    const auto it = std::find(c.begin(), c.end(), name);
    REQUIRE(it != c.end());
    return static_cast<std::size_t>(it - c.begin());
  }
};

Lines influence(const Deck& d) {
  const DofMap map(*d.model);
  const auto recs = make_recorders(d, map, {});
  return {compute_influence(d, map, recs)};
}

}  // namespace

TEST_CASE("influence lines of a simply supported beam equal the closed forms") {
  const double L = 10;
  const Deck d = vbi_deck(beam(1, "", "<influence><line id=\"u\" step=\"0.25\" from=\"0\" to=\"20\"/></influence>",
                               "<node_history name=\"mid\" node=\"10\" dofs=\"uz ry\"/>"
                               "<reaction_history name=\"left\" node=\"0\" dofs=\"uz\"/>"
                               "<element_forces name=\"left_of_mid\" element=\"e9\"/>"
                               "<element_forces name=\"right_of_mid\" element=\"e10\"/>"
                               "<node_history name=\"speed\" node=\"10\" dofs=\"uz\" quantity=\"velocity\"/>"));
  const Lines l = influence(d);
  REQUIRE(l.results.size() == 1);
  const InfluenceResult& r = l.results[0];
  REQUIRE(r.positions.size() == 41);  // 0 to 10 m in 0.25 m
  CHECK(r.positions.back() == L);
  // A velocity has no static influence line: it is left out.
  CHECK(std::find(r.channels.begin(), r.channels.end(), "speed:10_uz") == r.channels.end());
  const auto uz = l.channel(0, "mid:10_uz"), ry = l.channel(0, "mid:10_ry"), R = l.channel(0, "left:0_reaction_uz"),
             M2 = l.channel(0, "left_of_mid:e9_M2"), V1 = l.channel(0, "right_of_mid:e10_V1");
  for (std::size_t i = 0; i < r.positions.size(); ++i) {
    const double a = r.positions[i], b = std::min(a, L - a);  // distance to the nearer support
    // Deflection at midspan under 1 N at a (Maxwell: the deflection at a under 1 N at midspan).
    CHECK_THAT(r.values[i][uz], WithinAbs(-b * (3 * L * L - 4 * b * b) / (48 * EI), 1e-12 * L * L * L / EI));
    // Reaction at the left support: 1 - a / L upwards.
    CHECK_THAT(r.values[i][R], WithinAbs(1 - a / L, 1e-12));
    // Sagging moment at midspan b / 2 = -M2 of the element to its left, the load inside it too.
    CHECK_THAT(-r.values[i][M2], WithinAbs(b / 2, 1e-9));
    // Shear at end 1 of the element right of midspan (the force of the left part on it,
    // upwards): -a / L while the load is left of the cut, 1 - a / L once it stands on the
    // element or beyond. (At a = 5 m the load is on node 10, which the lane gives to either.)
    if (a != 5) CHECK_THAT(r.values[i][V1], WithinAbs(a < 5 ? -a / L : 1 - a / L, 1e-9));
  }
  // Midspan rotation under 1 N at a = L/4. The downward deflection right of the load (x >= a) is
  // w(x) = a (L - x) (2 L x - x^2 - a^2) / (6 EI L); the rotation about y is -d(w up)/dx = dw/dx.
  const auto quarter = static_cast<std::size_t>(10);  // a = 2.5 m
  const double a = r.positions[quarter];
  const double x = L / 2, dw_down = a / (6 * EI * L) * (-(2 * L * x - x * x - a * a) + (L - x) * (2 * L - 2 * x));
  CHECK_THAT(r.values[quarter][ry], WithinRel(dw_down, 1e-9));
  // The envelope: the extremes and the positions that give them.
  const auto env = envelope(r);
  CHECK_THAT(env[uz].min, WithinRel(-L * L * L / (48 * EI), 1e-12));
  CHECK(env[uz].at_min == 5);
  CHECK_THAT(env[R].max, WithinAbs(1, 1e-12));
  CHECK(env[R].at_max == 0);
}

TEST_CASE("influence lines of a two-span continuous beam follow Mueller-Breslau") {
  // Released beam: 2L simply supported; the middle reaction is its deflection at L under 1 N
  // at a, over its deflection at L under 1 N at L: R_B = a (3 L^2 - a^2) / (2 L^3), a <= L.
  const double L = 10;
  const Deck d = vbi_deck(beam(2, "", "<influence><line id=\"u\" step=\"0.5\" from=\"0\" to=\"40\"/></influence>",
                               "<reaction_history name=\"B\" node=\"20\" dofs=\"uz\"/>"
                               "<reaction_history name=\"A\" node=\"0\" dofs=\"uz\"/>"
                               "<element_forces name=\"over_B\" element=\"e19\"/>"));
  const Lines l = influence(d);
  const InfluenceResult& r = l.results[0];
  const auto RB = l.channel(0, "B:20_reaction_uz"), RA = l.channel(0, "A:0_reaction_uz"), M2 = l.channel(0, "over_B:e19_M2");
  REQUIRE(r.positions.size() == 41);
  for (std::size_t i = 0; i < r.positions.size(); ++i) {
    const double s = r.positions[i], a = std::min(s, 2 * L - s);  // by symmetry
    const double rb = a * (3 * L * L - a * a) / (2 * L * L * L);
    CHECK_THAT(r.values[i][RB], WithinAbs(rb, 1e-9));
    // Statics of the whole beam with R_B known: moments about C give R_A.
    const double ra = ((2 * L - s) - rb * L) / (2 * L);
    CHECK_THAT(r.values[i][RA], WithinAbs(ra, 1e-9));
    // Sagging moment over B: R_A L, less the load's moment when it is left of B.
    const double mb = ra * L - (s < L ? L - s : 0.0);
    CHECK_THAT(-r.values[i][M2], WithinAbs(mb, 1e-8));
  }
  // The largest hogging moment over B is -L / (6 sqrt 3) = -0.962 N*m per N, at a = L / sqrt 3 =
  // 5.77 m, between two steps: the envelope finds it at the step a = 6 m (-0.96), or 14 m.
  const auto env = envelope(r);
  CHECK_THAT(-env[M2].max, WithinAbs(-0.96, 1e-8));
  CHECK((env[M2].at_max == 6 || env[M2].at_max == 14));
  CHECK(-env[M2].max > -L / (6 * std::sqrt(3.0)));
}

TEST_CASE("an axle train's influence line is the sum of the unit line at its axles, and trestle static's answer") {
  const std::string truck = "<moving_force id=\"t\"><axle x=\"2\" force=\"60000\"/><axle x=\"-2\" force=\"90000\"/></moving_force>\n"
                            "<vehicle id=\"parked\" type=\"t\" from=\"0\" to=\"20\" speed=\"0\" start=\"0\"/>\n";
  const Deck d = vbi_deck(beam(1, truck,
                               "<influence><line id=\"unit\" step=\"0.5\" from=\"0\" to=\"20\"/>"
                               "<line id=\"train\" load=\"t\" step=\"0.5\" from=\"0\" to=\"20\"/></influence>",
                               "<node_history name=\"mid\" node=\"10\" dofs=\"uz\"/><reaction_history name=\"left\" node=\"0\" dofs=\"uz\"/>"
                               "<element_forces name=\"f\" element=\"e14\"/>"));
  const Lines l = influence(d);
  REQUIRE(l.results.size() == 2);
  const InfluenceResult &unit = l.results[0], &train = l.results[1];
  CHECK(train.positions.front() == -2);  // the front axle enters
  CHECK(train.positions.back() == 12);   // the rear axle leaves
  auto unit_at = [&](double s, std::size_t k) {
    if (s < -1e-9 || s > 10 + 1e-9) return 0.0;  // off the deck
    const auto i = static_cast<std::size_t>(std::lround(s / 0.5));
    REQUIRE(std::abs(unit.positions[i] - s) < 1e-12);
    return unit.values[i][k];
  };
  double scale = 0;
  for (const auto& row : train.values)
    for (double v : row) scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < train.positions.size(); ++i)
    for (std::size_t k = 0; k < train.channels.size(); ++k) {
      const double d_i = train.positions[i];
      const double sum = 60000 * unit_at(d_i + 2, k) + 90000 * unit_at(d_i - 2, k);
      CHECK_THAT(train.values[i][k], WithinAbs(sum, 1e-12 * scale));
    }
  // trestle static with the same train at the same travels (its deck loads: none).
  const DofMap map(*d.model);
  const auto recs = make_recorders(d, map, {});
  const std::vector<double> travel{-2, 1.5, 5, 8.5, 12};
  const auto cases = solve_static_with_vehicles(*d.model, map, *d.model->find_extension<VbiProblem>(), travel);
  const int eq = map.equation(10, Dof::uz);
  for (std::size_t c = 0; c < travel.size(); ++c) {
    const auto i = static_cast<std::size_t>(std::lround((travel[c] + 2) / 0.5));
    CHECK_THAT(cases[c].result.displacement[eq], WithinAbs(train.values[i][0], 1e-12 * scale));
    CHECK_THAT(cases[c].result.reaction[map.fixed_index(0, Dof::uz)], WithinAbs(train.values[i][1], 1e-9 * scale));
  }
  CHECK(cases[0].wheels_on_deck == 1);  // the rear axle is still on the approach
  CHECK(cases[2].wheels_on_deck == 2);
  CHECK_THAT(cases[2].wheel_load, WithinRel(150000, 1e-14));
}

TEST_CASE("trestle static places vehicles by their static axle loads, with the deck's own loads") {
  // A quarter car parked at midspan presses with its weight (m_b + m_w) g; with a nodal load
  // of 1 kN there too, the midspan deflection is (W + 1000) L^3 / (48 EI).
  const std::string model = "<quarter_car id=\"q\" body_mass=\"900\" wheel_mass=\"80\" ks=\"5e4\" kt=\"6e5\"/>\n"
                            "<vehicle id=\"car\" type=\"q\" from=\"0\" to=\"20\" speed=\"12\" start=\"5\"/>\n"
                            "<nodal_load node=\"10\" fz=\"-1000\"/>\n";
  const Deck d = vbi_deck(beam(1, model, "", ""));
  const DofMap map(*d.model);
  const auto cases = solve_static_with_vehicles(*d.model, map, *d.model->find_extension<VbiProblem>(), {0.0, 2.5});
  const double W = 980 * 9.81, L = 10;
  CHECK_THAT(cases[0].result.displacement[map.equation(10, Dof::uz)], WithinRel(-(W + 1000) * L * L * L / (48 * EI), 1e-12));
  CHECK_THAT(cases[0].result.reaction[map.fixed_index(0, Dof::uz)], WithinRel((W + 1000) / 2, 1e-12));
  // 2.5 m further on: the car at x = 7.5 m; the left reaction W / 4 + 500.
  CHECK_THAT(cases[1].result.reaction[map.fixed_index(0, Dof::uz)], WithinRel(W / 4 + 500, 1e-12));
}

TEST_CASE("trestle static with vehicles is guarded like the deck's own loads") {
  // E = 1e-300: the parked car's weight deflects the beam beyond any structure's reach, or overflows.
  std::string text = beam(1, "<quarter_car id=\"q\" body_mass=\"900\" wheel_mass=\"80\" ks=\"5e4\" kt=\"6e5\"/>\n"
                             "<vehicle id=\"car\" type=\"q\" from=\"0\" to=\"20\" speed=\"12\" start=\"5\"/>\n", "", "");
  text.replace(text.find("E=\"2e11\""), 8, "E=\"1e-300\"");
  const Deck d = vbi_deck(text);
  const DofMap map(*d.model);
  CHECK_THROWS_WITH(solve_static_with_vehicles(*d.model, map, *d.model->find_extension<VbiProblem>(), {0.0}),
                    Contains("the static displacement at node") && Contains("check E, A, I and the loads"));
  // An influence line on the same beam: a unit load, the same guard.
  std::string line = beam(1, "", "<influence><line id=\"u\" step=\"0.5\" from=\"0\" to=\"20\"/></influence>",
                          "<node_history name=\"mid\" node=\"10\" dofs=\"uz\"/>");
  line.replace(line.find("E=\"2e11\""), 8, "E=\"1e-300\"");
  CHECK_THROWS_WITH(influence(vbi_deck(line)), Contains("the static displacement at node") && Contains("check E, A, I"));
}

TEST_CASE("trestle static refuses what it cannot honour, naming the place") {
  const std::string car = "<quarter_car id=\"q\" body_mass=\"900\" wheel_mass=\"80\" ks=\"5e4\" kt=\"6e5\"/>\n";
  const Deck rough = vbi_deck(beam(1, car + "<road id=\"b\" type=\"iso8608\" class=\"B\"/>\n"
                                          "<vehicle id=\"car\" type=\"q\" from=\"0\" to=\"20\" speed=\"12\" road=\"b\"/>\n", "", ""));
  const DofMap map(*rough.model);
  CHECK_THROWS_WITH(solve_static_with_vehicles(*rough.model, map, *rough.model->find_extension<VbiProblem>(), {0.0}),
                    Contains("il.xml:") && Contains("vehicle 'car'") && Contains("road profile"));
  const Deck moving = vbi_deck(beam(1, car + "<vehicle id=\"car\" type=\"q\" from=\"0\" to=\"20\" speed=\"12\"/>\n"
                                             "<moving_load id=\"m\" from=\"0\" to=\"20\" force=\"1000\" speed=\"10\"/>\n", "", ""));
  const DofMap map2(*moving.model);
  CHECK_THROWS_WITH(solve_static_with_vehicles(*moving.model, map2, *moving.model->find_extension<VbiProblem>(), {0.0}),
                    Contains("il.xml:") && Contains("<moving_load>"));
}

TEST_CASE("influence input errors name the place") {
  CHECK_THROWS_WITH(vbi_deck(beam(1, "", "<influence><line id=\"u\" load=\"bus\" step=\"0.5\" from=\"0\" to=\"20\"/></influence>", "")),
                    Contains("il.xml:") && Contains("no vehicle type 'bus'"));
  CHECK_THROWS_WITH(vbi_deck(beam(1, "", "<influence><line id=\"u\" step=\"0.5\" from=\"0\" to=\"20\" surface=\"true\"/></influence>", "")),
                    Contains("il.xml:") && Contains("needs a grillage lane"));
  CHECK_THROWS_WITH(vbi_deck(beam(1, "", "<influence><line id=\"u\" step=\"0\" from=\"0\" to=\"20\"/></influence>", "")),
                    Contains("il.xml:") && Contains("step"));
}

TEST_CASE("beam_line: a continuous beam in a few lines, its spans supported, its stations named") {
  // Two 10 m spans of 20 divisions each, the middle support by the spans, a named station at
  // 5 m: its influence lines equal those of the hand-written beam above (Mueller-Breslau).
  const Deck d = vbi_deck("<trestle version=\"1\"><model dimension=\"2\">\n"
                          "<material id=\"steel\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/>\n"
                          "<section id=\"rect\" A=\"0.02\" Iy=\"6.666666666666667e-05\"/>\n"
                          "<beam_line id=\"b\" spans=\"10 10\" n_div=\"20\" material=\"steel\" section=\"rect\">"
                          "<station name=\"quarter\" x=\"5\"/></beam_line>\n"
                          "</model><analysis><influence><line id=\"u\" step=\"0.5\" from=\"b.0\" to=\"b.40\"/></influence></analysis>\n"
                          "<recorders><reaction_history name=\"B\" node=\"b.20\" dofs=\"uz\"/>"
                          "<node_history name=\"q\" node=\"b.quarter\" dofs=\"uz\"/></recorders></trestle>\n");
  const Model& m = *d.model;
  CHECK(m.n_nodes() == 41);
  CHECK(m.elements().size() == 40);
  CHECK(m.nodes()[m.node_index("b.quarter")].x[0] == 5);
  const DofMap map(m);
  CHECK(map.n_fixed() == 4);  // ux uz at the pin, uz at the two rollers
  CHECK(map.fixed_index(m.node_index("b.40"), Dof::uz) >= 0);
  const Lines l = influence(d);
  const InfluenceResult& r = l.results[0];
  const double L = 10;
  for (std::size_t i = 0; i < r.positions.size(); ++i) {
    const double a = std::min(r.positions[i], 2 * L - r.positions[i]);
    CHECK_THAT(r.values[i][0], WithinAbs(a * (3 * L * L - a * a) / (2 * L * L * L), 1e-9));
  }
  CHECK_THROWS_WITH(vbi_deck("<trestle version=\"1\"><model dimension=\"2\">\n"
                             "<material id=\"steel\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/>\n"
                             "<section id=\"rect\" A=\"0.02\" Iy=\"1e-4\"/>\n"
                             "<beam_line id=\"b\" length=\"10\" n_div=\"4\" material=\"steel\" section=\"rect\">\n"
                             "<support x=\"12\" type=\"pin\"/></beam_line></model></trestle>"),
                    Contains("il.xml:5:") && Contains("x = 12 m lies off beam_line 'b' (0 to 10 m)"));
}

TEST_CASE("grillage spans: a support line at every span end, so a two-span deck carries R_B by Mueller-Breslau") {
  // Loads in proportion to each longitudinal line's width share (the edges carry half) bend
  // the grillage as one beam: the middle support line takes a (3 L^2 - a^2) / (2 L^3) of them
  // for a line of loads at a.
  const Deck d = vbi_deck("<trestle version=\"1\"><model>\n"
                          "<material id=\"c\" E=\"3e10\" nu=\"0.2\" density=\"2500\"/>\n"
                          "<grillage id=\"g\" spans=\"10 10\" width=\"6\" n_lines=\"4\" n_div=\"4\" thickness=\"0.4\" material=\"c\"/>\n"
                          "<nodal_load node=\"@2.5,-3,0\" fz=\"-1000\"/><nodal_load node=\"@2.5,-1,0\" fz=\"-2000\"/>"
                          "<nodal_load node=\"@2.5,1,0\" fz=\"-2000\"/><nodal_load node=\"@2.5,3,0\" fz=\"-1000\"/>\n"
                          "</model></trestle>");
  const DofMap map(*d.model);
  const StaticResult s = solve_static(*d.model, map);
  double middle = 0, total = 0;
  for (std::size_t k = 0; k < map.n_fixed(); ++k) {
    const DofRef& f = map.fixed_dof(k);
    if (f.dof != Dof::uz) continue;
    total += s.reaction[static_cast<Eigen::Index>(k)];
    if (d.model->nodes()[f.node].x[0] == 10) middle += s.reaction[static_cast<Eigen::Index>(k)];
  }
  const double a = 2.5, L = 10;
  CHECK_THAT(total, WithinRel(6000, 1e-12));
  CHECK_THAT(middle, WithinRel(6000 * a * (3 * L * L - a * a) / (2 * L * L * L), 1e-9));
}

TEST_CASE("beam_line in 3D: frame3d members, pins that restrain torsion, PL^3 / 48 EI at midspan") {
  const Deck d = vbi_deck("<trestle version=\"1\"><model dimension=\"3\">\n"
                          "<material id=\"steel\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/>\n"
                          "<section id=\"s\" A=\"0.02\" Iy=\"6.666666666666667e-05\" Iz=\"1e-5\" J=\"2e-5\"/>\n"
                          "<beam_line id=\"b\" length=\"10\" n_div=\"8\" material=\"steel\" section=\"s\">"
                          "<support x=\"0\" type=\"pin\"/><support x=\"10\" type=\"roller\" fix=\"ux\"/>"
                          "<station name=\"mid\" x=\"5\"/></beam_line>\n"
                          "<nodal_load node=\"b.mid\" fz=\"-1000\"/></model></trestle>\n");
  CHECK(d.model->elements().front()->type() == "frame3d");
  const DofMap map(*d.model);
  const StaticResult s = solve_static(*d.model, map);
  CHECK_THAT(dof_value(map, s.displacement, d.model->node_index("b.mid"), Dof::uz), WithinRel(-1000.0 * 1000 / (48 * EI), 1e-12));
}
