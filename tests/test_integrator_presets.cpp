// The registered integrator presets against the papers that define them: their parameters,
// their spectral radius at infinite dt (from the amplification matrix of a one-DOF oscillator),
// their order of accuracy, and HHT and WBZ against their own published recurrences, written
// out here for a one-DOF system (Hilber, Hughes and Taylor 1977; Wood, Bossak and Zienkiewicz
// 1980; Chung and Hulbert 1993). Also the <transient> attributes that choose them.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "io/integrator_attributes.hpp"
#include "solvers/dense_system.hpp"
#include "solvers/generalized_alpha.hpp"
#include "test_support.hpp"

using namespace trestle;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using std::numbers::pi;

namespace {

DenseSystem oscillator(double m, double c, double k) {
  return DenseSystem(Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Constant(1, 1, c),
                     Eigen::MatrixXd::Constant(1, 1, k));
}

Eigen::VectorXd scalar(double x) { return Eigen::VectorXd::Constant(1, x); }

// A <transient> with the given integrator attributes, read through the built-in registries.
std::string transient_deck(const std::string& attributes) {
  return "<trestle version=\"1\">\n<model dimension=\"2\">\n<node id=\"a\"/>\n</model>\n<analysis>\n"
         "<transient dt=\"0.01\" n_steps=\"10\" " + attributes + "/>\n</analysis>\n</trestle>\n";
}

IntegratorParameters preset(const std::string& attributes) {
  return test::deck(transient_deck(attributes)).transient.integrator_parameters;
}

void check_parameters(const IntegratorParameters& p, double am, double af, double beta, double gamma) {
  CHECK_THAT(p.alpha_m, WithinAbs(am, 1e-15));
  CHECK_THAT(p.alpha_f, WithinAbs(af, 1e-15));
  CHECK_THAT(p.beta, WithinRel(beta, 1e-15));
  CHECK_THAT(p.gamma, WithinRel(gamma, 1e-15));
}

// Largest error against the exact undamped free vibration u = cos(2 pi t) over two periods.
double free_vibration_error(const IntegratorParameters& p, int steps_per_period) {
  auto sys = oscillator(1, 0, 4 * pi * pi);
  const double dt = 1.0 / steps_per_period;
  const auto g = make_integrator(sys, dt, p);
  g->initialize(0, scalar(1), scalar(0), scalar(0));
  double worst = 0;
  for (int n = 1; n <= 2 * steps_per_period; ++n) {
    const double t = g->solve_step(scalar(0)).t;
    g->commit();
    worst = std::max(worst, std::abs(g->state().u[0] - std::cos(2 * pi * t)));
  }
  return worst;
}

// One step's amplification matrix on the scaled state (u, dt v, dt^2 a) of an undamped
// oscillator with omega dt = big_omega, found by stepping from unit states.
Eigen::Matrix3d amplification(const IntegratorParameters& p, double big_omega) {
  const double dt = big_omega;  // omega = 1
  auto sys = oscillator(1, 0, 1);
  const auto g = make_integrator(sys, dt, p);
  Eigen::Matrix3d A;
  for (int j = 0; j < 3; ++j) {
    g->initialize(DynamicState{0, scalar(j == 0), scalar((j == 1) / dt), scalar((j == 2) / (dt * dt)), scalar(0)});
    const auto& next = g->solve_step(scalar(0));
    A.col(j) << next.u[0], next.v[0] * dt, next.a[0] * dt * dt;
  }
  return A;
}

double spectral_radius(const IntegratorParameters& p, double big_omega) {
  return amplification(p, big_omega).eigenvalues().cwiseAbs().maxCoeff();
}

// Records the effective matrix's coefficients an integrator factors with.
class RecordingSystem final : public SecondOrderSystem {
 public:
  Eigen::Index size() const override { return 1; }
  void add_mass_times(const Eigen::VectorXd&, double, Eigen::VectorXd&) const override {}
  void add_damping_times(const Eigen::VectorXd&, double, Eigen::VectorXd&) const override {}
  void add_stiffness_times(const Eigen::VectorXd&, double, Eigen::VectorXd&) const override {}
  void factor_effective(double cm, double cc, double ck) override { factored = {cm, cc, ck, 0}; }
  void solve_effective(const Eigen::VectorXd& b, Eigen::VectorXd& x) const override { x = b; }
  EffectiveCoefficients factored;
};

// m a'' + c v + k u = F sin(omega_f t), from rest, in the integrator under test and in a
// recurrence of the paper; returns the largest difference of u over the run, relative to max |u|.
template <class Recurrence>
double against_recurrence(const IntegratorParameters& p, Recurrence step) {
  const double m = 2, c = 0.8, k = 300, F = 5, wf = 9, dt = 0.02;
  auto force = [&](double t) { return F * std::sin(wf * t); };
  auto sys = oscillator(m, c, k);
  const auto g = make_integrator(sys, dt, p);
  g->initialize(0, scalar(0), scalar(0), scalar(0));
  double u = 0, v = 0, a = 0, worst = 0, peak = 0;
  for (int n = 0; n < 400; ++n) {
    const double t0 = n * dt, t1 = (n + 1) * dt;
    g->solve_step(scalar(force(t1)));
    g->commit();
    const double up = u + dt * v + dt * dt * (0.5 - p.beta) * a, vp = v + dt * (1 - p.gamma) * a;
    const double a1 = step(m, c, k, dt, up, vp, u, v, a, force(t0), force(t1));
    u = up + p.beta * dt * dt * a1;
    v = vp + p.gamma * dt * a1;
    a = a1;
    worst = std::max(worst, std::abs(g->state().u[0] - u));
    peak = std::max(peak, std::abs(u));
  }
  return worst / peak;
}

}  // namespace

TEST_CASE("integrator presets: parameters as the papers define them") {
  check_parameters(preset("integrator=\"newmark_average\""), 0, 0, 0.25, 0.5);
  check_parameters(preset("integrator=\"newmark_linear\""), 0, 0, 1.0 / 6, 0.5);
  check_parameters(preset("integrator=\"newmark\" beta=\"0.3\" gamma=\"0.6\""), 0, 0, 0.3, 0.6);
  check_parameters(preset(""), 0, 0, 0.25, 0.5);  // the default: newmark, average acceleration
  for (double alpha : {0.0, -0.05, -0.2, -1.0 / 3}) {
    // HHT 1977: (1 + alpha) on the step-end stiffness, gamma = (1 - 2 alpha) / 2, beta = (1 - alpha)^2 / 4.
    check_parameters(preset("integrator=\"hht\" alpha=\"" + test::num(alpha) + "\""), 0, -alpha,
                     (1 - alpha) * (1 - alpha) / 4, (1 - 2 * alpha) / 2);
    // WBZ 1980: (1 - alpha_B) on the step-end inertia, gamma = 1/2 - alpha_B, beta = (1 - alpha_B)^2 / 4.
    check_parameters(preset("integrator=\"wbz\" alpha_m=\"" + test::num(alpha) + "\""), alpha, 0,
                     (1 - alpha) * (1 - alpha) / 4, 0.5 - alpha);
  }
  for (double rho : {0.0, 0.5, 0.8, 1.0}) {
    // Chung and Hulbert 1993: alpha_m = (2 rho - 1) / (rho + 1), alpha_f = rho / (rho + 1),
    // gamma = 1/2 - alpha_m + alpha_f, beta = (1 - alpha_m + alpha_f)^2 / 4.
    const double am = (2 * rho - 1) / (rho + 1), af = rho / (rho + 1);
    check_parameters(preset("integrator=\"generalized_alpha\" rho_inf=\"" + test::num(rho) + "\""), am, af,
                     (1 - am + af) * (1 - am + af) / 4, 0.5 - am + af);
  }
}

TEST_CASE("integrator presets: HHT and WBZ are generalized-alpha with alpha_m = 0 and alpha_f = 0") {
  // Chung and Hulbert's family: second order when gamma = 1/2 - alpha_m + alpha_f, the most
  // high-frequency damping when beta = (1 - alpha_m + alpha_f)^2 / 4.
  for (double alpha : {-0.1, -0.3}) {
    for (const IntegratorParameters& p : {IntegratorParameters::hht(alpha), IntegratorParameters::wbz(alpha)}) {
      CHECK(p.alpha_m * p.alpha_f == 0);
      CHECK_THAT(p.gamma, WithinRel(0.5 - p.alpha_m + p.alpha_f, 1e-15));
      CHECK_THAT(p.beta, WithinRel(0.25 * (1 - p.alpha_m + p.alpha_f) * (1 - p.alpha_m + p.alpha_f), 1e-15));
    }
  }
  // HHT's own recurrence: M a(n+1) + (1 + alpha)(C v(n+1) + K u(n+1)) - alpha (C v(n) + K u(n))
  //   = (1 + alpha) f(n+1) - alpha f(n), with Newmark's updates.
  const double alpha = -0.15;
  const double hht = against_recurrence(IntegratorParameters::hht(alpha), [&](double m, double c, double k, double dt,
                                                                              double up, double vp, double u, double v,
                                                                              double, double f0, double f1) {
    const IntegratorParameters p = IntegratorParameters::hht(alpha);
    const double rhs = (1 + alpha) * f1 - alpha * f0 - (1 + alpha) * (c * vp + k * up) + alpha * (c * v + k * u);
    return rhs / (m + (1 + alpha) * (c * p.gamma * dt + k * p.beta * dt * dt));
  });
  CHECK(hht < 1e-12);
  // WBZ's: (1 - alpha_B) M a(n+1) + alpha_B M a(n) + C v(n+1) + K u(n+1) = f(n+1).
  const double ab = -0.2;
  const double wbz = against_recurrence(IntegratorParameters::wbz(ab), [&](double m, double c, double k, double dt,
                                                                           double up, double vp, double, double,
                                                                           double a, double, double f1) {
    const IntegratorParameters p = IntegratorParameters::wbz(ab);
    return (f1 - ab * m * a - c * vp - k * up) / ((1 - ab) * m + c * p.gamma * dt + k * p.beta * dt * dt);
  });
  CHECK(wbz < 1e-12);
}

TEST_CASE("integrator presets: spectral radius at infinite dt from the amplification matrix") {
  // HHT: rho_inf = (1 + alpha) / (1 - alpha); WBZ: (1 + alpha_m) / (1 - alpha_m) (Chung and
  // Hulbert 1993, their relations inverted); no dissipation for the average acceleration rule.
  for (double alpha : {0.0, -0.1, -0.2, -1.0 / 3}) {
    const double expected = (1 + alpha) / (1 - alpha);
    INFO("alpha " << alpha);
    CHECK_THAT(spectral_radius(preset("integrator=\"hht\" alpha=\"" + test::num(alpha) + "\""), 1e7), WithinAbs(expected, 1e-4));
    CHECK_THAT(spectral_radius(preset("integrator=\"wbz\" alpha_m=\"" + test::num(alpha) + "\""), 1e7), WithinAbs(expected, 1e-4));
  }
  for (double rho : {0.0, 0.4, 0.9}) {
    INFO("rho_inf " << rho);
    CHECK_THAT(spectral_radius(preset("integrator=\"generalized_alpha\" rho_inf=\"" + test::num(rho) + "\""), 1e7),
               WithinAbs(rho, 1e-4));
  }
  CHECK_THAT(spectral_radius(preset("integrator=\"newmark_average\""), 1e7), WithinAbs(1.0, 1e-6));
  // The linear acceleration rule is stable only up to omega dt = 1 / sqrt(gamma / 2 - beta) = 2 sqrt(3).
  const IntegratorParameters linear = preset("integrator=\"newmark_linear\"");
  CHECK(spectral_radius(linear, 2 * std::sqrt(3.0) * 0.99) <= 1 + 1e-12);
  CHECK(spectral_radius(linear, 2 * std::sqrt(3.0) * 1.01) > 1.01);
}

TEST_CASE("integrator presets: second-order accuracy on an undamped oscillator") {
  for (const char* attributes : {"integrator=\"newmark_average\"", "integrator=\"newmark_linear\"",
                                 "integrator=\"newmark\" beta=\"0.3\"", "integrator=\"hht\" alpha=\"-0.1\"",
                                 "integrator=\"wbz\" alpha_m=\"-0.1\"", "integrator=\"generalized_alpha\" rho_inf=\"0.7\""}) {
    const IntegratorParameters p = preset(attributes);
    const double e1 = free_vibration_error(p, 40), e2 = free_vibration_error(p, 80), e3 = free_vibration_error(p, 160);
    INFO(attributes << ": errors " << e1 << " " << e2 << " " << e3);
    CHECK_THAT(e1 / e2, WithinAbs(4.0, 0.1));
    CHECK_THAT(e2 / e3, WithinAbs(4.0, 0.05));
  }
  // gamma > 1/2 damps at first order: the error halves with the step.
  const IntegratorParameters first = preset("integrator=\"newmark\" gamma=\"0.6\" beta=\"0.3025\"");
  CHECK_THAT(free_vibration_error(first, 160) / free_vibration_error(first, 320), WithinAbs(2.0, 0.1));
}

TEST_CASE("integrator presets: the effective matrix is factored with effective_coefficients()") {
  const double dt = 0.01;
  for (const IntegratorParameters& p : {IntegratorParameters::newmark(), IntegratorParameters::hht(-0.2),
                                        IntegratorParameters::wbz(-0.2), IntegratorParameters::generalized_alpha(0.6)}) {
    RecordingSystem sys;
    const auto g = make_integrator(sys, dt, p);
    const EffectiveCoefficients c = g->effective_coefficients();
    CHECK(sys.factored.cm == c.cm);
    CHECK(sys.factored.cc == c.cc);
    CHECK(sys.factored.ck == c.ck);
    CHECK_THAT(c.cm, WithinRel(1 - p.alpha_m, 1e-15));
    CHECK_THAT(c.w, WithinRel(1 - p.alpha_f, 1e-15));
    CHECK_THAT(c.cc, WithinRel((1 - p.alpha_f) * p.gamma * dt, 1e-15));
    CHECK_THAT(c.ck, WithinRel((1 - p.alpha_f) * p.beta * dt * dt, 1e-15));
  }
}

TEST_CASE("integrator presets: deck errors name the attribute and what was expected") {
  auto error = [](const std::string& attributes) {
    try {
      test::deck(transient_deck(attributes));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error("integrator=\"hht\""), Contains("test.xml:6:") && Contains("integrator=\"hht\" needs the attribute alpha"));
  CHECK_THAT(error("alpha=\"-0.1\""),
             Contains("test.xml:6:") && Contains("alpha is an attribute of integrator=\"hht\", not of integrator=\"newmark\""));
  CHECK_THAT(error("integrator=\"generalized_alpha\" beta=\"0.3\""), Contains("beta is an attribute of integrator=\"newmark\""));
  CHECK_THAT(error("integrator=\"hht\" alpha=\"-0.5\""), Contains("test.xml:6:") && Contains("alpha"));
  CHECK_THAT(error("integrator=\"wbz\" alpha_m=\"0.1\""), Contains("alpha_m"));
  CHECK_THAT(error("integrator=\"bossak\""), Contains("generalized_alpha") && Contains("hht") && Contains("newmark_linear") &&
                                                 Contains("wbz"));
}

TEST_CASE("integrator presets: one registered by a plugin is read from its attributes") {
  Registries r = test::builtin();
  Registries plugin;
  Schema s("collocation_test", "A preset of a test.");
  s.add(ParamSpec::real("theta", "1", "A factor.").at_least(0).at_most(1));
  plugin.integrators.add("collocation_test",
                         {s, [](const ParamValues& p) { return IntegratorParameters::newmark(0.25 * p.real("theta"), 0.5); }});
  r.absorb(std::move(plugin), "test plugin");
  const Deck d = read_deck_text("test.xml", transient_deck("integrator=\"collocation_test\" theta=\"0.8\""), r);
  check_parameters(d.transient.integrator_parameters, 0, 0, 0.2, 0.5);
  // The same preset with its attribute bound to a struct (bound_preset, docs/extending.md).
  struct Theta {
    double theta = 1;
  };
  FieldBinding<Theta> bound("bound_collocation_test", "A bound preset of a test.");
  bound.real("theta", &Theta::theta, "1", "A factor.").at_least(0).at_most(1);
  Registries bound_plugin;
  bound_plugin.integrators.add("bound_collocation_test", bound_preset(bound, [](const Theta& t) {
    return IntegratorParameters::newmark(0.25 * t.theta, 0.5);
  }));
  r.absorb(std::move(bound_plugin), "bound test plugin");
  const Deck db = read_deck_text("test.xml", transient_deck("integrator=\"bound_collocation_test\" theta=\"0.6\""), r);
  check_parameters(db.transient.integrator_parameters, 0, 0, 0.15, 0.5);
  CHECK(db.transient.integrator == "bound_collocation_test");
  // An attribute a second preset declares differently is refused when the schema is built.
  Registries clash;
  Schema c("clash_test", "Clashes.");
  c.add(ParamSpec::real("alpha", "1", "Another alpha.").defaults_to("0.5"));
  clash.integrators.add("clash_test", {c, [](const ParamValues&) { return IntegratorParameters{}; }});
  r.absorb(std::move(clash), "clashing plugin");
  Schema transient("transient", "");
  CHECK_THROWS_WITH(add_integrator_attributes(transient, r), Contains("'alpha'") && Contains("unlike preset 'clash_test'"));
}
