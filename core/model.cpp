#include "core/model.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace trestle {

namespace {
std::string first_location(const SourceLocation& w) {
  return w.known() ? " (first defined at " + w.str() + ")" : "";
}

// Parses "@x,y,z" (spaces allowed) into coordinates.
std::optional<Vec3> parse_point_ref(std::string_view ref) {
  if (ref.empty() || ref.front() != '@') return std::nullopt;
  ref.remove_prefix(1);
  Vec3 x{};
  for (int i = 0; i < 3; ++i) {
    while (!ref.empty() && (ref.front() == ' ' || ref.front() == ',')) ref.remove_prefix(1);
    auto [end, ec] = std::from_chars(ref.data(), ref.data() + ref.size(), x[i]);
    if (ec != std::errc()) return std::nullopt;
    ref.remove_prefix(static_cast<std::size_t>(end - ref.data()));
  }
  while (!ref.empty() && ref.front() == ' ') ref.remove_prefix(1);
  if (!ref.empty()) return std::nullopt;
  return x;
}
}  // namespace

Model::Model(int dimension) : dimension_(dimension) {
  if (dimension != 2 && dimension != 3)
    throw ModelError("model dimension must be 2 or 3, not " + std::to_string(dimension));
}

std::span<const Dof> Model::node_dofs() const {
  if (dimension_ == 2) return all_dofs_2d;
  return all_dofs_3d;
}

bool Model::has_dof(Dof d) const {
  const auto dofs = node_dofs();
  return std::find(dofs.begin(), dofs.end(), d) != dofs.end();
}

std::size_t Model::add_node(Node n) {
  if (auto it = node_ids_.find(n.id); it != node_ids_.end())
    throw InputError(n.where, "duplicate node id '" + n.id + "'" +
                                  first_location(nodes_[it->second].where));
  if (dimension_ == 2 && n.x[1] != 0.0)
    throw InputError(n.where, "node '" + n.id + "': a 2D model lies in the x-z plane, so y must be 0");
  const std::size_t index = nodes_.size();
  node_ids_.emplace(n.id, index);
  nodes_.push_back(std::move(n));
  return index;
}

void Model::add_material(Material m) {
  if (auto it = materials_.find(m.id); it != materials_.end())
    throw InputError(m.where, "duplicate material id '" + m.id + "'" + first_location(it->second.where));
  materials_.emplace(m.id, std::move(m));
}

void Model::add_section(Section s) {
  if (auto it = sections_.find(s.id); it != sections_.end())
    throw InputError(s.where, "duplicate section id '" + s.id + "'" + first_location(it->second.where));
  sections_.emplace(s.id, std::move(s));
}

void Model::add_element(std::unique_ptr<Element> e) {
  if (auto it = element_ids_.find(e->id()); it != element_ids_.end())
    throw InputError(e->where(), "duplicate element id '" + e->id() + "'" +
                                     first_location(elements_[it->second]->where()));
  for (const DofRef& d : e->dofs()) {
    if (d.node >= nodes_.size()) throw std::logic_error("element refers to a node index out of range");
    if (!has_dof(d.dof))
      throw InputError(e->where(), std::string(e->type()) + " '" + e->id() + "' uses DOF " +
                                       std::string(dof_name(d.dof)) + ", which a " +
                                       std::to_string(dimension_) + "D model does not have");
  }
  element_ids_.emplace(e->id(), elements_.size());
  elements_.push_back(std::move(e));
}

void Model::fix(std::size_t node, Dof dof, const SourceLocation& where) {
  if (!has_dof(dof))
    throw InputError(where, "cannot fix DOF " + std::string(dof_name(dof)) + ": a " +
                                std::to_string(dimension_) + "D model does not have it");
  fixed_.emplace(node, dof);
}

void Model::add_load(NodalLoad load) {
  if (!has_dof(load.dof))
    throw InputError(load.where, "a load on DOF " + std::string(dof_name(load.dof)) + ": a " +
                                     std::to_string(dimension_) + "D model does not have it");
  loads_.push_back(std::move(load));
}

std::size_t Model::node_at_from(const Vec3& x, double tol, std::size_t first) const {
  for (std::size_t i = first; i < nodes_.size(); ++i) {
    const auto& y = nodes_[i].x;
    if (std::abs(x[0] - y[0]) <= tol && std::abs(x[1] - y[1]) <= tol && std::abs(x[2] - y[2]) <= tol)
      return i;
  }
  return npos;
}

std::size_t Model::node_at(const Vec3& x, double tol) const {
  return node_at_from(x, tol, 0);
}

std::size_t Model::node_index(std::string_view ref, const SourceLocation& where) const {
  if (auto it = node_ids_.find(ref); it != node_ids_.end()) return it->second;
  if (!ref.empty() && ref.front() == '@') {
    auto x = parse_point_ref(ref);
    if (!x) throw InputError(where, "node reference '" + std::string(ref) + "': expected \"@x,y,z\"");
    const std::size_t i = node_at(*x);
    if (i == npos)
      throw InputError(where, "no node at coordinates " + std::string(ref.substr(1)) + " (within 1e-6 m)");
    // Coincident nodes (a hinge, a spring of zero length) make a place that names no one node.
    if (const std::size_t j = node_at_from(*x, 1e-6, i + 1); j != npos)
      throw InputError(where, "node reference '" + std::string(ref) + "' is ambiguous: nodes '" + nodes_[i].id + "' and '" +
                                  nodes_[j].id + "' both lie there (within 1e-6 m); use a node id");
    return i;
  }
  std::string hint = nodes_.empty() ? "no nodes are defined yet"
                                    : std::to_string(nodes_.size()) + (nodes_.size() == 1 ? " node is" : " nodes are") + " defined, from '" +
                                          nodes_.front().id + "' to '" + nodes_.back().id + "'";
  throw InputError(where, "no node with id '" + std::string(ref) + "' (" + hint +
                              "; a node must be defined before it is used)");
}

namespace {
template <class Map>
std::string known_ids(const Map& m) {
  std::string out;
  for (const auto& [id, v] : m) out += (out.empty() ? "" : ", ") + id;
  return out.empty() ? "(none)" : out;
}
}  // namespace

const Material& Model::material(std::string_view id, const SourceLocation& where) const {
  if (auto it = materials_.find(id); it != materials_.end()) return it->second;
  throw InputError(where, "no material with id '" + std::string(id) + "'; defined: " + known_ids(materials_));
}

const Section& Model::section(std::string_view id, const SourceLocation& where) const {
  if (auto it = sections_.find(id); it != sections_.end()) return it->second;
  throw InputError(where, "no section with id '" + std::string(id) + "'; defined: " + known_ids(sections_));
}

const Element& Model::element(std::string_view id, const SourceLocation& where) const {
  if (auto it = element_ids_.find(id); it != element_ids_.end()) return *elements_[it->second];
  throw InputError(where, "no element with id '" + std::string(id) + "'");
}

void Model::add_time_function(const std::string& id, std::shared_ptr<const TimeFunction> f,
                              const SourceLocation& where) {
  if (!functions_.emplace(id, std::move(f)).second)
    throw InputError(where, "duplicate time function id '" + id + "'");
}

std::shared_ptr<const TimeFunction> Model::time_function(std::string_view id, const SourceLocation& where) const {
  if (auto it = functions_.find(id); it != functions_.end()) return it->second;
  throw InputError(where, "no time function with id '" + std::string(id) + "'; defined: " + known_ids(functions_));
}

void Model::add_deck_grid(DeckGrid grid) {
  const std::string id = grid.id;
  grids_.insert_or_assign(id, std::move(grid));
}

const DeckGrid& Model::deck_grid(std::string_view id, const SourceLocation& where) const {
  if (auto it = grids_.find(id); it != grids_.end()) return it->second;
  throw InputError(where, "no grillage with id '" + std::string(id) + "'; defined: " + known_ids(grids_));
}

void Model::add_moving_load(std::shared_ptr<const MovingLoad> load) { moving_loads_.push_back(std::move(load)); }

}  // namespace trestle
