// The sprung_mass vehicle type and the eigenvalue-based time-step check, against closed forms:
// f = sqrt(k/m)/(2 pi) on a rigid road, the quarter car's 2x2 frequencies, a parked sprung mass
// against the same spring and mass built in the kernel, and a crossing against Biggs' modal
// solution of a sprung mass on a simply supported beam (integrated here, independently).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "io/recorders.hpp"
#include "io/transient_setup.hpp"
#include "plugins/vbi/time_step_check.hpp"
#include "plugins/vbi/vbi_results.hpp"
#include "test_support_vbi.hpp"

using namespace trestle;
using namespace trestle::vbi;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double g = 9.81;

Deck vbi_deck(const std::string& text) { return read_deck_text("sprung.xml", text, test::with_vbi()); }

// A 2D simply supported beam of length L in n elements (nodes 0..n), E I = 2e11 * 6.667e-5,
// 157 kg/m, with `model` and `analysis` inserted and the midspan uz recorded.
const double beam_L = 10, beam_EI = 2e11 * 6.666666666666667e-05, beam_m = 7850 * 0.02;
std::string beam(const std::string& model, const std::string& analysis, int n = 40) {
  std::string s = "<trestle version=\"1\"><model dimension=\"2\">\n"
                  "<material id=\"steel\" E=\"2e11\" nu=\"0.3\" density=\"7850\"/>\n"
                  "<section id=\"rect\" A=\"0.02\" Iy=\"6.666666666666667e-05\"/>\n";
  for (int i = 0; i <= n; ++i) s += "<node id=\"" + std::to_string(i) + "\" x=\"" + test::num(beam_L * i / n) + "\"/>\n";
  for (int i = 0; i < n; ++i)
    s += "<beam2d id=\"e" + std::to_string(i) + "\" n1=\"" + std::to_string(i) + "\" n2=\"" + std::to_string(i + 1) +
         "\" material=\"steel\" section=\"rect\"/>\n";
  s += "<fix node=\"0\" dofs=\"ux uz\"/><fix node=\"" + std::to_string(n) + "\" dofs=\"uz\"/>\n" + model +
       "</model>\n<analysis>" + analysis + "</analysis>\n<recorders><node_history name=\"mid\" node=\"" +
       std::to_string(n / 2) + "\" dofs=\"uz\"/></recorders></trestle>\n";
  return s;
}

struct Histories {
  std::vector<std::vector<double>> mid, vehicle, forces;
};

Histories run(const Deck& d) {
  const DofMap map(*d.model);
  auto recs = make_recorders(d, map, {});
  auto hist = make_run_histories(*d.model->find_extension<VbiProblem>());
  std::vector<StepObserver*> bo{recs[0].get()};
  std::vector<VbiObserver*> vo;
  for (auto& h : hist) vo.push_back(h.get());
  CoupledRun r(*d.model, map, *d.model->find_extension<VbiProblem>(), transient_settings(d, map, {}));
  r.run(bo, vo);
  return {recs[0]->rows(), hist[1]->history().rows(), hist[0]->history().rows()};
}

}  // namespace

TEST_CASE("a sprung mass on a rigid road bounces at sqrt(k/m)/(2 pi) and presses with m g") {
  const Deck d = vbi_deck("<trestle version=\"1\"><model><sprung_mass id=\"s\" mass=\"5750\" k=\"1.595e6\" c=\"0\"/></model></trestle>");
  const VehicleModel& v = *d.model->find_extension<VbiProblem>()->vehicle_types.at("s");
  REQUIRE(v.n_dofs() == 1);
  CHECK(v.dof_names() == std::vector<std::string>{"bounce"});
  CHECK(v.wheel_dof(0) == 0);
  CHECK_THAT(v.static_load(0), WithinRel(5750 * g, 1e-14));
  CHECK_THAT(v.total_mass(), WithinRel(5750, 1e-14));
  CHECK_THAT(v.rigid_road_frequencies()[0], WithinRel(std::sqrt(1.595e6 / 5750) / (2 * pi), 1e-12));
}

TEST_CASE("the time-step check uses the vehicle's own modes: the quarter car's 2x2 problem, the sprung mass") {
  // Quarter car on a rigid road: mb mw w^4 - (ks mw + (ks + kt) mb) w^2 + ks kt = 0.
  const double mb = 900, mw = 80, ks = 5e4, kt = 6e5;
  const double b = ks * mw + (ks + kt) * mb, disc = std::sqrt(b * b - 4 * mb * mw * ks * kt);
  const double f_low = std::sqrt((b - disc) / (2 * mb * mw)) / (2 * pi), f_high = std::sqrt((b + disc) / (2 * mb * mw)) / (2 * pi);
  const Deck d = vbi_deck(beam("<quarter_car id=\"q\" body_mass=\"900\" wheel_mass=\"80\" ks=\"5e4\" kt=\"6e5\"/>\n"
                               "<sprung_mass id=\"s\" mass=\"500\" k=\"2e6\" c=\"1e3\"/>\n"
                               "<vehicle id=\"car\" type=\"q\" from=\"0\" to=\"40\" speed=\"10\"/>\n"
                               "<vehicle id=\"biggs\" type=\"s\" from=\"0\" to=\"40\" speed=\"10\"/>\n",
                               "<transient dt=\"0.001\" duration=\"0.1\"/>"));
  const VbiProblem& p = *d.model->find_extension<VbiProblem>();
  const Eigen::VectorXd f = p.vehicles[0].model->rigid_road_frequencies();
  CHECK_THAT(f[0], WithinRel(f_low, 1e-10));
  CHECK_THAT(f[1], WithinRel(f_high, 1e-10));
  const double f_sprung = std::sqrt(2e6 / 500) / (2 * pi);  // 10.07 Hz
  // The misfire: a sprung mass at dt = 1 ms (a tenth of its period is 9.9 ms) is fine.
  CHECK(time_step_advice(p, 0.001).size() == 0);
  // At 10 ms the quarter car (f_high = 14.4 Hz) warns, the sprung mass (10.07 Hz) too.
  const auto advice = time_step_advice(p, 0.01);
  REQUIRE(advice.size() == 2);
  CHECK(advice[0].vehicle == "car");
  CHECK_THAT(advice[0].highest_hz, WithinRel(f_high, 1e-10));
  CHECK(advice[0].suggested_dt == 0.002);  // 1 / (20 f) = 3.5 ms
  CHECK(advice[1].vehicle == "biggs");
  CHECK_THAT(advice[1].highest_hz, WithinRel(f_sprung, 1e-10));
  CHECK(advice[1].suggested_dt == 0.002);  // 1 / (20 f) = 4.97 ms
  CHECK_THAT(describe(advice[1], 0.01), Contains("vehicle 'biggs'") && Contains("highest mode") &&
                                            Contains("10.07 Hz") && Contains("suggested dt = 0.002 s"));
  // Just below a tenth of the period, no warning.
  CHECK(time_step_advice(p, 0.099 / f_high).empty());
}

TEST_CASE("a sprung mass parked at midspan equals the same spring and mass built in the kernel") {
  const double m = 1200, k = 3e6, c = 4e3;
  const double u_b = -m * g / k;  // the mass's static equilibrium on a rigid road
  const std::string analysis = "<transient dt=\"0.0005\" duration=\"0.3\"/>";
  // Monolithic coupling solves the same equations as the kernel at once (the iteration would
  // stop at its tolerance, 1e-8 of the displacement).
  const Deck vbi = vbi_deck(beam("<sprung_mass id=\"s\" mass=\"1200\" k=\"3e6\" c=\"4e3\"/>\n"
                                 "<vehicle id=\"v\" type=\"s\" from=\"0\" to=\"40\" speed=\"0\" start=\"5\"/>\n",
                                 analysis + "<vbi coupling=\"monolithic\"/>"));
  const Deck kernel = vbi_deck(beam(
      "<node id=\"b\" x=\"5\"/><fix node=\"b\" dofs=\"ux ry\"/>\n"
      "<spring id=\"k\" n1=\"20\" n2=\"b\" dof=\"uz\" k=\"" + test::num(k) + "\" c=\"" + test::num(c) + "\"/>\n"
      "<point_mass id=\"mb\" node=\"b\" mass=\"" + test::num(m) + "\"/>\n"
      "<nodal_load node=\"b\" fz=\"" + test::num(-m * g) + "\"/>\n",
      "<transient dt=\"0.0005\" duration=\"0.3\"><initial_displacement node=\"b\" dof=\"uz\" value=\"" + test::num(u_b) +
          "\"/></transient>"));
  const Histories a = run(vbi);
  const DofMap map(*kernel.model);
  auto recs = make_recorders(kernel, map, {});
  std::vector<StepObserver*> obs{recs[0].get()};
  run_transient(*kernel.model, map, transient_settings(kernel, map, {}), obs);
  const auto& b = recs[0]->rows();
  REQUIRE(a.mid.size() == b.size());
  double worst = 0, peak = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    worst = std::max(worst, std::abs(a.mid[i][1] - b[i][1]));
    peak = std::max(peak, std::abs(b[i][1]));
  }
  CHECK(peak > 0.5 * m * g * beam_L * beam_L * beam_L / (48 * beam_EI));  // the beam did move
  CHECK(worst <= 1e-9 * peak);
}

TEST_CASE("a sprung mass crossing a simply supported beam follows Biggs' modal solution") {
  // Biggs (1964), Yang and Yau (1997): modes phi_n = sin(n pi x / L) of the beam, modal mass
  // m L / 2; the mass's spring acts at the contact x = v t:
  //   (m L / 2)(q_n'' + w_n^2 q_n) = -P phi_n(v t),   M z'' = P - M g,
  //   P = M g + k (z_c - z) + c (z_c' - z'),   z_c = sum q_n phi_n(v t)
  // (z from the static position on a rigid road). Integrated here with RK4 over 12 modes.
  const double M = 800, k = 2e6, c = 2e3, v = 25;
  const int n_modes = 12;
  const double L = beam_L, w1 = pi * pi / (L * L) * std::sqrt(beam_EI / beam_m), t_cross = L / v;
  const std::size_t n = n_modes * 2 + 2;
  auto rhs = [&](double t, const std::vector<double>& y) {
    std::vector<double> d(n);
    const double x = v * t;
    double zc = 0, zc_dot = 0;
    for (int j = 0; j < n_modes; ++j) {
      const double a = (j + 1) * pi / L;
      zc += y[2 * j] * std::sin(a * x);
      zc_dot += y[2 * j + 1] * std::sin(a * x) + y[2 * j] * a * v * std::cos(a * x);
    }
    const double z = y[2 * n_modes], z_dot = y[2 * n_modes + 1];
    const double P = M * g + k * (zc - z) + c * (zc_dot - z_dot);
    for (int j = 0; j < n_modes; ++j) {
      const double a = (j + 1) * pi / L, wn = w1 * (j + 1) * (j + 1);
      d[2 * j] = y[2 * j + 1];
      d[2 * j + 1] = -wn * wn * y[2 * j] - P * std::sin(a * x) / (beam_m * L / 2);
    }
    d[2 * n_modes] = z_dot;
    d[2 * n_modes + 1] = (P - M * g) / M;
    return d;
  };
  const double h = 2e-6;
  std::vector<double> y(n, 0.0);
  double peak_mid = 0, peak_acc = 0;
  for (long s = 0; s * h < t_cross; ++s) {
    const double t = s * h;
    auto add = [&](const std::vector<double>& a, const std::vector<double>& b, double f) {
      std::vector<double> r(a);
      for (std::size_t i = 0; i < n; ++i) r[i] += f * b[i];
      return r;
    };
    const auto k1 = rhs(t, y), k2 = rhs(t + h / 2, add(y, k1, h / 2)), k3 = rhs(t + h / 2, add(y, k2, h / 2)),
               k4 = rhs(t + h, add(y, k3, h));
    for (std::size_t i = 0; i < n; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    double mid = 0;
    for (int j = 0; j < n_modes; ++j) mid += y[2 * j] * std::sin((j + 1) * pi / 2);
    peak_mid = std::min(peak_mid, mid);
    peak_acc = std::max(peak_acc, std::abs(rhs(t + h, y)[2 * n_modes + 1]));
  }
  const Deck d = vbi_deck(beam("<sprung_mass id=\"s\" mass=\"800\" k=\"2e6\" c=\"2e3\"/>\n"
                               "<vehicle id=\"v\" type=\"s\" from=\"0\" to=\"40\" speed=\"25\"/>\n",
                               "<transient dt=\"0.00005\" duration=\"0.4\"/>", 40));
  const Histories r = run(d);
  double fe_mid = 0, fe_acc = 0;
  for (std::size_t i = 0; i < r.mid.size(); ++i) {
    if (r.mid[i][0] > t_cross) break;
    fe_mid = std::min(fe_mid, r.mid[i][1]);
    fe_acc = std::max(fe_acc, std::abs(r.vehicle[i][2]));  // bounce_acc
  }
  // The FE beam (40 elements, dt = T1/700) against 12 exact modes: both converged to 0.1%.
  CHECK_THAT(fe_mid, WithinRel(peak_mid, 2e-3));
  CHECK_THAT(fe_acc, WithinRel(peak_acc, 1e-2));
  // The static deflection under M g at midspan, for scale: the DAF is a few per cent above 1.
  CHECK(-fe_mid > M * g * L * L * L / (48 * beam_EI));
}

TEST_CASE("sprung_mass input errors name the place") {
  CHECK_THROWS_WITH(vbi_deck("<trestle version=\"1\"><model>\n<sprung_mass id=\"s\" mass=\"0\" k=\"1e6\"/></model></trestle>"),
                    Contains("sprung.xml:2:") && Contains("mass"));
  CHECK_THROWS_WITH(vbi_deck("<trestle version=\"1\"><model>\n<sprung_mass id=\"s\" mass=\"10\"/></model></trestle>"),
                    Contains("sprung.xml:2:") && Contains("k"));
}
