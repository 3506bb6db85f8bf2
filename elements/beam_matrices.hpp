#pragma once
// Local matrices of a straight prismatic beam, shared by the 2D beam and the 3D frame.
// Bending blocks are ordered (w1, theta1, w2, theta2) for bending in the local x-y plane,
// where theta = +dv/dx (rotation about local z). For bending in the local x-z plane the
// rotation about local y is theta = -dw/dx, so the coupling terms change sign: see
// flip_rotation_sign().

#include <Eigen/Dense>

namespace trestle::beam {

using Mat4 = Eigen::Matrix4d;

// Bending stiffness with optional shear flexibility (Timoshenko). phi = 12 EI / (G As L^2);
// phi = 0 gives Euler-Bernoulli. (Przemieniecki, Theory of Matrix Structural Analysis, 1968.)
inline Mat4 bending_stiffness(double EI, double L, double phi) {
  const double k = EI / (L * L * L * (1.0 + phi));
  Mat4 m;
  m << 12, 6 * L, -12, 6 * L,
       6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L,
       -12, -6 * L, 12, -6 * L,
       6 * L, (2 - phi) * L * L, -6 * L, (4 + phi) * L * L;
  return k * m;
}

// Consistent translational mass of the cubic (Euler-Bernoulli) shape functions; mass = rho A L.
inline Mat4 bending_consistent_mass(double mass, double L) {
  Mat4 m;
  m << 156, 22 * L, 54, -13 * L,
       22 * L, 4 * L * L, 13 * L, -3 * L * L,
       54, 13 * L, 156, -22 * L,
       -13 * L, -3 * L * L, -22 * L, 4 * L * L;
  return (mass / 420.0) * m;
}

// Converts a block from the (v, +dv/dx) convention to (w, -dw/dx).
inline Mat4 flip_rotation_sign(const Mat4& m) {
  const Eigen::Vector4d s(1, -1, 1, -1);
  return s.asDiagonal() * m * s.asDiagonal();
}

// Two-node bar block [1 -1; -1 1] * k and consistent [2 1; 1 2] * m / 6.
inline Eigen::Matrix2d bar_stiffness(double k) {
  Eigen::Matrix2d m;
  m << k, -k, -k, k;
  return m;
}
inline Eigen::Matrix2d bar_consistent_mass(double mass) {
  Eigen::Matrix2d m;
  m << 2, 1, 1, 2;
  return (mass / 6.0) * m;
}

// Shear flexibility parameter; 0 when no shear area is given.
inline double shear_parameter(double E, double I, double G, double As, double L) {
  return (As > 0 && G > 0) ? 12.0 * E * I / (G * As * L * L) : 0.0;
}

// Places a block into a larger matrix at the given local indices.
template <class Block, std::size_t N>
void scatter(Eigen::MatrixXd& into, const Block& block, const int (&idx)[N]) {
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j)
      into(idx[i], idx[j]) += block(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
}

}  // namespace trestle::beam

namespace trestle::beam {

// Cubic Hermite shape functions at xi for (w1, dw/dx1, w2, dw/dx2) on a member of length L.
inline Eigen::Vector4d hermite(double xi, double L) {
  const double x2 = xi * xi, x3 = x2 * xi;
  return {1 - 3 * x2 + 2 * x3, L * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, L * (x3 - x2)};
}

}  // namespace trestle::beam

namespace trestle::beam {

// d/dx of the Hermite functions above (x = xi L).
inline Eigen::Vector4d hermite_slope(double xi, double L) {
  const double x2 = xi * xi;
  return {(-6 * xi + 6 * x2) / L, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / L, 3 * x2 - 2 * xi};
}

}  // namespace trestle::beam

namespace trestle::beam {

// d2/dx2 of the Hermite functions (x = xi L).
inline Eigen::Vector4d hermite_curvature(double xi, double L) {
  return {(-6 + 12 * xi) / (L * L), (-4 + 6 * xi) / L, (6 - 12 * xi) / (L * L), (6 * xi - 2) / L};
}

}  // namespace trestle::beam
