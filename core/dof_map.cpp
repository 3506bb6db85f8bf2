#include "core/dof_map.hpp"

#include <stdexcept>

namespace trestle {

DofMap::DofMap(const Model& model) : model_(model), slot_of_dof_(6, -1) {
  const auto dofs = model.node_dofs();
  per_node_ = dofs.size();
  for (std::size_t k = 0; k < dofs.size(); ++k) slot_of_dof_[static_cast<int>(dofs[k])] = static_cast<int>(k);
  codes_.resize(model.n_nodes() * per_node_);
  for (std::size_t n = 0; n < model.n_nodes(); ++n) {
    for (std::size_t k = 0; k < per_node_; ++k) {
      const DofRef ref{n, dofs[k]};
      if (model.fixed().count({n, dofs[k]})) {
        codes_[n * per_node_ + k] = -static_cast<int>(fixed_dofs_.size()) - 1;
        fixed_dofs_.push_back(ref);
      } else {
        codes_[n * per_node_ + k] = static_cast<int>(free_dofs_.size());
        free_dofs_.push_back(ref);
      }
    }
  }
}

int DofMap::code(std::size_t node, Dof dof) const {
  const int slot = slot_of_dof_[static_cast<int>(dof)];
  if (slot < 0 || node >= model_.n_nodes()) throw std::logic_error("DofMap: DOF not in the model");
  return codes_[node * per_node_ + static_cast<std::size_t>(slot)];
}

std::string DofMap::describe(const DofRef& d) const {
  return "node '" + model_.nodes()[d.node].id + "' DOF " + std::string(dof_name(d.dof));
}

}  // namespace trestle
