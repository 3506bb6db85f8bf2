#include "io/integrator_attributes.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace trestle {

namespace {

constexpr const char* integrator_attribute = "integrator";  // declared and read here only

bool same_spec(const ParamSpec& a, const ParamSpec& b) {
  return a.type == b.type && a.unit == b.unit && a.required == b.required && a.default_text == b.default_text &&
         a.min == b.min && a.max == b.max && a.min_exclusive == b.min_exclusive && a.max_exclusive == b.max_exclusive;
}

}  // namespace

void add_integrator_attributes(Schema& transient, const Registries& r) {
  transient.add(ParamSpec::choice(integrator_attribute, r.integrators.names(),
                                  "Time integration scheme: a registered preset (Integrator presets, below), with its attributes.")
                    .defaults_to("newmark"));
  std::vector<std::string> owner;  // the preset that declared each attribute added here, by position
  const std::size_t first = transient.params.size();
  r.integrators.for_each([&](const std::string& name, const IntegratorPreset& preset) {
    for (const ParamSpec& p : preset.schema.params) {
      if (const ParamSpec* seen = transient.find(p.name)) {
        const auto k = seen - transient.params.data();
        ParamSpec as_added = p;
        as_added.required = false;  // as the first preset's was added, below: a required one is shared too
        const bool shared = k >= static_cast<std::ptrdiff_t>(first) && same_spec(*seen, as_added);
        if (!shared)
          throw InputError({}, "integrator preset '" + name + "' declares the attribute '" + p.name + "' of <transient> unlike " +
                                   (k < static_cast<std::ptrdiff_t>(first) ? std::string("<transient> itself")
                                                                          : "preset '" + owner[static_cast<std::size_t>(k) - first] + "'"));
        std::string& doc = transient.params[static_cast<std::size_t>(k)].doc;
        doc.insert(doc.find(':'), ", " + name);
        continue;
      }
      ParamSpec q = p;
      q.required = false;
      q.doc = "integrator=" + name + ": " + p.doc;
      transient.add(std::move(q));
      owner.push_back(name);
    }
  });
}

IntegratorChoice read_integrator(const ItemInput& t, const Registries& r) {
  const ParamValues& p = t.params;
  const std::string& name = p.text(integrator_attribute);
  const IntegratorPreset& preset = r.integrators.get(name, p.where(integrator_attribute));
  r.integrators.for_each([&](const std::string& other, const IntegratorPreset& o) {
    for (const ParamSpec& s : o.schema.params)
      if (p.given(s.name) && !preset.schema.find(s.name))
        throw InputError(p.where(s.name), s.name + " is an attribute of integrator=\"" + other + "\", not of integrator=\"" + name + "\"");
  });
  for (const ParamSpec& s : preset.schema.params)
    if (s.required && !p.has(s.name)) throw InputError(t.where, "integrator=\"" + name + "\" needs the attribute " + s.name);
  try {
    return {name, preset.parameters(p)};
  } catch (const std::invalid_argument& e) {
    throw InputError(p.where(integrator_attribute), "integrator=\"" + name + "\": " + e.what());
  }
}

}  // namespace trestle
