// Cantilevers of frame3d and beam2d members against the closed-form Euler-Bernoulli (and
// Timoshenko) tip responses. Several elements per cantilever, so assembly is exercised too;
// cubic elements are exact at the nodes for tip loads.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/dof_map.hpp"
#include "elements/beam2d.hpp"
#include "elements/beam_matrices.hpp"
#include "elements/frame3d.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/static_solver.hpp"
#include "test_support.hpp"

using namespace trestle;
using Catch::Matchers::WithinRel;

namespace {

constexpr double E = 2.1e11, G = 8.0e10, L = 2.5;
constexpr double A = 3.0e-3, Iy = 4.0e-6, Iz = 1.5e-6, J = 2.0e-6;

BeamProperties props(double Asy = 0, double Asz = 0) {
  BeamProperties p;
  p.E = E;
  p.G = G;
  p.A = A;
  p.Iy = Iy;
  p.Iz = Iz;
  p.J = J;
  p.Asy = Asy;
  p.Asz = Asz;
  return p;
}

struct Cantilever {
  Model model{3};
  std::size_t tip = 0;
  Eigen::Matrix3d R;  // local axes (rows) in global components
};

// A cantilever of n frame3d members along `axis`, clamped at the origin.
Cantilever cantilever3d(const Eigen::Vector3d& axis, const Vec3& vecxz, int n, BeamProperties p = props()) {
  Cantilever c;
  const Eigen::Vector3d dir = axis.normalized();
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector3d x = dir * (L * i / n);
    c.model.add_node({"n" + std::to_string(i), {x[0], x[1], x[2]}, {}});
  }
  for (int i = 0; i < n; ++i) {
    auto e = std::make_unique<Frame3d>("e" + std::to_string(i), i, i + 1, c.model.nodes()[i].x,
                                       c.model.nodes()[i + 1].x, vecxz, p);
    c.R = e->rotation();
    c.model.add_element(std::move(e));
  }
  for (Dof d : all_dofs_3d) c.model.fix(0, d);
  c.tip = static_cast<std::size_t>(n);
  return c;
}

// Applies a local force (f) and moment (m) at the tip; returns local tip translation and rotation.
std::pair<Eigen::Vector3d, Eigen::Vector3d> tip_response(Cantilever& c, const Eigen::Vector3d& f_local,
                                                          const Eigen::Vector3d& m_local) {
  const Eigen::Vector3d f = c.R.transpose() * f_local, m = c.R.transpose() * m_local;
  for (int k = 0; k < 3; ++k) {
    if (f[k] != 0) c.model.add_load(NodalLoad::constant(c.tip, static_cast<Dof>(k), f[k]));
    if (m[k] != 0) c.model.add_load(NodalLoad::constant(c.tip, static_cast<Dof>(k + 3), m[k]));
  }
  const DofMap map(c.model);
  const StaticResult r = solve_static(c.model, map);
  Eigen::Vector3d u, th;
  for (int k = 0; k < 3; ++k) {
    u[k] = dof_value(map, r.displacement, c.tip, static_cast<Dof>(k));
    th[k] = dof_value(map, r.displacement, c.tip, static_cast<Dof>(k + 3));
  }
  return {c.R * u, c.R * th};
}

constexpr double tol = 1e-9;

}  // namespace

TEST_CASE("frame3d cantilever: tip force and moment about each axis, torque, axial force") {
  // Along global x, and along a skewed axis to exercise the transformation.
  const std::vector<std::pair<Eigen::Vector3d, Vec3>> axes{{{1, 0, 0}, {0, 0, 1}}, {{1, 2, -0.5}, {0.3, -0.2, 1}}};
  for (const auto& [axis, vecxz] : axes) {
    SECTION("axis " + std::to_string(axis[1])) {
      const double P = 1500.0, M = 800.0;
      {
        auto c = cantilever3d(axis, vecxz, 4);
        auto [u, th] = tip_response(c, {0, 0, P}, {0, 0, 0});  // local z force: bending with Iy
        CHECK_THAT(u[2], WithinRel(P * L * L * L / (3 * E * Iy), tol));
        CHECK_THAT(th[1], WithinRel(-P * L * L / (2 * E * Iy), tol));  // theta_y = -dw/dx
        CHECK(std::abs(u[1]) < 1e-12 * std::abs(u[2]));
      }
      {
        auto c = cantilever3d(axis, vecxz, 4);
        auto [u, th] = tip_response(c, {0, P, 0}, {0, 0, 0});  // local y force: bending with Iz
        CHECK_THAT(u[1], WithinRel(P * L * L * L / (3 * E * Iz), tol));
        CHECK_THAT(th[2], WithinRel(P * L * L / (2 * E * Iz), tol));
      }
      {
        auto c = cantilever3d(axis, vecxz, 4);
        auto [u, th] = tip_response(c, {0, 0, 0}, {0, M, 0});
        CHECK_THAT(th[1], WithinRel(M * L / (E * Iy), tol));
        CHECK_THAT(u[2], WithinRel(-M * L * L / (2 * E * Iy), tol));
      }
      {
        auto c = cantilever3d(axis, vecxz, 4);
        auto [u, th] = tip_response(c, {0, 0, 0}, {0, 0, M});
        CHECK_THAT(th[2], WithinRel(M * L / (E * Iz), tol));
        CHECK_THAT(u[1], WithinRel(M * L * L / (2 * E * Iz), tol));
      }
      {
        auto c = cantilever3d(axis, vecxz, 4);
        auto [u, th] = tip_response(c, {0, 0, 0}, {M, 0, 0});  // torque
        CHECK_THAT(th[0], WithinRel(M * L / (G * J), tol));
      }
      {
        auto c = cantilever3d(axis, vecxz, 4);
        auto [u, th] = tip_response(c, {P, 0, 0}, {0, 0, 0});  // axial
        CHECK_THAT(u[0], WithinRel(P * L / (E * A), tol));
      }
    }
  }
}

TEST_CASE("frame3d cantilever with shear areas: Timoshenko tip deflection") {
  const double Asy = 2.0e-3, Asz = 1.0e-3, P = 2000.0;
  auto c = cantilever3d({1, 0, 0}, {0, 0, 1}, 3, props(Asy, Asz));
  auto [u, th] = tip_response(c, {0, P, P}, {0, 0, 0});
  CHECK_THAT(u[2], WithinRel(P * L * L * L / (3 * E * Iy) + P * L / (G * Asz), tol));
  CHECK_THAT(u[1], WithinRel(P * L * L * L / (3 * E * Iz) + P * L / (G * Asy), tol));
  // Shear strain does not rotate the section: the tip rotation is the bending one.
  CHECK_THAT(th[1], WithinRel(-P * L * L / (2 * E * Iy), tol));
}

TEST_CASE("beam2d cantilever, horizontal and inclined: tip force and moment") {
  for (double angle : {0.0, 0.7}) {
    Model m(2);
    const int n = 5;
    const double c = std::cos(angle), s = std::sin(angle);
    for (int i = 0; i <= n; ++i) m.add_node({"n" + std::to_string(i), {c * L * i / n, 0, s * L * i / n}, {}});
    for (int i = 0; i < n; ++i)
      m.add_element(std::make_unique<Beam2d>("e" + std::to_string(i), i, i + 1, m.nodes()[i].x, m.nodes()[i + 1].x, props()));
    for (Dof d : all_dofs_2d) m.fix(0, d);
    const double P = 1000.0, M = 300.0;
    // Force normal to the member (local z = (-s, c) in x-z), moment about y.
    m.add_load(NodalLoad::constant(static_cast<std::size_t>(n), Dof::ux, -s * P));
    m.add_load(NodalLoad::constant(static_cast<std::size_t>(n), Dof::uz, c * P));
    m.add_load(NodalLoad::constant(static_cast<std::size_t>(n), Dof::ry, M));
    const DofMap map(m);
    const auto r = solve_static(m, map);
    const double ux = dof_value(map, r.displacement, n, Dof::ux), uz = dof_value(map, r.displacement, n, Dof::uz);
    const double w = -s * ux + c * uz;
    const double theta = dof_value(map, r.displacement, n, Dof::ry);
    CHECK_THAT(w, WithinRel(P * L * L * L / (3 * E * Iy) - M * L * L / (2 * E * Iy), tol));
    CHECK_THAT(theta, WithinRel(-P * L * L / (2 * E * Iy) + M * L / (E * Iy), tol));
  }
}

TEST_CASE("frame3d matrices are symmetric and consistent mass sums to the member mass") {
  BeamProperties p = props();
  p.mass_per_length = 23.55;
  p.rotary_mass_per_length = 7850 * (Iy + Iz);
  Frame3d e("e", 0, 1, {0, 0, 0}, {1.2, 0.5, 0.3}, {0, 0, 1}, p);
  const Eigen::MatrixXd K = e.stiffness(), M = e.mass();
  CHECK((K - K.transpose()).norm() < 1e-12 * K.norm());
  CHECK((M - M.transpose()).norm() < 1e-12 * M.norm());
  // Rigid translation along any global axis carries the member's whole mass and no force.
  const double mass = p.mass_per_length * e.length();
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(12);
    r[k] = r[6 + k] = 1;
    CHECK_THAT(r.dot(M * r), WithinRel(mass, 1e-12));
    CHECK((K * r).norm() < 1e-12 * K.norm());
  }
}

// The interpolation rows R' n T skip the zero terms of R' n (elements/frame3d.cpp): they must
// equal the dense product, block by block as Eigen forms it, to the last bit (a zero's sign
// aside), on members that are level, inclined and skewed about their axis.
TEST_CASE("frame3d interpolation rows equal the dense product R' n T") {
  const BeamProperties p = props();
  const std::vector<std::pair<Vec3, Vec3>> members{{{2.0, 0, 0}, {0, 0, 1}},
                                                   {{1.2, 0.5, 0.3}, {0, 0, 1}},
                                                   {{0.1, -0.7, 2.3}, {0.6, 0.8, 0.1}},
                                                   {{0, 1.5, 0}, {0, 0, 1}}};
  for (const auto& [end, up] : members) {
    const Frame3d e("e", 0, 1, {0, 0, 0}, end, up, p);
    const Eigen::Matrix3d& R = e.rotation();
    const double L = e.length();
    for (int k = 0; k <= 20; ++k) {
      const double xi = k / 20.0;
      for (int order = 0; order < 3; ++order) {
        const Eigen::Vector4d h = order == 0   ? beam::hermite(xi, L)
                                  : order == 1 ? beam::hermite_slope(xi, L)
                                               : beam::hermite_curvature(xi, L);
        const double a0 = order == 0 ? 1 - xi : order == 1 ? -1 / L : 0.0;
        const double a6 = order == 0 ? xi : order == 1 ? 1 / L : 0.0;
        Eigen::Matrix<double, 3, 12> n = Eigen::Matrix<double, 3, 12>::Zero();
        n(0, 0) = a0, n(0, 6) = a6;
        n(1, 1) = h[0], n(1, 5) = h[1], n(1, 7) = h[2], n(1, 11) = h[3];
        n(2, 2) = h[0], n(2, 4) = -h[1], n(2, 8) = h[2], n(2, 10) = -h[3];
        Eigen::Matrix<double, 3, 12> dense;
        for (int b = 0; b < 4; ++b) {
          const Eigen::Matrix3d block = R.transpose() * n.block<3, 3>(0, 3 * b) * R;
          dense.block<3, 3>(0, 3 * b) = block;
        }
        const Eigen::MatrixXd rows = order == 0   ? e.interpolation(xi)
                                     : order == 1 ? e.interpolation_slope(xi)
                                                  : e.interpolation_curvature(xi);
        REQUIRE(rows.rows() == 3);
        REQUIRE(rows.cols() == 12);
        int differ = 0;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 12; ++j) differ += rows(i, j) != dense(i, j);  // == holds for -0 against +0
        CHECK(differ == 0);
      }
    }
  }
}

// A wheel's rows come from vertical_rows(); they must be row 2 of the three matrices exactly, so
// that a run does not depend on which of the two asked. Element::vertical_rows (the default,
// called past the override) takes that row of the matrices, and so gives the reference.
void check_vertical_rows(const Element& e) {
  const std::size_t n = e.dofs().size();
  std::vector<double> shape(n), slope(n), curvature(n), s0(n), s1(n), s2(n);
  for (int k = 0; k <= 20; ++k) {
    const double xi = k / 20.0;
    REQUIRE(e.vertical_rows(xi, shape, slope, curvature));
    REQUIRE(e.Element::vertical_rows(xi, s0, s1, s2));
    const Eigen::MatrixXd N = e.interpolation(xi);
    int differ = 0;
    for (std::size_t i = 0; i < n; ++i) {
      differ += shape[i] != N(2, static_cast<Eigen::Index>(i));
      differ += shape[i] != s0[i] || slope[i] != s1[i] || curvature[i] != s2[i];
    }
    CHECK(differ == 0);
  }
}

TEST_CASE("vertical_rows are row 2 of interpolation, its slope and its curvature, bit for bit") {
  const BeamProperties p = props();
  for (const auto& [end, up] : std::vector<std::pair<Vec3, Vec3>>{{{2.0, 0, 0}, {0, 0, 1}},
                                                                  {{1.2, 0.5, 0.3}, {0, 0, 1}},
                                                                  {{0.1, -0.7, 2.3}, {0.6, 0.8, 0.1}},
                                                                  {{0, 1.5, 0}, {0, 0, 1}}})
    check_vertical_rows(Frame3d("e", 0, 1, {0, 0, 0}, end, up, p));
  for (const Vec3& end : std::vector<Vec3>{{2.0, 0, 0}, {1.6, 0, 1.2}, {-0.3, 0, -2.1}})
    check_vertical_rows(Beam2d("b", 0, 1, {0, 0, 0}, end, p));
}

TEST_CASE("frame3d torsional mass: rho (Iy + Iz) by default, rho Ip where the section gives Ip") {
  // A shaft fixed at one end, free to twist only: its first mode is a quarter wave,
  // w1 = (pi / 2 L) sqrt(G J / (rho Ip)).
  auto first_torsion_hz = [](const std::string& section) {
    std::string s = "<material id=\"steel\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/>\n" + section;
    const int n = 40;
    for (int i = 0; i <= n; ++i) {
      s += "<node id=\"" + std::to_string(i) + "\" x=\"" + test::num(2.0 * i / n) + "\"/>\n";
      s += "<fix node=\"" + std::to_string(i) + "\" dofs=\"" + (i == 0 ? "ux uy uz rx ry rz" : "ux uy uz ry rz") + "\"/>\n";
    }
    for (int i = 0; i < n; ++i)
      s += "<frame3d id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) + "\" n2=\"" + std::to_string(i + 1) +
           "\" material=\"steel\" section=\"s\"/>\n";
    const Deck d = test::deck(test::in_model(s));
    const DofMap map(*d.model);
    ModalOptions o;
    o.n_modes = 1;
    return solve_modal(*d.model, map, o).frequency_hz(0);
  };
  const double G = 2e11 / 2.6, J = 1e-6, pi = std::acos(-1.0);
  auto closed = [&](double Ip) { return pi / 4 * std::sqrt(G * J / (7850 * Ip)) / (2 * pi); };  // pi / (2 L), L = 2
  CHECK_THAT(first_torsion_hz("<section id=\"s\" A=\"0.01\" Iy=\"3e-7\" Iz=\"5e-7\" J=\"1e-6\"/>\n"), WithinRel(closed(8e-7), 2e-4));
  CHECK_THAT(first_torsion_hz("<section id=\"s\" A=\"0.01\" Iy=\"3e-7\" Iz=\"5e-7\" J=\"1e-6\" Ip=\"1e-6\"/>\n"),
             WithinRel(closed(1e-6), 2e-4));
}
