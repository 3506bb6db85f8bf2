#pragma once
// The one-step integrators of the Newmark family as data, and the registry entry that names a
// preset of them in a deck (<transient integrator="hht" alpha="-0.1">). The family is the
// generalized-alpha method of Chung and Hulbert (J. Appl. Mech. 60, 1993): equilibrium at
//   M a(n+1-alpha_m) + C v(n+1-alpha_f) + K u(n+1-alpha_f) = f(n+1-alpha_f),
// x(n+1-alpha) = (1 - alpha) x(n+1) + alpha x(n), with Newmark's updates (beta, gamma) for u and
// v. Newmark (alpha_m = alpha_f = 0), HHT-alpha and WBZ are its special cases. The presets are
// in core so that a plugin adds one through the Registries it is given (core/registries.hpp);
// the integrator that steps with them is solvers/time_integrator.hpp.

#include <functional>
#include <utility>

#include "core/parameter.hpp"
#include "core/schema_binding.hpp"

namespace trestle {

// The effective matrix cm M + cc C + ck K that a step solves with for the new acceleration, and
// w, the weight of the step-end load (and of C v, K u at the step's end) in the balance.
struct EffectiveCoefficients {
  double cm = 1, cc = 0, ck = 0, w = 1;
};

struct IntegratorParameters {
  double alpha_m = 0, alpha_f = 0, beta = 0.25, gamma = 0.5;

  // Newmark-beta; the default is the average acceleration (trapezoidal) rule.
  static IntegratorParameters newmark(double beta = 0.25, double gamma = 0.5);
  // Generalized-alpha with spectral radius rho_inf in [0, 1] at infinite dt (1: no dissipation).
  static IntegratorParameters generalized_alpha(double rho_inf);
  // Hilber, Hughes and Taylor (Earthq. Eng. Struct. Dyn. 5, 1977), alpha in [-1/3, 0].
  static IntegratorParameters hht(double alpha);
  // Wood, Bossak and Zienkiewicz (Int. J. Numer. Meth. Eng. 15, 1980), alpha_m in [-1/3, 0].
  static IntegratorParameters wbz(double alpha_m);

  // For a step dt: cm = 1 - alpha_m, w = 1 - alpha_f, cc = w gamma dt, ck = w beta dt^2.
  EffectiveCoefficients effective_coefficients(double dt) const;
};

// A named preset: its schema lists the attributes of <transient> it reads (its name is the
// preset's name), and `parameters` turns their validated values into the family's parameters.
struct IntegratorPreset {
  Schema schema;
  std::function<IntegratorParameters(const ParamValues&)> parameters;
};

// A preset whose attributes are bound to the members of Args (each named once, in the
// binding, whose name is the preset's), and the parameters those values stand for:
//   FieldBinding<Theta> b("collocation", "...");
//   b.real("theta", &Theta::theta, "1", "...").at_least(0).at_most(1);
//   r.integrators.add("collocation", bound_preset(b, [](const Theta& t) { return ...; }));
template <class Args, class Make>
IntegratorPreset bound_preset(FieldBinding<Args> attributes, Make make) {
  Schema schema = attributes.schema();
  return {std::move(schema), [attributes = std::move(attributes), make = std::move(make)](const ParamValues& p) {
            return make(attributes.read(p));
          }};
}

}  // namespace trestle
