// The built-in integrator presets, each a named parameter set of the Newmark family
// (core/integrator_preset.hpp) with the <transient> attributes it reads, each bound once to
// the member of the small struct its parameters are made from.
#include "core/registries.hpp"

namespace trestle {

namespace {

IntegratorPreset fixed(const char* name, const char* doc, IntegratorParameters p) {
  return {Schema(name, doc), [p](const ParamValues&) { return p; }};
}

struct NewmarkArgs {
  double beta = 0.25, gamma = 0.5;
};

IntegratorPreset newmark() {
  FieldBinding<NewmarkArgs> b("newmark", "Newmark-beta with the given beta and gamma (gamma = 1/2: second order, no numerical damping; "
                                         "unconditionally stable for 2 beta >= gamma >= 1/2).");
  b.real("beta", &NewmarkArgs::beta, "1", "Newmark beta (default: average acceleration).").defaults_to("0.25").positive().at_most(0.5);
  b.real("gamma", &NewmarkArgs::gamma, "1", "Newmark gamma.").defaults_to("0.5").at_least(0.5).at_most(1);
  return bound_preset(b, [](const NewmarkArgs& a) { return IntegratorParameters::newmark(a.beta, a.gamma); });
}

// The one attribute of the presets below (HHT's alpha, WBZ's alpha_m, rho_inf).
struct OneValue {
  double value = 0;
};

IntegratorPreset hht() {
  FieldBinding<OneValue> b("hht", "Hilber-Hughes-Taylor alpha (1977): Newmark with the stiffness, damping and load weighted between the "
                                  "step's ends; second order, unconditionally stable, spectral radius (1 + alpha) / (1 - alpha) at infinite dt.");
  b.real("alpha", &OneValue::value, "1", "HHT alpha: 0 is the average acceleration rule, -1/3 the most dissipative.")
      .at_least(-1.0 / 3).at_most(0);
  return bound_preset(b, [](const OneValue& a) { return IntegratorParameters::hht(a.value); });
}

IntegratorPreset wbz() {
  FieldBinding<OneValue> b("wbz", "Wood-Bossak-Zienkiewicz alpha (1980): Newmark with the inertia weighted between the step's ends; "
                                  "second order, unconditionally stable, spectral radius (1 + alpha_m) / (1 - alpha_m) at infinite dt.");
  b.real("alpha_m", &OneValue::value, "1", "WBZ (Bossak) alpha: 0 is the average acceleration rule, -1/3 the most dissipative.")
      .at_least(-1.0 / 3).at_most(0);
  return bound_preset(b, [](const OneValue& a) { return IntegratorParameters::wbz(a.value); });
}

IntegratorPreset generalized_alpha() {
  FieldBinding<OneValue> b("generalized_alpha", "Generalized-alpha (Chung and Hulbert 1993): second order, unconditionally stable, the "
                                                "least low-frequency damping for a given spectral radius rho_inf at infinite dt.");
  b.real("rho_inf", &OneValue::value, "1", "Spectral radius at infinite dt (1: no numerical dissipation).")
      .defaults_to("1").non_negative().at_most(1);
  return bound_preset(b, [](const OneValue& a) { return IntegratorParameters::generalized_alpha(a.value); });
}

}  // namespace

void register_integrator_presets(Registries& r) {
  r.integrators.add("newmark", newmark());
  r.integrators.add("newmark_average", fixed("newmark_average", "Newmark's average acceleration (trapezoidal) rule, "
                                             "beta = 1/4, gamma = 1/2: second order, unconditionally stable, no numerical damping.",
                                             IntegratorParameters::newmark(0.25, 0.5)));
  r.integrators.add("newmark_linear", fixed("newmark_linear", "Newmark's linear acceleration rule, beta = 1/6, gamma = 1/2: "
                                            "second order, stable only for omega dt < 2 sqrt(3) (a period over 1.8 steps).",
                                            IntegratorParameters::newmark(1.0 / 6, 0.5)));
  r.integrators.add("hht", hht());
  r.integrators.add("wbz", wbz());
  r.integrators.add("generalized_alpha", generalized_alpha());
}

}  // namespace trestle
