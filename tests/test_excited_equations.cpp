// The direct method integrates only the equations the loads can set in motion, renumbered into
// one block. On a flat grillage loaded vertically those are the out-of-plane DOFs; the result
// must equal a run over every equation, and a load on a dropped equation must be caught, not
// ignored.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/dof_map.hpp"
#include "core/transient_loads.hpp"
#include "solvers/equation_subset.hpp"
#include "solvers/excited_equations.hpp"
#include "solvers/generalized_alpha.hpp"
#include "solvers/sparse_system.hpp"
#include "solvers/transient.hpp"
#include "test_support.hpp"

using namespace trestle;

namespace {

// A 3 m x 0.8 m steel plate as a five-line grillage, pinned and roller-supported near its ends.
std::string plate(const std::string& extra) {
  return test::in_model(
      "<material id=\"steel\" E=\"2.06e11\" nu=\"0.3\" density=\"7850\"/>\n"
      "<grillage id=\"plate\" length=\"3.0\" width=\"0.8\" n_lines=\"5\" n_div=\"12\" thickness=\"0.012\" "
      "material=\"steel\"><support x=\"0.1\" type=\"pin\"/><support x=\"2.9\" type=\"roller\"/></grillage>\n" +
      extra);
}

TransientSettings settings(long steps) {
  TransientSettings s;
  s.dt = 1e-3;
  s.n_steps = steps;
  s.rayleigh = RayleighDamping::from_ratio(0.03, 2 * M_PI * 3, 2 * M_PI * 30);
  return s;
}

struct Trace final : StepObserver {
  int eq;
  std::vector<double> u;
  explicit Trace(int e) : eq(e) {}
  void observe(const ResponseView& r) override { u.push_back(r.displacement(eq)); }
};

// The same run over every equation: no reduction, the loads applied step by step here.
std::vector<double> full_run(const Model& model, const DofMap& map, const TransientSettings& s, int eq) {
  SparseSystem sys(assemble(model, map, MatrixKind::stiffness, Triangle::lower),
                   assemble(model, map, MatrixKind::mass, Triangle::lower),
                   assemble(model, map, MatrixKind::damping, Triangle::lower), s.rayleigh);
  const TransientLoads loads(model, map, s.gravity);
  const auto n = sys.size();
  SparseLoad l;
  std::vector<AttachedMass> masses;
  auto load_at = [&](double t) {
    loads.evaluate(t, l);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
    l.scatter(f);
    loads.attached_masses(t, masses);
    sys.attach_masses(masses);
    return f;
  };
  GeneralizedAlpha ga(sys, s.dt, s.integrator);
  ga.initialize(0, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), load_at(0));
  std::vector<double> u{ga.state().u[eq]};
  for (long k = 1; k <= s.n_steps; ++k) {
    ga.solve_step(load_at(static_cast<double>(k) * s.dt));
    ga.commit();
    u.push_back(ga.state().u[eq]);
  }
  return u;
}

}  // namespace

TEST_CASE("a vertical load on a flat grillage excites exactly its out-of-plane DOFs") {
  const Deck d = test::deck(plate("<nodal_load node=\"@1.5,0,0\" fz=\"-100\"/>\n"));
  const DofMap map(*d.model);
  const SparseMatrix K = assemble(*d.model, map, MatrixKind::stiffness), M = assemble(*d.model, map, MatrixKind::mass);
  const SparseMatrix* matrices[] = {&K, &M};
  const std::vector<bool> mask = excited_equations(matrices, {map.equation(d.model->node_index("@1.5,0,0"), Dof::uz)});
  long excited = 0;
  for (std::size_t eq = 0; eq < mask.size(); ++eq) {
    const Dof dof = map.free_dof(eq).dof;
    const bool out_of_plane = dof == Dof::uz || dof == Dof::rx || dof == Dof::ry;
    CHECK(mask[eq] == out_of_plane);
    excited += mask[eq];
  }
  CHECK(excited > 0);
  CHECK(excited < static_cast<long>(mask.size()));
}

TEST_CASE("integrating only the excited equations equals integrating all of them") {
  // A moving force and a moving mass (its convective terms go through the Woodbury update).
  const std::string load = GENERATE(std::string("force=\"800\""), std::string("mass=\"40\""));
  const Deck d = test::deck(plate("<moving_load id=\"P\" grillage=\"plate\" offset=\"0.1\" speed=\"3\" start=\"-0.2\" " +
                                  load + "/>\n"));
  const DofMap map(*d.model);
  const TransientSettings s = settings(600);
  const int mid = map.equation(d.model->node_index("@1.5,0,0"), Dof::uz);
  Trace trace(mid);
  StepObserver* obs[] = {&trace};
  const TransientStats st = run_transient(*d.model, map, s, obs);
  CHECK(st.integrated_equations < static_cast<long>(map.n_free()));
  const std::vector<double> reference = full_run(*d.model, map, s, mid);
  REQUIRE(reference.size() == trace.u.size());
  double peak = 0, error = 0;
  for (std::size_t k = 0; k < reference.size(); ++k) {
    peak = std::max(peak, std::abs(reference[k]));
    error = std::max(error, std::abs(reference[k] - trace.u[k]));
  }
  CHECK(peak > 1e-5);
  CHECK(error <= 1e-10 * peak);
}

TEST_CASE("a load in the plane of the grillage brings the in-plane DOFs back into the run") {
  const Deck d = test::deck(plate("<nodal_load node=\"@1.5,0,0\" fz=\"-100\" fx=\"50\"/>\n"));
  const DofMap map(*d.model);
  const TransientStats st = run_transient(*d.model, map, settings(5), {});
  CHECK(st.integrated_equations == static_cast<long>(map.n_free()));
}

TEST_CASE("a load or a deck point on a dropped equation is an error, not a silent zero") {
  const Deck d = test::deck(plate(""));
  const DofMap map(*d.model);
  const SparseMatrix K = assemble(*d.model, map, MatrixKind::stiffness, Triangle::lower);
  const int uz = map.equation(d.model->node_index("@1.5,0,0"), Dof::uz);
  const int ux = map.equation(d.model->node_index("@1.5,0,0"), Dof::ux);
  const SparseMatrix* matrices[] = {&K};
  const EquationSubset eqs(excited_equations(matrices, {uz}));
  REQUIRE(eqs.local(uz) >= 0);
  CHECK(eqs.local(ux) == -1);
  CHECK(eqs.full(eqs.local(uz)) == uz);
  SparseLoad load;
  load.free_eq = {uz, ux};
  load.free_value = {1, 0};  // a zero entry on a dropped equation is harmless
  Eigen::VectorXd f = Eigen::VectorXd::Zero(eqs.size());
  eqs.scatter(load, f);
  CHECK(f[eqs.local(uz)] == 1);
  load.free_value = {1, 1};
  CHECK_THROWS_AS(eqs.scatter(load, f), std::logic_error);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(eqs.full_size());
  x[ux] = 1e-3;
  CHECK_THROWS_AS(eqs.restrict(x), std::logic_error);
  DeckPointRows rows;
  rows.eq = {ux, uz};
  rows.shape = {0, 0.5}, rows.slope = {0, 0}, rows.curvature = {0, 0};
  eqs.to_local(rows);
  CHECK(rows.eq == std::vector<int>{eqs.local(uz)});
  CHECK(rows.shape == std::vector<double>{0.5});
  rows.eq = {ux}, rows.shape = {0.5}, rows.slope = {0}, rows.curvature = {0};
  CHECK_THROWS_AS(eqs.to_local(rows), std::logic_error);
}

TEST_CASE("a block is cut out of a matrix only along a decoupling") {
  // Equations 0-1 coupled, 2 on its own, in both storage schemes.
  const Triangle part = GENERATE(Triangle::both, Triangle::lower);
  std::vector<Eigen::Triplet<double, int>> t{{0, 0, 4}, {1, 1, 5}, {2, 2, 6}, {1, 0, -1}};
  if (part == Triangle::both) t.emplace_back(0, 1, -1);
  SparseMatrix A(3, 3);
  A.setFromTriplets(t.begin(), t.end());
  const SparseMatrix B = EquationSubset({true, true, false}).restrict(A);
  CHECK(B.rows() == 2);
  CHECK(B.coeff(1, 0) == -1);
  CHECK(B.coeff(1, 1) == 5);
  CHECK_THROWS_AS(EquationSubset({true, false, true}).restrict(A), std::logic_error);
  CHECK_THROWS_AS(EquationSubset({false, true, true}).restrict(A), std::logic_error);
}

TEST_CASE("C v + K u is the same whether or not K stores every entry that M does") {
  // SparseSystem makes alpha M v + K (u + beta v) in one pass when M's entries are all among
  // K's (M's values kept on K's pattern), in two passes otherwise. Both against dense matrices.
  const auto lower = [](std::initializer_list<Eigen::Triplet<double>> entries) {
    SparseMatrix A(4, 4);
    A.setFromTriplets(entries.begin(), entries.end());
    A.makeCompressed();
    return A;
  };
  const SparseMatrix K = lower({{0, 0, 9}, {1, 0, -2}, {1, 1, 7}, {2, 2, 5}, {3, 1, -1}, {3, 3, 6}});
  const SparseMatrix M_within = lower({{0, 0, 2}, {1, 0, 0.5}, {2, 2, 1.5}, {3, 3, 3}});
  const SparseMatrix M_beyond = lower({{0, 0, 2}, {2, 0, 0.25}, {1, 1, 1}, {2, 2, 1.5}, {3, 3, 3}});  // (2, 0): not in K
  const RayleighDamping rayleigh{0.7, 2e-4};
  const Eigen::VectorXd u = Eigen::VectorXd::Random(4), v = Eigen::VectorXd::Random(4);
  for (const SparseMatrix& M : {M_within, M_beyond}) {
    const Eigen::MatrixXd Kd = Eigen::MatrixXd(K).selfadjointView<Eigen::Lower>();
    const Eigen::MatrixXd Md = Eigen::MatrixXd(M).selfadjointView<Eigen::Lower>();
    SparseSystem sys(SparseMatrix(K), SparseMatrix(M), SparseMatrix(4, 4), rayleigh);
    Eigen::VectorXd y = Eigen::VectorXd::Ones(4);
    sys.add_damping_stiffness_times(v, u, -2, y);
    const Eigen::VectorXd expected =
        Eigen::VectorXd::Ones(4) - 2 * (Kd * u + rayleigh.alpha * (Md * v) + rayleigh.beta * (Kd * v));
    CHECK((y - expected).lpNorm<Eigen::Infinity>() <= 1e-14 * expected.lpNorm<Eigen::Infinity>());
  }
}

TEST_CASE("the products of a system stored by its lower triangles equal those of the full matrices") {
  // A dashpot between two deck nodes and one to the ground give C entries off the diagonal.
  const Deck d = test::deck(plate("<spring id=\"d1\" n1=\"@1.5,0,0\" n2=\"@1.75,0.2,0\" dof=\"uz\" c=\"300\"/>\n"
                                  "<spring id=\"d2\" n1=\"@1,0,0\" dof=\"uz\" k=\"1e4\" c=\"50\"/>\n"));
  const DofMap map(*d.model);
  const RayleighDamping rayleigh{0.7, 2e-4};
  SparseSystem sys(assemble(*d.model, map, MatrixKind::stiffness, Triangle::lower),
                   assemble(*d.model, map, MatrixKind::mass, Triangle::lower),
                   assemble(*d.model, map, MatrixKind::damping, Triangle::lower), rayleigh);
  const SparseMatrix K = assemble(*d.model, map, MatrixKind::stiffness), M = assemble(*d.model, map, MatrixKind::mass),
                     C = assemble(*d.model, map, MatrixKind::damping);
  REQUIRE(C.nonZeros() > 3);
  const Eigen::VectorXd u = Eigen::VectorXd::Random(sys.size()), v = Eigen::VectorXd::Random(sys.size());
  Eigen::VectorXd y = Eigen::VectorXd::Zero(sys.size());
  sys.add_damping_stiffness_times(v, u, -2, y);
  const Eigen::VectorXd expected = -2 * (K * u + C * v + rayleigh.alpha * (M * v) + rayleigh.beta * (K * v));
  CHECK((y - expected).lpNorm<Eigen::Infinity>() <= 1e-12 * expected.lpNorm<Eigen::Infinity>());
  y.setZero();
  sys.add_damping_times(v, 1, y);
  const Eigen::VectorXd Cv = C * v + rayleigh.alpha * (M * v) + rayleigh.beta * (K * v);
  CHECK((y - Cv).lpNorm<Eigen::Infinity>() <= 1e-12 * Cv.lpNorm<Eigen::Infinity>());
  y.setZero();
  sys.add_mass_times(u, 3, y);
  CHECK_THROWS_AS(SparseSystem(assemble(*d.model, map, MatrixKind::stiffness), SparseMatrix(M), SparseMatrix(M)),
                  std::invalid_argument);  // both triangles
  const Eigen::VectorXd Mu = 3 * (M * u);
  CHECK((y - Mu).lpNorm<Eigen::Infinity>() <= 1e-12 * Mu.lpNorm<Eigen::Infinity>());
}

TEST_CASE("the block cut from a study case's full K and M is the one assembled by its lower triangles") {
  const Deck d = test::deck(plate("<spring id=\"d1\" n1=\"@1.5,0,0\" n2=\"@1.75,0.2,0\" dof=\"uz\" c=\"300\"/>\n"));
  const DofMap map(*d.model);
  const int uz = map.equation(d.model->node_index("@1.5,0,0"), Dof::uz);
  AssembledMatrices matrices(*d.model, map);
  const SparseMatrix* K = &matrices.full(MatrixKind::stiffness);
  CHECK(&matrices.full(MatrixKind::stiffness) == K);  // assembled once, then kept
  CHECK(K->nonZeros() > assemble(*d.model, map, MatrixKind::stiffness, Triangle::lower).nonZeros());  // both triangles
  const ExcitedBlock cut = assemble_excited_block(matrices, {uz});
  const ExcitedBlock direct = assemble_excited_block(*d.model, map, {uz});
  REQUIRE(cut.eqs.size() == direct.eqs.size());
  CHECK(cut.eqs.size() < static_cast<Eigen::Index>(map.n_free()));  // the in-plane DOFs dropped
  // Bit for bit: the same element entries summed in the same order (fewer than 2^18 of them).
  CHECK(identical(cut.K, direct.K));
  CHECK(identical(cut.M, direct.M));
  CHECK(identical(cut.C, direct.C));
  CHECK_FALSE(identical(cut.K, cut.M));
  SparseMatrix nudged = direct.K;
  nudged.valuePtr()[0] = std::nextafter(nudged.valuePtr()[0], 0.0);
  CHECK_FALSE(identical(cut.K, nudged));  // one bit of one value
  CHECK(identical(lower_triangle(matrices.full(MatrixKind::mass)), assemble(*d.model, map, MatrixKind::mass, Triangle::lower)));
}
