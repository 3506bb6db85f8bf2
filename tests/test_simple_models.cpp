// Simply supported beams, springs and masses from decks, against closed-form results.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/assembly.hpp"
#include "core/dof_map.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/static_solver.hpp"
#include "test_support.hpp"

using namespace trestle;
using Catch::Matchers::WithinRel;
using std::numbers::pi;

namespace {

constexpr double E = 2.0e11, rho = 7850, b = 0.1, h = 0.2, span = 10.0;
constexpr double A = b * h, I = b * h * h * h / 12;

// A 2D simply supported beam of n beam2d elements; `extra` goes inside <model>.
std::string ss_beam(int n, const std::string& extra = "") {
  std::string s = "<material id=\"steel\" E=\"" + test::num(E) + "\" nu=\"0.3\" density=\"" + test::num(rho) + "\"/>\n";
  s += "<section id=\"rect\" A=\"" + test::num(A) + "\" Iy=\"" + test::num(I) + "\"/>\n";
  char buf[200];
  for (int i = 0; i <= n; ++i) {
    std::snprintf(buf, sizeof buf, "<node id=\"%d\" x=\"%.17g\"/>\n", i, span * i / n);
    s += buf;
  }
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "<beam2d id=\"e%d\" n1=\"%d\" n2=\"%d\" material=\"steel\" section=\"rect\"/>\n", i, i, i + 1);
    s += buf;
  }
  s += "<fix node=\"0\" dofs=\"ux uz\"/>\n<fix node=\"" + std::to_string(n) + "\" dofs=\"uz\"/>\n";
  return test::in_model(s + extra, 2);
}

double uz(const Deck& d, const DofMap& map, const StaticResult& r, const std::string& node) {
  return dof_value(map, r.displacement, d.model->node_index(node), Dof::uz);
}

}  // namespace

TEST_CASE("simply supported beam: midspan deflection under a point load") {
  const double P = 5000;
  const Deck d = test::deck(ss_beam(8, "<nodal_load node=\"4\" fz=\"-5000\"/>\n"));
  const DofMap map(*d.model);
  const auto r = solve_static(*d.model, map);
  CHECK_THAT(uz(d, map, r, "4"), WithinRel(-P * span * span * span / (48 * E * I), 1e-9));
  // Reactions: half the load at each support, upwards.
  const int k0 = map.fixed_index(d.model->node_index("0"), Dof::uz);
  CHECK_THAT(r.reaction[k0], WithinRel(P / 2, 1e-9));
}

TEST_CASE("simply supported beam: midspan deflection under a uniform load") {
  // Consistent nodal loads of a uniform load w on elements of length a: w a at interior nodes,
  // w a / 2 at the ends, and end moments +-w a^2 / 12 (interior moments cancel). Cubic
  // elements then give the exact nodal deflections.
  const int n = 10;
  const double w = 2000, a = span / n;
  std::string loads;
  for (int i = 0; i <= n; ++i) {
    const double f = (i == 0 || i == n) ? w * a / 2 : w * a;
    loads += "<nodal_load node=\"" + std::to_string(i) + "\" fz=\"" + test::num(-f) + "\"/>\n";
  }
  loads += "<nodal_load node=\"0\" my=\"" + test::num(w * a * a / 12) + "\"/>\n";
  loads += "<nodal_load node=\"" + std::to_string(n) + "\" my=\"" + test::num(-w * a * a / 12) + "\"/>\n";
  const Deck d = test::deck(ss_beam(n, loads));
  const DofMap map(*d.model);
  const auto r = solve_static(*d.model, map);
  CHECK_THAT(uz(d, map, r, "5"), WithinRel(-5 * w * std::pow(span, 4) / (384 * E * I), 1e-9));
  // End rotation w L^3 / (24 EI); theta_y = -dw/dx is positive at the left end for a sagging beam.
  CHECK_THAT(dof_value(map, r.displacement, 0, Dof::ry), WithinRel(w * std::pow(span, 3) / (24 * E * I), 1e-9));
}

TEST_CASE("simply supported beam: first five bending frequencies with 20 elements") {
  const Deck d = test::deck(ss_beam(20));
  const DofMap map(*d.model);
  ModalOptions o;
  o.n_modes = 8;
  const auto r = solve_modal(*d.model, map, o);
  // Bending modes are those whose shape is mostly vertical (the others are axial).
  std::vector<double> bending;
  for (Eigen::Index k = 0; k < r.n_modes(); ++k) {
    double ux2 = 0, uz2 = 0;
    for (std::size_t eq = 0; eq < map.n_free(); ++eq) {
      const double v = r.shapes(static_cast<Eigen::Index>(eq), k);
      if (map.free_dof(eq).dof == Dof::ux) ux2 += v * v;
      if (map.free_dof(eq).dof == Dof::uz) uz2 += v * v;
    }
    if (uz2 > ux2) bending.push_back(r.frequency_hz(k));
  }
  REQUIRE(bending.size() >= 5);
  for (int n = 1; n <= 5; ++n) {
    const double exact = std::pow(n * pi / span, 2) * std::sqrt(E * I / (rho * A)) / (2 * pi);
    INFO("mode " << n << ": " << bending[n - 1] << " Hz, exact " << exact << " Hz");
    CHECK_THAT(bending[n - 1], WithinRel(exact, 1e-3));
  }
}

TEST_CASE("springs in series and in parallel") {
  // 2D: node a on two parallel springs to the ground; node b on a spring from a (series).
  const std::string deck = test::in_model(R"(
<node id="a"/><node id="b" x="1"/>
<fix node="a" dofs="ux ry"/><fix node="b" dofs="ux ry"/>
<spring id="g1" n1="a" dof="uz" k="1000"/>
<spring id="g2" n1="a" dof="uz" k="3000"/>
<spring id="ab" n1="a" n2="b" dof="uz" k="2000"/>
<nodal_load node="b" fz="-100"/>
)", 2);
  const Deck d = test::deck(deck);
  const DofMap map(*d.model);
  const auto r = solve_static(*d.model, map);
  const double ua = -100.0 / (1000 + 3000);
  CHECK_THAT(uz(d, map, r, "a"), WithinRel(ua, 1e-12));
  CHECK_THAT(uz(d, map, r, "b"), WithinRel(ua - 100.0 / 2000, 1e-12));
}

TEST_CASE("point mass on a spring: f = sqrt(k/m) / (2 pi), translation and rotation") {
  const std::string deck = test::in_model(R"(
<node id="a"/>
<spring id="kx" n1="a" dof="ux" k="1.0e8"/>
<spring id="kz" n1="a" dof="uz" k="4.0e4"/>
<spring id="kr" n1="a" dof="ry" k="900"/>
<point_mass id="m" node="a" mass="25" Iyy="0.4"/>
)", 2);
  const Deck d = test::deck(deck);
  const DofMap map(*d.model);
  ModalOptions o;
  o.n_modes = 2;  // of three DOFs: a solver needs fewer modes than DOFs
  const auto r = solve_modal(*d.model, map, o);
  CHECK_THAT(r.frequency_hz(0), WithinRel(std::sqrt(4.0e4 / 25) / (2 * pi), 1e-12));
  CHECK_THAT(r.frequency_hz(1), WithinRel(std::sqrt(900 / 0.4) / (2 * pi), 1e-12));
  // The vertical mode carries the whole mass in z, the rotational one none.
  CHECK_THAT(r.effective_mass(0, 2), WithinRel(25.0, 1e-12));
  CHECK(r.effective_mass(1, 2) < 1e-20);
}

TEST_CASE("lumped mass: same total mass, frequencies converge to the same beam from below") {
  // Lumped mass drops the rotary terms, so its frequencies sit below the consistent ones
  // and approach the closed form as the mesh refines.
  const double f1 = std::pow(pi / span, 2) * std::sqrt(E * I / (rho * A)) / (2 * pi);
  double previous_error = 1;
  for (int n : {10, 20, 40}) {
    std::string text = ss_beam(n);
    for (std::size_t p = text.find("section=\"rect\""); p != std::string::npos; p = text.find("section=\"rect\"", p + 1))
      text.insert(p + 14, " mass=\"lumped\"");
    const Deck d = test::deck(text);
    const DofMap map(*d.model);
    ModalOptions o;
    o.n_modes = 1;
    const auto r = solve_modal(*d.model, map, o);
    const double error = (f1 - r.frequency_hz(0)) / f1;
    CHECK(error > 0);
    CHECK(error < previous_error / 3);  // second-order convergence: about 4x per halving
    previous_error = error;
  }
  CHECK(previous_error < 1e-3);
}

TEST_CASE("dashpots assemble into the damping matrix") {
  const std::string deck = test::in_model(R"(
<node id="a"/><node id="b" x="1"/>
<fix node="a" dofs="ux ry"/><fix node="b" dofs="ux ry"/>
<spring id="g" n1="a" dof="uz" k="100" c="7"/>
<spring id="ab" n1="a" n2="b" dof="uz" c="3"/>
)", 2);
  const Deck d = test::deck(deck);
  const DofMap map(*d.model);
  REQUIRE(model_has_damping(*d.model));
  const Eigen::MatrixXd C(assemble(*d.model, map, MatrixKind::damping));
  const int a = map.equation(0, Dof::uz), b = map.equation(1, Dof::uz);
  CHECK(C(a, a) == 10.0);
  CHECK(C(b, b) == 3.0);
  CHECK(C(a, b) == -3.0);
  CHECK(C(b, a) == -3.0);
}
