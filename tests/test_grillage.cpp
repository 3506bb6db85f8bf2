// The grillage generator on the seed paper's lab plate (3 m x 0.8 m x 12 mm Q235 steel,
// supports 0.1 m from each end): its mass, a width-uniform load against beam theory, its
// first vertical mode against a 2D beam model of the same plate, and convergence under
// refinement, printed beside the seed paper's Table 3.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "core/dof_map.hpp"
#include "elements/grillage.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/static_solver.hpp"
#include "test_support.hpp"

using namespace trestle;
using Catch::Matchers::WithinRel;

namespace {

constexpr double E = 2.06e11, nu = 0.3, rho = 7850, t = 0.012, W = 0.8, Ltot = 3.0, a = 0.1;
constexpr double span = Ltot - 2 * a;

std::string material() {
  return "<material id=\"q235\" E=\"2.06e11\" nu=\"0.3\" density=\"7850\"/>\n";
}

std::string plate(int n_lines, int n_div, const std::string& extra = "") {
  return test::in_model(material() + "<grillage id=\"p\" length=\"3\" width=\"0.8\" n_lines=\"" + std::to_string(n_lines) +
                        "\" n_div=\"" + std::to_string(n_div) + "\" thickness=\"0.012\" material=\"q235\">\n"
                        "<support x=\"0.1\" type=\"pin\"/><support x=\"2.9\" type=\"roller\"/></grillage>\n" + extra);
}

double element_mass_z(const Model& m) {
  double total = 0;
  for (const auto& e : m.elements()) {
    if (!e->has_mass()) continue;
    Eigen::VectorXd r = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(e->dofs().size()));
    for (std::size_t i = 0; i < e->dofs().size(); ++i)
      if (e->dofs()[i].dof == Dof::uz) r[static_cast<Eigen::Index>(i)] = 1;
    total += r.dot(e->mass() * r);
  }
  return total;
}

double first_vertical_hz(const Model& m) {
  const DofMap map(m);
  ModalOptions o;
  o.n_modes = 6;
  const auto r = solve_modal(m, map, o);
  const auto k = nth_mode_in_direction(r, 2);
  REQUIRE(k >= 0);
  return r.frequency_hz(k);
}

double midspan_deflection(const Deck& d) {
  const DofMap map(*d.model);
  const auto r = solve_static(*d.model, map);
  return dof_value(map, r.displacement, d.model->node_index("@1.5,0,0"), Dof::uz);
}

}  // namespace

TEST_CASE("lab plate grillage carries the plate's mass once: 226.08 kg") {
  const Deck d = test::deck(plate(5, 30));
  CHECK_THAT(element_mass_z(*d.model), WithinRel(Ltot * W * t * rho, 1e-12));
  CHECK_THAT(Ltot * W * t * rho, WithinRel(226.08, 1e-12));
}

TEST_CASE("a load spread across the width by width share: every line deflects as a beam") {
  // 120 N at midspan shared between lines in proportion to their width: no transverse
  // bending or twist, so each line is a beam of the plate's bending stiffness E W t^3 / 12.
  const int n_lines = 5;
  std::string loads;
  for (int j = 0; j < n_lines; ++j) {
    const double share = (j == 0 || j == n_lines - 1) ? 0.5 / (n_lines - 1) : 1.0 / (n_lines - 1);
    loads += "<nodal_load node=\"@1.5," + test::num(-W / 2 + W * j / (n_lines - 1)) + ",0\" fz=\"" +
             test::num(-120.0 * share) + "\"/>\n";
  }
  const Deck d = test::deck(plate(n_lines, 30, loads));
  const DofMap map(*d.model);
  const auto r = solve_static(*d.model, map);
  const double EI = E * W * t * t * t / 12;
  const double beam = -120.0 * span * span * span / (48 * EI);
  for (int j = 0; j < n_lines; ++j) {
    const double y = -W / 2 + W * j / (n_lines - 1);
    const auto node = d.model->node_at({1.5, y, 0});
    CHECK_THAT(dof_value(map, r.displacement, node, Dof::uz), WithinRel(beam, 1e-9));
  }
}

TEST_CASE("first vertical mode of the grillage equals a 2D beam model of the same plate") {
  // The first vertical mode is uniform across the width, so the grillage must reproduce the
  // beam with overhangs on the same stations (a second method in the program).
  const int n_div = 30;
  std::string beam = "<material id=\"q235\" E=\"2.06e11\" nu=\"0.3\" density=\"7850\"/>\n"
                     "<section id=\"plate\" A=\"" + test::num(W * t) + "\" Iy=\"" +
                     test::num(W * t * t * t / 12) + "\"/>\n";
  for (int i = 0; i <= n_div; ++i) beam += "<node id=\"" + std::to_string(i) + "\" x=\"" + test::num(Ltot * i / n_div) + "\"/>\n";
  for (int i = 0; i < n_div; ++i)
    beam += "<beam2d id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) + "\" n2=\"" + std::to_string(i + 1) +
            "\" material=\"q235\" section=\"plate\"/>\n";
  beam += "<fix node=\"1\" dofs=\"ux uz\"/><fix node=\"29\" dofs=\"uz\"/>\n";
  const Deck b = test::deck(test::in_model(beam, 2));
  const Deck g = test::deck(plate(5, n_div));
  CHECK_THAT(first_vertical_hz(*g.model), WithinRel(first_vertical_hz(*b.model), 1e-9));
}

TEST_CASE("lab plate: midspan deflection under 120 N and first vertical frequency converge with refinement") {
  struct Row {
    int n_lines, n_div;
    double deflection_mm, frequency_hz;
  };
  std::vector<Row> rows;
  for (auto [n_lines, n_div] : {std::pair{3, 10}, {5, 20}, {9, 40}, {17, 80}}) {
    const Deck d = test::deck(plate(n_lines, n_div, "<nodal_load node=\"@1.5,0,0\" fz=\"-120\"/>\n"));
    rows.push_back({n_lines, n_div, -1e3 * midspan_deflection(d), first_vertical_hz(*d.model)});
  }
  std::printf("\nLab plate grillage under 120 N at midspan, beside the seed paper's Table 3\n");
  std::printf("  %-26s %16s %14s\n", "model", "deflection (mm)", "f1 vert. (Hz)");
  for (const auto& r : rows) {
    const std::string name = "Trestle " + std::to_string(r.n_lines) + " lines x " + std::to_string(r.n_div) + " div";
    std::printf("  %-26s %16.4f %14.4f\n", name.c_str(), r.deflection_mm, r.frequency_hz);
  }
  std::printf("  %-26s %16.4f %14.4f\n", "beam theory (E W t^3/12)", 120.0 * span * span * span / (48 * E * W * t * t * t / 12) * 1e3,
              0.0);
  std::printf("  %-26s %16.4f %14.4f\n", "seed Table 3, FE", 2.451, 3.1343);
  std::printf("  %-26s %16.4f %14.4f\n", "seed Table 3, measured", 2.567, 3.000);
  // Successive changes shrink, and the finest two meshes agree closely.
  for (std::size_t i = 2; i < rows.size(); ++i) {
    CHECK(std::abs(rows[i].deflection_mm - rows[i - 1].deflection_mm) <
          std::abs(rows[i - 1].deflection_mm - rows[i - 2].deflection_mm));
    CHECK(std::abs(rows[i].frequency_hz - rows[i - 1].frequency_hz) <
          std::abs(rows[i - 1].frequency_hz - rows[i - 2].frequency_hz));
  }
  CHECK_THAT(rows.back().deflection_mm, WithinRel(rows[rows.size() - 2].deflection_mm, 5e-3));
  CHECK_THAT(rows.back().frequency_hz, WithinRel(rows[rows.size() - 2].frequency_hz, 1e-4));
}

TEST_CASE("grillage support off the deck is an input error") {
  const std::string deck = test::in_model(material() +
      "<grillage id=\"p\" length=\"3\" width=\"0.8\" n_lines=\"3\" n_div=\"6\" thickness=\"0.012\" material=\"q235\">\n"
      "<support x=\"3.5\" type=\"pin\"/></grillage>\n");
  CHECK_THROWS_WITH(test::deck(deck), Catch::Matchers::Contains("lies off grillage 'p'") &&
                                          Catch::Matchers::Contains("test.xml:5:"));
}
