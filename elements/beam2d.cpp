#include "elements/beam2d.hpp"

#include <cmath>

#include "elements/beam_matrices.hpp"

namespace trestle {

Beam2d::Beam2d(std::string id, std::size_t n1, std::size_t n2, const Vec3& x1, const Vec3& x2,
               BeamProperties props)
    : Element(std::move(id)), props_(props) {
  for (std::size_t n : {n1, n2})
    for (Dof d : all_dofs_2d) dofs_.push_back({n, d});
  const double dx = x2[0] - x1[0], dz = x2[2] - x1[2];
  length_ = std::hypot(dx, dz);
  if (std::abs(x2[1] - x1[1]) > 1e-12 * std::max(1.0, length_))
    throw ModelError("beam2d '" + this->id() + "': its nodes must lie in one x-z plane (same y)");
  if (!(length_ > 0)) throw ModelError("beam2d '" + this->id() + "': its two nodes coincide");
  cos_ = dx / length_;
  sin_ = dz / length_;
}

Eigen::MatrixXd Beam2d::transformation() const {
  // Local (u, w, theta) from global (ux, uz, ry): u = c ux + s uz, w = -s ux + c uz, and the
  // rotation axis (y) is shared.
  Eigen::Matrix3d r;
  r << cos_, sin_, 0, -sin_, cos_, 0, 0, 0, 1;
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(6, 6);
  T.block<3, 3>(0, 0) = r;
  T.block<3, 3>(3, 3) = r;
  return T;
}

Eigen::MatrixXd Beam2d::to_global(const Eigen::MatrixXd& local) const {
  const Eigen::MatrixXd T = transformation();
  return T.transpose() * local * T;
}

Eigen::MatrixXd Beam2d::interpolation(double xi) const {
  const Eigen::Vector4d h = beam::hermite(xi, length_);
  Eigen::MatrixXd n = Eigen::MatrixXd::Zero(2, 6);  // local (u, w) from local DOFs
  n(0, 0) = 1 - xi;
  n(0, 3) = xi;
  n(1, 1) = h[0], n(1, 2) = -h[1], n(1, 4) = h[2], n(1, 5) = -h[3];
  Eigen::MatrixXd to_xz(3, 2);  // global (x, y, z) from local (u, w)
  to_xz << cos_, -sin_, 0, 0, sin_, cos_;
  return to_xz * n * transformation();
}

Eigen::MatrixXd Beam2d::stiffness() const {
  const auto& p = props_;
  const double L = length_;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(6, 6);
  beam::scatter(k, beam::bar_stiffness(p.E * p.A / L), {0, 3});
  const double phi = beam::shear_parameter(p.E, p.Iy, p.G, p.Asz, L);
  beam::scatter(k, beam::flip_rotation_sign(beam::bending_stiffness(p.E * p.Iy, L, phi)), {1, 2, 4, 5});
  return to_global(k);
}

Eigen::MatrixXd Beam2d::mass() const {
  const double m = props_.mass_per_length * length_;
  Eigen::MatrixXd mm = Eigen::MatrixXd::Zero(6, 6);
  if (props_.mass_form == MassForm::lumped) {
    for (int i : {0, 1, 3, 4}) mm(i, i) = m / 2;
    return to_global(mm);
  }
  beam::scatter(mm, beam::bar_consistent_mass(m), {0, 3});
  beam::scatter(mm, beam::flip_rotation_sign(beam::bending_consistent_mass(m, length_)), {1, 2, 4, 5});
  return to_global(mm);
}

Eigen::MatrixXd Beam2d::interpolation_slope(double xi) const {
  const Eigen::Vector4d h = beam::hermite_slope(xi, length_);
  Eigen::MatrixXd n = Eigen::MatrixXd::Zero(2, 6);
  n(0, 0) = -1 / length_;
  n(0, 3) = 1 / length_;
  n(1, 1) = h[0], n(1, 2) = -h[1], n(1, 4) = h[2], n(1, 5) = -h[3];
  Eigen::MatrixXd to_xz(3, 2);
  to_xz << cos_, -sin_, 0, 0, sin_, cos_;
  return to_xz * n * transformation();
}

Eigen::MatrixXd Beam2d::interpolation_curvature(double xi) const {
  const Eigen::Vector4d h = beam::hermite_curvature(xi, length_);
  Eigen::MatrixXd n = Eigen::MatrixXd::Zero(2, 6);
  n(1, 1) = h[0], n(1, 2) = -h[1], n(1, 4) = h[2], n(1, 5) = -h[3];
  Eigen::MatrixXd to_xz(3, 2);
  to_xz << cos_, -sin_, 0, 0, sin_, cos_;
  return to_xz * n * transformation();
}

Eigen::VectorXd Beam2d::local_end_forces(const Eigen::VectorXd& u) const {
  return transformation() * (stiffness() * u);
}

std::vector<ResponseChannel> Beam2d::response_channels() const {
  std::vector<ResponseChannel> out;
  for (int end = 1; end <= 2; ++end)  // V acts along local z, M about local y
    for (ResponseChannel c : {ResponseChannel{"N", "N", end, 0}, {"V", "N", end, 2}, {"M", "N*m", end, 4}}) out.push_back(c);
  return out;
}

namespace {
// Row 2 (global z) of to_xz n T, from the local rows n_u (axial) and n_w (transverse) and the
// direction cosines, into `out` (6 long): (s n_u + c n_w) T, summed in the order of the dense
// products, so the values are those of the full rows (tests/test_beam_elements.cpp).
void vertical_row(double c, double s, const double n_u[6], const double n_w[6], std::span<double> out) {
  double r[6];
  for (int k = 0; k < 6; ++k) r[k] = s * n_u[k] + c * n_w[k];
  // T's blocks [[c, s, 0], [-s, c, 0], [0, 0, 1]] at each node.
  for (int node = 0; node < 2; ++node) {
    const double* q = r + 3 * node;
    double* o = out.data() + 3 * node;
    o[0] = q[0] * c + q[1] * -s;
    o[1] = q[0] * s + q[1] * c;
    o[2] = q[2];
  }
}
}  // namespace

bool Beam2d::vertical_rows(double xi, std::span<double> shape, std::span<double> slope,
                           std::span<double> curvature) const {
  const auto rows = [&](const Eigen::Vector4d& h, double u0, double u3, std::span<double> out) {
    const double n_u[6] = {u0, 0, 0, u3, 0, 0};
    const double n_w[6] = {0, h[0], -h[1], 0, h[2], -h[3]};
    vertical_row(cos_, sin_, n_u, n_w, out);
  };
  if (!shape.empty()) rows(beam::hermite(xi, length_), 1 - xi, xi, shape);
  if (!slope.empty()) rows(beam::hermite_slope(xi, length_), -1 / length_, 1 / length_, slope);
  if (!curvature.empty()) rows(beam::hermite_curvature(xi, length_), 0, 0, curvature);
  return true;
}

// Both local_end_forces() are T K u (T: local DOFs from global), so the fixed-end forces are
// -T N' F with the same interpolation that spreads the force onto the nodes.
Eigen::VectorXd Beam2d::fixed_end_forces(double xi, const Vec3& force) const {
  const Eigen::Vector3d f(force[0], force[1], force[2]);
  return -(transformation() * (interpolation(xi).transpose() * f));
}

}  // namespace trestle
