#include "elements/frame3d.hpp"

#include <cmath>

#include "elements/beam_matrices.hpp"

namespace trestle {

Frame3d::Frame3d(std::string id, std::size_t n1, std::size_t n2, const Vec3& x1, const Vec3& x2,
                 const Vec3& vecxz, BeamProperties props)
    : Element(std::move(id)), props_(props) {
  for (std::size_t n : {n1, n2})
    for (Dof d : all_dofs_3d) dofs_.push_back({n, d});
  const Eigen::Vector3d a(x1[0], x1[1], x1[2]), b(x2[0], x2[1], x2[2]), v(vecxz[0], vecxz[1], vecxz[2]);
  length_ = (b - a).norm();
  if (!(length_ > 0)) throw ModelError("frame3d '" + this->id() + "': its two nodes coincide");
  const Eigen::Vector3d ex = (b - a) / length_;
  Eigen::Vector3d ey = v.cross(ex);
  if (ey.norm() < 1e-8 * std::max(1.0, v.norm()))
    throw ModelError("frame3d '" + this->id() + "': vecxz is parallel to the member; give a vecxz that is not");
  ey.normalize();
  const Eigen::Vector3d ez = ex.cross(ey);
  rotation_.row(0) = ex;
  rotation_.row(1) = ey;
  rotation_.row(2) = ez;
}

Eigen::MatrixXd Frame3d::local_stiffness() const {
  const auto& p = props_;
  const double L = length_;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(12, 12);
  beam::scatter(k, beam::bar_stiffness(p.E * p.A / L), {0, 6});
  beam::scatter(k, beam::bar_stiffness(p.G * p.J / L), {3, 9});
  // Bending in local x-y (v, theta_z) uses Iz and Asy; in local x-z (w, theta_y) Iy and Asz.
  const double phi_y = beam::shear_parameter(p.E, p.Iz, p.G, p.Asy, L);
  const double phi_z = beam::shear_parameter(p.E, p.Iy, p.G, p.Asz, L);
  beam::scatter(k, beam::bending_stiffness(p.E * p.Iz, L, phi_y), {1, 5, 7, 11});
  beam::scatter(k, beam::flip_rotation_sign(beam::bending_stiffness(p.E * p.Iy, L, phi_z)), {2, 4, 8, 10});
  return k;
}

Eigen::MatrixXd Frame3d::local_mass() const {
  const auto& p = props_;
  const double L = length_;
  const double m = p.mass_per_length * L;
  const double mr = p.rotary_mass_per_length * L;
  Eigen::MatrixXd mm = Eigen::MatrixXd::Zero(12, 12);
  if (p.mass_form == MassForm::lumped) {
    for (int i : {0, 1, 2, 6, 7, 8}) mm(i, i) = m / 2;
    mm(3, 3) = mm(9, 9) = mr / 2;
    return mm;
  }
  beam::scatter(mm, beam::bar_consistent_mass(m), {0, 6});
  beam::scatter(mm, beam::bar_consistent_mass(mr), {3, 9});
  beam::scatter(mm, beam::bending_consistent_mass(m, L), {1, 5, 7, 11});
  beam::scatter(mm, beam::flip_rotation_sign(beam::bending_consistent_mass(m, L)), {2, 4, 8, 10});
  return mm;
}

Eigen::MatrixXd Frame3d::transformation() const {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(12, 12);
  for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = rotation_;
  return T;
}

Eigen::MatrixXd Frame3d::to_global(const Eigen::MatrixXd& local) const {
  const Eigen::MatrixXd T = transformation();
  return T.transpose() * local * T;
}

namespace {

// Local interpolation rows (3 x 12) n: translation linear along the axis (n(0, 0) = a0,
// n(0, 6) = a6), Hermite across it (h: n(1, 1, 5, 7, 11) = h0..h3 and n(2, 2, 4, 8, 10) = h0, -h1,
// h2, -h3), with theta_y = -dw/dx.

// R' n T with T = diag(R, R, R, R) for those rows n, block by block, in fixed
// sizes: called for every wheel at every step (three times), so it must not allocate beyond its
// result. A block of n has one nonzero a column (diag(a0, h0, h0), diag(a6, h2, h2), and h1 or h3
// at (1, 2) and minus it at (2, 1)), so R' n_b is one product a coefficient: the dense product's
// other terms are zeros, which change no sum but the sign of a zero one. Then (R' n_b) R as
// before. Equal to the dense R' n_b R (tests/test_beam_elements.cpp).
Eigen::MatrixXd to_global_rows(const Eigen::Matrix3d& R, double a0, double a6, const Eigen::Vector4d& h) {
  Eigen::MatrixXd out(3, 12);
  Eigen::Matrix3d t;
  for (int b = 0; b < 4; ++b) {
    if (b % 2 == 0) {  // diagonal: t(i, j) = R(j, i) d_j
      const double d[3] = {b == 0 ? a0 : a6, h[b], h[b]};
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) t(i, j) = R(j, i) * d[j];
    } else {  // rotations: n_b(1, 2) = h, n_b(2, 1) = -h
      const double hb = h[b];
      for (int i = 0; i < 3; ++i) t(i, 0) = 0.0, t(i, 1) = R(2, i) * -hb, t(i, 2) = R(1, i) * hb;
    }
    out.block<3, 3>(0, 3 * b) = t * R;
  }
  return out;
}

// Row 2 (global z) of to_global_rows(R, a0, a6, h) into `out` (12 long), for a wheel's rows:
// row 2 of R' n_b, then its products with R's columns, in the order of the 3 x 3 product, so
// the values are those of the full rows (tests/test_beam_elements.cpp).
void to_global_vertical_row(const Eigen::Matrix3d& R, double a0, double a6, const Eigen::Vector4d& h,
                            std::span<double> out) {
  for (int b = 0; b < 4; ++b) {
    double t[3];
    if (b % 2 == 0) {
      const double d[3] = {b == 0 ? a0 : a6, h[b], h[b]};
      for (int j = 0; j < 3; ++j) t[j] = R(j, 2) * d[j];
    } else {
      t[0] = 0.0, t[1] = R(2, 2) * -h[b], t[2] = R(1, 2) * h[b];
    }
    for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>(3 * b + c)] = t[0] * R(0, c) + (t[1] * R(1, c) + t[2] * R(2, c));
  }
}

}  // namespace

bool Frame3d::vertical_rows(double xi, std::span<double> shape, std::span<double> slope,
                            std::span<double> curvature) const {
  if (!shape.empty()) to_global_vertical_row(rotation_, 1 - xi, xi, beam::hermite(xi, length_), shape);
  if (!slope.empty()) to_global_vertical_row(rotation_, -1 / length_, 1 / length_, beam::hermite_slope(xi, length_), slope);
  if (!curvature.empty()) to_global_vertical_row(rotation_, 0, 0, beam::hermite_curvature(xi, length_), curvature);
  return true;
}

Eigen::MatrixXd Frame3d::interpolation(double xi) const {
  return to_global_rows(rotation_, 1 - xi, xi, beam::hermite(xi, length_));
}

Eigen::MatrixXd Frame3d::interpolation_slope(double xi) const {
  return to_global_rows(rotation_, -1 / length_, 1 / length_, beam::hermite_slope(xi, length_));
}

Eigen::MatrixXd Frame3d::interpolation_curvature(double xi) const {
  // The axial part is linear: no curvature.
  return to_global_rows(rotation_, 0, 0, beam::hermite_curvature(xi, length_));
}

Eigen::VectorXd Frame3d::local_end_forces(const Eigen::VectorXd& u) const {
  return local_stiffness() * (transformation() * u);
}

std::vector<ResponseChannel> Frame3d::response_channels() const {
  static const char* const labels[6] = {"N", "Vy", "Vz", "T", "My", "Mz"};
  std::vector<ResponseChannel> out;
  for (int end = 1; end <= 2; ++end)
    for (int k = 0; k < 6; ++k) out.push_back({labels[k], k < 3 ? "N" : "N*m", end, k});
  return out;
}

Eigen::MatrixXd Frame3d::stiffness() const { return to_global(local_stiffness()); }
Eigen::MatrixXd Frame3d::mass() const { return to_global(local_mass()); }

// Both local_end_forces() are T K u (T: local DOFs from global), so the fixed-end forces are
// -T N' F with the same interpolation that spreads the force onto the nodes.
Eigen::VectorXd Frame3d::fixed_end_forces(double xi, const Vec3& force) const {
  const Eigen::Vector3d f(force[0], force[1], force[2]);
  return -(transformation() * (interpolation(xi).transpose() * f));
}

}  // namespace trestle
