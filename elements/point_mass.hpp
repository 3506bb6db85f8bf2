#pragma once
// A point mass at a node, with optional rotary inertias about the global axes. The role of
// ANSYS MASS21 in the seed paper. In a 2D model only Iyy has a DOF to act on.

#include "core/element.hpp"

namespace trestle {

class PointMass final : public Element {
 public:
  PointMass(std::string id, std::size_t node, int dimension, double mass, const Vec3& rotary_inertia);

  std::string_view type() const override { return "point_mass"; }
  const std::vector<DofRef>& dofs() const override { return dofs_; }
  Eigen::MatrixXd stiffness() const override { return zero(); }
  Eigen::MatrixXd mass() const override { return diagonal_.asDiagonal(); }
  bool has_mass() const override { return true; }

 private:
  std::vector<DofRef> dofs_;
  Eigen::VectorXd diagonal_;
};

}  // namespace trestle
