#pragma once
// Parameters declared once, against the member of the struct they fill:
//
//   FieldBinding<VehicleSpec> b("quarter_car", "Vehicle type: ...");
//   b.real("body_mass", &VehicleSpec::body_mass, "kg", "Sprung (body) mass.").positive();
//   b.choice("method", &Settings::method, {{"iterative", Method::iterative}, ...}, "...");
//
// gives the Schema (validation, the deck reference) and the reader that fills the struct
// from the validated ParamValues. A choice maps each word to a value in one table, and the
// schema's choice list comes from it. An optional parameter without a default leaves its
// member as it was (or a std::optional member empty) when absent. A builder that checks a
// value across members finds the attribute by member too, without naming it again:
//   throw InputError(b.where(p, &Settings::end), "end must not come before start");

#include <functional>
#include <initializer_list>
#include <optional>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeindex>
#include <utility>
#include <vector>

#include "core/parameter.hpp"

namespace trestle {

namespace binding_detail {
template <class M> struct unwrapped { using type = M; };
template <class M> struct unwrapped<std::optional<M>> { using type = M; };
template <class M> using unwrapped_t = typename unwrapped<M>::type;

// Stores a parsed value into a member of type M (or std::optional<M>), converting whole
// numbers to the member's integer type (the schema's range keeps them representable).
template <class M, class V>
void store(M& member, const V& value) {
  using Target = unwrapped_t<M>;
  if constexpr (std::is_integral_v<Target> && !std::is_same_v<Target, bool> && std::is_same_v<V, long>)
    member = static_cast<Target>(value);
  else
    member = value;
}
}  // namespace binding_detail

// The words of a choice and the values they stand for, in the order the schema lists them.
template <class V>
class ChoiceTable {
 public:
  ChoiceTable(std::initializer_list<std::pair<std::string, V>> entries) : entries_(entries) {}

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, value] : entries_) out.push_back(name);
    return out;
  }
  // The value of a word the schema has accepted; anything else is a programming error.
  const V& value(std::string_view name) const {
    for (const auto& [n, v] : entries_)
      if (n == name) return v;
    throw std::logic_error("choice '" + std::string(name) + "' is not in its table");
  }
  const std::string& name(const V& value) const {
    for (const auto& [n, v] : entries_)
      if (v == value) return n;
    throw std::logic_error("a choice value without a name");
  }

 private:
  std::vector<std::pair<std::string, V>> entries_;
};

template <class T>
class FieldBinding {
 public:
  FieldBinding(std::string name, std::string doc) : schema_(std::move(name), std::move(doc)) {}

  // The spec just declared, for its range and default (the builders of ParamSpec).
  class Param {
   public:
    Param(Schema& s, std::size_t i) : s_(&s), i_(i) {}
    Param& optional() { return spec().optional(), *this; }
    Param& defaults_to(std::string text) { return spec().defaults_to(std::move(text)), *this; }
    Param& positive() { return spec().positive(), *this; }
    Param& non_negative() { return spec().non_negative(), *this; }
    Param& at_least(double v) { return spec().at_least(v), *this; }
    Param& at_most(double v) { return spec().at_most(v), *this; }
    Param& below(double v) { return spec().below(v), *this; }

   private:
    ParamSpec& spec() { return s_->params[i_]; }
    Schema* s_;
    std::size_t i_;
  };

  template <class M>
  Param real(std::string name, M T::*member, std::string unit, std::string doc) {
    return bind<double>(ParamSpec::real(std::move(name), std::move(unit), std::move(doc)), member);
  }
  template <class M>
  Param integer(std::string name, M T::*member, std::string doc) {
    return bind<long>(ParamSpec::integer(std::move(name), std::move(doc)), member);
  }
  template <class M>
  Param boolean(std::string name, M T::*member, std::string doc) {
    return bind<bool>(ParamSpec::boolean(std::move(name), std::move(doc)), member);
  }
  template <class M>
  Param text(std::string name, M T::*member, std::string doc) {
    return bind<std::string>(ParamSpec::text(std::move(name), std::move(doc)), member);
  }
  template <class M>
  Param vector3(std::string name, M T::*member, std::string unit, std::string doc) {
    return bind<Vec3>(ParamSpec::vector3(std::move(name), std::move(unit), std::move(doc)), member);
  }
  template <class M>
  Param real_list(std::string name, M T::*member, std::string unit, std::string doc) {
    return bind<std::vector<double>>(ParamSpec::real_list(std::move(name), std::move(unit), std::move(doc)), member);
  }
  template <class M>
  Param dof_list(std::string name, M T::*member, std::string doc) {
    return bind<std::vector<Dof>>(ParamSpec::dof_list(std::move(name), std::move(doc)), member);
  }
  // A node, material or section id, as written (the builder resolves it against the model).
  template <class M>
  Param reference(std::string name, M T::*member, ParamType ref_type, std::string doc) {
    return bind<std::string>(ParamSpec::reference(std::move(name), ref_type, std::move(doc)), member);
  }
  template <class M>
  Param choice(std::string name, M T::*member, ChoiceTable<binding_detail::unwrapped_t<M>> table, std::string doc) {
    Param p = add(ParamSpec::choice(name, table.names(), std::move(doc)));
    remember(name, member);
    readers_.push_back([name, member, table = std::move(table)](const ParamValues& v, T& out) {
      if (v.has(name)) out.*member = table.value(v.text(name));
    });
    return p;
  }

  // A parameter the item's builder reads itself (one that no member holds, or a rule across
  // parameters): declared here so that it is still named once, in the schema.
  Param declare(ParamSpec spec) { return add(std::move(spec)); }

  // The parameters of another binding, filling the part of T that `part` returns.
  template <class U, class Part>
  FieldBinding& include(const FieldBinding<U>& other, Part part) {
    for (const ParamSpec& p : other.schema().params) schema_.add(p);
    readers_.push_back([other, part](const ParamValues& v, T& out) { other.fill(v, part(out)); });
    return *this;
  }

  Schema& schema() { return schema_; }
  const Schema& schema() const { return schema_; }

  // The name of the parameter bound to `member` (of T itself, not of an included binding).
  template <class M>
  const std::string& name_of(M T::*member) const {
    for (const Member& m : members_)
      if (m.offset == offset_of(member) && m.type == std::type_index(typeid(M))) return m.name;
    throw std::logic_error("a member bound to no parameter");
  }
  // Where the parameter bound to `member` was given (or its element, for a default).
  template <class M>
  SourceLocation where(const ParamValues& values, M T::*member) const {
    return values.where(name_of(member));
  }
  // Whether the parameter bound to `member` has a value (given, or by default).
  template <class M>
  bool has(const ParamValues& values, M T::*member) const {
    return values.has(name_of(member));
  }
  // Whether the deck gave the parameter bound to `member` (a default does not count).
  template <class M>
  bool given(const ParamValues& values, M T::*member) const {
    return values.given(name_of(member));
  }

  void fill(const ParamValues& values, T& out) const {
    for (const auto& r : readers_) r(values, out);
  }
  T read(const ParamValues& values, T out = {}) const {
    fill(values, out);
    return out;
  }

 private:
  Param add(ParamSpec spec) {
    schema_.add(std::move(spec));
    return Param(schema_, schema_.params.size() - 1);
  }

  template <class V, class M>
  Param bind(ParamSpec spec, M T::*member) {
    const std::string name = spec.name;
    Param p = add(std::move(spec));
    remember(name, member);
    readers_.push_back([name, member](const ParamValues& v, T& out) {
      if (v.has(name)) binding_detail::store(out.*member, value<V>(v, name));
    });
    return p;
  }

  template <class V>
  static V value(const ParamValues& v, const std::string& name) {
    if constexpr (std::is_same_v<V, double>) return v.real(name);
    else if constexpr (std::is_same_v<V, long>) return v.integer(name);
    else if constexpr (std::is_same_v<V, bool>) return v.boolean(name);
    else if constexpr (std::is_same_v<V, std::string>) return v.text(name);
    else if constexpr (std::is_same_v<V, Vec3>) return v.vector3(name);
    else if constexpr (std::is_same_v<V, std::vector<double>>) return v.reals(name);
    else return v.dofs(name);
  }

  // A member is told apart by its offset in T and its type (a member pointer cannot be
  // stored whatever its type, nor compared with one of another type).
  struct Member {
    std::string name;
    std::ptrdiff_t offset;
    std::type_index type;
  };
  template <class M>
  static std::ptrdiff_t offset_of(M T::*member) {
    static const T probe{};
    return reinterpret_cast<const char*>(&(probe.*member)) - reinterpret_cast<const char*>(&probe);
  }
  template <class M>
  void remember(const std::string& name, M T::*member) {
    members_.push_back({name, offset_of(member), std::type_index(typeid(M))});
  }

  Schema schema_;
  std::vector<std::function<void(const ParamValues&, T&)>> readers_;
  std::vector<Member> members_;
};

}  // namespace trestle
