#pragma once
// 12-DOF straight 3D frame member: axial, torsion (St Venant), bending about both local axes
// (Euler-Bernoulli, or Timoshenko where the section gives shear areas), consistent or lumped
// mass. The grillage member.
//
// Local axes follow OpenSees' geomTransf convention: local x runs from node 1 to node 2;
// `vecxz` is any vector in the local x-z plane; local y = vecxz x local x; local z = x x y.
// For a horizontal member with vecxz = global Z, local z is vertical and Iy is the vertical
// bending inertia.

#include <Eigen/Dense>

#include "core/element.hpp"
#include "elements/beam_properties.hpp"

namespace trestle {

class Frame3d final : public Element {
 public:
  Frame3d(std::string id, std::size_t n1, std::size_t n2, const Vec3& x1, const Vec3& x2,
          const Vec3& vecxz, BeamProperties props);

  std::string_view type() const override { return "frame3d"; }
  const std::vector<DofRef>& dofs() const override { return dofs_; }
  Eigen::MatrixXd stiffness() const override;
  Eigen::MatrixXd mass() const override;
  bool has_mass() const override { return props_.mass_per_length > 0 || props_.rotary_mass_per_length > 0; }

  double length() const { return length_; }
  // Rows are local x, y, z in global components.
  const Eigen::Matrix3d& rotation() const { return rotation_; }
  Eigen::MatrixXd local_stiffness() const;
  Eigen::MatrixXd interpolation(double xi) const override;
  Eigen::MatrixXd interpolation_slope(double xi) const override;
  Eigen::MatrixXd interpolation_curvature(double xi) const override;
  bool vertical_rows(double xi, std::span<double> shape, std::span<double> slope,
                     std::span<double> curvature) const override;
  Eigen::VectorXd local_end_forces(const Eigen::VectorXd& u) const override;
  std::vector<ResponseChannel> response_channels() const override;  // N, Vy, Vz, T, My, Mz at each end
  Eigen::VectorXd fixed_end_forces(double xi, const Vec3& force) const override;
  Eigen::MatrixXd local_mass() const;

 private:
  Eigen::MatrixXd to_global(const Eigen::MatrixXd& local) const;
  Eigen::MatrixXd transformation() const;  // 12 x 12: local DOFs from global
  std::vector<DofRef> dofs_;
  double length_;
  Eigen::Matrix3d rotation_;
  BeamProperties props_;
};

}  // namespace trestle
