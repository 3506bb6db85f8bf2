#pragma once
// A linear spring and dashpot acting on one DOF: between two nodes (on the same global DOF of
// each), or from one node to the ground. The role of ANSYS COMBIN14 in the seed paper.

#include <optional>

#include "core/element.hpp"

namespace trestle {

class SpringDashpot final : public Element {
 public:
  // n2 == nullopt: grounded. k in N/m (N*m/rad for rotations), c in N*s/m (N*m*s/rad).
  SpringDashpot(std::string id, std::size_t n1, std::optional<std::size_t> n2, Dof dof, double k, double c);

  std::string_view type() const override { return "spring"; }
  const std::vector<DofRef>& dofs() const override { return dofs_; }
  Eigen::MatrixXd stiffness() const override { return pattern() * k_; }
  Eigen::MatrixXd damping() const override { return pattern() * c_; }
  bool has_damping() const override { return c_ > 0; }

 private:
  Eigen::MatrixXd pattern() const;
  std::vector<DofRef> dofs_;
  double k_, c_;
};

}  // namespace trestle
