#pragma once
// A pretensioned cable between two nodes: a straight bar carrying an initial tension T, linear
// about that pretensioned state. Its stiffness has two parts in the cable's direction e:
//   K = (E A / L) e e'  +  (T / L) (I - e e')
// the elastic axial stiffness, and the geometric stiffness of the tension across the chord
// (a taut string resists a sideways push by T / L). Translational DOFs only; mass lumped at the
// ends. The kernel is linear, so the cable cannot go slack: it is valid while its axial force
// T + (E A / L) elongation stays positive, which axial_force() reports.

#include "core/element.hpp"

namespace example {

struct CableProperties {
  double E = 0;           // Pa
  double A = 0;           // m^2
  double density = 0;     // kg/m^3 (0: no mass)
  double pretension = 0;  // N, > 0
};

class Cable final : public trestle::Element {
 public:
  // x1, x2: node coordinates; dimension 2 (ux, uz) or 3 (ux, uy, uz).
  Cable(std::string id, std::size_t n1, std::size_t n2, const trestle::Vec3& x1, const trestle::Vec3& x2,
        int dimension, const CableProperties& props);

  std::string_view type() const override { return "cable"; }
  const std::vector<trestle::DofRef>& dofs() const override { return dofs_; }
  Eigen::MatrixXd stiffness() const override;
  Eigen::MatrixXd mass() const override;
  bool has_mass() const override { return props_.density > 0; }
  // The axial force (N, tension positive) at element displacements u (ordered like dofs()),
  // as the one entry of local_end_forces().
  double axial_force(const Eigen::VectorXd& u) const;
  Eigen::VectorXd local_end_forces(const Eigen::VectorXd& u) const override {
    return Eigen::VectorXd::Constant(1, axial_force(u));
  }

 private:
  std::vector<trestle::DofRef> dofs_;
  Eigen::VectorXd direction_;  // unit vector from n1 to n2 over the node's translations
  double length_;
  CableProperties props_;
};

}  // namespace example
