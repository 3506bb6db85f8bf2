#include "core/element.hpp"

#include <algorithm>

namespace trestle {

namespace {
// Row 2 of N into `out`, or zeros when N is empty (an element with a shape but no slope).
void copy_vertical_row(const Eigen::MatrixXd& N, std::span<double> out) {
  if (out.empty()) return;
  if (N.size() == 0) return std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = N(2, static_cast<Eigen::Index>(i));
}
}  // namespace

bool Element::vertical_rows(double xi, std::span<double> shape, std::span<double> slope,
                            std::span<double> curvature) const {
  const Eigen::MatrixXd N = interpolation(xi);
  if (N.size() == 0) return false;
  copy_vertical_row(N, shape);
  if (!slope.empty()) copy_vertical_row(interpolation_slope(xi), slope);
  if (!curvature.empty()) copy_vertical_row(interpolation_curvature(xi), curvature);
  return true;
}

}  // namespace trestle
