// Solver behaviour: the two eigen-solvers agree, effective masses add up, mechanisms are
// reported with a node and DOF, reactions balance the loads.
#include <catch2/catch.hpp>

#include "core/dof_map.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/static_solver.hpp"
#include "test_support.hpp"

using namespace trestle;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

TEST_CASE("sparse (Spectra + CHOLMOD) and dense eigen-solvers agree on the lab plate") {
  const Deck d = read_deck(test::source_path("examples/seed-lab/lab-plate.xml"), test::builtin());
  const DofMap map(*d.model);
  ModalOptions o;
  o.n_modes = 10;
  o.method = EigenMethod::sparse;
  const auto sparse = solve_modal(*d.model, map, o);
  o.method = EigenMethod::dense;
  const auto dense = solve_modal(*d.model, map, o);
  for (Eigen::Index k = 0; k < 10; ++k) {
    CHECK_THAT(sparse.omega_squared[k], WithinRel(dense.omega_squared[k], 1e-9));
    CHECK_THAT(sparse.effective_mass(k, 2) + 1.0, WithinRel(dense.effective_mass(k, 2) + 1.0, 1e-6));
  }
}

TEST_CASE("effective masses of all modes add up to the moving mass") {
  // A small 3D frame: all modes from the dense solver.
  const std::string deck = test::in_model(R"(
<material id="m" E="2e11" nu="0.3" density="7800"/>
<section id="s" A="1e-3" Iy="2e-6" Iz="1e-6" J="1.5e-6"/>
<node id="a"/><node id="b" z="3"/><node id="c" x="2" z="3"/><node id="d" x="2"/>
<frame3d id="ab" n1="a" n2="b" material="m" section="s" vecxz="1 0 0"/>
<frame3d id="bc" n1="b" n2="c" material="m" section="s"/>
<frame3d id="cd" n1="c" n2="d" material="m" section="s" vecxz="1 0 0"/>
<fix node="a" dofs="ux uy uz rx ry rz"/><fix node="d" dofs="ux uy uz rx ry rz"/>
<point_mass id="pm" node="b" mass="50"/>
)");
  const Deck d = test::deck(deck);
  const DofMap map(*d.model);
  ModalOptions o;
  o.n_modes = static_cast<int>(map.n_free());
  o.method = EigenMethod::dense;
  const auto r = solve_modal(*d.model, map, o);
  for (int dir = 0; dir < 3; ++dir)
    CHECK_THAT(r.effective_mass.col(dir).sum(), WithinRel(r.total_mass[dir], 1e-9));
  // The total mass moving in x: the point mass, the girder bc and the free parts of the columns.
  CHECK(r.total_mass[0] > 50.0);
}

TEST_CASE("a mechanism is reported with a node and DOF") {
  // A 2D beam on two rollers: nothing stops it sliding along x.
  const std::string deck = test::in_model(R"(
<material id="m" E="2e11" nu="0.3" density="7800"/>
<section id="s" A="1e-3" Iy="2e-6"/>
<node id="a"/><node id="b" x="1"/><node id="c" x="2"/>
<beam2d id="ab" n1="a" n2="b" material="m" section="s"/>
<beam2d id="bc" n1="b" n2="c" material="m" section="s"/>
<fix node="a" dofs="uz"/><fix node="c" dofs="uz"/>
<nodal_load node="b" fz="-1"/>
)", 2);
  const Deck d = test::deck(deck);
  const DofMap map(*d.model);
  REQUIRE_THROWS_MATCHES(solve_static(*d.model, map), ModelError,
                         Catch::Matchers::Predicate<ModelError>([](const ModelError& e) {
                           const std::string m = e.what();
                           return m.find("mechanism") != std::string::npos && m.find("DOF ux") != std::string::npos;
                         }, "message names the mechanism and DOF ux"));
}

TEST_CASE("a DOF that nothing acts on is reported by name") {
  const std::string deck = test::in_model(R"(
<node id="a"/><node id="lonely" x="5"/>
<spring id="k" n1="a" dof="uz" k="10"/>
<fix node="a" dofs="ux ry"/><fix node="lonely" dofs="ux uz"/>
)", 2);
  const Deck d = test::deck(deck);
  const DofMap map(*d.model);
  try {
    solve_static(*d.model, map);
    FAIL("expected a ModelError");
  } catch (const ModelError& e) {
    CHECK_THAT(e.what(), Contains("node 'lonely' DOF ry") && Contains("no stiffness"));
  }
}

TEST_CASE("reactions balance the applied loads in a 3D frame") {
  const std::string deck = test::in_model(R"(
<material id="m" E="2e11" nu="0.3" density="0"/>
<section id="s" A="1e-3" Iy="2e-6" Iz="1e-6" J="1.5e-6"/>
<node id="a"/><node id="b" z="3"/><node id="c" x="2" y="1" z="3"/>
<frame3d id="ab" n1="a" n2="b" material="m" section="s" vecxz="1 0 0"/>
<frame3d id="bc" n1="b" n2="c" material="m" section="s"/>
<fix node="a" dofs="ux uy uz rx ry rz"/>
<nodal_load node="c" fx="100" fy="-250" fz="-400"/>
)");
  const Deck d = test::deck(deck);
  const DofMap map(*d.model);
  const auto r = solve_static(*d.model, map);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < map.n_fixed(); ++k) {
    const DofRef& f = map.fixed_dof(k);
    if (static_cast<int>(f.dof) < 3) sum[static_cast<int>(f.dof)] += r.reaction[static_cast<Eigen::Index>(k)];
    else moment[static_cast<int>(f.dof) - 3] += r.reaction[static_cast<Eigen::Index>(k)];
  }
  CHECK_THAT(sum[0], WithinRel(-100.0, 1e-9));
  CHECK_THAT(sum[1], WithinRel(250.0, 1e-9));
  CHECK_THAT(sum[2], WithinRel(400.0, 1e-9));
  // Moment about the support of the load at c = (2, 1, 3): r x F, balanced by the reaction moment.
  const Eigen::Vector3d arm(2, 1, 3), F(100, -250, -400);
  const Eigen::Vector3d expected = -arm.cross(F);
  for (int k = 0; k < 3; ++k) CHECK_THAT(moment[k], WithinRel(expected[k], 1e-9));
}
