#pragma once
// DOF numbering. Free DOFs get equation numbers 0..n_free-1 (node by node, in node order);
// fixed DOFs are eliminated from the equations and numbered separately for reactions.

#include <string>
#include <vector>

#include "core/element.hpp"
#include "core/model.hpp"

namespace trestle {

class DofMap {
 public:
  explicit DofMap(const Model& model);

  std::size_t n_free() const { return free_dofs_.size(); }
  std::size_t n_fixed() const { return fixed_dofs_.size(); }

  // Equation number of a free DOF, or -1 when the DOF is fixed.
  int equation(std::size_t node, Dof dof) const {
    const int c = code(node, dof);
    return c >= 0 ? c : -1;
  }
  // Index among the fixed DOFs, or -1 when the DOF is free.
  int fixed_index(std::size_t node, Dof dof) const {
    const int c = code(node, dof);
    return c < 0 ? -c - 1 : -1;
  }

  const DofRef& free_dof(std::size_t equation) const { return free_dofs_[equation]; }
  const DofRef& fixed_dof(std::size_t index) const { return fixed_dofs_[index]; }
  // "node 'n12' DOF uz" for messages.
  std::string describe(const DofRef& d) const;

 private:
  int code(std::size_t node, Dof dof) const;
  const Model& model_;
  std::vector<int> slot_of_dof_;  // index of Dof in a node's DOF list, -1 if absent
  std::size_t per_node_;
  std::vector<int> codes_;  // >=0: equation; <0: -(fixed index)-1
  std::vector<DofRef> free_dofs_;
  std::vector<DofRef> fixed_dofs_;
};

}  // namespace trestle
