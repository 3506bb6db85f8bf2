#pragma once
// 2D beam in the x-z plane (DOFs ux, uz, ry at each node): axial bar plus Euler-Bernoulli
// bending (Timoshenko when the section gives Asz), consistent or lumped mass. Bending uses the
// section's Iy, the second moment for bending in the x-z plane.

#include "core/element.hpp"
#include "elements/beam_properties.hpp"

namespace trestle {

class Beam2d final : public Element {
 public:
  Beam2d(std::string id, std::size_t n1, std::size_t n2, const Vec3& x1, const Vec3& x2,
         BeamProperties props);

  std::string_view type() const override { return "beam2d"; }
  const std::vector<DofRef>& dofs() const override { return dofs_; }
  Eigen::MatrixXd stiffness() const override;
  Eigen::MatrixXd mass() const override;
  bool has_mass() const override { return props_.mass_per_length > 0; }
  double length() const { return length_; }
  Eigen::MatrixXd interpolation(double xi) const override;
  Eigen::MatrixXd interpolation_slope(double xi) const override;
  Eigen::MatrixXd interpolation_curvature(double xi) const override;
  bool vertical_rows(double xi, std::span<double> shape, std::span<double> slope,
                     std::span<double> curvature) const override;
  Eigen::VectorXd local_end_forces(const Eigen::VectorXd& u) const override;
  std::vector<ResponseChannel> response_channels() const override;  // N, V, M at each end
  Eigen::VectorXd fixed_end_forces(double xi, const Vec3& force) const override;

 private:
  Eigen::MatrixXd to_global(const Eigen::MatrixXd& local) const;
  Eigen::MatrixXd transformation() const;  // 6 x 6: local (u, w, theta) from global
  std::vector<DofRef> dofs_;
  double length_, cos_, sin_;
  BeamProperties props_;
};

}  // namespace trestle
