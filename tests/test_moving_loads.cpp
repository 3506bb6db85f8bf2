// Moving loads and masses against independent results: Fryba's series solution for a force
// crossing a simply supported beam; modal superposition against direct integration; static
// equivalence of the loads a grillage lane distributes; a parked mass against a point mass.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/dof_map.hpp"
#include "core/transient_loads.hpp"
#include "solvers/modal_solver.hpp"
#include "solvers/static_solver.hpp"
#include "solvers/transient.hpp"
#include "fryba.hpp"
#include "test_support.hpp"

using namespace trestle;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using std::numbers::pi;

namespace {

constexpr double E = 2.0e11, rho = 7850, b = 0.1, h = 0.2, L = 10.0, P = 1.0e4;
constexpr double A = b * h, I = b * h * h * h / 12, mu = rho * A;
const double omega1 = std::pow(pi / L, 2) * std::sqrt(E * I / mu);
const double v_cr = omega1 * L / pi;  // speed at which the load's frequency pi v / L equals omega1

// A 2D simply supported beam of n elements with `extra` inside <model>.
std::string beam_deck(int n, const std::string& extra) {
  std::string s = "<material id=\"steel\" E=\"" + test::num(E) + "\" nu=\"0.3\" density=\"" + test::num(rho) + "\"/>\n";
  s += "<section id=\"rect\" A=\"" + test::num(A) + "\" Iy=\"" + test::num(I) + "\"/>\n";
  for (int i = 0; i <= n; ++i) s += "<node id=\"" + std::to_string(i) + "\" x=\"" + test::num(L * i / n) + "\"/>\n";
  for (int i = 0; i < n; ++i)
    s += "<beam2d id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) + "\" n2=\"" + std::to_string(i + 1) +
         "\" material=\"steel\" section=\"rect\"/>\n";
  s += "<fix node=\"0\" dofs=\"ux uz\"/><fix node=\"" + std::to_string(n) + "\" dofs=\"uz\"/>\n";
  return test::in_model(s + extra, 2);
}

const test::FrybaBeam fryba{L, E * I, mu};

// Records one DOF's displacement at every step.
struct Trace final : StepObserver {
  int eq;
  std::vector<double> t, u;
  explicit Trace(int e) : eq(e) {}
  void observe(const ResponseView& r) override {
    t.push_back(r.t);
    u.push_back(r.displacement(eq));
  }
};

Trace run(const Deck& d, TransientSettings s, const std::string& node) {
  const DofMap map(*d.model);
  Trace trace(map.equation(d.model->node_index(node), Dof::uz));
  StepObserver* obs[] = {&trace};
  run_transient(*d.model, map, s, obs);
  return trace;
}

}  // namespace

TEST_CASE("a force crossing a simply supported beam: midspan history and peak against Fryba's series") {
  for (double alpha : {0.1, 0.25, 0.5, 1.0}) {
    const double v = alpha * v_cr, t_cross = L / v;
    const Deck d = test::deck(beam_deck(20, "<moving_load id=\"P\" from=\"0\" to=\"20\" speed=\"" + test::num(v) +
                                                "\" force=\"" + test::num(P) + "\"/>\n"));
    TransientSettings s;
    s.dt = (2 * pi / omega1) / 200;
    s.n_steps = static_cast<long>(std::floor(t_cross / s.dt));
    const Trace tr = run(d, s, "10");
    double peak_fe = 0, peak_exact = 0, worst = 0;
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
      const double exact = -fryba.deflection(P, v, L / 2, tr.t[k]);
      peak_fe = std::min(peak_fe, tr.u[k]);
      peak_exact = std::min(peak_exact, exact);
      worst = std::max(worst, std::abs(tr.u[k] - exact));
    }
    INFO("alpha " << alpha << ": peak " << peak_fe << " m, Fryba " << peak_exact << " m, worst difference " << worst);
    // The issue asks for 1 %; 20 cubic elements and 200 steps a period give 0.05 %.
    CHECK_THAT(peak_fe, WithinRel(peak_exact, 2e-3));
    CHECK(worst < 2e-3 * std::abs(peak_exact));
  }
}

TEST_CASE("modal superposition converges to direct integration on the same run") {
  const double v = 0.3 * v_cr;
  const Deck d = test::deck(beam_deck(20, "<moving_load id=\"P\" from=\"0\" to=\"20\" speed=\"" + test::num(v) +
                                              "\" force=\"" + test::num(P) + "\"/>\n"));
  TransientSettings s;
  s.dt = 1e-3;
  s.n_steps = static_cast<long>(1.5 * L / v / s.dt);  // the crossing and some free vibration after it
  s.rayleigh = RayleighDamping::from_ratio(0.02, omega1, 9 * omega1);
  const Trace direct = run(d, s, "10");
  // Without the static correction the truncated modes' quasi-static part is lost; with it
  // (mode acceleration) only their dynamic part is, and convergence is much faster.
  for (bool correction : {false, true}) {
    double previous = 1e30;
    for (int n_modes : {1, 3, 10, 30}) {
      s.method = TransientMethod::modal;
      s.n_modes = n_modes;
      s.static_correction = correction;
      const Trace modal = run(d, s, "10");
      double worst = 0, peak = 0;
      for (std::size_t k = 0; k < direct.u.size(); ++k) {
        worst = std::max(worst, std::abs(modal.u[k] - direct.u[k]));
        peak = std::max(peak, std::abs(direct.u[k]));
      }
      INFO(n_modes << " modes, static correction " << correction << ": worst difference " << worst / peak << " of the peak");
      CHECK(worst < previous);
      previous = worst;
      if (n_modes == 30) CHECK(worst < (correction ? 1e-6 : 1e-4) * peak);
    }
  }
}

TEST_CASE("a grillage lane distributes a force statically equivalently between two lines") {
  const std::string deck = test::in_model(R"(
<material id="q235" E="2.06e11" nu="0.3" density="7850"/>
<grillage id="p" length="3" width="0.8" n_lines="5" n_div="12" thickness="0.012" material="q235">
  <support x="0" type="pin"/><support x="3" type="roller"/>
</grillage>
<moving_load id="w" grillage="p" offset="0.13" speed="1" start="0.4" force="500"/>
)");
  const Deck d = test::deck(deck);
  const DofMap map(*d.model);
  const TransientLoads loads(*d.model, map);
  SparseLoad l;
  const double t = 0.77;  // the force at x = 1.17 m, between stations and between lines
  loads.evaluate(t, l);
  double Fz = 0, Mx = 0, My = 0;
  auto add = [&](const DofRef& r, double value) {
    const Vec3& x = d.model->nodes()[r.node].x;
    if (r.dof == Dof::uz) {
      Fz += value;
      Mx += x[1] * value;
      My -= x[0] * value;
    }
    if (r.dof == Dof::rx) Mx += value;
    if (r.dof == Dof::ry) My += value;
  };
  for (std::size_t k = 0; k < l.free_eq.size(); ++k) add(map.free_dof(static_cast<std::size_t>(l.free_eq[k])), l.free_value[k]);
  for (std::size_t k = 0; k < l.fixed_index.size(); ++k) add(map.fixed_dof(static_cast<std::size_t>(l.fixed_index[k])), l.fixed_value[k]);
  const double x_load = 0.4 + 1 * t, y_load = 0.13;
  CHECK_THAT(Fz, WithinRel(-500.0, 1e-12));
  CHECK_THAT(Mx, WithinRel(-500.0 * y_load, 1e-12));
  CHECK_THAT(My, WithinRel(500.0 * x_load, 1e-12));
}

TEST_CASE("a parked moving mass: weight applied suddenly oscillates about the static deflection") {
  // Speed 0 at midspan: the mass's weight enters at t = 0 with the beam at rest, so the beam
  // swings between 0 and twice the static deflection at the frequency of the beam carrying a
  // point mass, which a modal analysis with a point_mass element gives independently.
  const double m = 500.0, g = 9.81;
  const Deck d = test::deck(beam_deck(20, "<moving_load id=\"m\" from=\"0\" to=\"20\" speed=\"0\" start=\"5\" mass=\"" +
                                              test::num(m) + "\"/>\n"));
  const Deck with_point_mass = test::deck(beam_deck(20, "<point_mass id=\"pm\" node=\"10\" mass=\"" + test::num(m) +
                                                            "\"/>\n<nodal_load node=\"10\" fz=\"" + test::num(-m * g) + "\"/>\n"));
  const DofMap map(*with_point_mass.model);
  ModalOptions o;
  o.n_modes = 1;
  const double f = solve_modal(*with_point_mass.model, map, o).frequency_hz(0);
  const double u_static =
      dof_value(map, solve_static(*with_point_mass.model, map).displacement, with_point_mass.model->node_index("10"), Dof::uz);

  TransientSettings s;
  s.dt = 1 / f / 400;
  s.n_steps = 4 * 400;
  const Trace tr = run(d, s, "10");
  double lowest = 0;
  std::vector<double> up_crossings;  // where u - u_static crosses zero upwards
  for (std::size_t k = 1; k < tr.u.size(); ++k) {
    lowest = std::min(lowest, tr.u[k]);
    const double a = tr.u[k - 1] - u_static, c = tr.u[k] - u_static;
    if (a < 0 && c >= 0) up_crossings.push_back(tr.t[k - 1] + (tr.t[k] - tr.t[k - 1]) * (-a) / (c - a));
  }
  CHECK_THAT(lowest, WithinRel(2 * u_static, 2e-3));
  REQUIRE(up_crossings.size() >= 3);
  const double period = (up_crossings.back() - up_crossings.front()) / static_cast<double>(up_crossings.size() - 1);
  CHECK_THAT(1 / period, WithinRel(f, 1e-3));
}

TEST_CASE("a moving mass at speed against an independent modal solution with convective terms") {
  // Reference: the continuous beam's first 12 sine modes, the mass's contact acceleration
  // sum_n (q_n'' phi_n + 2 v q_n' phi_n' + v^2 q_n phi_n'') at x = v t, integrated with RK4 at
  // a tiny step (Sherman-Morrison for the mass matrix D + m phi phi').
  const double m = 2000, v = 20, g = 9.81, T = 0.5;
  const int N = 12;
  const double d = mu * L / 2;
  auto rhs = [&](double t, const std::vector<double>& y) {
    std::vector<double> out(2 * N);
    const double x = v * t;
    std::vector<double> p(N), p1(N), p2(N);
    double conv = 0;
    for (int n = 0; n < N; ++n) {
      const double k = (n + 1) * pi / L;
      p[n] = std::sin(k * x), p1[n] = k * std::cos(k * x), p2[n] = -k * k * std::sin(k * x);
      conv += 2 * v * p1[n] * y[N + n] + v * v * p2[n] * y[n];
    }
    std::vector<double> r(N);
    double pr = 0, pp = 0;
    for (int n = 0; n < N; ++n) {
      const double w = fryba.omega(n + 1);
      r[n] = -d * w * w * y[n] - (x <= L ? m * p[n] * (conv + g) : 0.0);
      pr += p[n] * r[n], pp += p[n] * p[n];
    }
    for (int n = 0; n < N; ++n) {
      out[n] = y[N + n];
      out[N + n] = (r[n] - (x <= L ? m * p[n] * pr / (d + m * pp) : 0.0)) / d;
    }
    return out;
  };
  std::vector<double> y(2 * N, 0.0), reference;
  const double h = 2e-6;
  const long steps = static_cast<long>(std::llround(T / h));
  for (long s = 0; s <= steps; ++s) {
    const double t = s * h;
    if (s % 250 == 0) {  // every 0.5 ms, the FE run's step
      double w = 0;
      for (int n = 0; n < N; ++n) w += y[n] * std::sin((n + 1) * pi / 2);
      reference.push_back(w);
    }
    auto add = [&](const std::vector<double>& a, const std::vector<double>& b, double c) {
      std::vector<double> o(a.size());
      for (std::size_t i = 0; i < a.size(); ++i) o[i] = a[i] + c * b[i];
      return o;
    };
    const auto k1 = rhs(t, y), k2 = rhs(t + h / 2, add(y, k1, h / 2)), k3 = rhs(t + h / 2, add(y, k2, h / 2)),
               k4 = rhs(t + h, add(y, k3, h));
    for (std::size_t i = 0; i < y.size(); ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  const Deck deck = test::deck(beam_deck(20, "<moving_load id=\"m\" from=\"0\" to=\"20\" speed=\"20\" mass=\"2000\"/>\n"));
  TransientSettings s;
  s.dt = 5e-4;
  s.n_steps = 1000;
  const Trace fe = run(deck, s, "10");
  REQUIRE(fe.u.size() == reference.size());
  double worst = 0, peak = 0, peak_fe = 0, peak_ref = 0;
  for (std::size_t k = 0; k < reference.size(); ++k) {
    worst = std::max(worst, std::abs(fe.u[k] - reference[k]));
    peak = std::max(peak, std::abs(reference[k]));
    peak_fe = std::min(peak_fe, fe.u[k]);
    peak_ref = std::min(peak_ref, reference[k]);
  }
  // 20 elements and dt = 0.5 ms against 12 exact modes: 0.015 % on the peak, 0.04 % on the history.
  CHECK_THAT(peak_fe, WithinRel(peak_ref, 1e-3));
  CHECK(worst < 2e-3 * peak);
}
