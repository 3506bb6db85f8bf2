#pragma once
// A typed registry: one per kind of extension (element, model item, later vehicle, road
// profile, output writer). Modules fill it explicitly with their register_*() function; there
// is no static self-registration, which linkers drop silently from static libraries.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.hpp"

namespace trestle {

// Entry must have a member `schema` (a trestle::Schema).
template <class Entry>
class Registry {
 public:
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  // `origin` names who registered the entry ("trestle", a plugin's file) so that a clash
  // can name both parties.
  void add(const std::string& name, Entry entry, const std::string& origin = "trestle") {
    require_free(name, origin);
    entries_.emplace(name, Slot{std::move(entry), origin});
  }

  // Throws unless every name of `other` is free here, so that absorbing it adds all or nothing.
  void require_free(const Registry& other, const std::string& origin) const {
    for (const auto& [name, slot] : other.entries_) require_free(name, origin);
  }

  // Moves every entry of `other` here, recorded as registered by `origin` (a plugin's file).
  void absorb(Registry&& other, const std::string& origin) {
    require_free(other, origin);
    for (auto& [name, slot] : other.entries_) entries_.emplace(name, Slot{std::move(slot.entry), origin});
    other.entries_.clear();
  }

  const Entry* find(std::string_view name) const {
    auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second.entry;
  }

  // Throws InputError at `where` listing the registered names when `name` is unknown.
  const Entry& get(std::string_view name, const SourceLocation& where) const {
    if (const Entry* e = find(name)) return *e;
    throw InputError(where, "unknown " + kind_ + " '" + std::string(name) +
                                "'; registered: " + names_text());
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, slot] : entries_) out.push_back(name);
    return out;
  }

  std::string names_text() const {
    std::string out;
    for (const auto& [name, slot] : entries_) out += (out.empty() ? "" : ", ") + name;
    return out.empty() ? "(none)" : out;
  }

  const std::string& kind() const { return kind_; }

  // Who registered `name` ("trestle", a plugin's file); empty when it is not registered.
  std::string origin(std::string_view name) const {
    auto it = entries_.find(name);
    return it == entries_.end() ? std::string() : it->second.origin;
  }

  // Entries in name order, for the generated deck reference.
  template <class F>
  void for_each(F&& f) const {
    for (const auto& [name, slot] : entries_) f(name, slot.entry);
  }

 private:
  void require_free(const std::string& name, const std::string& origin) const {
    if (auto it = entries_.find(name); it != entries_.end())
      throw InputError({}, kind_ + " '" + name + "' is registered twice: by " + it->second.origin + " and by " + origin);
  }

  struct Slot {
    Entry entry;
    std::string origin;
  };
  std::string kind_;
  std::map<std::string, Slot, std::less<>> entries_;
};

}  // namespace trestle
