#pragma once
// Member properties of a beam, resolved from a material and a section (or set directly, as the
// grillage generator does). Mass per length is separate from E A so that a member can be
// massless when its mass is carried elsewhere.

#include "core/model.hpp"

namespace trestle {

enum class MassForm { consistent, lumped };

struct BeamProperties {
  double E = 0, G = 0;
  double A = 0, Iy = 0, Iz = 0, J = 0;
  double Asy = 0, Asz = 0;
  double mass_per_length = 0;         // kg/m
  double rotary_mass_per_length = 0;  // kg*m (torsional: rho Ip, the section's Ip defaulting to Iy + Iz)
  MassForm mass_form = MassForm::consistent;

  static BeamProperties from(const Material& m, const Section& s, MassForm form) {
    BeamProperties p;
    p.E = m.E;
    p.G = m.G;
    p.A = s.A;
    p.Iy = s.Iy;
    p.Iz = s.Iz;
    p.J = s.J;
    p.Asy = s.Asy;
    p.Asz = s.Asz;
    p.mass_per_length = m.density * s.A;
    p.rotary_mass_per_length = m.density * (s.Ip > 0 ? s.Ip : s.Iy + s.Iz);
    p.mass_form = form;
    return p;
  }
};

}  // namespace trestle
